#include "automaton/explicit_strategy.hpp"

#include <algorithm>
#include <stdexcept>

namespace mnemo {

ExplicitStrategy::ExplicitStrategy(const Controller& controller) : controller_(controller) {
  const int n = static_cast<int>(controller.states.size());
  for (const auto& st : controller.states) {
    if (st.valuation.size() != controller.variables.size())
      throw std::invalid_argument("a controller state has " + std::to_string(st.valuation.size()) + " values for " +
                                  std::to_string(controller.variables.size()) + " columns");
    for (int succ : st.successors)
      if (succ < 0 || succ >= n) throw std::invalid_argument("a controller state has a successor out of range");
  }
  for (int s : controller.initial)
    if (s < 0 || s >= n) throw std::invalid_argument("a controller's initial state is out of range");
}

const std::vector<bool>& ExplicitStrategy::valuation(int state) const {
  return controller_.states.at(static_cast<std::size_t>(state)).valuation;
}

std::string ExplicitStrategy::rank(int state) const { return controller_.states.at(static_cast<std::size_t>(state)).rank; }

std::optional<int> ExplicitStrategy::start(const std::vector<std::pair<int, bool>>& fixed,
                                           const std::vector<int>& prefer_false) {
  auto matches = [&](int state) {
    const auto& v = valuation(state);
    return std::all_of(fixed.begin(), fixed.end(),
                       [&](const auto& f) { return v[static_cast<std::size_t>(f.first)] == f.second; });
  };
  // The initial states; every state, for a table read from a file that does not say which states
  // are initial (strategy.hpp). Not the others after the initial ones: a preference must not move
  // a run's start out of the initial states, and a symbolic controller could not follow it there.
  std::vector<int> order = controller_.initial;
  if (order.empty())
    for (int s = 0; s < static_cast<int>(controller_.states.size()); ++s) order.push_back(s);
  std::optional<int> found;
  for (int s : order) {
    if (!matches(s)) continue;
    const auto& v = valuation(s);
    if (std::none_of(prefer_false.begin(), prefer_false.end(), [&](int c) { return v[static_cast<std::size_t>(c)]; }))
      return s;
    if (!found) found = s;
  }
  return found;
}

std::vector<int> ExplicitStrategy::moves(int state, const std::vector<bool>& inputs) {
  std::vector<int> out;
  for (int succ : controller_.states.at(static_cast<std::size_t>(state)).successors) {
    const auto& v = valuation(succ);
    bool same = true;
    for (std::size_t k = 0; k < controller_.num_inputs && same; ++k) same = v[k] == inputs[k];
    if (same && std::find(out.begin(), out.end(), succ) == out.end()) out.push_back(succ);
  }
  return out;
}

std::optional<std::vector<bool>> ExplicitStrategy::random_inputs(int state, std::mt19937_64& rng) {
  // The distinct inputs of the successors (several successors per input only in tables from other
  // tools), drawn bit by bit as a symbolic controller draws them (each value with the share of
  // admissible inputs it leaves), so that one seed gives both kinds of controller the same run.
  std::vector<std::vector<bool>> inputs;
  for (int succ : controller_.states.at(static_cast<std::size_t>(state)).successors) {
    const auto& v = valuation(succ);
    std::vector<bool> in(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(controller_.num_inputs));
    if (std::find(inputs.begin(), inputs.end(), in) == inputs.end()) inputs.push_back(std::move(in));
  }
  if (inputs.empty()) return std::nullopt;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<bool> drawn(controller_.num_inputs, false);
  for (std::size_t k = 0; k < controller_.num_inputs; ++k) {
    const auto zeros = static_cast<double>(std::count_if(inputs.begin(), inputs.end(), [&](const auto& in) { return !in[k]; }));
    drawn[k] = unit(rng) * static_cast<double>(inputs.size()) >= zeros;
    inputs.erase(std::remove_if(inputs.begin(), inputs.end(), [&](const auto& in) { return in[k] != drawn[k]; }), inputs.end());
  }
  return drawn;
}

}  // namespace mnemo
