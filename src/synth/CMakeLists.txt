mnemo_library(mnemo_synth
  SOURCES bdd_manager.cpp symbolic_game.cpp transition_partition.cpp gr1_fixpoint.cpp eager_layers.cpp strategy_step.cpp strategy_extraction.cpp symbolic_export.cpp symbolic_strategy.cpp symbolic_verify.cpp synthesis.cpp variable_order.cpp
    result_codec.cpp portfolio.cpp run_synthesis.cpp
  DEPS mnemo_gr1 mnemo_automaton buddy::bdd fmt::fmt)
