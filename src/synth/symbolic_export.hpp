// A solved game's strategy as a symbolic controller (automaton/symbolic_controller.hpp): Z, every
// goal's layers Y_j^r and X_{j,r,i}, the initial conditions, rho_e and rho_s as the conjuncts the game
// reads them as (the partition's clusters where split), the livenesses, and each [ENV_TRANS]
// requirement's own BDD with its source, so that a run can name the assumption an input breaks.
//
// All the X layers are kept, not recomputed at load: Y_j^{r+1} is their union, so they share most of
// their nodes with the Y layers (docs/symbolic.md has the measured sizes), and recomputing them would
// be the fixpoint's last round again at every load.
#pragma once

#include "automaton/symbolic_controller.hpp"
#include "synth/gr1_fixpoint.hpp"
#include "synth/strategy_kind.hpp"
#include "synth/symbolic_game.hpp"

namespace mnemo {

// Needs the region of a realizable game computed with keep_strategy (its goals filled).
SymbolicController export_symbolic(const SymbolicGame& game, const WinningRegion& region, InitSemantics semantics,
                                   StrategyKind strategy = StrategyKind::Standard);

// The table's BDDs, index by index (0 false, 1 true), built in the live manager, children first.
// Reordering is off while they are built and on again after.
std::vector<bdd> import_nodes(const SymbolicController& controller);

// The table's node count (shared) of the Y layers alone and with the X layers, for the stats.
struct SymbolicSizes {
  int y_nodes = 0, strategy_nodes = 0;
};
SymbolicSizes symbolic_sizes(const WinningRegion& region);

}  // namespace mnemo
