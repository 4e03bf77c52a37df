// Where the stand-in robot is on the restaurant's map, for the tests that run the restaurant on it
// (tests/robot, tests/studio): their ROBOT.json calibrates map to robot as robot = 0.01 map, y
// flipped (the regions file is 600 x 400, y down; the robot's frame is in metres, y up).
#pragma once

#include "stand_in.hpp"

namespace mnemo::test {

inline bool in_rect(const StandInWorld& w, double x0, double y0, double x1, double y1) {
  const double mx = w.x / 0.01, my = (4 - w.y) / 0.01;
  return mx > x0 && mx < x1 && my > y0 && my < y1;
}
inline bool in_desk(const StandInWorld& w) { return in_rect(w, 450, 160, 600, 280); }
inline bool in_room2(const StandInWorld& w) { return in_rect(w, 200, 0, 400, 160); }
inline bool in_kitchen(const StandInWorld& w) { return in_rect(w, 0, 160, 450, 280); }

}  // namespace mnemo::test
