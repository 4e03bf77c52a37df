// An explicit controller: the finite automaton that synthesis extracts and the executor runs.
//
// Each state is a full valuation of the specification's propositions together with the index of the
// system liveness it is working towards (slugs' "rank"); its successors are the states the system
// may move to, one for each next input the environment may choose. This is the automaton of the
// `.aut` format shared by slugs and LTLMoP (io/aut.hpp), so controllers read from other tools use
// the same type.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mnemo {

struct ControllerState {
  std::vector<bool> valuation;  // indexed like Controller::variables
  std::string rank;             // slugs: the goal index ("0"); JTLV counterstrategies: "(i,j)"
  std::vector<int> successors;  // indices into Controller::states
  // The environment liveness (index) this state's moves wait for on some input (c-steps of
  // strategy_step.hpp), -1 when none does or it is not known (a controller read from a file).
  int waits_for = -1;
};

struct Controller {
  std::vector<std::string> variables;  // column order: inputs first, then outputs
  std::vector<ControllerState> states;
  std::size_t num_inputs = 0;          // the first num_inputs variables are inputs
  std::vector<int> initial;            // initial states, where known (a read .aut does not say)

  std::optional<int> column(const std::string& name) const {
    for (std::size_t i = 0; i < variables.size(); ++i)
      if (variables[i] == name) return static_cast<int>(i);
    return std::nullopt;
  }
};

}  // namespace mnemo
