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
  // Laid out as slugs does, one node a line, so that large controllers stay readable and diffable;
  // each piece is serialized by nlohmann-json, which does the escaping.
  std::string out = "{\"version\": 0,\n \"slugs\": \"0.0.1\",\n \"variables\": ";
  out += nlohmann::json(controller.variables).dump();
  out += ",\n \"inputs\": " + std::to_string(controller.num_inputs);
  if (!controller.initial.empty()) out += ",\n \"initial\": " + nlohmann::json(controller.initial).dump();
  out += ",\n \"nodes\": {";
  for (std::size_t s = 0; s < controller.states.size(); ++s) {
    const ControllerState& state = controller.states[s];
    std::vector<int> bits(controller.variables.size(), 0);
    for (std::size_t v = 0; v < bits.size() && v < state.valuation.size(); ++v) bits[v] = state.valuation[v] ? 1 : 0;
    nlohmann::ordered_json node;
    node["rank"] = rank_value(state.rank.empty() ? "0" : state.rank);
    node["state"] = bits;
    node["trans"] = state.successors;
    out += s == 0 ? "\n" : ",\n";
    out += "  \"" + std::to_string(s) + "\": " + node.dump();
  }
  out += controller.states.empty() ? "}\n}\n" : "\n }\n}\n";
  return out;
}

}  // namespace mnemo
