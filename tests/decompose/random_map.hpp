// Random maps for the decomposition tests: overlapping rectangles, convex and star-shaped polygons
// inside a boundary (every third with a hole), an obstacle, and three locatives over them.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "decompose/decomposition.hpp"

namespace mnemo::decompose::test {

using ltlmop::Point;
using ltlmop::Region;

inline std::vector<Point> rectangle(double x, double y, double w, double h) {
  return {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}};
}

struct RandomMap {
  ltlmop::RegionMap map;
  std::vector<Locative> locatives;
};

inline RandomMap random_map(unsigned seed) {
  std::mt19937 rng(seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  RandomMap out;
  auto& map = out.map;
  map.path = std::string("random").append(std::to_string(seed)).append(".regions");
  auto add = [&](std::string name, std::vector<Point> outline) {
    Region r;
    r.name = std::move(name);
    r.outline = std::move(outline);
    r.color = {integer(0, 255), integer(0, 255), integer(0, 255)};
    r.where = {map.path, static_cast<int>(map.regions.size()) + 1, 1, 1, r.name};
    map.regions.push_back(std::move(r));
    return static_cast<int>(map.regions.size()) - 1;
  };
  map.boundary = add("boundary", rectangle(0, 0, 1000, 800));
  if (seed % 3 == 0) map.regions[0].holes.push_back(rectangle(integer(100, 800), integer(100, 600), 60, 50));
  const int regions = integer(3, 6);
  for (int i = 0; i < regions; ++i) {
    std::string name = std::string("r").append(std::to_string(i));
    switch (integer(0, 2)) {
      case 0:
        add(name, rectangle(integer(0, 800), integer(0, 600), integer(60, 400), integer(60, 300)));
        break;
      case 1: {  // convex: a random polygon's points around a circle, in angle order
        double cx = uniform(150, 850), cy = uniform(150, 650), r = uniform(60, 150);
        std::vector<double> angles;
        for (int k = integer(3, 8); k > 0; --k) angles.push_back(uniform(0, 2 * std::numbers::pi));
        std::sort(angles.begin(), angles.end());
        std::vector<Point> pts;
        for (double a : angles) pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
        add(name, pts);
        break;
      }
      default: {  // star-shaped, non-convex
        double cx = uniform(150, 850), cy = uniform(150, 650);
        std::vector<Point> pts;
        const int n = integer(5, 10);
        for (int k = 0; k < n; ++k) {
          double a = 2 * std::numbers::pi * (k + uniform(0, 0.6)) / n, r = uniform(40, 160);
          pts.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
        }
        add(name, pts);
      }
    }
  }
  int obstacle = add("pillar", rectangle(integer(0, 900), integer(0, 700), integer(40, 120), integer(40, 120)));
  map.regions[static_cast<std::size_t>(obstacle)].obstacle = true;

  out.locatives.push_back({Locative::Kind::Near, "r0", "", kNearDistance, {"task.spec", 1, 1, 6, "near r0"}});
  out.locatives.push_back({Locative::Kind::Within, "r1", "", 30, {"task.spec", 2, 1, 12, "within 30 of r1"}});
  out.locatives.push_back({Locative::Kind::Between, "r0", "r2", 0, {"task.spec", 3, 1, 14, "between r0 and r2"}});
  return out;
}

}  // namespace mnemo::decompose::test
