// The synthesis pipeline: encode the game, solve the fixpoint, decide realizability, extract.
#include "synth/synthesis.hpp"

#include "synth/eager_layers.hpp"

#include <chrono>

#include "synth/bdd_manager.hpp"
#include "synth/gr1_fixpoint.hpp"
#include "synth/strategy_extraction.hpp"
#include "synth/symbolic_export.hpp"
#include "synth/symbolic_game.hpp"
#include "synth/variable_order.hpp"

namespace mnemo {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Whether the system wins from the initial states the semantics demands, given a (candidate)
// winning region z. Over-approximations of the winning region give over-approximate answers.
bool initial_states_win(const SymbolicGame& game, const bdd& z, InitSemantics semantics) {
  if (semantics == InitSemantics::Robotics) return (game.env_init & game.sys_init & !z) == bddfalse;
  const bdd choosable = bdd_exist(game.sys_init & z, game.outputs);
  return bdd_appall(game.env_init, choosable, bddop_imp, game.inputs) == bddtrue;
}

}  // namespace

SynthesisResult synthesize(const Gr1Spec& spec, const SynthesisOptions& options) {
  SynthesisResult result;
  auto stat = [&](const char* name, double value) { result.stats.push_back({name, value}); };

  BddManager manager(spec.num_vars(), options.force_order ? force_variable_order(spec) : std::vector<int>{});
  {
    auto start = Clock::now();
    SymbolicGame game(spec);
    if (options.reorder_after_encoding) bdd_reorder(BDD_REORDER_SIFT);
    stat("bdd.rho_e.nodes", bdd_nodecount(game.env_trans));
    stat("bdd.rho_s.nodes", bdd_nodecount(game.sys_trans));
    if (options.cluster_nodes > 0) game.partition_transitions(options.cluster_nodes);
    stat("time.encode", seconds_since(start));
    stat("bdd.rho_e.clusters", static_cast<double>(game.env_partition().clusters()));
    stat("bdd.rho_s.clusters", static_cast<double>(game.sys_partition().clusters()));
    stat("bdd.rho_s.largest_cluster_nodes", game.sys_partition().largest_cluster_nodes());
    stat("bdd.rho_s.cluster_nodes", game.sys_partition().total_cluster_nodes());
    stat("bdd.rho_e.cluster_nodes", game.env_partition().total_cluster_nodes());

    start = Clock::now();
    FixpointOptions fixpoint;
    fixpoint.keep_strategy = options.extract_controller || options.symbolic_controller;
    fixpoint.still_winnable = [&](const bdd& z) { return initial_states_win(game, z, options.semantics); };
    WinningRegion region = winning_region(game, fixpoint);
    result.realizable = !region.stopped_early && initial_states_win(game, region.z, options.semantics);
    stat("time.fixpoint", seconds_since(start));
    stat("bdd.winning.nodes", bdd_nodecount(region.z));
    stat("iterations.z", static_cast<double>(region.z_iterations));
    stat("iterations.y", static_cast<double>(region.y_iterations));
    stat("iterations.x", static_cast<double>(region.x_iterations));
    if (result.realizable && fixpoint.keep_strategy && options.strategy == StrategyKind::Eager) {
      start = Clock::now();
      make_eager(game, region);
      stat("time.eager_layers", seconds_since(start));
    }

    if (result.realizable && options.symbolic_controller) {
      start = Clock::now();
      result.symbolic = export_symbolic(game, region, options.semantics, options.strategy);
      stat("time.symbolic_export", seconds_since(start));
      const SymbolicSizes sizes = symbolic_sizes(region);
      stat("symbolic.nodes", static_cast<double>(result.symbolic->nodes.size()));
      stat("symbolic.y_layer_nodes", sizes.y_nodes);
      stat("symbolic.strategy_nodes", sizes.strategy_nodes);
    }
    if (result.realizable && options.extract_controller) {
      start = Clock::now();
      result.controller = extract_controller(game, region, options.semantics, options.max_controller_size);
      stat("time.extraction", seconds_since(start));
      stat("controller.states", static_cast<double>(result.controller->states.size()));
      double edges = 0;
      for (const ControllerState& s : result.controller->states) edges += static_cast<double>(s.successors.size());
      stat("controller.edges", edges);
    }
  }
  stat("bdd.reorderings", manager.reorderings());
  stat("time.reordering", manager.reorder_seconds());
  stat("bdd.garbage_collections", manager.garbage_collections());
  stat("bdd.peak_table_nodes", manager.peak_table_nodes());
  stat("bdd.produced_nodes", static_cast<double>(manager.produced_nodes()));
  return result;
}

}  // namespace mnemo
