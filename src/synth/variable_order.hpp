// A static variable order from the specification's structure: FORCE (Aloul, Markov and Sakallah,
// GLSVLSI 2003). Every top-level conjunct of a requirement is a hyperedge over the propositions it
// reads (a proposition and its primed copy count as one); FORCE moves each proposition to the mean
// of the centres of gravity of its hyperedges and sorts, a few times over, keeping the order of
// least total span. Propositions read together end up near one another before any BDD is built,
// which is where dynamic sifting, a local search, is weak at moving them.
#pragma once

#include <vector>

#include "gr1/spec.hpp"

namespace mnemo {

// A permutation of 0 .. spec.num_vars()-1: order[level] is the proposition placed at that level.
// Deterministic; the declaration order when FORCE finds nothing with a smaller span.
std::vector<int> force_variable_order(const Gr1Spec& spec);

}  // namespace mnemo
