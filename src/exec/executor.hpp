// The executor: a synthesized controller run as a hybrid controller, by LTLMoP's rules exactly.
//
// The controller is any Strategy (automaton/strategy.hpp): an explicit table or a symbolic
// controller computing each move when it is needed; the executor sees only states and moves.
//
// Start: the state matching the robot's region, the initial actions and the current sensor readings
// (initial states of the controller first; among equals, one with every memory proposition false).
// Each tick:
//   1. read every sensor;
//   2. the candidates are the moves of the CURRENT state whose inputs equal the readings;
//   3. when the candidates differ from last tick's, choose one again: the first in successor order,
//      the current state itself only when it is the sole candidate (a real transition is preferred
//      to the self-loop); this fixes the target region;
//   4. one motion step toward the target region (MotionHandler::goto_region);
//   5. on arrival, set the actions (customs and memory propositions are internal) of the chosen
//      state and make it current. A transition that stays in the region arrives at once, so it
//      commits in the tick it is chosen.
// Because outputs change only on arrival, a sensor reading that changes during a motion makes the
// executor choose again from the old state: the memory the first choice would have set is lost.
// This is Problem 2 of Raman, Xu and Kress-Gazit, "Avoiding Forgetfulness" (IROS 2012), Sec. III,
// and the executor reproduces it on purpose: the cure belongs in the specification (stay there).
// One refinement of step 3 (ExecutionModel::keep_started_moves, on unless `--strategy standard`):
// when the readings change during a motion and some new candidate has exactly the outputs of the
// choice being executed (same target region, actions and memory), that candidate is taken and the
// motion goes on: the move did not depend on the input that changed (a short pulse that ended), so
// the robot does not turn back. Where no candidate has them, the safety demands another move, and
// the executor chooses again as LTLMoP does.
//
// A fast-slow controller (`fastslow: True`, ExecutionModel::fast_slow) is run by other rules, its
// own tick (exec/fast_slow_tick.cpp): its commands take time and their completions are inputs, so a
// transition is taken in the tick it is chosen, and the motion follows the current state's command.
#pragma once

#include <vector>

#include "automaton/strategy.hpp"
#include "diag/diagnostic.hpp"
#include "exec/execution_model.hpp"
#include "exec/handlers.hpp"

namespace mnemo {

struct RobotHandlers {
  SensorHandler& sensors;
  ActuatorHandler& actuators;
  PoseHandler& pose;
  MotionHandler& motion;
};

// What one tick did, for the trace and the summary.
struct TickReport {
  bool stuck = false;      // no move accepts the readings (the environment broke its assumptions)
  bool chose = false;      // a (new) successor was chosen this tick
  bool rechose = false;    // ... replacing a different earlier choice whose motion had not arrived
  bool committed = false;  // the chosen state became current this tick
  int from = -1, to = -1;  // the committed transition (states), when committed
};

class Executor {
 public:
  // Throws std::invalid_argument when the model names a column the controller lacks.
  Executor(Strategy& strategy, const ExecutionModel& model, RobotHandlers handlers);

  // Finds the start state and sets the initial actions. Throws InputError at `where` (the place that
  // chose the start: a scenario's `start`) when no state matches, listing what the robot reads.
  void start(const SourceLocation& where);
  TickReport tick();

  int current_state() const { return current_; }
  int chosen_state() const { return next_; }         // -1 when nothing is chosen
  int current_region() const;                         // of the current state
  int target_region() const { return next_region_; }  // -1 when nothing is chosen
  const std::vector<bool>& readings() const { return readings_; }  // by column; outputs unused
  const ResolvedModel& model() const { return model_; }
  const Strategy& strategy() const { return strategy_; }
  // Stops the motion and drops the choice whose motion had not arrived (the current state, and with
  // it every memory proposition, is kept): the next tick chooses afresh from the readings. For a
  // robot that must stop (a lost link, a stale pose) without forgetting.
  void halt();

 private:
  TickReport tick_fast_slow();  // exec/fast_slow_tick.cpp
  void read_sensors();
  std::vector<int> candidates() const;
  // The first of `cands` whose outputs equal those of `pending`, or -1.
  int same_outputs(const std::vector<int>& cands, int pending) const;
  void commit();

  const std::vector<bool>& valuation(int state) const { return strategy_.valuation(state); }

  Strategy& strategy_;
  ResolvedModel model_;
  RobotHandlers handlers_;
  std::vector<bool> readings_;
  int current_ = -1;
  int next_ = -1;
  int next_region_ = -1;
  bool arrived_ = false;
  std::vector<int> last_candidates_;
};

}  // namespace mnemo
