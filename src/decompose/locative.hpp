// Locative phrases: regions described by where they lie relative to named regions (LTLMoP's
// `near R`, `within D of R` / `within D from R`, `between A and B`), and their polygons.
//
//   near R           R grown by LTLMoP's default distance, 50 map units (R itself included)
//   within D of R    R grown by D
//   between A and B  the convex hull of A and B, minus A and minus B
//
// Growing is Boost.Geometry's buffer with mitred joins (LTLMoP's "overEstimate" offset polygon).
// Both are clipped to the boundary when the map has one.
#pragma once

#include <string>

#include "diag/diagnostic.hpp"

namespace mnemo::decompose {

constexpr double kNearDistance = 50;  // LTLMoP's `near`

struct Locative {
  enum class Kind { Near, Within, Between };
  Kind kind = Kind::Near;
  std::string a, b;              // the regions named (b: Between only)
  double distance = kNearDistance;  // Near and Within
  SourceLocation where;          // the phrase in the .spec, for messages

  // LTLMoP's RegionMapping key: near$R$50, near$R$40 (within 40 of R), between$A$and$B$.
  std::string name() const;
  // As a user writes it: "near R", "within 40 of R", "between A and B".
  std::string text() const;
};

bool operator==(const Locative& x, const Locative& y);  // same kind, regions and distance

}  // namespace mnemo::decompose
