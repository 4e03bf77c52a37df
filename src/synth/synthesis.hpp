// GR(1) synthesis on BDDs (BuDDy): realizability and an explicit controller.
//
// Computes the system's winning region of the GR(1) game of a Gr1Spec with the fixpoint of
// Piterman, Pnueli and Sa'ar ("Synthesis of Reactive(1) Designs", VMCAI 2006; Bloem et al., JCSS
// 2012), with transition-based livenesses as slugs (Ehlers and Raman, CAV 2016):
//
//   Z = nu Z. /\_j mu Y. \/_i nu X. cpre( (J^s_j & Z') | Y' | (!J^e_i & X') )
//   cpre(Q) = forall x'. rho_e -> exists y'. rho_s & Q
//
// and decides realizability under the chosen initial-state semantics (gr1/spec.hpp). When realizable
// and asked for, it extracts an explicit controller: from the initial states only the reachable
// states, one per valuation and goal index, the same controller for the same input.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "automaton/controller.hpp"
#include "automaton/symbolic_controller.hpp"
#include "gr1/spec.hpp"
#include "synth/strategy_kind.hpp"

namespace mnemo {

struct SynthesisOptions {
  InitSemantics semantics = InitSemantics::Standard;
  bool extract_controller = true;
  // Node budget of one cluster of the partitioned transition relations (transition_partition.hpp);
  // 0 keeps them monolithic. 2000 measured best of 0/500/1000/2000/5000 on the quick corpus
  // (genbuf_03 0.8 -> 0.1 s, moving_obstacle_32x32_11 4.1 -> 1.9 s) and on the specs slugs left
  // undecided: 1000 loses amba_10 and cinderella n7c1_33, 500 also makes 4 quick specs slower
  // than slugs. Splitting moving_obstacle_64x64_28's rho_s (1 020 nodes) in two takes it from 76
  // to 39 s, but the same rule (split relations over half the budget) makes arbiter50 and
  // gr1c_gw2goals1obs 2-3x slower.
  int cluster_nodes = 2000;
  // One explicit SIFT reordering once the relations are built (before they are partitioned).
  bool reorder_after_encoding = false;
  // Start from FORCE's static variable order (variable_order.hpp) instead of the declaration order.
  // Not the default: on the specs slugs left undecided it took cinderella n7c1_33 from over 60 to
  // 52 s and factory 7x5_2_11 from 37 to 22 s, but amba_07, amba_10, factory 7x5_2_10 and
  // moving_obstacle_64x64_27 past 60 s, and amba_04 from 0.5 to 13 s; the portfolio races it.
  bool force_order = false;
  // Extraction stops with ControllerTooLarge past this many states and transitions together.
  // amba_03's controller has 1 016 393 states and 228 million transitions: 14 s, 5 GB at the peak
  // with its 2.1 GB .aut text; the default stops at under half of that. amba_04 and arbiter15 have
  // none that fits in 24 GB (2^15 successors a state on arbiter15).
  std::size_t max_controller_size = 100'000'000;
  // Also keep the strategy symbolically (symbolic_export.hpp), for a controller whose moves are
  // computed when a run needs them: every realizable specification has one, of the fixpoint's size.
  bool symbolic_controller = false;
  // The layers the controllers are extracted from (strategy_kind.hpp); the verdict never depends on it.
  StrategyKind strategy = StrategyKind::Eager;
};

// Figures for `mnemo synth --stats`: one line each, in the order measured.
struct SynthesisStat {
  std::string name;   // "time.fixpoint", "bdd.rho_s.nodes", "iterations.z", ...
  double value = 0;
};

struct SynthesisResult {
  bool realizable = false;
  std::optional<Controller> controller;  // set when realizable and extract_controller
  std::optional<SymbolicController> symbolic;  // set when realizable and symbolic_controller
  std::vector<SynthesisStat> stats;
};

// Thrown by synthesize() when the specification is realizable but its explicit controller is over
// SynthesisOptions::max_controller_size.
struct ControllerTooLarge : std::runtime_error {
  ControllerTooLarge(std::size_t bound, std::size_t states, std::size_t transitions);
  std::size_t bound, states, transitions;  // states and transitions built when extraction stopped
};

SynthesisResult synthesize(const Gr1Spec& spec, const SynthesisOptions& options = {});

}  // namespace mnemo
