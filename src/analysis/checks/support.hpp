// What the model-level checks of `mnemo check` share, beside game_support.hpp (whose
// reachable_states they use: the states some run reaches while the environment and the robot both
// keep their safety, so a state outside it is out of reach of every run the task allows): the
// states of a region, a valuation told in places and sensors, and findings located at the user's
// sentences or declarations.
#pragma once

#include <string>
#include <vector>

#include <bdd.h>

#include "analysis/checks/finding.hpp"
#include "analysis/checks/game_support.hpp"
#include "analysis/problem.hpp"
#include "synth/symbolic_game.hpp"

namespace mnemo::analysis {

// The states in region `code` (Problem::regions[code]): its bits, or its one proposition true and the
// others false; bddfalse for a task without regions.
bdd region_states(const Problem& problem, std::size_t code);
// Variable `var` true in the current state.
bdd holds(int var);
// Every current-state variable, as a cube (for counting states).
bdd current_cube(const SymbolicGame& game);

// One valuation of the current-state variables in the non-empty `states`.
std::vector<bool> example_valuation(const Problem& problem, const bdd& states);
// "in kitchen, sensing order" / "sensing nothing"; for a task without regions every variable,
// "a = 1, b = 0".
std::string describe_valuation(const Problem& problem, const std::vector<bool>& valuation);

// Where sentence s is; the whole file when s < 0.
SourceLocation sentence_where(const Problem& problem, int s);
SourceLocation whole_file(const Problem& problem);
// The user's sentences holding a requirement of `part`, in file order.
std::vector<int> sentences_in(const Problem& problem, Part part);

Finding warning(const char* check, SourceLocation where, std::string message, std::vector<std::string> notes,
                std::vector<int> sentences = {});

}  // namespace mnemo::analysis
