// Controllers as Graphviz graphs (`dot -Tsvg controller.dot`), for looking at small ones.
//
// A state is a box headed by its number and rank, then the true inputs (in blue, prefixed "in:")
// and the true outputs ("out:"); an initial state has a bold border and an arrow from nowhere. When
// the controller does not know its inputs (num_inputs 0, as after reading an .aut), all true
// propositions are listed together.
#pragma once

#include <string>

#include "automaton/controller.hpp"

namespace mnemo {

std::string write_dot(const Controller& controller);

}  // namespace mnemo
