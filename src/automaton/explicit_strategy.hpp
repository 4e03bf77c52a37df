// An explicit controller (automaton/controller.hpp) behind the Strategy interface: its states are
// the table's, its moves the successors whose inputs equal the readings.
#pragma once

#include "automaton/controller.hpp"
#include "automaton/strategy.hpp"

namespace mnemo {

class ExplicitStrategy : public Strategy {
 public:
  // Throws std::invalid_argument for a malformed table (a hand-edited .aut, say): a state with the
  // wrong number of values, or a successor out of range, fails here rather than out of range later.
  explicit ExplicitStrategy(const Controller& controller);

  const std::vector<std::string>& variables() const override { return controller_.variables; }
  std::size_t num_inputs() const override { return controller_.num_inputs; }
  const std::vector<bool>& valuation(int state) const override;
  std::string rank(int state) const override;
  int waits_for(int state) const override { return controller_.states.at(static_cast<std::size_t>(state)).waits_for; }
  std::optional<int> start(const std::vector<std::pair<int, bool>>& fixed,
                           const std::vector<int>& prefer_false) override;
  std::vector<int> moves(int state, const std::vector<bool>& inputs) override;
  std::optional<std::vector<bool>> random_inputs(int state, std::mt19937_64& rng) override;
  const char* kind() const override { return "explicit"; }

  const Controller& controller() const { return controller_; }

 private:
  const Controller& controller_;
};

}  // namespace mnemo
