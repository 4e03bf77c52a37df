mnemo_test(sim_tests
  SOURCES test_motion.cpp test_executor.cpp test_scenario.cpp test_outputs.cpp
  DEPS mnemo_draw)

mnemo_test(sim_task_tests
  SOURCES test_task_model.cpp
  DEPS mnemo_exec_task mnemo_ltlmop mnemo_sim mnemo_synth)
