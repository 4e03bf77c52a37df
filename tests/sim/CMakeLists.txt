mnemo_test(sim_tests
  SOURCES test_motion.cpp test_executor.cpp test_scenario.cpp test_outputs.cpp test_places.cpp
  DEPS mnemo_draw)

# Real maps read by the ltlmop stage's reader, as drawn and decomposed into pieces.
mnemo_test(sim_map_tests
  SOURCES test_real_maps.cpp
  DEPS mnemo_sim mnemo_ltlmop mnemo_decompose)

# The compiled and synthesized restaurant: needs the compiler and the engine.
mnemo_test(sim_task_tests
  SOURCES test_task_model.cpp
  DEPS mnemo_exec_task mnemo_ltlmop mnemo_sim mnemo_synth)

# The paper's demonstration on the synthesized restaurant (issue: hybrid execution and simulation).
mnemo_test(sim_demonstration_tests
  SOURCES test_demonstration.cpp
  DEPS mnemo_exec_task mnemo_ltlmop mnemo_sim mnemo_synth)

# Issue #6: the locatives example over its decomposed map, and corpus tasks over their free space.
mnemo_test(sim_locatives_tests
  SOURCES test_locatives.cpp
  DEPS mnemo_exec_task mnemo_ltlmop mnemo_sim mnemo_synth mnemo_io)

# Issue #27 item 4: `fastslow: True`, from the formulas to the simulated run.
mnemo_test(sim_fast_slow_tests
  SOURCES test_fast_slow.cpp
  DEPS mnemo_exec_task mnemo_ltlmop mnemo_sim mnemo_synth mnemo_explicit mnemo_robot)
