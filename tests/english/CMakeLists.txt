# tests of src/english (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_english_table1 SOURCES test_table1.cpp DEPS mnemo_english)
mnemo_test(test_english_pipeline SOURCES test_pipeline.cpp DEPS mnemo_english)
mnemo_test(test_english_base_grammar SOURCES test_base_grammar.cpp DEPS mnemo_english)
# The compile subcommand's own file, driven through CLI11 without the rest of the command line.
mnemo_test(test_english_cli SOURCES test_compile_cli.cpp ${CMAKE_SOURCE_DIR}/src/cli/cmd_compile.cpp
  ${CMAKE_SOURCE_DIR}/src/cli/outputs.cpp ${CMAKE_SOURCE_DIR}/src/cli/load_spec.cpp
  DEPS mnemo_english mnemo_io CLI11::CLI11)
mnemo_test(test_english_synthesis SOURCES test_synthesis.cpp DEPS mnemo_english mnemo_synth)

# Not a test: `bench_compile` times the compiler on the corpus and the restaurant (Google Benchmark).
add_executable(bench_compile bench/bench_compile.cpp)
target_link_libraries(bench_compile PRIVATE mnemo_english benchmark::benchmark)
target_compile_definitions(bench_compile PRIVATE MNEMO_SHARED_DIR="${MNEMO_SHARED_DIR}" MNEMO_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
mnemo_test(test_english_robustness SOURCES test_robustness.cpp DEPS mnemo_english)
mnemo_test(test_english_locatives SOURCES test_locatives.cpp DEPS mnemo_english)
mnemo_test(test_english_pieces SOURCES test_pieces.cpp DEPS mnemo_english mnemo_synth mnemo_explicit)
mnemo_test(test_english_ltl_spec SOURCES test_ltl_spec.cpp DEPS mnemo_english mnemo_synth)
mnemo_test(test_english_group_locatives SOURCES test_group_locatives.cpp DEPS mnemo_english)
mnemo_test(test_english_option_warnings SOURCES test_option_warnings.cpp ${CMAKE_SOURCE_DIR}/src/cli/cmd_compile.cpp
  ${CMAKE_SOURCE_DIR}/src/cli/outputs.cpp ${CMAKE_SOURCE_DIR}/src/cli/load_spec.cpp
  DEPS mnemo_english mnemo_io CLI11::CLI11)
# Issue #21: the mission patterns' meaning against an explicit lasso oracle (the catalogue's LTL).
mnemo_test(test_english_mission_meaning SOURCES test_mission_meaning.cpp lasso_oracle.cpp mission_patterns.cpp DEPS mnemo_english)
# use_region_bit_encoding: False, compiled, synthesized, decoded and simulated (runs the built mnemo).
mnemo_test(test_english_region_coding SOURCES test_region_coding.cpp
  DEPS mnemo_english mnemo_synth mnemo_analysis mnemo_exec_task nlohmann_json::nlohmann_json)
add_dependencies(test_english_region_coding mnemo)
# the mission patterns of Menghi et al. (issue 21): their formulas, and whole tasks on a map
mnemo_test(test_english_mission_patterns SOURCES test_mission_patterns.cpp DEPS mnemo_english)
mnemo_test(test_english_mission_tasks SOURCES test_mission_tasks.cpp DEPS mnemo_english mnemo_synth)
# Issue #21: mission-pattern tasks simulated on examples/missions/wards.regions (order, counts, wait, stays).
mnemo_test(test_english_mission_behaviour SOURCES test_mission_behaviour.cpp
  DEPS mnemo_english mnemo_exec_task mnemo_ltlmop mnemo_sim mnemo_synth)
# Issue #27: the eager strategy's two tasks on tests/english/six_rooms/ (and the ablation).
mnemo_test(test_english_eager_behaviour SOURCES test_eager_behaviour.cpp
  DEPS mnemo_english mnemo_exec_task mnemo_ltlmop mnemo_sim mnemo_synth)
