#include "draw/map_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "draw/events.hpp"
#include "draw/svg.hpp"
#include "sim/geometry.hpp"

namespace mnemo::draw {

namespace {

namespace bg = boost::geometry;

constexpr double kMargin = 24, kSize = 760, kLegendLine = 17;
constexpr std::size_t kLettered = 26;  // a longer legend would hide the map it explains
const char* const kLocative = "#6c3483";
const char* const kPalette[] = {"#1b1b1b", "#c0392b", "#1f5fbf", "#1e8449", "#8e44ad", "#d35400", "#117a8b"};

struct View {
  double x0 = 0, y0 = 0, s = 1;
  double X(double x) const { return kMargin + (x - x0) * s; }
  double Y(double y) const { return kMargin + (y - y0) * s; }
};

std::string ring_path(const View& v, const std::vector<ltlmop::Point>& ring) {
  std::string d;
  for (std::size_t i = 0; i < ring.size(); ++i) d += fmt::format("{}{} {} ", i == 0 ? "M" : "L", num(v.X(ring[i].x)), num(v.Y(ring[i].y)));
  return d + "Z ";
}

// Consecutive poses along one direction carry no information for the picture.
std::vector<Pose> simplify(const std::vector<Pose>& in) {
  std::vector<Pose> out;
  for (const auto& p : in) {
    if (!out.empty() && std::hypot(p.x - out.back().x, p.y - out.back().y) < 1e-9) continue;
    if (out.size() >= 2) {
      const Pose& a = out[out.size() - 2];
      const Pose& b = out.back();
      double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
      double dot = (b.x - a.x) * (p.x - b.x) + (b.y - a.y) * (p.y - b.y);
      if (std::abs(cross) < 1e-9 * (1 + std::hypot(p.x - a.x, p.y - a.y)) && dot > 0) out.back() = p;
      else out.push_back(p);
    } else {
      out.push_back(p);
    }
  }
  return out;
}

// The outline of a union of pieces: every edge of a piece that does not run along another piece
// of the same set. (Boost's union_ would do, but GCC 12 warns falsely inside its rescaling.)
std::string union_outline(const View& v, const sim::MapGeometry& geo, const std::vector<int>& regions) {
  const double tolerance = 1e-6 * geo.scale();
  std::string path;
  for (int r : regions) {
    const auto& poly = geo.polygon(r);
    std::vector<const sim::BRing*> rings{&poly.outer()};
    for (const auto& h : poly.inners()) rings.push_back(&h);
    for (const sim::BRing* ring : rings)
      for (std::size_t i = 0; i + 1 < ring->size(); ++i) {
        const auto& a = (*ring)[i];
        const auto& b = (*ring)[i + 1];
        sim::BPoint m((a.x() + b.x()) / 2, (a.y() + b.y()) / 2);
        bool inner = std::any_of(regions.begin(), regions.end(),
                                 [&](int o) { return o != r && bg::distance(m, geo.polygon(o)) <= tolerance; });
        if (!inner)
          path += fmt::format("M{} {} L{} {} ", num(v.X(a.x())), num(v.Y(a.y())), num(v.X(b.x())), num(v.Y(b.y())));
      }
  }
  return path;
}

// The pieces the controller runs on, faint and dashed over the regions, labelled (small and
// faint) only where the label says more than the region's own name and the piece is big enough
// to hold it; then each locative's area (the union of its pieces) outlined in purple with its text.
void draw_pieces(Svg& svg, const View& v, const decompose::Decomposition& d) {
  const auto& pieces = d.pieces;
  sim::MapGeometry geo(pieces);
  double view_area = 0;
  if (d.original.boundary >= 0) view_area = std::abs(bg::area(sim::MapGeometry(d.original).polygon(d.original.boundary)));
  for (int r : d.piece_region) {
    const auto& piece = pieces.regions[static_cast<std::size_t>(r)];
    std::string path = ring_path(v, piece.outline);
    for (const auto& h : piece.holes) path += ring_path(v, h);
    svg.raw(fmt::format("<path class=\"piece\" d=\"{}\" fill=\"none\" stroke=\"#333\" stroke-opacity=\"0.45\" "
                        "stroke-width=\"0.8\" stroke-dasharray=\"3 3\"/>", path));
  }
  // Labels the picture already shows (a region's or a locative's own text), and the sole piece of
  // a region (its name says where it is), are left out.
  std::vector<bool> unlabelled(pieces.regions.size(), false);
  for (const auto& name : d.names)
    if (!name.locative && name.pieces.size() == 1 && name.pieces[0] >= 0 && name.pieces[0] < d.piece_count())
      unlabelled[static_cast<std::size_t>(d.piece_region[static_cast<std::size_t>(name.pieces[0])])] = true;
  auto shown = [&](const std::string& label) {
    return std::any_of(d.original.regions.begin(), d.original.regions.end(), [&](const auto& o) { return o.name == label; }) ||
           std::any_of(d.names.begin(), d.names.end(), [&](const auto& n) { return n.locative && n.text == label; });
  };
  for (int r : d.piece_region) {
    const auto& piece = pieces.regions[static_cast<std::size_t>(r)];
    if (unlabelled[static_cast<std::size_t>(r)] || shown(piece.name)) continue;
    if (view_area > 0 && std::abs(bg::area(geo.polygon(r))) < 0.01 * view_area) continue;
    Pose c = geo.interior_point(r);
    svg.text(v.X(c.x), v.Y(c.y) + 12, piece.name, "class=\"piece-label\" font-size=\"9\" text-anchor=\"middle\" fill=\"#444\" fill-opacity=\"0.6\"");
  }
  for (const auto& name : d.names) {
    if (!name.locative || name.pieces.empty()) continue;
    std::vector<int> regions;
    double left = std::numeric_limits<double>::infinity(), right = -left, top = left;
    for (int k : name.pieces) {
      if (k < 0 || k >= d.piece_count()) continue;
      int r = d.piece_region[static_cast<std::size_t>(k)];
      regions.push_back(r);
      for (const auto& p : geo.polygon(r).outer()) left = std::min(left, p.x()), right = std::max(right, p.x()), top = std::min(top, p.y());
    }
    std::string fill;
    for (int r : regions) {
      const auto& piece = d.pieces.regions[static_cast<std::size_t>(r)];
      fill += ring_path(v, piece.outline);
      for (const auto& h : piece.holes) fill += ring_path(v, h);
    }
    const std::string path = union_outline(v, geo, regions);
    if (path.empty()) continue;
    svg.raw(fmt::format("<path d=\"{}\" fill=\"{}\" fill-opacity=\"0.08\" fill-rule=\"evenodd\" stroke=\"none\"/>", fill, kLocative));
    svg.raw(fmt::format("<path class=\"locative\" d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2\" "
                        "stroke-dasharray=\"9 4\"/>", path, kLocative));
    // Just inside the top of its area: a ring's centre is the region it surrounds.
    svg.text(v.X((left + right) / 2), v.Y(top) + 15, name.text, fmt::format("font-size=\"12\" font-style=\"italic\" text-anchor=\"middle\" fill=\"{}\"", kLocative));
  }
}

// The view of a map and of the runs' poses: map units to picture, the map's box with margins.
struct Frame {
  View v;
  double map_w = 0, map_h = 0;
};

Frame frame_of(const ltlmop::RegionMap& map, const std::vector<const sim::SimulationResult*>& runs) {
  double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const auto& r : map.regions)
    for (const auto& p : r.outline) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  for (const sim::SimulationResult* result : runs)
    for (const auto& row : result->trace)
      x0 = std::min(x0, row.pose.x), y0 = std::min(y0, row.pose.y), x1 = std::max(x1, row.pose.x), y1 = std::max(y1, row.pose.y);
  if (!(x1 > x0)) x0 = 0, x1 = 1;
  if (!(y1 > y0)) y0 = 0, y1 = 1;
  Frame f{View{x0, y0, kSize / std::max(x1 - x0, y1 - y0)}};
  f.map_w = (x1 - x0) * f.v.s + 2 * kMargin, f.map_h = (y1 - y0) * f.v.s + 2 * kMargin;
  return f;
}

// The regions in the file's colours, obstacles hatched, the pieces of a decomposition, the names.
void draw_regions(Svg& svg, const View& v, const ltlmop::RegionMap& map, const decompose::Decomposition* dec) {
  svg.raw(
      "<defs><pattern id=\"hatch\" width=\"8\" height=\"8\" patternUnits=\"userSpaceOnUse\" "
      "patternTransform=\"rotate(45)\"><rect width=\"8\" height=\"8\" fill=\"#777\"/>"
      "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"8\" stroke=\"#333\" stroke-width=\"3\"/></pattern></defs>");
  sim::MapGeometry geo(map);
  for (std::size_t i = 0; i < map.regions.size(); ++i) {
    const auto& r = map.regions[i];
    std::string path = ring_path(v, r.outline);
    for (const auto& h : r.holes) path += ring_path(v, h);
    if (static_cast<int>(i) == map.boundary)
      svg.raw(fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"#222\" stroke-width=\"3\"/>", path));
    else if (r.obstacle)
      svg.raw(fmt::format("<path d=\"{}\" fill=\"url(#hatch)\" fill-rule=\"evenodd\" stroke=\"#222\" stroke-width=\"1.5\"/>", path));
    else
      svg.raw(fmt::format("<path class=\"region\" d=\"{}\" fill=\"{}\" fill-opacity=\"{}\" fill-rule=\"evenodd\" stroke=\"#444\" stroke-width=\"1.2\"/>",
                          path, rgb(r.color[0], r.color[1], r.color[2]), dec ? "0.4" : "0.55"));
  }
  if (dec) draw_pieces(svg, v, *dec);
  for (int r : geo.places()) {
    Pose c = geo.interior_point(r);
    svg.text(v.X(c.x), v.Y(c.y) - 12, map.regions[static_cast<std::size_t>(r)].name,
             "font-size=\"13\" text-anchor=\"middle\" fill=\"#222\" fill-opacity=\"0.8\"");
  }
}

std::string polyline(const View& v, const std::vector<Pose>& pts, double dx = 0, double dy = 0) {
  std::string d;
  for (std::size_t k = 0; k < pts.size(); ++k)
    d += fmt::format("{}{} {} ", k == 0 ? "M" : "L", num(v.X(pts[k].x) + dx), num(v.Y(pts[k].y) + dy));
  return d;
}

std::string render(const ltlmop::RegionMap& map, const decompose::Decomposition* dec, const sim::SimulationResult& result) {
  const Frame frame = frame_of(map, {&result});
  const View& v = frame.v;
  const double map_w = frame.map_w, map_h = frame.map_h;
  const auto events = memory_events(result);
  const std::size_t listed = std::min(events.size(), kLettered);
  const double legend_lines = static_cast<double>(listed) + 3 + (dec ? 1 : 0);
  const double height = map_h + kLegendLine * legend_lines;
  Svg svg(std::max(map_w, 520.0), height);
  draw_regions(svg, v, map, dec);

  // The trajectory, one piece per interval between memory events.
  std::vector<std::vector<Pose>> pieces(1);
  std::size_t next_event = 0;
  for (const auto& row : result.trace) {
    while (next_event < events.size() && events[next_event].time <= row.time) {
      Pose at = events[next_event].pose;
      pieces.back().push_back(at);
      pieces.push_back({at});
      ++next_event;
    }
    pieces.back().push_back(row.pose);
  }
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    auto pts = simplify(pieces[i]);
    if (pts.size() < 2) continue;
    svg.raw(fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.4\" stroke-linejoin=\"round\"{}/>", polyline(v, pts),
                        kPalette[i % std::size(kPalette)], i % 2 == 1 ? " stroke-dasharray=\"7 5\"" : ""));
  }
  if (!result.trace.empty()) {
    Pose s = result.trace.front().pose, e = result.trace.back().pose;
    svg.raw(fmt::format("<rect x=\"{}\" y=\"{}\" width=\"10\" height=\"10\" fill=\"#1b1b1b\"/>", num(v.X(s.x) - 5), num(v.Y(s.y) - 5)));
    svg.text(v.X(s.x) + 8, v.Y(s.y) + 16, "start", "font-size=\"11\" fill=\"#1b1b1b\"");
    svg.raw(fmt::format("<path d=\"M{} {} l7 12 l-14 0 Z\" fill=\"#1b1b1b\"/>", num(v.X(e.x)), num(v.Y(e.y) - 7)));
    svg.text(v.X(e.x) + 8, v.Y(e.y) + 16, "end", "font-size=\"11\" fill=\"#1b1b1b\"");
  }
  // Letters for the first kLettered events (beyond, markers only), moved aside from earlier ones.
  std::vector<std::pair<double, double>> placed;
  for (std::size_t i = 0; i < events.size(); ++i) {
    double X = v.X(events[i].pose.x), Y = v.Y(events[i].pose.y);
    const bool lettered = i < kLettered;
    svg.raw(fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" fill=\"white\" stroke=\"#000\" stroke-width=\"{}\"/>", num(X),
                        num(Y), lettered ? 5 : 2.5, lettered ? 2 : 1));
    if (!lettered) continue;
    // The first free spot of a few around the marker; when all are taken, the first.
    const double w = 9.5 * static_cast<double>(events[i].letter.size());
    const std::pair<double, double> spots[] = {{7, -7}, {7, 17}, {-7 - w, -7}, {-7 - w, 17}, {-w / 2, -12}, {-w / 2, 23}};
    double lx = X + spots[0].first, ly = Y + spots[0].second;
    for (auto [dx, dy] : spots) {
      bool free = std::none_of(placed.begin(), placed.end(), [&](auto p) {
        return std::abs(p.first - (X + dx)) < w + 2 && std::abs(p.second - (Y + dy)) < 13;
      });
      if (free) {
        lx = X + dx, ly = Y + dy;
        break;
      }
    }
    placed.emplace_back(lx, ly);
    svg.text(lx, ly, events[i].letter, "font-size=\"14\" font-weight=\"bold\" fill=\"#000\" stroke=\"white\" stroke-width=\"0.6\"");
  }

  double y = map_h + kLegendLine * 0.5;
  svg.text(kMargin, y, "Trajectory split at each memory event: pieces alternate solid / dashed (and colour).",
           "font-size=\"12\" fill=\"#333\"");
  if (dec) {
    y += kLegendLine;
    const bool locatives = std::any_of(dec->names.begin(), dec->names.end(), [](const auto& n) { return n.locative; });
    svg.text(kMargin, y, fmt::format("Faint dashed lines: the {} pieces the controller runs on{}.", dec->piece_count(),
                                     locatives ? "; purple: the areas of locative phrases" : ""),
             "font-size=\"12\" fill=\"#333\"");
  }
  for (std::size_t i = 0; i < listed; ++i) {
    y += kLegendLine;
    svg.text(kMargin, y, fmt::format("{}   t = {:.2f} s   {}", events[i].letter, events[i].time, events[i].caption()),
             "font-size=\"12\" fill=\"#000\"");
  }
  if (events.size() > listed)
    svg.text(kMargin, y + kLegendLine, fmt::format("... and {} more memory events (small dots; see summary.json)", events.size() - listed),
             "font-size=\"12\" fill=\"#555\"");
  if (events.empty()) svg.text(kMargin, y + kLegendLine, "(no memory proposition changed)", "font-size=\"12\" fill=\"#555\"");
  return svg.str();
}

}  // namespace

std::string map_svg(const ltlmop::RegionMap& map, const sim::SimulationResult& result) { return render(map, nullptr, result); }

std::string map_svg(const decompose::Decomposition& d, const sim::SimulationResult& result) {
  return render(d.original, &d, result);
}

std::string paths_svg(const ltlmop::RegionMap& map, const std::vector<LabelledRun>& runs) {
  std::vector<const sim::SimulationResult*> results;
  for (const LabelledRun& r : runs) results.push_back(r.result);
  const Frame frame = frame_of(map, results);
  Svg svg(std::max(frame.map_w, 520.0), frame.map_h + kLegendLine * (static_cast<double>(runs.size()) + 1));
  draw_regions(svg, frame.v, map, nullptr);
  const char* const colours[] = {"#c0392b", "#1f5fbf", "#1e8449", "#8e44ad"};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    std::vector<Pose> poses;
    for (const auto& row : runs[i].result->trace) poses.push_back(row.pose);
    const auto pts = simplify(poses);
    // Side by side where the paths share a corridor: each a few pixels off the centre line.
    const double off = (static_cast<double>(i) - static_cast<double>(runs.size() - 1) / 2) * 5;
    const char* colour = colours[i % std::size(colours)];
    if (pts.size() >= 2)
      svg.raw(fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"2.4\" stroke-linejoin=\"round\"{}/>",
                          polyline(frame.v, pts, off, off), colour, i % 2 == 1 ? " stroke-dasharray=\"7 5\"" : ""));
    if (!pts.empty())
      svg.raw(fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"6\" fill=\"{}\"/>", num(frame.v.X(pts.back().x) + off),
                          num(frame.v.Y(pts.back().y) + off), colour));
    svg.text(kMargin, frame.map_h + kLegendLine * (static_cast<double>(i) + 0.5),
             fmt::format("{} line, dot where it ended: {}", i % 2 == 1 ? "dashed" : "solid", runs[i].label),
             fmt::format("font-size=\"12\" fill=\"{}\"", colour));
  }
  return svg.str();
}

}  // namespace mnemo::draw
