#include "sim/report.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

namespace mnemo::sim {

namespace {

using nlohmann::json;

std::string region_name(const ltlmop::RegionMap& map, int r) {
  return r >= 0 && r < static_cast<int>(map.regions.size()) ? map.regions[static_cast<std::size_t>(r)].name : "";
}

json region_json(const ltlmop::RegionMap& map, int r) { return r < 0 ? json(nullptr) : json(region_name(map, r)); }

std::size_t goal_only_commits(const SimulationResult& result) {
  std::size_t n = 0;
  for (const Commit& c : result.commits) n += c.goal_only ? 1 : 0;
  return n;
}

struct Arrival {
  double time;
  int region;
};

std::vector<Arrival> arrivals(const SimulationResult& result) {
  std::vector<Arrival> out;
  int last = -2;
  for (const auto& row : result.trace)
    if (row.region != last) {
      if (row.region >= 0) out.push_back({row.time, row.region});
      last = row.region;
    }
  return out;
}

// Per place: the times the robot came into it from outside (the start counts) and the seconds it
// spent in it.
struct PlaceVisits {
  std::vector<double> arrivals;
  double seconds = 0;
};

std::vector<PlaceVisits> place_visits(const SimulationResult& result) {
  std::vector<PlaceVisits> out(result.places.size());
  const double dt = result.trace.size() >= 2 ? result.trace[1].time - result.trace[0].time : 0;
  for (std::size_t p = 0; p < result.places.size(); ++p) {
    bool was_in = false;
    for (const auto& row : result.trace) {
      bool now_in = result.places[p].contains(row.region);
      if (now_in && !was_in) out[p].arrivals.push_back(row.time);
      if (now_in) out[p].seconds += dt;
      was_in = now_in;
    }
  }
  return out;
}

}  // namespace

std::string trace_line(const TraceRow& row, const std::vector<std::string>& columns, const ltlmop::RegionMap& map,
                       const std::vector<Place>& places) {
  json props = json::object();
  for (std::size_t c = 0; c < columns.size(); ++c) props[columns[c]] = static_cast<bool>(row.values[c]);
  json in = json::array();
  for (const auto& p : places)
    if (p.contains(row.region)) in.push_back(p.text);
  json line = {{"t", row.time},
               {"x", row.pose.x},
               {"y", row.pose.y},
               {"region", region_json(map, row.region)},
               {"in", in},
               {"state", row.state},
               {"chosen", row.chosen},
               {"target", region_json(map, row.target_region)},
               {"props", props}};
  if (!row.waiting.empty()) line["waiting"] = row.waiting;
  return line.dump() + '\n';
}

std::string trace_jsonl(const SimulationResult& result, const ltlmop::RegionMap& map) {
  std::string out;
  for (const auto& row : result.trace) out += trace_line(row, result.columns, map, result.places);
  return out;
}

TraceStream::TraceStream(const std::string& path, const ltlmop::RegionMap& map, std::vector<Place> places)
    : path_(path), map_(map), places_(std::move(places)), out_(path, std::ios::out | std::ios::trunc) {
  if (!out_) throw InputError(SourceLocation::whole_file(path), "cannot write the trace");
}

void TraceStream::on_step(const Run& run, const RunStep& step) {
  out_ << trace_line(step.row, run.columns(), map_, places_);
  out_.flush();  // a run cut short leaves every tick so far, each line whole
  if (!out_) throw InputError(SourceLocation::whole_file(path_), "cannot write the trace");
}

std::string summary_json(const SimulationResult& result, const ltlmop::RegionMap& map) {
  json goals = json::array();
  for (std::size_t g = 0; g < result.num_goals; ++g) {
    json times = json::array();
    std::string text;
    for (const auto& r : result.goals)
      if (r.goal == static_cast<int>(g)) times.push_back(r.time), text = r.text;
    goals.push_back({{"goal", g}, {"text", text}, {"reached", times}});
  }
  auto changes = [](const std::vector<std::string>& names, const std::vector<PropositionChange>& all, const char* on,
                    const char* off) {
    json out = json::array();
    for (const auto& name : names) {
      json up = json::array(), down = json::array();
      for (const auto& c : all)
        if (c.name == name) (c.value ? up : down).push_back(c.time);
      out.push_back({{"name", name}, {on, up}, {off, down}});
    }
    return out;
  };
  json visits = json::array();
  for (const auto& a : arrivals(result)) visits.push_back({{"t", a.time}, {"region", region_name(map, a.region)}});
  json places = json::array();
  const auto per_place = place_visits(result);
  for (std::size_t p = 0; p < result.places.size(); ++p)
    places.push_back({{"name", result.places[p].text},
                      {"pieces", result.places[p].regions.size()},
                      {"arrivals", per_place[p].arrivals},
                      {"seconds", per_place[p].seconds}});
  json violations = json::array();
  for (const auto& v : result.violations)
    violations.push_back({{"t", v.time}, {"from", v.from_state}, {"to", v.to_state}, {"requirement", v.requirement},
                          {"line", v.where.line}, {"states", v.states}});
  json s = {{"seed", result.seed},
            {"duration", result.duration},
            {"ticks", result.trace.size()},
            {"commits", result.commits.size()},
            {"commits_goal_only", goal_only_commits(result)},
            {"rechoices_during_motion", result.rechoices_during_motion},
            {"distance", result.distance},
            {"wall_seconds", result.wall_seconds},
            {"goals", goals},
            {"memory", changes(result.model.memory, result.memory_changes, "set", "reset")},
            {"actions", changes(result.model.actions, result.action_changes, "on", "off")},
            {"arrivals", visits},
            {"places", places},
            {"violations", violations},
            {"warnings", result.warnings}};
  return s.dump(2) + "\n";
}

std::string summary_text(const SimulationResult& result, const ltlmop::RegionMap& map) {
  std::string out = fmt::format(
      "simulated {:.1f} s in {:.3f} s ({} ticks, {} steps committed of which {} only moved on to the next goal, {} re-choices "
      "during motion)\n",
      result.duration, result.wall_seconds, result.trace.size(), result.commits.size(), goal_only_commits(result),
      result.rechoices_during_motion);
  std::vector<int> count(result.num_goals, 0);
  for (const auto& g : result.goals) ++count[static_cast<std::size_t>(g.goal)];
  for (std::size_t g = 0; g < result.num_goals; ++g) out += fmt::format("goal {} reached {} times\n", g, count[g]);
  for (const auto& m : result.memory_changes)
    out += fmt::format("{:8.2f} s  {} {} in {}\n", m.time, m.name, m.value ? "set" : "reset", region_name(map, m.region));
  const auto per_place = place_visits(result);
  std::string visited, never;
  for (std::size_t p = 0; p < result.places.size(); ++p) {
    const std::string& name = result.places[p].text;
    if (per_place[p].arrivals.empty()) never += (never.empty() ? "" : ", ") + name;
    else visited += fmt::format("{}{} {}x ({:.1f} s)", visited.empty() ? "" : ", ", name, per_place[p].arrivals.size(), per_place[p].seconds);
  }
  if (!visited.empty()) out += "visited: " + visited + "\n";
  if (!never.empty()) out += "never in: " + never + "\n";
  for (const auto& v : result.violations)
    out += fmt::format("{:8.2f} s  VIOLATION of {} ({})\n", v.time, v.requirement, v.states);
  for (const auto& w : result.warnings) out += "warning: " + w + "\n";
  return out;
}

}  // namespace mnemo::sim
