#include "analysis/checks/well_separation.hpp"

#include "analysis/checks/game_support.hpp"
#include "analysis/game_checks.hpp"

namespace mnemo::analysis {

namespace {

struct Judgement {
  Separation separation = Separation::WellSeparated;
  bool safety = false;  // the safety assumptions alone are lost there (else a liveness is)
};

Judgement judge(SentenceGame& sg) {
  const SymbolicGame& g = sg.game();
  const bdd init = g.env_init & g.sys_init;
  // No initial state: nothing to separate (sys-init-unsat or env-init-unsat, which explain reports).
  if (init == bddfalse) return {};
  const bdd lost = !env_winning(g);
  bdd where = init & lost;
  Judgement j;
  if (where != bddfalse) {
    j.separation = Separation::FromStart;
  } else {
    where = reachable_states(g) & lost;
    if (where == bddfalse) return {};
    j.separation = Separation::FromReachable;
  }
  j.safety = (where & !env_safety_winning(g)) != bddfalse;
  return j;
}

}  // namespace

SeparationVerdict well_separation(SentenceGame& sg) {
  const Problem& problem = sg.problem();
  sg.select_all();
  const Judgement whole = judge(sg);
  if (whole.separation == Separation::WellSeparated) return {};
  // Removing assumptions one at a time, keeping the rest not well-separated: a 1-minimal set.
  const std::vector<bool> assumption = sentences_of(problem, Side::Environment);
  std::vector<bool> keep(problem.sentences.size(), true);
  for (std::size_t s = 0; s < keep.size(); ++s) {
    if (!assumption[s]) continue;
    keep[s] = false;
    sg.select(keep);
    if (judge(sg).separation == Separation::WellSeparated) keep[s] = true;
  }
  std::vector<int> core;
  for (std::size_t s = 0; s < keep.size(); ++s)
    if (assumption[s] && keep[s]) core.push_back(static_cast<int>(s));
  sg.select_all();
  return {whole.separation, whole.safety, core};
}

std::vector<Finding> check_well_separation(const Problem& problem) {
  SeparationVerdict whole;
  {
    SentenceGame sg(problem);
    whole = well_separation(sg);
  }
  if (whole.separation == Separation::WellSeparated) return {};
  const std::vector<int>& core = whole.core;

  std::string message = std::string("the robot can force the environment to break its ") +
                        (whole.safety ? "safety" : "liveness") + " assumptions " +
                        (whole.separation == Separation::FromStart ? "from the start" : "from a state it can reach");
  std::vector<std::string> notes;
  for (int s : core) notes.push_back("assumption involved: " + cite(problem, s));
  notes.push_back(
      "a controller may then satisfy the task by making the environment break an assumption instead of "
      "doing what it asks: the specification is not well-separated (Maoz and Ringert, 2016)");
  notes.push_back(whole.safety
                      ? "make these assumptions hold whatever the robot does: a sensor's next value should "
                        "never be left without a choice by where the robot is or what it does"
                      : "make these assumptions hold whatever the robot does: a sensor's liveness should not "
                        "depend on the robot's moves (or say which moves it depends on as a guarantee)");
  const int at = core.empty() ? 0 : core.front();
  return {warning_at(kNotWellSeparated, problem, at, std::move(message), std::move(notes), core)};
}

}  // namespace mnemo::analysis
