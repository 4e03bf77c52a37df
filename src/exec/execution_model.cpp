#include "exec/execution_model.hpp"

#include <algorithm>
#include <stdexcept>

namespace mnemo {

bool FastSlowModel::is_completion(const std::string& name) const {
  if (std::find(region_done.begin(), region_done.end(), name) != region_done.end()) return true;
  return std::any_of(action_done.begin(), action_done.end(), [&](const auto& a) { return a.second == name; });
}

std::vector<int> proposition_regions(const ltlmop::RegionMap& map) {
  std::vector<int> out;
  for (std::size_t i = 0; i < map.regions.size(); ++i)
    if (static_cast<int>(i) != map.boundary && !map.regions[i].obstacle) out.push_back(static_cast<int>(i));
  return out;
}

ExecutionModel default_execution_model(const Controller& controller, const ltlmop::RegionMap& map,
                                       const std::vector<std::string>& actions,
                                       const std::vector<std::string>& memory) {
  ExecutionModel model;
  model.actions = actions;
  model.memory = memory;
  for (std::size_t i = 0; i < controller.num_inputs && i < controller.variables.size(); ++i)
    model.sensors.push_back(controller.variables[i]);
  for (int b = 0; controller.column("bit" + std::to_string(b)); ++b) model.region_bits.push_back("bit" + std::to_string(b));
  model.region_of_code = proposition_regions(map);
  if (model.region_bits.empty() && model.region_of_code.size() > 1) {
    std::vector<std::string> props;
    for (int r : model.region_of_code) props.push_back(map.regions[static_cast<std::size_t>(r)].name);
    bool all = std::all_of(props.begin(), props.end(), [&](const std::string& n) {
      auto col = controller.column(n);
      return col && *col >= static_cast<int>(controller.num_inputs);
    });
    if (all) model.region_props = std::move(props);
  }
  auto in = [](const std::vector<std::string>& v, const std::string& n) { return std::find(v.begin(), v.end(), n) != v.end(); };
  auto listed = [&](const std::string& name) {
    return in(actions, name) || in(memory, name) || in(model.region_bits, name) || in(model.region_props, name);
  };
  for (std::size_t i = controller.num_inputs; i < controller.variables.size(); ++i)
    if (!listed(controller.variables[i])) model.customs.push_back(controller.variables[i]);
  model.region_of_code = proposition_regions(map);
  for (const auto& r : map.regions) model.region_names.push_back(r.name);
  ResolvedModel check(model, controller);  // throws on a name the controller lacks
  return model;
}

namespace {

std::optional<int> column_of(const std::vector<std::string>& columns, const std::string& name) {
  auto it = std::find(columns.begin(), columns.end(), name);
  if (it == columns.end()) return std::nullopt;
  return static_cast<int>(it - columns.begin());
}

std::vector<int> columns_of(const std::vector<std::string>& names, const std::vector<std::string>& columns,
                            const char* what) {
  std::vector<int> out;
  for (const auto& n : names) {
    auto col = column_of(columns, n);
    if (!col) throw std::invalid_argument(std::string("the controller has no column for the ") + what + " '" + n + "'");
    out.push_back(*col);
  }
  return out;
}

}  // namespace

ResolvedModel::ResolvedModel(const ExecutionModel& model, const std::vector<std::string>& columns,
                             std::size_t num_inputs)
    : sensors(columns_of(model.sensors, columns, "sensor")),
      actions(columns_of(model.actions, columns, "action")),
      customs(columns_of(model.customs, columns, "custom proposition")),
      memory(columns_of(model.memory, columns, "memory proposition")),
      region_bits(columns_of(model.region_bits, columns, "region bit")),
      region_props(columns_of(model.region_props, columns, "region proposition")),
      region_of_code(model.region_of_code), region_names(model.region_names), fast_slow(model.fast_slow.enabled),
      region_done(columns_of(model.fast_slow.region_done, columns, "region completion")),
      keep_started_moves(model.keep_started_moves) {
  for (const auto& [name, value] : model.initial_actions) {
    auto col = column_of(columns, name);
    if (!col) throw std::invalid_argument("the controller has no column for the initial action '" + name + "'");
    initial_actions.emplace_back(*col, value);
  }
  // Every input must be read from a sensor, or successor matching would compare against garbage.
  for (std::size_t i = 0; i < num_inputs; ++i)
    if (std::find(sensors.begin(), sensors.end(), static_cast<int>(i)) == sensors.end())
      throw std::invalid_argument("the controller input '" + columns[i] + "' is not a sensor of the model");
  for (int s : sensors)
    if (s >= static_cast<int>(num_inputs))
      throw std::invalid_argument("the sensor '" + columns[static_cast<std::size_t>(s)] +
                                  "' is an output of the controller");
  if (!region_props.empty() && region_props.size() != region_of_code.size())
    throw std::invalid_argument("the model has " + std::to_string(region_props.size()) + " region propositions for " +
                                std::to_string(region_of_code.size()) + " regions");
}

std::optional<std::vector<std::pair<int, bool>>> ResolvedModel::region_code(int wanted) const {
  if (!region_props.empty()) {
    for (std::size_t code = 0; code < region_of_code.size(); ++code) {
      if (region_of_code[code] != wanted) continue;
      std::vector<std::pair<int, bool>> values;
      for (std::size_t k = 0; k < region_props.size(); ++k) values.emplace_back(region_props[k], k == code);
      return values;
    }
    return std::nullopt;
  }
  if (region_bits.empty()) {
    if (region(std::vector<bool>{}) != wanted) return std::nullopt;
    return std::vector<std::pair<int, bool>>{};
  }
  for (std::size_t code = 0; code < region_of_code.size(); ++code) {
    if (region_of_code[code] != wanted) continue;
    std::vector<std::pair<int, bool>> bits;
    for (std::size_t b = 0; b < region_bits.size(); ++b)  // bit0 is the most significant
      bits.emplace_back(region_bits[b], (code >> (region_bits.size() - 1 - b)) & 1);
    return bits;
  }
  return std::nullopt;
}

int ResolvedModel::region(const std::vector<bool>& valuation) const {
  return decode(valuation, region_props.empty() ? region_bits : region_props);
}

int ResolvedModel::sensed_region(const std::vector<bool>& readings) const { return decode(readings, region_done); }

int ResolvedModel::decode(const std::vector<bool>& valuation, const std::vector<int>& columns) const {
  if (!region_props.empty()) {
    int found = -1;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (!valuation[static_cast<std::size_t>(columns[k])]) continue;
      if (found >= 0) return -1;  // two regions at once: no place
      found = region_of_code[k];
    }
    return found;
  }
  if (columns.empty()) return region_of_code.size() == 1 ? region_of_code[0] : -1;
  std::size_t code = 0;
  for (int bit : columns) code = code * 2 + (valuation[static_cast<std::size_t>(bit)] ? 1 : 0);
  return code < region_of_code.size() ? region_of_code[code] : -1;
}

}  // namespace mnemo

namespace mnemo {

std::string ResolvedModel::region_name(int region) const {
  if (region < 0) return "(none)";
  if (region < static_cast<int>(region_names.size())) return region_names[static_cast<std::size_t>(region)];
  std::string out = std::to_string(region);
  return out.insert(0, 1, '#');
}

}  // namespace mnemo
