// The environment's winning strategy when the system loses: the counterstrategy, as JTLV writes it.
//
// The environment wins exactly from the complement of the system's winning region. Negating the
// GR(1) fixpoint (synth/gr1_fixpoint.hpp) gives the environment's own:
//
//   W = mu W. \/_j nu V. /\_i mu U. epre( (!J^s_j | W') & V' & (J^e_i | U') )
//   epre(Q) = exists x'. rho_e & forall y'. rho_s -> Q      (game_checks.hpp)
//
// Its strategy needs the memory of the layers (JTLV's counterstrategy, rank `(i,j)`): in the layer
// W_{k+1} \ W_k the environment blocks system goal j (keeps J^s_j false or drops to a lower layer)
// while working towards its own liveness i, the U-rank l falling with each step until J^e_i holds,
// then i moves on. Every play therefore keeps the assumptions and either leaves the robot without a
// move that keeps its safety, or keeps J^s_j false for ever once the layer no longer falls.
//
// The explicit automaton has one state per (valuation, i, j) reachable from the initial states; the
// environment's choice of x' is the least valuation (declared order, 0 first) among those that
// keep its strategy, and a state's successors are every response y' the system's safety allows
// (none: the robot is stuck). Initial states: standard semantics: an initial input from which no
// allowed initial output wins, with every such output; robotics: one losing initial state.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "analysis/sentence_game.hpp"
#include "automaton/controller.hpp"

namespace mnemo::analysis {

struct Counterstrategy {
  Controller automaton;     // rank "(i,j)": working towards env liveness i, blocking system goal j
  bool truncated = false;   // stopped at max_states: the automaton is only a prefix
  // For each dead end: the environment's move that leaves the robot no answer (the inputs of the
  // valuation are the next inputs; its outputs are the state's own).
  std::map<int, std::vector<bool>> dead_end_moves;
};

// Precondition: the game's current selection is unrealizable (system side).
Counterstrategy extract_counterstrategy(SentenceGame& game, std::size_t max_states = 20000);

}  // namespace mnemo::analysis
