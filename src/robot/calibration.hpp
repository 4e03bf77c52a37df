// The map-to-robot transform: a 2D affine map from the region file's coordinates (y grows downward,
// in the drawing's units) to the robot's frame (metres, y to the left), as LTLMoP's calibration.
//
// Given as a matrix, or fitted by linear least squares from three or more pairs of a map point and
// the robot's coordinates of it (LTLMoP's calibrate tool asks for the same pairs). The fit solves the
// 3x3 normal equations of each output row; points on one line leave them singular, which the fit
// reports instead of returning a degenerate transform.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "exec/handlers.hpp"

namespace mnemo::robot {

struct Affine2 {
  // robot = [a b; c d] * map + [tx; ty]
  double a = 1, b = 0, tx = 0, c = 0, d = 1, ty = 0;

  Pose apply(Pose p) const { return {a * p.x + b * p.y + tx, c * p.x + d * p.y + ty}; }
  double determinant() const { return a * d - b * c; }
  // The inverse transform (robot -> map); nullopt when the matrix is singular.
  std::optional<Affine2> inverse() const;
  // A map direction (dx, dy) in the robot's frame (the linear part alone).
  Pose apply_vector(Pose v) const { return {a * v.x + b * v.y, c * v.x + d * v.y}; }
};

// Least squares over pairs (map point, robot point); nullopt when fewer than three pairs or all on
// one line.
std::optional<Affine2> fit_affine(const std::vector<std::pair<Pose, Pose>>& pairs);

}  // namespace mnemo::robot
