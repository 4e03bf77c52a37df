#include "exec/task_model.hpp"

#include <algorithm>
#include <stdexcept>

namespace mnemo {

namespace {

ExecutionModel propositions(const english::CompiledTask& task) {
  ExecutionModel m;
  const auto& vars = task.spec.variables;
  for (int i : task.spec.inputs()) m.sensors.push_back(vars[static_cast<std::size_t>(i)].name);
  for (const auto& a : task.file.enabled_actions())
    if (task.spec.find(a)) m.actions.push_back(a);
  for (const auto& mem : task.memories) m.memory.push_back(mem.name);
  m.region_props = task.region_props;
  for (int b = 0; m.region_props.empty() && task.spec.find("bit" + std::to_string(b)); ++b)
    m.region_bits.push_back("bit" + std::to_string(b));
  if (task.fast_slow.on()) {
    m.fast_slow.enabled = true;
    m.fast_slow.region_done = task.fast_slow.region_done;
    m.fast_slow.action_done = task.fast_slow.action_done;
  }
  auto in = [](const std::vector<std::string>& v, const std::string& n) { return std::find(v.begin(), v.end(), n) != v.end(); };
  for (int o : task.spec.outputs()) {
    const auto& n = vars[static_cast<std::size_t>(o)].name;
    if (!in(m.actions, n) && !in(m.memory, n) && !in(m.region_bits, n) && !in(m.region_props, n)) m.customs.push_back(n);
  }
  return m;
}

}  // namespace

ExecutionModel task_execution_model(const english::CompiledTask& task, const ltlmop::RegionMap& map) {
  ExecutionModel m = propositions(task);
  for (const auto& r : task.regions) {
    int index = -1;
    for (std::size_t k = 0; k < map.regions.size(); ++k)
      if (map.regions[k].name == r) index = static_cast<int>(k);
    if (index < 0) throw std::invalid_argument("the task's region '" + r + "' is not in the map " + map.path);
    m.region_of_code.push_back(index);
  }
  for (const auto& r : map.regions) m.region_names.push_back(r.name);
  return m;
}

ExecutionModel task_execution_model(const english::CompiledTask& task) {
  const auto& d = task.decomposition;
  if (d.piece_region.size() != task.regions.size()) return task_execution_model(task, d.pieces);
  ExecutionModel m = propositions(task);
  m.region_of_code = d.piece_region;
  for (const auto& r : d.pieces.regions) m.region_names.push_back(r.name);
  return m;
}

}  // namespace mnemo
