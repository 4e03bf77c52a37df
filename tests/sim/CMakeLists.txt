mnemo_test(sim_tests
  SOURCES test_motion.cpp test_executor.cpp test_scenario.cpp test_outputs.cpp
  DEPS mnemo_draw)
