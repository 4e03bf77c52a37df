#include "draw/events.hpp"

#include "draw/svg.hpp"

namespace mnemo::draw {

std::string LabelledEvent::caption() const {
  std::string out;
  for (const auto& c : changes) out += (out.empty() ? "" : ", ") + c.name + (c.value ? " set" : " reset");
  return out;
}

std::vector<LabelledEvent> memory_events(const sim::SimulationResult& result) {
  std::vector<LabelledEvent> out;
  for (const auto& c : result.memory_changes) {
    if (out.empty() || out.back().time != c.time) out.push_back({event_letter(out.size()), c.time, c.pose, {}});
    out.back().changes.push_back(c);
  }
  return out;
}

}  // namespace mnemo::draw
