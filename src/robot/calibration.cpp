#include "robot/calibration.hpp"

#include <array>
#include <cmath>

namespace mnemo::robot {

std::optional<Affine2> Affine2::inverse() const {
  const double det = determinant();
  if (!(std::abs(det) > 1e-12)) return std::nullopt;
  Affine2 inv;
  inv.a = d / det;
  inv.b = -b / det;
  inv.c = -c / det;
  inv.d = a / det;
  inv.tx = -(inv.a * tx + inv.b * ty);
  inv.ty = -(inv.c * tx + inv.d * ty);
  return inv;
}

namespace {

// Solves the 3x3 system m * x = r by Gaussian elimination with partial pivoting.
std::optional<std::array<double, 3>> solve3(std::array<std::array<double, 3>, 3> m, std::array<double, 3> r) {
  for (int col = 0; col < 3; ++col) {
    int pivot = col;
    for (int row = col + 1; row < 3; ++row)
      if (std::abs(m[row][col]) > std::abs(m[pivot][col])) pivot = row;
    if (!(std::abs(m[pivot][col]) > 1e-9)) return std::nullopt;
    std::swap(m[col], m[pivot]);
    std::swap(r[col], r[pivot]);
    for (int row = 0; row < 3; ++row) {
      if (row == col) continue;
      const double f = m[row][col] / m[col][col];
      for (int k = 0; k < 3; ++k) m[row][k] -= f * m[col][k];
      r[row] -= f * r[col];
    }
  }
  return std::array<double, 3>{r[0] / m[0][0], r[1] / m[1][1], r[2] / m[2][2]};
}

}  // namespace

std::optional<Affine2> fit_affine(const std::vector<std::pair<Pose, Pose>>& pairs) {
  if (pairs.size() < 3) return std::nullopt;
  // Centre and scale the map points so that the normal equations are well conditioned whatever the
  // drawing's units are.
  double cx = 0, cy = 0;
  for (const auto& [m, r] : pairs) cx += m.x, cy += m.y;
  cx /= static_cast<double>(pairs.size());
  cy /= static_cast<double>(pairs.size());
  double s = 0;
  for (const auto& [m, r] : pairs) s = std::max(s, std::hypot(m.x - cx, m.y - cy));
  if (!(s > 0)) return std::nullopt;
  std::array<std::array<double, 3>, 3> n{};
  std::array<double, 3> bx{}, by{};
  for (const auto& [m, r] : pairs) {
    const std::array<double, 3> u{(m.x - cx) / s, (m.y - cy) / s, 1};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) n[i][j] += u[i] * u[j];
      bx[i] += u[i] * r.x;
      by[i] += u[i] * r.y;
    }
  }
  auto px = solve3(n, bx), py = solve3(n, by);
  if (!px || !py) return std::nullopt;
  // Undo the centring: robot = P * ((map - c) / s) + q.
  Affine2 t;
  t.a = (*px)[0] / s;
  t.b = (*px)[1] / s;
  t.tx = (*px)[2] - t.a * cx - t.b * cy;
  t.c = (*py)[0] / s;
  t.d = (*py)[1] / s;
  t.ty = (*py)[2] - t.c * cx - t.d * cy;
  if (!(std::abs(t.determinant()) > 1e-12)) return std::nullopt;
  return t;
}

}  // namespace mnemo::robot
