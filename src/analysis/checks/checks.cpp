#include "analysis/checks/checks.hpp"

#include <algorithm>

#include "analysis/checks/stay_blocks_goal.hpp"
#include "analysis/checks/vacuity.hpp"
#include "analysis/checks/well_separation.hpp"
#include "analysis/checks/losing_initial_states.hpp"
#include "analysis/checks/memory_never_set.hpp"
#include "analysis/checks/pulse_lost_in_motion.hpp"
#include "analysis/checks/trivial_controller.hpp"
#include "analysis/checks/unreachable_region.hpp"
#include "analysis/checks/unused_proposition.hpp"

namespace mnemo::analysis {

const std::vector<CheckInfo>& all_checks() {
  // One line per check, added by the file that implements it.
  static const std::vector<CheckInfo> checks = {
      {kNotWellSeparated, "the robot can force the environment to break its assumptions", check_well_separation},
      {kVacuousRequirement, "a sentence implied by the others, or whose condition never holds", check_vacuity},
      {kStayBlocksGoal, "a stay-there condition that lets the sensors keep the robot from a goal", check_stay_blocks_goal},
      {kTrivialController, "the robot never has to move, or every goal holds from the start", check_trivial_controller},
      {kUnreachableRegion, "a region of the map that no run the safety allows enters", check_unreachable_region},
      {kUnusedProposition, "a sensor no sentence reads, an action no sentence requires or forbids", check_unused_proposition},
      {kMemoryNeverSet, "a memory proposition that no run the safety allows ever sets", check_memory_never_set},
      {kPulseLostInMotion, "a hand-written memory of a sensor without a stay-there: a pulse during a motion is lost",
       check_pulse_lost_in_motion},
      {kLosingInitialStates, "allowed initial states from which the robot loses (with an example)", check_losing_initial_states},
  };
  return checks;
}

std::vector<Finding> run_checks(const Problem& problem) {
  std::vector<Finding> all;
  for (const CheckInfo& c : all_checks()) {
    std::vector<Finding> found = c.run(problem);
    std::stable_sort(found.begin(), found.end(), [](const Finding& a, const Finding& b) {
      return a.diagnostic.where.line < b.diagnostic.where.line;
    });
    all.insert(all.end(), found.begin(), found.end());
  }
  return all;
}

}  // namespace mnemo::analysis
