#include "io/controller_json.hpp"

#include <charconv>
#include <map>

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "diag/diagnostic.hpp"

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

Controller parse_controller_json(const std::string& text, const std::string& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // nlohmann gives a byte offset (1-based, of the last byte read): back to line and column.
    const std::size_t at = e.byte == 0 ? 0 : std::min<std::size_t>(e.byte - 1, text.size());
    int line = 1;
    std::size_t line_start = 0;
    for (std::size_t k = 0; k < at; ++k)
      if (text[k] == '\n') {
        ++line;
        line_start = k + 1;
      }
    const std::size_t line_end = text.find('\n', line_start);
    SourceLocation where{file, line, static_cast<int>(at - line_start) + 1, 1,
                         text.substr(line_start, line_end == std::string::npos ? std::string::npos : line_end - line_start)};
    throw InputError(where, "the controller is not JSON", {e.what()});
  }
  Controller c;
  auto fail = [&](const std::string& message) -> void { throw InputError(SourceLocation::whole_file(file), message); };
  try {
    if (!j.is_object() || !j.contains("variables") || !j.contains("nodes")) fail("expected a controller: 'variables' and 'nodes'");
    c.variables = j.at("variables").get<std::vector<std::string>>();
    if (j.contains("inputs")) c.num_inputs = j.at("inputs").get<std::size_t>();
    if (c.num_inputs > c.variables.size()) fail("'inputs' is larger than the number of variables");
    if (j.contains("initial")) c.initial = j.at("initial").get<std::vector<int>>();
    std::map<long long, const nlohmann::json*> nodes;
    for (const auto& [key, node] : j.at("nodes").items()) {
      long long id = -1;
      auto [p, ec] = std::from_chars(key.data(), key.data() + key.size(), id);
      if (ec != std::errc{} || p != key.data() + key.size() || id < 0) fail(fmt::format("node key '{}' is not a state number", key));
      nodes[id] = &node;
    }
    for (const auto& [id, node] : nodes) {
      if (id != static_cast<long long>(c.states.size())) fail(fmt::format("node {} is missing: states are numbered 0 to n-1", c.states.size()));
      ControllerState st;
      const auto bits = node->at("state").get<std::vector<int>>();
      if (bits.size() != c.variables.size()) fail(fmt::format("node {} has {} values for {} variables", id, bits.size(), c.variables.size()));
      for (int b : bits) st.valuation.push_back(b != 0);
      const auto& rank = node->at("rank");
      st.rank = rank.is_string() ? rank.get<std::string>() : std::to_string(rank.get<long long>());
      st.successors = node->at("trans").get<std::vector<int>>();
      c.states.push_back(std::move(st));
    }
  } catch (const nlohmann::json::exception& e) {
    fail(std::string("the controller's JSON does not have the expected shape: ") + e.what());
  }
  return c;
}

}  // namespace mnemo
