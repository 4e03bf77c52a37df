#include "analysis/game_checks.hpp"

#include "synth/gr1_fixpoint.hpp"

namespace mnemo::analysis {

bool system_initially_wins(const SymbolicGame& game, const bdd& winning, InitSemantics semantics) {
  if (semantics == InitSemantics::Robotics) return (game.env_init & game.sys_init & !winning) == bddfalse;
  const bdd choosable = bdd_exist(game.sys_init & winning, game.outputs);
  return bdd_appall(game.env_init, choosable, bddop_imp, game.inputs) == bddtrue;
}

bool environment_initially_wins(const SymbolicGame& game, const bdd& winning) {
  return (game.env_init & game.sys_init & !winning) == bddfalse;
}

bdd joint_step(const SymbolicGame& game, const bdd& target) {
  const bdd env_stuck = !bdd_exist(game.env_trans, game.next_inputs);
  return bdd_appex(game.env_trans, game.system_can(target), bddop_and, game.next_inputs) | env_stuck;
}

namespace {

template <class Pre>
bdd greatest_run(const SymbolicGame& game, Pre step) {
  bdd x = bddtrue;
  for (;;) {
    bdd next = step(game.prime(x));
    if (next == x) return x;
    x = next;
  }
}

}  // namespace

bdd generalized_buchi(const SymbolicGame& game, const std::vector<bdd>& goals, const Step& step) {
  bdd z = bddtrue;
  for (;;) {
    bdd next_z = z;
    for (const bdd& goal : goals) {
      const bdd reach_goal = goal & game.prime(next_z);
      bdd y = bddfalse;
      for (;;) {
        bdd next_y = step(reach_goal | game.prime(y));
        if (next_y == y) break;
        y = next_y;
      }
      next_z &= y;
    }
    if (next_z == z) return z;
    z = next_z;
  }
}

bdd sys_can_run(const SymbolicGame& game) {
  return greatest_run(game, [&](const bdd& t) { return joint_step(game, t); });
}

bdd sys_can_visit(const SymbolicGame& game, const std::vector<bdd>& goals) {
  return generalized_buchi(game, goals, [&](const bdd& t) { return joint_step(game, t); });
}

bdd sys_safety_winning(const SymbolicGame& game) {
  return greatest_run(game, [&](const bdd& t) { return game.cpre(t); });
}

bdd env_step(const SymbolicGame& game, const bdd& target) {
  return bdd_appex(game.env_trans, target, bddop_and, game.next_inputs & game.next_outputs);
}

bdd epre(const SymbolicGame& game, const bdd& target) {
  const bdd forced = bdd_appall(game.sys_trans, target, bddop_imp, game.next_outputs);
  return bdd_appex(game.env_trans, forced, bddop_and, game.next_inputs);
}

bdd env_can_run(const SymbolicGame& game) {
  return greatest_run(game, [&](const bdd& t) { return env_step(game, t); });
}

bdd env_can_visit(const SymbolicGame& game) {
  return generalized_buchi(game, game.env_liveness, [&](const bdd& t) { return env_step(game, t); });
}

bdd env_safety_winning(const SymbolicGame& game) {
  return greatest_run(game, [&](const bdd& t) { return epre(game, t); });
}

bdd env_winning(const SymbolicGame& game) {
  return generalized_buchi(game, game.env_liveness, [&](const bdd& t) { return epre(game, t); });
}

bool realizable(const SymbolicGame& game, InitSemantics semantics) {
  FixpointOptions options;
  options.still_winnable = [&](const bdd& z) { return system_initially_wins(game, z, semantics); };
  WinningRegion region = winning_region(game, options);
  return !region.stopped_early && system_initially_wins(game, region.z, semantics);
}

}  // namespace mnemo::analysis
