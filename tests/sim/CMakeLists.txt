mnemo_test(sim_tests
  SOURCES test_motion.cpp
  DEPS mnemo_sim)
