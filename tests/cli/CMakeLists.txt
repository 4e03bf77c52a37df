# tests of src/cli (see tests/CMakeLists.txt for mnemo_test): they run the built `mnemo` binary.
mnemo_test(test_cli_synth SOURCES test_cli_synth.cpp DEPS mnemo_io nlohmann_json::nlohmann_json)
mnemo_test(test_cli_errors SOURCES test_cli_errors.cpp DEPS mnemo_io)
add_dependencies(test_cli_synth mnemo)
add_dependencies(test_cli_errors mnemo)
mnemo_test(test_cli_random SOURCES test_cli_random.cpp DEPS mnemo_io mnemo_explicit)
add_dependencies(test_cli_random mnemo)
# `mnemo play` through a pipe and --script (issue 19).
mnemo_test(test_cli_play SOURCES test_cli_play.cpp)
add_dependencies(test_cli_play mnemo)
