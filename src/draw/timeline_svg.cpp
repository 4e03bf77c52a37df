#include "draw/timeline_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "draw/events.hpp"
#include "draw/svg.hpp"

namespace mnemo::draw {

namespace {

constexpr double kPlot = 900, kRow = 24, kTop = 40, kBar = 14;

struct Row {
  std::string label;
  const char* colour;
  std::vector<bool> on;  // per trace row
};

double nice_step(double span) {
  double raw = span / 10, p = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

}  // namespace

std::string timeline_svg(const sim::SimulationResult& result, const ltlmop::RegionMap& map) {
  std::vector<Row> rows;
  auto column_rows = [&](const std::vector<std::string>& names, const char* colour, const char* kind) {
    for (const auto& name : names) {
      auto it = std::find(result.columns.begin(), result.columns.end(), name);
      if (it == result.columns.end()) continue;
      std::size_t c = static_cast<std::size_t>(it - result.columns.begin());
      Row row{std::string(kind) + " " + name, colour, {}};
      for (const auto& t : result.trace) row.on.push_back(t.values[c]);
      rows.push_back(std::move(row));
    }
  };
  column_rows(result.model.sensors, "#c0392b", "sensor");
  column_rows(result.model.actions, "#1e8449", "action");
  column_rows(result.model.memory, "#1f5fbf", "memory");
  column_rows(result.model.customs, "#8e44ad", "custom");
  // Where the robot is, in the user's names (each holds in any of its pieces); a result without
  // places (made by hand) shows the map's regions.
  auto place_row = [&](const std::string& name, auto in) {
    Row row{"in " + name, "#7f6000", {}};
    bool ever = false;
    for (const auto& t : result.trace) {
      row.on.push_back(in(t.region));
      ever |= row.on.back();
    }
    if (ever) rows.push_back(std::move(row));
  };
  if (!result.places.empty())
    for (const auto& p : result.places) place_row(p.text, [&](int region) { return p.contains(region); });
  else
    for (std::size_t r = 0; r < map.regions.size(); ++r)
      place_row(map.regions[r].name, [r](int region) { return region == static_cast<int>(r); });

  std::size_t longest = 0;
  for (const auto& row : rows) longest = std::max(longest, row.label.size());
  const double kLabel = 24 + 7.2 * static_cast<double>(longest);  // DejaVu Sans at 12 px: about 7 px a letter
  const double t0 = result.trace.empty() ? 0 : result.trace.front().time;
  const double t1 = result.trace.empty() ? 1 : std::max(result.trace.back().time, t0 + 1e-3);
  const double dt = result.trace.size() >= 2 ? result.trace[1].time - result.trace[0].time : 0.05;
  auto X = [&](double t) { return kLabel + (t - t0) / (t1 + dt - t0) * kPlot; };
  const auto events = memory_events(result);
  const double height = kTop + kRow * static_cast<double>(rows.size()) + 40;
  Svg svg(kLabel + kPlot + 20, height);
  svg.text(kLabel, 18, fmt::format("propositions over time, {:.1f} s to {:.1f} s", t0, t1 + dt),
           "font-size=\"13\" fill=\"#222\"");

  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double y = kTop + kRow * static_cast<double>(i);
    if (i % 2 == 0)
      svg.raw(fmt::format("<rect x=\"0\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"#f3f3f3\"/>", num(y), num(kLabel + kPlot + 20), num(kRow)));
    svg.text(kLabel - 8, y + kRow / 2 + 4, rows[i].label, "font-size=\"12\" text-anchor=\"end\" fill=\"#222\"");
    const double base = y + kRow / 2 + kBar / 2;
    svg.raw(fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#999\" stroke-width=\"1\"/>", num(kLabel), num(base),
                        num(kLabel + kPlot), num(base)));
    const auto& on = rows[i].on;
    for (std::size_t k = 0; k < on.size();) {
      if (!on[k]) {
        ++k;
        continue;
      }
      std::size_t e = k;
      while (e < on.size() && on[e]) ++e;
      double a = X(result.trace[k].time), b = e < on.size() ? X(result.trace[e].time) : X(t1 + dt);
      svg.raw(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"{}\"/>", num(a), num(base - kBar),
                          num(std::max(b - a, 1.5)), num(kBar), rows[i].colour));
      k = e;
    }
  }
  const double bottom = kTop + kRow * static_cast<double>(rows.size());
  double last_letter = -1e9;  // letters closer than their width are left out (the lines stay)
  for (const auto& ev : events) {
    double x = X(ev.time);
    svg.raw(fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#000\" stroke-width=\"0.6\" stroke-dasharray=\"3 3\"/>",
                        num(x), num(kTop - 6), num(bottom)));
    if (x - last_letter < 9 * static_cast<double>(ev.letter.size()) + 4) continue;
    last_letter = x;
    svg.text(x, kTop - 9, ev.letter, "font-size=\"11\" font-weight=\"bold\" text-anchor=\"middle\"");
  }
  const double step = nice_step(t1 + dt - t0);
  for (double t = std::ceil(t0 / step) * step; t <= t1 + dt + 1e-9; t += step) {
    double x = X(t);
    svg.raw(fmt::format("<line x1=\"{0}\" y1=\"{1}\" x2=\"{0}\" y2=\"{2}\" stroke=\"#555\"/>", num(x), num(bottom), num(bottom + 5)));
    svg.text(x, bottom + 18, fmt::format("{:g} s", std::round(t * 1000) / 1000), "font-size=\"11\" text-anchor=\"middle\" fill=\"#333\"");
  }
  return svg.str();
}

}  // namespace mnemo::draw
