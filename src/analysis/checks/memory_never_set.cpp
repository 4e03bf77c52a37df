#include "analysis/checks/memory_never_set.hpp"

#include "analysis/checks/support.hpp"
#include "analysis/sentence_game.hpp"

namespace mnemo::analysis {

std::vector<int> memories_never_set(const Problem& problem) {
  if (problem.memories.empty()) return {};
  SentenceGame game(problem);
  const bdd reached = reachable_states(game.game());
  std::vector<int> out;
  for (const auto& m : problem.memories)
    if ((reached & holds(m.var)) == bddfalse) out.push_back(m.var);
  return out;
}

std::vector<Finding> check_memory_never_set(const Problem& problem) {
  std::vector<Finding> out;
  for (int var : memories_never_set(problem)) {
    const Problem::Memory* m = nullptr;
    for (const auto& candidate : problem.memories)
      if (candidate.var == var) m = &candidate;
    const std::string& name = problem.spec.variables[static_cast<std::size_t>(var)].name;
    std::vector<std::string> notes = {
        "it would remember that " + m->remembers + ", but that never happens in any run that keeps the "
        "robot's and the environment's safety (the assumptions and the robot's own sentences rule it out)",
        "so the part of the sentence that waits for it can never start",
        "check the condition against the assumptions and the sentences that keep the robot away"};
    out.push_back(warning(kMemoryNeverSet, sentence_where(problem, m->sentence),
                          "memory proposition '" + name + "' is never set", std::move(notes),
                          m->sentence >= 0 ? std::vector<int>{m->sentence} : std::vector<int>{}));
  }
  return out;
}

}  // namespace mnemo::analysis
