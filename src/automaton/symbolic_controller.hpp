// A symbolic controller: the fixpoint's BDDs (gr1_fixpoint.hpp: Z and per goal the layers Y_j^r and
// X_{j,r,i}) and the game's relations as one shared node table, with what a run needs besides
// (variables, semantics, the environment's safety requirements with their source, to name a broken
// one). Plain data, no BuDDy: synth/symbolic_export.hpp fills it from a solved game,
// synth/symbolic_strategy.hpp turns it back into BDDs and runs it, io/symbolic_file.hpp is its file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace mnemo {

// A node of the table: BuDDy variable `var` (2k: proposition k, 2k+1: its primed copy), and the
// table indices of its low and high children. Indices 0 and 1 are the constants false and true;
// node n of `nodes` has index n + 2, and its children have smaller indices.
struct SymbolicNode {
  int var = 0;
  std::uint32_t low = 0, high = 0;
};

struct SymbolicGoal {
  std::vector<std::uint32_t> y;               // y[r] = Y_j^r, y[0] = false
  std::vector<std::vector<std::uint32_t>> x;  // x[r][i] = X_{j,r,i}, r < y.size() - 1
  std::vector<char> forced;                   // eager: layer r is an attractor step (never waits)
  std::vector<std::uint32_t> moves_down, goal_moves;  // eager by move cost: per layer (else empty)
};

// An environment safety requirement, where it came from, and its BDD (over current and primed).
struct SymbolicAssumption {
  std::uint32_t root = 0;
  std::string file;
  int line = 0, column = 0;
  std::string text;  // the source line (a .spec sentence)
};

struct SymbolicController {
  std::vector<std::string> variables;  // inputs first, then outputs
  std::size_t num_inputs = 0;
  bool robotics = false;               // the initial-state semantics: robotics, else standard
  bool eager = false;                  // the eager strategy (synth/eager_layers.hpp), else standard
  std::vector<int> order;              // propositions from the top level of the diagrams down
  std::vector<SymbolicNode> nodes;
  std::uint32_t z = 0, env_init = 1, sys_init = 1;
  std::vector<std::uint32_t> env_trans, sys_trans;          // conjuncts of rho_e and rho_s
  std::vector<std::uint32_t> env_liveness, sys_liveness;    // never empty
  std::vector<SymbolicGoal> goals;                          // one per system liveness
  std::vector<SymbolicAssumption> assumptions;              // the [ENV_TRANS] requirements
};

}  // namespace mnemo
