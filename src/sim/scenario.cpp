#include "sim/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/format.h>

#include "io/text_file.hpp"
#include "sim/geometry.hpp"
#include "sim/located_json.hpp"

namespace mnemo::sim {

namespace {

using nlohmann::json;


SensorEvent read_event(const JsonFields& rd, const std::string& ptr, const json& e) {
  SensorEvent ev;
  ev.where = rd.at(ptr);
  if (!e.is_object()) rd.fail(ptr, "expected an event object", {"expected e.g. {\"sensor\": \"truck\", \"at\": 3.0, \"value\": true}"});
  if (!e.contains("sensor")) rd.fail(ptr, "event without a \"sensor\"", {"expected a key \"sensor\" naming the sensor"});
  ev.sensor = rd.string(ptr + "/sensor", e["sensor"]);
  ev.sensor_where = rd.at(ptr + "/sensor");
  auto window = [&] {
    if (e.contains("from")) ev.from = rd.number(ptr + "/from", e["from"], 0);
    if (e.contains("to")) ev.to = rd.number(ptr + "/to", e["to"], 0);
    if (ev.to <= ev.from) rd.fail(ptr + "/to", "the window ends before it begins", {"expected \"to\" above \"from\""});
  };
  if (e.contains("at")) {
    ev.kind = SensorEvent::Kind::At;
    rd.object(ptr, e, {"sensor", "at", "value"});
    ev.at = rd.number(ptr + "/at", e["at"], 0);
    if (e.contains("value")) ev.value = rd.boolean(ptr + "/value", e["value"]);
  } else if (e.contains("while_in")) {
    ev.kind = SensorEvent::Kind::WhileIn;
    rd.object(ptr, e, {"sensor", "while_in", "from", "to"});
    ev.region = rd.string(ptr + "/while_in", e["while_in"]);
    ev.region_where = rd.at(ptr + "/while_in");
    window();
  } else if (e.contains("on_entry")) {
    ev.kind = SensorEvent::Kind::OnEntry;
    rd.object(ptr, e, {"sensor", "on_entry", "delay", "length", "count"});
    ev.region = rd.string(ptr + "/on_entry", e["on_entry"]);
    ev.region_where = rd.at(ptr + "/on_entry");
    if (e.contains("delay")) ev.delay = rd.number(ptr + "/delay", e["delay"], 0);
    if (!e.contains("length")) rd.fail(ptr, "pulse without a \"length\"", {"expected \"length\": the pulse's seconds"});
    ev.length = rd.number(ptr + "/length", e["length"], 0, true);
    if (e.contains("count")) {
      if (!e["count"].is_number_integer() || e["count"].get<long long>() < 1)
        rd.fail(ptr + "/count", "expected a whole number of pulses, at least 1");
      ev.count = static_cast<int>(std::min<long long>(e["count"].get<long long>(), 1 << 30));
    }
  } else if (e.contains("random")) {
    ev.kind = SensorEvent::Kind::Random;
    rd.object(ptr, e, {"sensor", "random", "from", "to"});
    const json& r = rd.object(ptr + "/random", e["random"], {"mean_gap", "length"});
    if (!r.contains("mean_gap") || !r.contains("length"))
      rd.fail(ptr + "/random", "random pulses need \"mean_gap\" and \"length\"",
              {"expected e.g. \"random\": {\"mean_gap\": 30, \"length\": 0.2}"});
    ev.mean_gap = rd.number(ptr + "/random/mean_gap", r["mean_gap"], 0, true);
    ev.length = rd.number(ptr + "/random/length", r["length"], 0, true);
    window();
  } else if (e.contains("from") || e.contains("to")) {
    ev.kind = SensorEvent::Kind::Window;
    rd.object(ptr, e, {"sensor", "from", "to"});
    if (!e.contains("from") || !e.contains("to")) rd.fail(ptr, "a window needs both \"from\" and \"to\"");
    window();
  } else {
    rd.fail(ptr, "event of unknown kind",
            {"expected one of the keys \"at\", \"from\"/\"to\", \"while_in\", \"on_entry\", \"random\""});
  }
  return ev;
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& path) {
  LocatedJson doc(text, path);
  JsonFields rd(doc);
  const json& top = rd.object("", doc.value(),
                              {"duration", "rate", "speed", "seed", "start", "actions", "sensors", "durations", "events"});
  Scenario sc;
  sc.path = path;
  sc.start_where = SourceLocation::whole_file(path);
  if (top.contains("duration")) sc.duration = rd.number("/duration", top["duration"], 0, true);
  if (top.contains("rate")) sc.rate = rd.number("/rate", top["rate"], 0, true);
  if (!fits_one_run(sc.duration, sc.rate))
    rd.fail("/duration", "too many ticks for one run", {"expected duration * rate at most " + std::to_string(kMaxTicks)});
  if (top.contains("speed")) sc.speed = rd.number("/speed", top["speed"], 0, true);
  if (top.contains("seed")) {
    const json& s = top["seed"];
    if (!s.is_number_integer() || (s.is_number_integer() && !s.is_number_unsigned() && s.get<long long>() < 0))
      rd.fail("/seed", "expected a whole number at least 0");
    sc.seed = s.get<std::uint64_t>();
  }
  if (top.contains("start")) {
    sc.start_where = rd.at("/start");
    const json& s = rd.object("/start", top["start"], {"region", "x", "y"});
    if (s.contains("region")) {
      if (s.contains("x") || s.contains("y")) rd.fail("/start", "give the start as a region or as x and y, not both");
      sc.start_region = rd.string("/start/region", s["region"]);
      sc.start_where = rd.at("/start/region");
    } else if (s.contains("x") && s.contains("y")) {
      if (!s["x"].is_number()) rd.fail("/start/x", "expected a number");
      if (!s["y"].is_number()) rd.fail("/start/y", "expected a number");
      sc.start_point = Pose{s["x"].get<double>(), s["y"].get<double>()};
    } else {
      rd.fail("/start", "the start needs a \"region\" or both \"x\" and \"y\"");
    }
  }
  for (const char* key : {"actions", "sensors"}) {
    if (!top.contains(key)) continue;
    std::string ptr = std::string("/") + key;
    const json& m = top[key];
    if (!m.is_object()) rd.fail(ptr, "expected an object of names and true/false");
    for (auto it = m.begin(); it != m.end(); ++it) {
      bool v = rd.boolean(member_pointer(ptr, it.key()), it.value());
      (std::string(key) == "actions" ? sc.initial_actions : sc.initial_sensors)[it.key()] = v;
      sc.name_where[std::string(key) + ":" + it.key()] = rd.key_at(member_pointer(ptr, it.key()));
    }
  }
  if (top.contains("durations")) {
    const json& m = top["durations"];
    if (!m.is_object()) rd.fail("/durations", "expected an object of action names and seconds");
    for (auto it = m.begin(); it != m.end(); ++it) {
      sc.action_seconds[it.key()] = rd.number(member_pointer("/durations", it.key()), it.value(), 0);
      sc.name_where["durations:" + it.key()] = rd.key_at(member_pointer("/durations", it.key()));
    }
  }
  if (top.contains("events")) {
    const json& evs = top["events"];
    if (!evs.is_array()) rd.fail("/events", "expected an array of events");
    for (std::size_t i = 0; i < evs.size(); ++i) sc.events.push_back(read_event(rd, "/events/" + std::to_string(i), evs[i]));
  }
  return sc;
}

Scenario read_scenario(const std::string& path) { return parse_scenario(read_text_file(path), path); }

namespace {

[[noreturn]] void unknown(const SourceLocation& where, const std::string& what, const std::string& name,
                          const std::vector<std::string>& known) {
  std::vector<std::string> notes;
  std::string near = closest_name(name, known);
  if (!near.empty()) notes.push_back("did you mean '" + near + "'?");
  std::string all;
  for (const auto& k : known) all += (all.empty() ? "" : ", ") + k;
  notes.push_back(known.empty() ? "the controller has no " + what + "s" : "expected one of: " + all);
  throw InputError(where, "unknown " + what + " '" + name + "'", notes);
}

}  // namespace

Pose check_scenario(Scenario& sc, const ExecutionModel& model, const MapGeometry& geo, const std::vector<Place>& places) {
  const auto& map = geo.map();
  auto place_of = [&](const std::string& name, const SourceLocation& where) -> const Place& {
    int p = find_place(places, name);
    if (p < 0) unknown(where, "region", name, place_texts(places));
    return places[static_cast<std::size_t>(p)];
  };
  auto is = [](const std::vector<std::string>& v, const std::string& n) { return std::find(v.begin(), v.end(), n) != v.end(); };
  for (auto& ev : sc.events) {
    if (!is(model.sensors, ev.sensor)) unknown(ev.sensor_where, "sensor", ev.sensor, model.sensors);
    if (!ev.region.empty()) ev.regions = place_of(ev.region, ev.region_where).regions;
  }
  for (const auto& [name, v] : sc.initial_sensors)
    if (!is(model.sensors, name)) unknown(sc.name_where.at("sensors:" + name), "sensor", name, model.sensors);
  for (const auto& [name, v] : sc.initial_actions)
    if (!is(model.actions, name)) unknown(sc.name_where.at("actions:" + name), "action", name, model.actions);
  for (const auto& [name, v] : sc.action_seconds)
    if (!is(model.actions, name)) unknown(sc.name_where.at("durations:" + name), "action", name, model.actions);
  // A completion is sensed from its command and duration, never set by the scenario.
  auto completion = [&](const std::string& name, const SourceLocation& where) {
    for (const auto& [action, done] : model.fast_slow.action_done)
      if (done == name)
        throw InputError(where, "'" + name + "' is the completion of the action '" + action + "': it cannot be set",
                         {"the run senses it: '" + name + "' follows '" + action + "' after its duration, \"durations\": {\"" +
                          action + "\": seconds}"});
    for (const auto& done : model.fast_slow.region_done)
      if (done == name)
        throw InputError(where, "'" + name + "' says where the robot is: it cannot be set",
                         {"the run senses it from the robot's position"});
  };
  for (const auto& ev : sc.events) completion(ev.sensor, ev.sensor_where);
  for (const auto& [name, v] : sc.initial_sensors) completion(name, sc.name_where.at("sensors:" + name));
  if (sc.start_point) {
    const Pose p = *sc.start_point;
    const int r = geo.locate(p);
    if (r >= 0 && geo.strictly_inside(p, r)) return p;
    // Which of the three ways it missed, so the user knows which way to move it.
    const std::string expected = "expected a point strictly inside one region, outside every obstacle";
    if (const int o = geo.obstacle_at(p); o >= 0)
      throw InputError(sc.start_where,
                       fmt::format("the start point ({:g}, {:g}) is in the obstacle '{}'", p.x, p.y,
                                   map.regions[static_cast<std::size_t>(o)].name),
                       {expected});
    if (r < 0)
      throw InputError(sc.start_where,
                       fmt::format("the start point ({:g}, {:g}) is outside every region of the map", p.x, p.y),
                       {expected});
    const Pose inside = geo.interior_point(r);
    throw InputError(sc.start_where,
                     fmt::format("the start point ({:g}, {:g}) is on the border of region '{}'", p.x, p.y,
                                 map.regions[static_cast<std::size_t>(r)].name),
                     {expected, fmt::format("a point inside it: ({:g}, {:g})", inside.x, inside.y)});
  }
  if (geo.places().empty()) throw InputError(SourceLocation::whole_file(map.path), "the map has no regions");
  if (!sc.start_region) return geo.interior_point(geo.places().front());
  // The largest piece: the start a user expects in a region that overlaps others is in its own part.
  const Place& start = place_of(*sc.start_region, sc.start_where);
  int best = -1;
  double best_area = -1;
  for (int r : start.regions)
    if (double a = std::abs(bg::area(geo.polygon(r))); a > best_area) best = r, best_area = a;
  if (best < 0) throw InputError(sc.start_where, "the region '" + *sc.start_region + "' has no piece in the map");
  return geo.interior_point(best);
}

void apply_scenario(const Scenario& sc, ExecutionModel& model) {
  for (const auto& [name, value] : sc.initial_actions) model.initial_actions[name] = value;
  for (const auto& [name, seconds] : sc.action_seconds) model.fast_slow.action_seconds[name] = seconds;
}

Pose check_scenario(Scenario& sc, const ExecutionModel& model, const MapGeometry& geo) {
  return check_scenario(sc, model, geo, places_of_map(geo.map()));
}

ScenarioSensors::ScenarioSensors(const Scenario& scenario, std::uint64_t seed, double duration)
    : scenario_(scenario), pulses_(scenario.events.size()) {
  for (std::size_t i = 0; i < scenario.events.size(); ++i) {
    const auto& ev = scenario.events[i];
    if (ev.kind != SensorEvent::Kind::Random) continue;
    std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32), static_cast<std::uint32_t>(i)};
    std::mt19937_64 rng(seq);
    const double end = std::min(ev.to, duration);
    for (double t = ev.from;;) {
      double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;  // in [0, 1)
      t += -ev.mean_gap * std::log1p(-u);
      if (t >= end) break;
      pulses_[i].emplace_back(t, std::min(t + ev.length, end));
      t += ev.length;
    }
  }
}

void ScenarioSensors::advance(double time, int robot_region) {
  time_ = time;
  const bool first = !started_;
  const int before = region_;
  started_ = true;
  region_ = robot_region;
  if (!first && robot_region == before) return;
  for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
    const auto& ev = scenario_.events[i];
    if (ev.kind != SensorEvent::Kind::OnEntry || !in(ev, robot_region) || (!first && in(ev, before))) continue;
    if (ev.count >= 0 && static_cast<int>(pulses_[i].size()) >= ev.count) continue;
    pulses_[i].emplace_back(time + ev.delay, time + ev.delay + ev.length);
  }
}

bool ScenarioSensors::in(const SensorEvent& ev, int region) {
  return std::binary_search(ev.regions.begin(), ev.regions.end(), region);
}

bool ScenarioSensors::value(const std::string& sensor) const {
  bool base = false;
  if (auto it = scenario_.initial_sensors.find(sensor); it != scenario_.initial_sensors.end()) base = it->second;
  double last_at = -1;
  for (std::size_t i = 0; i < scenario_.events.size(); ++i) {
    const auto& ev = scenario_.events[i];
    if (ev.sensor != sensor) continue;
    switch (ev.kind) {
      case SensorEvent::Kind::At:
        if (ev.at <= time_ && ev.at >= last_at) base = ev.value, last_at = ev.at;
        break;
      case SensorEvent::Kind::Window:
        if (ev.from <= time_ && time_ < ev.to) return true;
        break;
      case SensorEvent::Kind::WhileIn:
        if (in(ev, region_) && ev.from <= time_ && time_ < ev.to) return true;
        break;
      case SensorEvent::Kind::OnEntry:
      case SensorEvent::Kind::Random:
        for (auto [b, e] : pulses_[i])
          if (b <= time_ && time_ < e) return true;
        break;
    }
  }
  return base;
}

bool ScenarioSensors::read(const std::string& sensor) { return value(sensor); }

}  // namespace mnemo::sim
