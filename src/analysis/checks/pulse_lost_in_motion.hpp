// `pulse-lost-in-motion`: a memory of a sensor written by hand, without the stay-there that keeps it.
//
// A robot proposition v (an action, a custom proposition, a memory) that remembers a sensor's next
// value, G(X v <-> (... X s ... | v ...)) or G((... X s ... | v) -> X v), as Listing 3 of Raman, Xu and
// Kress-Gazit, "Avoiding Forgetfulness" (IROS 2012) writes its memories, is set by LTLMoP's executor
// only when the robot arrives where the chosen step goes (exec/executor.hpp). When the safety lets
// the step that sets v also move the robot, a pulse of s that ends during that motion makes the
// executor choose again from the old state, with s false: v is never set and the event is forgotten
// (the paper's Problem 2). The memory grammar adds G((!v & X s) -> stay) for this; a hand-written
// memory must say it too.
//
// Warned when some state a run reaches (game_support.hpp's reachable_states) with v false has a step
// allowed by both safeties that senses s, sets v and changes the robot's region. The finding is at
// the sentence that defines v, with the fix in the task's own grammar (the stay-there sentence, or
// the memory grammar's own sentence for it), and says whether the task stays realizable with the
// stay-there (checked with the fix added to the safety).
#pragma once

#include <vector>

#include "analysis/checks/finding.hpp"
#include "analysis/problem.hpp"

namespace mnemo::analysis {

inline constexpr const char* kPulseLostInMotion = "pulse-lost-in-motion";

// A robot proposition remembering sensors' next values, found by the requirement's shape.
struct SensorMemory {
  int var = -1;              // the robot proposition
  Formula update;            // F of X v <-> F (or of F -> X v)
  bool iff = true;           // X v <-> F; false: F -> X v
  std::vector<int> sensors;  // the sensors F reads in the next state, in variable order
  int sentence = -1;         // the sentence defining it
};
std::vector<SensorMemory> sensor_memories(const Problem& problem);

std::vector<Finding> check_pulse_lost_in_motion(const Problem& problem);

}  // namespace mnemo::analysis
