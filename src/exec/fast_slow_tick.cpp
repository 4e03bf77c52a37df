// The executor's tick for a fast-slow controller (english/fast_slow.hpp), as LTLMoP's
// runStrategyIterationInstanteousAction runs one (Raman, Piterman and Kress-Gazit, ICRA 2013):
//   1. read every sensor, the completions among them (exec/completion.hpp): where the robot is,
//      which actions have done what they were told;
//   2. the candidates are the moves of the current state whose inputs equal the readings;
//   3. take the first at once (a real transition rather than the self-loop): its changed commands
//      are sent now, and it becomes the current state; their completions are read at later ticks;
//   4. one motion step from where the robot is toward the region the current state commands.
// Nothing waits for an arrival: a move's end, like an action's, is a change of the readings, and
// the controller answers it in the tick it is read. So no choice is ever dropped during a motion,
// and the memory a transition sets is set when it is taken.
#include <algorithm>

#include "exec/executor.hpp"

namespace mnemo {

TickReport Executor::tick_fast_slow() {
  TickReport report;
  read_sensors();
  std::vector<int> cands = candidates();
  if (cands.empty()) {
    report.stuck = true;
    return report;
  }
  if (cands.size() > 1) std::erase(cands, current_);
  next_ = cands.front();
  if (next_ != current_) {
    report.chose = report.committed = true;
    report.from = current_;
    report.to = next_;
    commit();
  }
  next_region_ = current_region();
  const int here = model_.sensed_region(readings_);
  handlers_.motion.goto_region(here >= 0 ? here : next_region_, next_region_);
  return report;
}

}  // namespace mnemo
