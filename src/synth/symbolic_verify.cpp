#include "synth/symbolic_verify.hpp"

#include <fmt/format.h>

#include "diag/diagnostic.hpp"
#include "synth/bdd_manager.hpp"
#include "synth/strategy_step.hpp"
#include "synth/symbolic_export.hpp"
#include "synth/symbolic_game.hpp"

namespace mnemo {

namespace {

bdd conjunction(const std::vector<bdd>& parts) {
  bdd r = bddtrue;
  for (const bdd& p : parts) r &= p;
  return r;
}

bool implies(const bdd& a, const bdd& b) { return bdd_imp(a, b) == bddtrue; }

SymbolicVerifyResult check(const SymbolicGame& game, const SymbolicController& c, const std::vector<bdd>& built,
                           InitSemantics semantics) {
  auto fail = [](std::string why) { return SymbolicVerifyResult{false, std::move(why)}; };
  auto all = [&](const std::vector<std::uint32_t>& ids) {
    std::vector<bdd> out;
    for (std::uint32_t id : ids) out.push_back(built.at(id));
    return out;
  };
  // 1. The specification's game, as functions.
  if (built.at(c.env_init) != game.env_init) return fail("the controller's env_init is not the specification's");
  if (built.at(c.sys_init) != game.sys_init) return fail("the controller's sys_init is not the specification's");
  if (conjunction(all(c.env_trans)) != game.env_trans) return fail("the controller's rho_e is not the specification's");
  if (conjunction(all(c.sys_trans)) != game.sys_trans) return fail("the controller's rho_s is not the specification's");
  if (all(c.env_liveness) != game.env_liveness) return fail("the controller's environment livenesses are not the specification's");
  if (all(c.sys_liveness) != game.sys_liveness) return fail("the controller's goals are not the specification's");

  // 2. Start states and Z.
  const bdd z = built.at(c.z);
  std::vector<int> output_vars;
  for (int k : game.spec.outputs()) output_vars.push_back(BddManager::unprimed(k));
  const bdd starts = c.robotics ? game.env_init & game.sys_init
                                : game.env_init & least_outputs(game.sys_init & z, output_vars, game.outputs);
  if (semantics == InitSemantics::Robotics && !implies(game.env_init & game.sys_init, starts))
    return fail("the robotics semantics demands every state of env_init & sys_init as a start, and the controller "
                "starts only from the least outputs for each input (it was made for the standard semantics)");
  if (semantics == InitSemantics::Standard &&
      bdd_appall(game.env_init, bdd_exist(starts, game.outputs), bddop_imp, game.inputs) != bddtrue)
    return fail("an initial input allowed by env_init has no start state");
  if (!implies(starts, z)) return fail("a start state lies outside the controller's winning region Z");

  // 3. Each goal's layers: a rank certificate under the specification's cpre.
  const bdd next_z = game.prime(z);
  for (std::size_t j = 0; j < c.goals.size(); ++j) {
    const std::vector<bdd> y = all(c.goals[j].y);
    if (y.front() != bddfalse) return fail(fmt::format("goal {}: Y^0 is not empty", j));
    if (!implies(z, y.back())) return fail(fmt::format("goal {}: Z is not inside the goal's layers", j));
    const bdd to_goal = game.sys_liveness[j] & next_z;
    for (std::size_t r = 0; r + 1 < y.size(); ++r) {
      const std::vector<bdd> x = all(c.goals[j].x[r]);
      if (!implies(y[r], y[r + 1])) return fail(fmt::format("goal {}: layer Y^{} is not inside Y^{}", j, r, r + 1));
      bdd layer_union = bddfalse;
      for (const bdd& xi : x) layer_union |= xi;
      if (layer_union != y[r + 1]) return fail(fmt::format("goal {}: Y^{} is not the union of its X layers", j, r + 1));
      const bdd next_lower = game.prime(y[r]);
      for (std::size_t i = 0; i < x.size(); ++i) {
        const bdd unfair = !game.env_liveness[i];
        const bdd target = to_goal | next_lower | (unfair & game.prime(x[i]));
        if (!implies(x[i], game.cpre(target)))
          return fail(fmt::format("goal {}, rank {}, assumption {}: a state of X has an input allowed by rho_e with no "
                                  "move that satisfies rho_s and makes progress toward the goal",
                                  j, r, i));
      }
    }
  }
  return {};
}

}  // namespace

SymbolicVerifyResult verify_symbolic(const Gr1Spec& spec, const SymbolicController& c, InitSemantics semantics,
                                     const std::string& path) {
  if (c.variables != spec.names() || c.num_inputs != spec.inputs().size())
    throw InputError(SourceLocation::whole_file(path), "the symbolic controller's variables are not the specification's",
                     {fmt::format("expected, inputs first: {}", fmt::join(spec.names(), " "))});
  BddManager manager(spec.num_vars(), c.order);
  SymbolicVerifyResult result;
  {
    const std::vector<bdd> built = import_nodes(c);
    SymbolicGame game(spec);
    result = check(game, c, built, semantics);
  }
  return result;
}

}  // namespace mnemo
