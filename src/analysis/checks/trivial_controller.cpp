#include "analysis/checks/trivial_controller.hpp"

#include "analysis/checks/support.hpp"
#include "analysis/game_checks.hpp"
#include "analysis/sentence_game.hpp"
#include "synth/bdd_manager.hpp"

namespace mnemo::analysis {

namespace {

bool has_user_goal(const Problem& problem) { return !sentences_in(problem, Part::SysLiveness).empty(); }

}  // namespace

Triviality triviality(const Problem& problem) {
  Triviality t;
  SentenceGame sentences(problem);
  SymbolicGame& game = sentences.game();
  t.realizable = realizable(game, problem.semantics);
  if (!t.realizable) return t;

  if (has_user_goal(problem)) {
    const bdd steps = reachable_states(game) & game.env_trans & game.sys_trans;
    t.goals_always_hold = true;
    for (const bdd& goal : game.sys_liveness)
      if ((steps & !goal) != bddfalse) t.goals_always_hold = false;
  }

  // Standing still: the region bits (the robot's place) keep their values; without a map, every output.
  std::vector<int> still = problem.region_bits;
  if (still.empty()) still = problem.spec.outputs();
  bdd stays = bddtrue;
  for (int var : still) stays &= bdd_biimp(bdd_ithvar(BddManager::primed(var)), bdd_ithvar(BddManager::unprimed(var)));
  game.sys_trans &= stays;
  t.never_moves = realizable(game, problem.semantics);
  return t;
}

std::vector<Finding> check_trivial_controller(const Problem& problem) {
  const Triviality t = triviality(problem);
  if (!t.never_moves && !t.goals_always_hold) return {};
  const std::vector<int> goals = sentences_in(problem, Part::SysLiveness);
  const SourceLocation at = goals.empty() ? whole_file(problem) : sentence_where(problem, goals.front());
  const bool map = !problem.region_bits.empty();
  std::vector<std::string> notes;
  std::string message;
  if (t.never_moves) {
    message = map ? "the robot never has to move: staying where it starts meets the whole task"
                  : "the controller is trivial: keeping every output constant meets the whole specification";
    notes.push_back(goals.empty() ? "the task has no goal, and standing still keeps every safety"
                                  : "a controller that " + std::string(map ? "never leaves its start region" : "never changes an output") +
                                        " keeps every safety and meets every goal, whatever the environment does");
  } else {
    message = "every goal holds from the start on: no goal asks anything of the robot";
  }
  if (t.goals_always_hold) notes.push_back("every goal holds at every step of every run that keeps the robot's and the environment's safety");
  notes.push_back(goals.empty() ? "add the goals the robot should achieve (visit ..., go to ...)"
                                : "check that the goals name where the robot must go, and that the start and the "
                                  "assumptions do not make them hold already");
  return {warning(kTrivialController, at, std::move(message), std::move(notes), goals)};
}

}  // namespace mnemo::analysis
