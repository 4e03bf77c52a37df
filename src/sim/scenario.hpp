// The scenario file: what the simulated world does to the robot's sensors, and how the run is set up.
// The schema is documented in docs/scenario.md.
//
// A sensor is true at time t when the last `at` event at or before t set it true (or, before any,
// its initial value), or when any of its windows, region conditions or pulses is active at t.
// Random pulses are drawn once, when the run starts, from the seed alone (mt19937_64 over
// std::seed_seq, exponential gaps by inverse transform), so a seed always gives the same run.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "diag/diagnostic.hpp"
#include "exec/execution_model.hpp"
#include "exec/handlers.hpp"
#include "ltlmop/region_map.hpp"
#include "sim/places.hpp"

namespace mnemo::sim {

class MapGeometry;

struct SensorEvent {
  enum class Kind { At, Window, WhileIn, OnEntry, Random };
  Kind kind = Kind::At;
  std::string sensor;
  SourceLocation where;         // the event in the file
  SourceLocation sensor_where;  // its sensor's name
  double at = 0;                // At: when the value is set
  bool value = true;            // At
  double from = 0, to = 1e300;  // Window, WhileIn, Random: when the event may be active
  std::string region;           // WhileIn, OnEntry: a place's name (sim/places.hpp)
  SourceLocation region_where;
  std::vector<int> regions;     // set by check_scenario: the place's pieces (RegionMap indices), ascending
  double delay = 0;             // OnEntry: from the entry to the pulse
  double length = 0;            // OnEntry, Random: of each pulse
  int count = -1;               // OnEntry: pulses on the first `count` entries (-1: every entry)
  double mean_gap = 0;          // Random: mean time between pulses
};

// The trace keeps every tick; a run longer than this (about 14 hours at 20 Hz) is refused.
inline constexpr long long kMaxTicks = 1'000'000;
// Whether `seconds` at `rate` ticks a second stays within kMaxTicks: the scenario's reader, the
// command line's --duration and sim::simulate ask it alike.
inline bool fits_one_run(double seconds, double rate) { return seconds * rate <= static_cast<double>(kMaxTicks); }

struct Scenario {
  std::string path;
  double duration = 60;               // simulated seconds
  double rate = 20;                   // executor ticks per simulated second
  std::optional<double> speed;        // map units per second (default: map diagonal / 30)
  std::uint64_t seed = 0;
  std::optional<std::string> start_region;
  std::optional<Pose> start_point;
  SourceLocation start_where;         // of `start` (the whole file when absent)
  std::map<std::string, bool> initial_actions;
  std::map<std::string, bool> initial_sensors;
  // Fast-slow (`fastslow: True`): how long each action takes to complete, in simulated seconds.
  std::map<std::string, double> action_seconds;
  std::map<std::string, SourceLocation> name_where;  // where each action/sensor name above is written
  std::vector<SensorEvent> events;
};

// Throws InputError (file:line:column) on malformed JSON, unknown keys, wrong types, bad values.
Scenario parse_scenario(const std::string& text, const std::string& path);
Scenario read_scenario(const std::string& path);

// Checks the names against the model and the places (unknown sensor, action or place: InputError at
// the name, with the closest known name among the user's names, not the pieces' labels) and
// resolves each region condition to its place's pieces; a start point must lie strictly inside a
// piece, a start region is a point well inside the place's largest piece. Returns the start pose.
Pose check_scenario(Scenario& scenario, const ExecutionModel& model, const MapGeometry& geometry,
                    const std::vector<Place>& places);
// The same with one place per proposition region of the geometry's map.
Pose check_scenario(Scenario& scenario, const ExecutionModel& model, const MapGeometry& geometry);

// What the scenario sets on a run's model: the initial actions and the actions' durations.
void apply_scenario(const Scenario& scenario, ExecutionModel& model);

// The scenario as the executor's sensor handler. advance() moves its clock (and sees the robot's
// region, for region-tied events) before each tick. A region condition holds while the robot is in
// any piece of its place; an entry is a move from outside the place into one of its pieces (moving
// between two pieces of one place is no entry).
class ScenarioSensors : public SensorHandler {
 public:
  ScenarioSensors(const Scenario& scenario, std::uint64_t seed, double duration);
  void advance(double time, int robot_region);
  bool read(const std::string& sensor) override;
  bool value(const std::string& sensor) const;

 private:
  static bool in(const SensorEvent& event, int region);  // the robot's region is a piece of the event's place
  const Scenario& scenario_;
  double time_ = 0;
  int region_ = -1;
  bool started_ = false;
  std::vector<std::vector<std::pair<double, double>>> pulses_;  // per event: [begin, end) intervals
};

}  // namespace mnemo::sim
