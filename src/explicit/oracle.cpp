// The explicit-state GR(1) oracle: the same fixpoint as synth/synthesis.hpp (Piterman, Pnueli and
// Sa'ar 2006, with slugs' transition-based livenesses), computed over all 2^n valuations with every
// requirement evaluated on every pair of states. Deliberately naive, so that it is obviously right.
#include <algorithm>
#include <stdexcept>
#include <vector>

#include "explicit/explicit.hpp"

namespace mnemo {

namespace {

using StateSet = std::vector<char>;  // indexed by state: bit k of a state is variable k

// Every requirement evaluated once on every pair (v, w) of states, flattened as v * size + w.
struct ExplicitGame {
  int num_inputs = 0;
  int num_outputs = 0;
  std::size_t size = 0;
  std::vector<std::vector<bool>> valuation;  // of each state
  std::vector<char> env_safe, sys_safe;      // rho_e, rho_s
  std::vector<std::vector<char>> env_live, sys_live;
  StateSet env_init, sys_init;  // on states (they read no primes)

  std::size_t state(std::size_t x, std::size_t y) const { return x | (y << num_inputs); }
};

// f on every pair that `needed` selects (the others stay false: cpre never reads them).
template <class Needed>
std::vector<char> on_pairs(const Formula& f, const ExplicitGame& g, Needed needed) {
  CompiledFormula c(f);
  std::vector<char> r(g.size * g.size, 0);
  for (std::size_t v = 0; v < g.size; ++v)
    for (std::size_t w = 0; w < g.size; ++w)
      if (needed(v, w)) r[v * g.size + w] = c(g.valuation[v], g.valuation[w]) ? 1 : 0;
  return r;
}

StateSet on_states(const Formula& f, const ExplicitGame& g) {
  CompiledFormula c(f);
  StateSet r(g.size);
  for (std::size_t v = 0; v < g.size; ++v) r[v] = c(g.valuation[v], g.valuation[v]) ? 1 : 0;
  return r;
}

ExplicitGame build_game(const Gr1Spec& spec) {
  ExplicitGame g;
  g.num_inputs = static_cast<int>(spec.inputs().size());
  g.num_outputs = spec.num_vars() - g.num_inputs;
  g.size = std::size_t{1} << spec.num_vars();
  g.valuation.resize(g.size);
  for (std::size_t s = 0; s < g.size; ++s)
    for (int k = 0; k < spec.num_vars(); ++k) g.valuation[s].push_back(((s >> k) & 1) != 0);
  // cpre reads rho_e at y' = 0 only (it reads no primed outputs), rho_s only where rho_e holds and
  // the livenesses only where both do: evaluating nothing else saves most of the work.
  const std::size_t outputs_mask = ((std::size_t{1} << g.num_outputs) - 1) << g.num_inputs;
  const std::size_t inputs_mask = (std::size_t{1} << g.num_inputs) - 1;
  g.env_safe = on_pairs(spec.conjunction(Part::EnvTrans), g,
                        [&](std::size_t, std::size_t w) { return (w & outputs_mask) == 0; });
  auto env_allows = [&](std::size_t v, std::size_t w) { return g.env_safe[v * g.size + (w & inputs_mask)] != 0; };
  g.sys_safe = on_pairs(spec.conjunction(Part::SysTrans), g, env_allows);
  auto both_allow = [&](std::size_t v, std::size_t w) { return g.sys_safe[v * g.size + w] != 0; };
  for (const Formula& f : spec.livenesses(Part::EnvLiveness)) g.env_live.push_back(on_pairs(f, g, both_allow));
  for (const Formula& f : spec.livenesses(Part::SysLiveness)) g.sys_live.push_back(on_pairs(f, g, both_allow));
  g.env_init = on_states(spec.conjunction(Part::EnvInit), g);
  g.sys_init = on_states(spec.conjunction(Part::SysInit), g);
  return g;
}

// The controllable predecessor of a set of transitions: the states v from which, for every next
// input x' the environment's safety allows, some next output y' keeps the system's safety and lands
// in `target`. rho_e reads no primed outputs, so it is read at y' = 0.
template <class Target>
StateSet cpre(const ExplicitGame& g, Target target) {
  const std::size_t inputs = std::size_t{1} << g.num_inputs, outputs = std::size_t{1} << g.num_outputs;
  StateSet r(g.size, 0);
  for (std::size_t v = 0; v < g.size; ++v) {
    bool forall = true;
    for (std::size_t x = 0; x < inputs && forall; ++x) {
      if (!g.env_safe[v * g.size + g.state(x, 0)]) continue;
      bool exists = false;
      for (std::size_t y = 0; y < outputs && !exists; ++y) {
        std::size_t w = g.state(x, y);
        exists = g.sys_safe[v * g.size + w] && target(v, w);
      }
      forall = exists;
    }
    r[v] = forall ? 1 : 0;
  }
  return r;
}

// Z = nu Z. /\_j mu Y. \/_i nu X. cpre((J^s_j & Z') | Y' | (!J^e_i & X'))
StateSet winning_states(const ExplicitGame& g) {
  StateSet z(g.size, 1);
  for (;;) {
    StateSet next_z(g.size, 1);
    for (const std::vector<char>& goal : g.sys_live) {
      StateSet y(g.size, 0);
      for (;;) {
        StateSet next_y(g.size, 0);
        for (const std::vector<char>& assumption : g.env_live) {
          StateSet x(g.size, 1);
          for (;;) {
            StateSet next_x = cpre(g, [&](std::size_t v, std::size_t w) {
              std::size_t e = v * g.size + w;
              return (goal[e] && z[w]) || y[w] || (!assumption[e] && x[w]);
            });
            if (next_x == x) break;
            x = std::move(next_x);
          }
          for (std::size_t s = 0; s < g.size; ++s) next_y[s] = next_y[s] || x[s];
        }
        if (next_y == y) break;
        y = std::move(next_y);
      }
      for (std::size_t s = 0; s < g.size; ++s) next_z[s] = next_z[s] && y[s];
    }
    if (next_z == z) return z;
    z = std::move(next_z);
  }
}

}  // namespace

ExplicitVerdicts explicit_verdicts(const Gr1Spec& spec) {
  if (spec.num_vars() > 12)
    throw std::invalid_argument("the explicit oracle enumerates 4^n state pairs: at most 12 variables");
  check_parts(spec);  // the oracle relies on rho_e and the initial conditions reading what slugs allows
  const ExplicitGame g = build_game(spec);
  const StateSet z = winning_states(g);
  const std::size_t inputs = std::size_t{1} << g.num_inputs, outputs = std::size_t{1} << g.num_outputs;
  ExplicitVerdicts r{true, true};
  for (std::size_t x = 0; x < inputs; ++x) {
    if (!g.env_init[g.state(x, 0)]) continue;
    bool some = false, all = true;
    for (std::size_t y = 0; y < outputs; ++y) {
      std::size_t s = g.state(x, y);
      if (!g.sys_init[s]) continue;
      some = some || z[s];
      all = all && z[s];
    }
    r.standard = r.standard && some;
    r.robotics = r.robotics && all;
  }
  return r;
}

ForcedProgress explicit_forced_progress(const Gr1Spec& spec) {
  if (spec.num_vars() > 12)
    throw std::invalid_argument("the explicit oracle enumerates 4^n state pairs: at most 12 variables");
  check_parts(spec);
  const ExplicitGame g = build_game(spec);
  ForcedProgress out;
  out.winning = winning_states(g);
  const StateSet& z = out.winning;
  for (const std::vector<char>& goal : g.sys_live) {
    // Attractor steps within Z: distance k+1 where cpre reaches the goal or distance <= k.
    std::vector<int> distance(g.size, -1);
    for (int k = 1;; ++k) {
      const StateSet reach = cpre(g, [&](std::size_t v, std::size_t w) {
        return (goal[v * g.size + w] && z[w]) || (distance[w] >= 0 && distance[w] < k);
      });
      bool grew = false;
      for (std::size_t s = 0; s < g.size; ++s)
        if (reach[s] && z[s] && distance[s] < 0) distance[s] = k, grew = true;
      if (!grew) break;
    }
    out.distance.push_back(std::move(distance));
  }
  // The same by move cost (a transition costs 1 + the extra of the first MoveCost holding on it):
  // the least total cost within which the system can force the goal.
  std::vector<CompiledFormula> cost_formulas;
  int max_cost = 1;
  for (const MoveCost& c : spec.move_costs) {
    cost_formulas.emplace_back(c.transition);
    max_cost = std::max(max_cost, 1 + c.extra);
  }
  std::vector<int> cost(g.size * g.size, 1);
  for (std::size_t v = 0; v < g.size; ++v)
    for (std::size_t w = 0; w < g.size; ++w)
      for (std::size_t c = 0; c < cost_formulas.size(); ++c)
        if (cost_formulas[c](g.valuation[v], g.valuation[w])) {
          cost[v * g.size + w] = 1 + spec.move_costs[c].extra;
          break;
        }
  out.move_cost = [cost, size = g.size](std::size_t v, std::size_t w) { return cost[v * size + w]; };
  for (const std::vector<char>& goal : g.sys_live) {
    std::vector<int> distance(g.size, -1);
    for (int k = 1, quiet = 0; quiet < max_cost || k <= max_cost; ++k) {
      const StateSet reach = cpre(g, [&](std::size_t v, std::size_t w) {
        const int c = cost[v * g.size + w];
        return (goal[v * g.size + w] && z[w] && c <= k) || (distance[w] >= 0 && distance[w] + c <= k);
      });
      bool grew = false;
      for (std::size_t s = 0; s < g.size; ++s)
        if (reach[s] && z[s] && distance[s] < 0) distance[s] = k, grew = true;
      quiet = grew ? 0 : quiet + 1;
    }
    out.cost.push_back(std::move(distance));
  }
  return out;
}

bool explicit_realizable(const Gr1Spec& spec, InitSemantics semantics) {
  const ExplicitVerdicts r = explicit_verdicts(spec);
  return semantics == InitSemantics::Standard ? r.standard : r.robotics;
}

}  // namespace mnemo
