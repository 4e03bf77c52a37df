// Small hand-made maps and controllers for the simulator's tests (the .regions reader and the
// synthesizer are other stages; these tests must not depend on them).
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "automaton/controller.hpp"
#include "decompose/decomposition.hpp"
#include "exec/execution_model.hpp"
#include "ltlmop/region_map.hpp"

namespace mnemo::test {

inline ltlmop::Region region(std::string name, std::vector<ltlmop::Point> outline, std::array<int, 3> color = {200, 200, 200}) {
  ltlmop::Region r;
  r.name = std::move(name);
  r.outline = std::move(outline);
  r.color = color;
  r.where = {"test.regions", 1, 1, 1, r.name};
  return r;
}

inline ltlmop::Region rect(std::string name, double x0, double y0, double x1, double y1, std::array<int, 3> color = {200, 200, 200}) {
  return region(std::move(name), {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, color);
}

inline void adjoin(ltlmop::RegionMap& map, int a, int b, std::vector<ltlmop::Face> faces) {
  map.adjacency.push_back({std::min(a, b), std::max(a, b), std::move(faces)});
}

// A non-convex map: an L-shaped hall, a room A beside its arm and a room B in its elbow, B with a
// pillar (an obstacle, and a hole in B). Regions: 0 boundary, 1 hall, 2 A, 3 B, 4 pillar.
//
//   (0,0)         (200,0)      (300,0)
//     +--------------+-----------+
//     |   hall       |     A     |
//     |      (100,100)+----------+ (300,100)
//     |       |          B       |
//     |       |      [pillar]    |
//     +-------+------------------+
//   (0,200) (100,200)          (300,200)
inline ltlmop::RegionMap l_map() {
  ltlmop::RegionMap map;
  map.path = "test.regions";
  map.regions.push_back(rect("boundary", 0, 0, 300, 200));
  map.boundary = 0;
  map.regions.push_back(region("hall", {{0, 0}, {200, 0}, {200, 100}, {100, 100}, {100, 200}, {0, 200}}, {255, 220, 150}));
  map.regions.push_back(rect("A", 200, 0, 300, 100, {150, 200, 255}));
  auto b = rect("B", 100, 100, 300, 200, {170, 240, 170});
  b.holes.push_back({{180, 130}, {220, 130}, {220, 170}, {180, 170}});
  map.regions.push_back(b);
  auto pillar = rect("pillar", 180, 130, 220, 170, {60, 60, 60});
  pillar.obstacle = true;
  map.regions.push_back(pillar);
  adjoin(map, 1, 2, {{{200, 0}, {200, 100}}});
  adjoin(map, 1, 3, {{{100, 100}, {200, 100}}, {{100, 100}, {100, 200}}});
  adjoin(map, 2, 3, {{{200, 100}, {300, 100}}});
  return map;
}

// Two rooms side by side: 0 r1 = [0,100]x[0,100], 1 r2 = [100,200]x[0,100] (no boundary).
inline ltlmop::RegionMap two_rooms() {
  ltlmop::RegionMap map;
  map.path = "two.regions";
  map.regions.push_back(rect("r1", 0, 0, 100, 100, {255, 200, 200}));
  map.regions.push_back(rect("r2", 100, 0, 200, 100, {200, 200, 255}));
  adjoin(map, 0, 1, {{{100, 0}, {100, 100}}});
  return map;
}

// A controller over the columns order (input), m_order, bit0 (r1 = 0, r2 = 1).
struct StateSpec {
  bool order, m_order, in_r2;
  std::vector<int> successors;
};

inline Controller order_controller(const std::vector<StateSpec>& states, std::vector<int> initial = {0}) {
  Controller c;
  c.variables = {"order", "m_order", "bit0"};
  c.num_inputs = 1;
  for (const auto& s : states) c.states.push_back({{s.order, s.m_order, s.in_r2}, "0", s.successors});
  c.initial = std::move(initial);
  return c;
}

inline ExecutionModel order_model() {
  ExecutionModel m;
  m.sensors = {"order"};
  m.memory = {"m_order"};
  m.region_bits = {"bit0"};
  m.region_of_code = {0, 1};
  return m;
}

}  // namespace mnemo::test

#include <map>
#include <tuple>

namespace mnemo::test {

// A hand-written controller on l_map() (regions hall, A, B on bits bit0 bit1: hall 00, A 01, B 10)
// for "patrol A, B, hall; after each time you have sensed order, go to A": the memory m_order is
// set by the sensor and reset on arrival in A (type *4). With `stay_there` a newly sensed order
// keeps the robot where it is for the step that sets the memory (the paper's cure); without it the
// robot moves on and the memory is set only on arrival, so it can be forgotten.
inline Controller memory_patrol_controller(bool stay_there) {
  const int hall = 1, a = 2, b = 3;                // RegionMap indices
  const int patrol[3] = {a, b, hall};
  auto code = [&](int region) { return region - 1; };  // hall 0, A 1, B 2
  using Key = std::tuple<bool, bool, int, int>;        // order, m_order, region, patrol goal
  Controller c;
  c.variables = {"order", "m_order", "bit0", "bit1"};
  c.num_inputs = 1;
  std::map<Key, int> index;
  std::vector<Key> keys;
  auto id = [&](const Key& k) {
    auto [it, fresh] = index.emplace(k, static_cast<int>(keys.size()));
    if (fresh) keys.push_back(k);
    return it->second;
  };
  c.initial = {id({false, false, hall, 0}), id({true, false, hall, 0})};
  for (std::size_t i = 0; i < keys.size(); ++i) {
    auto [order, m, region, goal] = keys[i];
    std::vector<int> succ;
    for (bool order2 : {false, true}) {
      int g = region == patrol[goal] ? (goal + 1) % 3 : goal;
      bool m2;
      int region2;
      if (m) {
        region2 = a;
        m2 = region2 != a;  // reset on arrival in A
      } else if (order2 && stay_there) {
        region2 = region;
        m2 = region2 != a;  // an order read in A is already served
      } else {
        region2 = region == patrol[g] ? patrol[(g + 1) % 3] : patrol[g];
        m2 = order2 && region2 != a;
      }
      succ.push_back(id({order2, m2, region2, g}));
    }
    const Key k = keys[i];
    int r = std::get<2>(k);
    c.states.push_back({{std::get<0>(k), std::get<1>(k), (code(r) & 2) != 0, (code(r) & 1) != 0},
                        std::to_string(std::get<3>(k)), succ});
  }
  return c;
}

inline ExecutionModel memory_patrol_model() {
  ExecutionModel m;
  m.sensors = {"order"};
  m.memory = {"m_order"};
  m.region_bits = {"bit0", "bit1"};
  m.region_of_code = {1, 2, 3};
  return m;
}

}  // namespace mnemo::test

namespace mnemo::test {

// Two overlapping rooms in a boundary, cut into pieces by hand as decompose() would (the
// simulator's tests must not depend on it):
//
//   (0,0)     (60,0)   (100,0)    (160,0)   (200,0)
//     +---------+--------+----------+---------+
//     |    A    | A & B  |    B     | others  |
//     +---------+--------+----------+---------+ y = 100
//
// original: 0 boundary, 1 A = [0,100]x[0,100], 2 B = [60,160]x[0,100].
// pieces map: 0 boundary, then the pieces k = 0..3 at indices 1..4: "A", "A & B", "B", "others".
// names: A -> pieces 0, 1; B -> 1, 2; others -> 3.
inline decompose::Decomposition overlap_decomposition() {
  decompose::Decomposition d;
  d.original.path = "overlap.regions";
  d.original.regions.push_back(rect("boundary", 0, 0, 200, 100));
  d.original.boundary = 0;
  d.original.regions.push_back(rect("A", 0, 0, 100, 100, {255, 190, 190}));
  d.original.regions.push_back(rect("B", 60, 0, 160, 100, {190, 190, 255}));
  d.pieces.path = "overlap.regions";
  d.pieces.regions.push_back(rect("boundary", 0, 0, 200, 100));
  d.pieces.boundary = 0;
  d.pieces.regions.push_back(rect("A", 0, 0, 60, 100, {255, 190, 190}));
  d.pieces.regions.push_back(rect("A & B", 60, 0, 100, 100, {220, 190, 220}));
  d.pieces.regions.push_back(rect("B", 100, 0, 160, 100, {190, 190, 255}));
  d.pieces.regions.push_back(rect("others", 160, 0, 200, 100, {240, 240, 240}));
  adjoin(d.pieces, 1, 2, {{{60, 0}, {60, 100}}});
  adjoin(d.pieces, 2, 3, {{{100, 0}, {100, 100}}});
  adjoin(d.pieces, 3, 4, {{{160, 0}, {160, 100}}});
  d.piece_region = {1, 2, 3, 4};
  d.names = {{"A", "A", false, d.original.regions[1].where, {0, 1}},
             {"B", "B", false, d.original.regions[2].where, {1, 2}},
             {"others", "others", false, {}, {3}}};
  d.covered_by = {{0}, {0, 1}, {1}, {2}};
  return d;
}

// A controller over bit0 bit1 (pieces 0..3 by code) that walks A -> A & B -> B -> others and back,
// with one sensor `ping` it ignores.
inline Controller walk_controller() {
  Controller c;
  c.variables = {"ping", "bit0", "bit1"};
  c.num_inputs = 1;
  const int route[] = {0, 1, 2, 3, 2, 1};
  for (int i = 0; i < 6; ++i)
    for (bool ping : {false, true}) {
      const int code = route[i], next = (i + 1) % 6;
      c.states.push_back({{ping, (code & 2) != 0, (code & 1) != 0}, "0", {2 * next, 2 * next + 1}});
    }
  c.initial = {0, 1};
  return c;
}

inline ExecutionModel walk_model() {
  ExecutionModel m;
  m.sensors = {"ping"};
  m.region_bits = {"bit0", "bit1"};
  m.region_of_code = {1, 2, 3, 4};
  return m;
}

}  // namespace mnemo::test
