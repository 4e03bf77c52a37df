// The runtime monitor: every committed step checked against the system's safety formulas.
//
// A controller proven correct satisfies rho_s on every edge whose inputs satisfy rho_e; executing it
// on a robot adds the executor and the handlers, which a proof does not cover. The monitor evaluates
// each sys_trans requirement of the Gr1Spec (formula/formula.hpp) on the two valuations of every
// committed transition, and sys_init on the start state, and reports the first requirement violated
// with the time and both states. Steps whose inputs break rho_e are not judged (GR(1) promises
// nothing there). It also reports which system livenesses a step satisfies, for the goals reached,
// and, when no move accepts the readings, which environment assumptions the readings break.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "automaton/strategy.hpp"
#include "diag/diagnostic.hpp"
#include "formula/formula.hpp"
#include "gr1/spec.hpp"

namespace mnemo {

struct Violation {
  double time = 0;
  int from_state = -1;      // -1 for the start state (sys_init)
  int to_state = -1;
  std::string requirement;  // the formula, infix, with the spec's names
  SourceLocation where;     // where the requirement came from
  std::string states;       // both valuations in words ("truck=1 m_truck=0 ...")
};

class RuntimeMonitor {
 public:
  // Columns are matched by name; throws std::invalid_argument when a proposition of the spec is not
  // a column of the controller.
  RuntimeMonitor(const Gr1Spec& spec, const Strategy& strategy);

  std::optional<Violation> check_start(int state, double time) const;
  std::optional<Violation> check_step(int from, int to, double time) const;
  // Indices of the system livenesses the step from -> to satisfies (from = -1: the start state alone).
  std::vector<int> goals_satisfied(int from, int to) const;
  // The env_trans requirements that moving from `state` to next inputs `inputs` (by column) breaks;
  // env_trans reads no next outputs (gr1/spec.hpp), so the inputs alone decide.
  std::vector<BrokenAssumption> broken_assumptions(int state, const std::vector<bool>& inputs) const;

  std::size_t num_goals() const { return goals_.size(); }
  const std::string& goal_text(std::size_t i) const { return goal_text_[i]; }

 private:
  std::vector<bool> spec_valuation(const std::vector<bool>& columns) const;
  std::vector<bool> spec_valuation(int state) const { return spec_valuation(strategy_.valuation(state)); }
  std::string describe(int state) const;

  const Strategy& strategy_;
  std::vector<std::string> names_;
  std::vector<int> column_of_;  // spec variable -> controller column
  struct Checked {
    CompiledFormula formula;
    std::string text;
    SourceLocation where;
  };
  std::vector<Checked> init_, env_trans_, sys_trans_, goals_;
  std::vector<bool> goal_primed_;
  std::vector<std::string> goal_text_;
};

}  // namespace mnemo
