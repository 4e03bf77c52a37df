// The mission patterns of Menghi, Tsigkanos, Pelliccione, Ghezzi and Berger, "Specification Patterns
// for Robotic Missions" (IEEE TSE 2019; online as "roboticpatterns"), as the tests of issue #21 use
// them: each pattern's English sentence (the memory grammar's wording) and its catalogue LTL
// template as a syntax tree of the lasso oracle, for a list of places, a bound N, a sensor and an
// action. Shared by the meaning test (lassos) and the realizability test (a connected map).
//
// Conventions, argued once here:
// - Time starts at the robot's first move. Position 0 of a run is where the robot stands when the
//   task begins; the memory grammar reads "visit", "you have visited", "you are sensing" in the next
//   state (Table I: G(X m <-> (X phi | m))), so standing in A at the start is not a visit of A, and a
//   sensor's value at the start is not sensed. Every template is therefore asserted as X(template)
//   from position 0, that is on the run from the first move on.
// - A visit is a state where the place holds (the catalogue's reading: "F l"), except where the
//   pattern counts visits: there a visit is an entry (the catalogue's examples say "enter l1 exactly
//   3 times"; a robot waiting in a room for several steps visits it once). The entry into the place
//   of the first move counts when the robot was elsewhere at the start, and so does the first move's
//   place when it stays where it started (as "Visit A." does, Table I).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "lasso_oracle.hpp"

namespace mnemo::english::testing {

struct PatternInstance {
  std::vector<std::string> names;  // the places, as written
  std::vector<int> places;         // their variables
  int n = 1;                       // the bound, for the counting patterns
  int sensor = -1, action = -1;    // variables of s and a
};

struct MissionPattern {
  std::string name;  // the catalogue's
  int min_places = 1, max_places = 1;
  bool counted = false;                                              // reads N
  std::function<std::string(const PatternInstance&)> sentence;       // English, memory grammar
  std::function<oracle::Ltl(const PatternInstance&)> ltl;            // catalogue template (from the first move)
  // Beside the template, where the property is not the template's LTL (fair patrolling's counts).
  std::function<bool(const oracle::Lasso&, const PatternInstance&)> also = nullptr;
};

// "A, B and C" / "A, then B, then C"
std::string listed(const std::vector<std::string>& names, const std::string& last_joint);
std::string then_listed(const std::vector<std::string>& names);

// The rows part 1 of issue #21 has landed in the grammar (see mission_patterns.cpp for each one's
// template and the argument for its convention), and Table I rows used to validate the harness.
std::vector<MissionPattern> table1_patterns();
std::vector<MissionPattern> mission_patterns();

}  // namespace mnemo::english::testing
