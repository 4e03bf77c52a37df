// A symbolic controller run directly (slugs' --symbolicStrategy, Spectra's just-in-time
// controllers): the fixpoint's BDDs loaded from a SymbolicController, each move computed when a run
// needs it by strategy_step.hpp for the one input read, the step explicit extraction computes for
// all inputs at once; so on a specification that has both, the two controllers make the same moves.
//
// States (valuation, goal) are numbered in the order a run meets them. start() takes the least
// initial valuation in lexicographic order (robotics semantics: the states of env_init & sys_init;
// standard: per initial input the least outputs of sys_init & Z), the order extraction numbers
// initial states in. A state's cell and its restricted options are computed once, on its first
// move; a move then costs a restriction to the input and a walk down the outputs. Automatic
// reordering stays off while it lives (the file brings synthesis' order).
//
// It owns a BddManager, and BuDDy has one node table per process: only one SymbolicStrategy (or any
// other BddManager) may be alive at a time in a process.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <bdd.h>

#include "automaton/strategy.hpp"
#include "automaton/symbolic_controller.hpp"
#include "synth/bdd_manager.hpp"
#include "synth/gr1_fixpoint.hpp"
#include "synth/strategy_step.hpp"

namespace mnemo {

class SymbolicStrategy : public Strategy {
 public:
  explicit SymbolicStrategy(const SymbolicController& controller);
  ~SymbolicStrategy() override;
  SymbolicStrategy(const SymbolicStrategy&) = delete;
  SymbolicStrategy& operator=(const SymbolicStrategy&) = delete;

  const std::vector<std::string>& variables() const override { return variables_; }
  std::size_t num_inputs() const override { return num_inputs_; }
  const std::vector<bool>& valuation(int state) const override;
  std::string rank(int state) const override;
  std::optional<int> start(const std::vector<std::pair<int, bool>>& fixed,
                           const std::vector<int>& prefer_false) override;
  std::vector<int> moves(int state, const std::vector<bool>& inputs) override;
  std::optional<std::vector<bool>> random_inputs(int state, std::mt19937_64& rng) override;
  std::vector<BrokenAssumption> broken_assumptions(int state, const std::vector<bool>& inputs) const override;
  const char* kind() const override { return "symbolic"; }
  int waits_for(int state) const override { return states_.at(static_cast<std::size_t>(state)).waits_for; }

  std::size_t goal(int state) const { return states_.at(static_cast<std::size_t>(state)).goal; }
  // The state's cell (r, i) in its goal's layers (strategy_step.hpp): between two goals it never
  // grows lexicographically, and stays only on steps violating J^e_i.
  StrategyCell cell(int state) { return expanded(state).cell; }
  std::size_t num_goals() const { return goals_.size(); }
  // Whether `valuation` lies in a forced layer of goal `goal` (eager_layers.hpp): the system can
  // force that goal from it without the environment's help. False outside Z, or for standard layers.
  bool forced_progress(const std::vector<bool>& valuation, std::size_t goal) const;
  std::size_t states_met() const { return states_.size(); }

 private:
  struct State {
    std::vector<bool> valuation;
    std::size_t goal = 0;
    bool expanded = false;
    StrategyCell cell;
    LocalOptions local;  // rho_s, J^s_j (by cost: the goal moves allowed), !J^e_i and rho_e restricted to the state
    bdd lower;           // the b-option's target restricted to the state: Y_j^r', or by cost moves_down
    int waits_for = -1;  // the liveness a move from it waited for (c-step), once one did
  };
  bool holds(const bdd& f, const std::vector<bool>& current) const;
  bdd current_cube(const std::vector<bool>& v) const;
  bdd next_inputs_cube(const std::vector<bool>& inputs) const;
  State& expanded(int state);
  int state_of(std::vector<bool> v, std::size_t goal);

  std::unique_ptr<BddManager> manager_;  // first: destroyed after every bdd below
  std::vector<std::string> variables_;
  std::size_t num_inputs_ = 0;
  bool robotics_ = false;
  std::vector<int> current_vars_, next_input_vars_, next_output_vars_;  // BuDDy variables, declared order
  bdd next_inputs_, next_outputs_;
  bdd z_, next_z_, initial_;
  std::vector<bdd> env_trans_, sys_trans_, sys_liveness_, not_env_liveness_;
  std::vector<GoalStrategy> goals_;
  std::vector<std::vector<bdd>> next_y_;                // [j][r]: Y_j^r', or by cost moves_down[r]
  std::vector<std::vector<std::vector<bdd>>> next_x_;  // [j][r][i]
  std::vector<std::pair<BrokenAssumption, bdd>> assumptions_;
  bddPair* to_next_ = nullptr;
  std::deque<State> states_;  // a deque: valuation() hands out references that must stay valid
  std::map<std::pair<std::vector<bool>, std::size_t>, int> index_;
};

}  // namespace mnemo
