#include "analysis/classify.hpp"

#include "analysis/game_checks.hpp"

namespace mnemo::analysis {

const char* cause_id(Cause c) {
  switch (c) {
    case Cause::None: return "none";
    case Cause::SysInitUnsat: return "sys-init-unsat";
    case Cause::SysSafetyUnsat: return "sys-safety-unsat";
    case Cause::SysSafetyUnsatLater: return "sys-safety-unsat-later";
    case Cause::SysInitVsSafety: return "sys-init-vs-safety";
    case Cause::SysLivenessUnsat: return "sys-liveness-unsat";
    case Cause::SysSafetyUnreal: return "sys-safety-unreal";
    case Cause::SysLivenessUnreal: return "sys-liveness-unreal";
    case Cause::EnvInitUnsat: return "env-init-unsat";
    case Cause::EnvSafetyUnsat: return "env-safety-unsat";
    case Cause::EnvSafetyUnsatLater: return "env-safety-unsat-later";
    case Cause::EnvInitVsSafety: return "env-init-vs-safety";
    case Cause::EnvLivenessUnsat: return "env-liveness-unsat";
    case Cause::EnvSafetyUnreal: return "env-safety-unreal";
    case Cause::EnvLivenessUnreal: return "env-liveness-unreal";
  }
  return "none";
}

std::string cause_words(Cause c) {
  switch (c) {
    case Cause::None: return "no problem found";
    case Cause::SysInitUnsat: return "the robot's initial condition is unsatisfiable";
    case Cause::SysSafetyUnsat:
      return "the robot's safety is unsatisfiable: no single step from the initial state keeps it";
    case Cause::SysSafetyUnsatLater:
      return "the robot's safety is unsatisfiable after several steps: it can be kept for a while, never for ever";
    case Cause::SysInitVsSafety:
      return "the robot's initial condition is inconsistent with its safety: the safety can be kept for ever, "
             "but not from where the robot starts";
    case Cause::SysLivenessUnsat:
      return "a liveness of the robot contradicts its safety: it cannot be reached again and again even if the "
             "environment helps";
    case Cause::SysSafetyUnreal: return "the environment can force the robot to violate its safety";
    case Cause::SysLivenessUnreal: return "the environment can prevent a liveness of the robot";
    case Cause::EnvInitUnsat: return "the environment's initial condition is unsatisfiable";
    case Cause::EnvSafetyUnsat:
      return "the environment's assumptions are unsatisfiable: no single step from the initial state keeps them";
    case Cause::EnvSafetyUnsatLater:
      return "the environment's assumptions are unsatisfiable after several steps";
    case Cause::EnvInitVsSafety:
      return "the environment's initial condition is inconsistent with its assumptions";
    case Cause::EnvLivenessUnsat: return "a liveness assumed of the environment contradicts its safety assumptions";
    case Cause::EnvSafetyUnreal: return "the robot can force the environment to violate its safety assumptions";
    case Cause::EnvLivenessUnreal: return "the robot can prevent a liveness assumed of the environment";
  }
  return "";
}

bool is_environment_side(Cause c) { return c >= Cause::EnvInitUnsat; }

namespace {

// The goals whose check fails alone; all of them when none does alone (it takes them together).
template <class FailsAlone>
std::vector<int> blame(const std::vector<int>& requirements, FailsAlone fails_alone) {
  std::vector<int> out;
  for (std::size_t j = 0; j < requirements.size(); ++j)
    if (fails_alone(j)) out.push_back(requirements[j]);
  if (out.empty()) out = requirements;
  return out;
}

std::vector<int> drop_implicit(std::vector<int> goals) {
  std::erase(goals, -1);
  return goals;
}

Classification classify_system(SentenceGame& sg) {
  SymbolicGame& g = sg.game();
  const InitSemantics sem = sg.problem().semantics;
  auto wins = [&](const bdd& w) { return system_initially_wins(g, w, sem); };
  Classification c;
  if (!wins(bddtrue)) return {false, Cause::SysInitUnsat, {}};
  const bdd can_step = joint_step(g, bddtrue);
  if (!wins(can_step)) return {false, Cause::SysSafetyUnsat, {}};
  const bdd can_run = sys_can_run(g);
  if (!wins(can_run)) return {false, can_run == bddfalse ? Cause::SysSafetyUnsatLater : Cause::SysInitVsSafety, {}};
  if (!wins(sys_can_visit(g, g.sys_liveness))) {
    const std::vector<bdd> goals = g.sys_liveness;
    auto goals_blamed = blame(sg.sys_goal_requirements(), [&](std::size_t j) { return !wins(sys_can_visit(g, {goals[j]})); });
    return {false, Cause::SysLivenessUnsat, drop_implicit(goals_blamed)};
  }
  if (!wins(sys_safety_winning(g))) return {false, Cause::SysSafetyUnreal, {}};
  const std::vector<bdd> goals = g.sys_liveness;
  auto goals_blamed = blame(sg.sys_goal_requirements(), [&](std::size_t j) {
    g.sys_liveness = {goals[j]};
    bool lost = !realizable(g, sem);
    g.sys_liveness = goals;
    return lost;
  });
  return {false, Cause::SysLivenessUnreal, drop_implicit(goals_blamed)};
}

Classification classify_environment(SentenceGame& sg) {
  SymbolicGame& g = sg.game();
  auto wins = [&](const bdd& w) { return environment_initially_wins(g, w); };
  if (g.env_init == bddfalse) return {true, Cause::EnvInitUnsat, {}};
  if (!wins(env_step(g, bddtrue))) return {true, Cause::EnvSafetyUnsat, {}};
  const bdd can_run = env_can_run(g);
  if (!wins(can_run)) return {true, can_run == bddfalse ? Cause::EnvSafetyUnsatLater : Cause::EnvInitVsSafety, {}};
  const std::vector<bdd> goals = g.env_liveness;
  auto alone = [&](std::size_t i, bdd (*check)(const SymbolicGame&)) {
    g.env_liveness = {goals[i]};
    bool lost = !wins(check(g));
    g.env_liveness = goals;
    return lost;
  };
  if (!wins(env_can_visit(g))) {
    auto blamed = blame(sg.env_goal_requirements(), [&](std::size_t i) { return alone(i, env_can_visit); });
    return {true, Cause::EnvLivenessUnsat, drop_implicit(blamed)};
  }
  if (!wins(env_safety_winning(g))) return {true, Cause::EnvSafetyUnreal, {}};
  if (!wins(env_winning(g))) {
    auto blamed = blame(sg.env_goal_requirements(), [&](std::size_t i) { return alone(i, env_winning); });
    return {true, Cause::EnvLivenessUnreal, drop_implicit(blamed)};
  }
  return {true, Cause::None, {}};
}

}  // namespace

Classification classify(SentenceGame& sg) {
  if (!realizable(sg.game(), sg.problem().semantics)) return classify_system(sg);
  return classify_environment(sg);
}

bool system_side_broken(SentenceGame& sg) { return !realizable(sg.game(), sg.problem().semantics); }

bool environment_side_broken(SentenceGame& sg) {
  SymbolicGame& g = sg.game();
  return g.env_init == bddfalse || !environment_initially_wins(g, env_winning(g));
}

}  // namespace mnemo::analysis
