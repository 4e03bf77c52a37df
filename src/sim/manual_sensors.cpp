#include "sim/manual_sensors.hpp"

#include <algorithm>
#include <stdexcept>

namespace mnemo::sim {

ManualSensors::ManualSensors(const std::vector<std::string>& sensors) {
  for (const auto& s : sensors) state_[s];
}

ManualSensors::State& ManualSensors::at(const std::string& sensor) {
  auto it = state_.find(sensor);
  if (it == state_.end()) throw std::invalid_argument("no sensor '" + sensor + "'");
  return it->second;
}

void ManualSensors::pulse(const std::string& sensor, double seconds) {
  if (!(seconds >= 0)) throw std::invalid_argument("a pulse's length must be 0 or more seconds");
  State& s = at(sensor);
  s.pulse_end = std::max(s.pulse_end, time_ + seconds);
  s.unread = true;
}

void ManualSensors::set(const std::string& sensor, bool value) { at(sensor).switched = value; }

bool ManualSensors::value(const std::string& sensor) const {
  auto it = state_.find(sensor);
  if (it == state_.end()) return false;
  const State& s = it->second;
  return s.switched || time_ < s.pulse_end || s.unread;
}

bool ManualSensors::read(const std::string& sensor) {
  bool v = value(sensor);
  if (auto it = state_.find(sensor); it != state_.end()) it->second.unread = false;
  return v;
}

}  // namespace mnemo::sim
