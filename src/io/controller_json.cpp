#include "io/controller_json.hpp"

#include <charconv>

#include <nlohmann/json.hpp>

namespace mnemo {

namespace {

nlohmann::json rank_value(const std::string& rank) {
  long long n = 0;
  auto [ptr, ec] = std::from_chars(rank.data(), rank.data() + rank.size(), n);
  if (!rank.empty() && ec == std::errc() && ptr == rank.data() + rank.size()) return n;
  return rank;
}

}  // namespace

std::string write_controller_json(const Controller& controller) {
  // ordered_json keeps slugs' member order, which makes the files easy to compare by eye.
  nlohmann::ordered_json out;
  out["version"] = 0;
  out["slugs"] = "0.0.1";
  out["variables"] = controller.variables;
  nlohmann::ordered_json nodes = nlohmann::ordered_json::object();
  for (std::size_t s = 0; s < controller.states.size(); ++s) {
    const ControllerState& state = controller.states[s];
    nlohmann::ordered_json node;
    node["rank"] = rank_value(state.rank.empty() ? "0" : state.rank);
    std::vector<int> bits(controller.variables.size(), 0);
    for (std::size_t v = 0; v < bits.size() && v < state.valuation.size(); ++v) bits[v] = state.valuation[v] ? 1 : 0;
    node["state"] = bits;
    node["trans"] = state.successors;
    nodes[std::to_string(s)] = std::move(node);
  }
  out["nodes"] = std::move(nodes);
  out["inputs"] = controller.num_inputs;
  if (!controller.initial.empty()) out["initial"] = controller.initial;
  return out.dump(1) + "\n";
}

}  // namespace mnemo
