#include "analysis/checks/losing_initial_states.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "analysis/checks/support.hpp"
#include "analysis/sentence_game.hpp"
#include "synth/gr1_fixpoint.hpp"

namespace mnemo::analysis {

LosingStarts losing_starts(const Problem& problem) {
  SentenceGame sentences(problem);
  const SymbolicGame& game = sentences.game();
  const bdd winning = winning_region(game, FixpointOptions{}).z;
  const bdd start = game.env_init & game.sys_init;
  const bdd losing = start & !winning;
  const bdd all = current_cube(game);
  LosingStarts out;
  out.allowed = bdd_satcountset(start, all);
  out.losing = bdd_satcountset(losing, all);
  if (losing != bddfalse) out.example = example_valuation(problem, losing);
  return out;
}

std::vector<Finding> check_losing_initial_states(const Problem& problem) {
  const LosingStarts l = losing_starts(problem);
  if (!l.example || l.losing >= l.allowed) return {};
  std::vector<int> init = sentences_in(problem, Part::EnvInit);
  for (int s : sentences_in(problem, Part::SysInit)) init.push_back(s);
  std::sort(init.begin(), init.end());
  init.erase(std::unique(init.begin(), init.end()), init.end());
  const SourceLocation at = init.empty() ? whole_file(problem) : sentence_where(problem, init.front());
  std::vector<std::string> notes = {
      "for example " + describe_valuation(problem, *l.example) +
          ": from there no controller meets the task, whatever the robot does",
      problem.semantics == InitSemantics::Robotics
          ? "every start the task allows must be winning (LTLMoP's semantics), so these make it unrealizable"
          : "the controller picks its start among the allowed ones and avoids these; if the robot can be put "
            "there, it will lose",
      "say where the robot starts and what it senses at first (initial conditions, or assumptions on the "
      "sensors), or weaken what it cannot meet from there"};
  return {warning(kLosingInitialStates, at,
                  fmt::format("the robot loses from {} of the {} initial states the task allows", std::llround(l.losing),
                              std::llround(l.allowed)),
                  std::move(notes), init)};
}

}  // namespace mnemo::analysis
