# tests of src/analysis (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_analysis_unsynth SOURCES test_unsynth_cases.cpp DEPS mnemo_analysis)
mnemo_test(test_analysis_random SOURCES test_random.cpp DEPS mnemo_analysis mnemo_explicit)

# Not a test: `bench_core` times the core against realizability on the slugsin corpus.
add_executable(bench_core bench/bench_core.cpp)
target_link_libraries(bench_core PRIVATE mnemo_analysis)
target_compile_definitions(bench_core PRIVATE MNEMO_SHARED_DIR="${MNEMO_SHARED_DIR}")
# The explain subcommand's own file, driven through CLI11 without the rest of the command line.
mnemo_test(test_analysis_cli SOURCES test_explain_cli.cpp ${CMAKE_SOURCE_DIR}/src/cli/cmd_explain.cpp
  ${CMAKE_SOURCE_DIR}/src/cli/load_spec.cpp DEPS mnemo_analysis mnemo_repair CLI11::CLI11)
# The told play: real, a best effort, and citing the core (issue 22).
mnemo_test(test_analysis_best_play SOURCES test_best_play.cpp DEPS mnemo_analysis)
# mnemo check's game checks (issue 19): tasks that trigger them and tasks that must not, and an
# explicit-state oracle on random specifications.
mnemo_test(test_analysis_checks_game SOURCES test_checks_game.cpp DEPS mnemo_checks)
mnemo_test(test_analysis_checks_oracle SOURCES test_checks_oracle.cpp DEPS mnemo_checks mnemo_explicit)
# `mnemo play`'s games driven by scripts: legal, refusals named, ending by themselves (issue 19).
mnemo_test(test_analysis_play SOURCES test_play.cpp DEPS mnemo_play)
# mnemo check's model checks (issue 19): tasks that trigger them and tasks that must not, and
# brute force on random specifications.
mnemo_test(test_analysis_checks_model SOURCES test_checks_model.cpp DEPS mnemo_checks)
mnemo_test(test_analysis_checks_model_oracle SOURCES test_checks_model_oracle.cpp DEPS mnemo_checks mnemo_explicit)
# The check subcommand's own file, driven through CLI11: text, JSON, exit codes.
mnemo_test(test_analysis_check_cli SOURCES test_check_cli.cpp ${CMAKE_SOURCE_DIR}/src/cli/cmd_check.cpp
  ${CMAKE_SOURCE_DIR}/src/cli/load_spec.cpp DEPS mnemo_checks CLI11::CLI11)
# `mnemo explain --fix` (issue 31): the restaurant's assumption found again, every language's
# sentences, the checks recomputed on the repaired text, and an explicit-state oracle.
mnemo_test(test_analysis_repair SOURCES test_repair.cpp DEPS mnemo_repair mnemo_explicit)
# Issue #31: pulse-lost-in-motion on Listing 3, its claim checked by runs, no false alarm on the
# examples and the corpus.
mnemo_test(test_analysis_pulse_lost SOURCES test_pulse_lost.cpp
  DEPS mnemo_checks mnemo_exec_task mnemo_sim mnemo_synth mnemo_io)
