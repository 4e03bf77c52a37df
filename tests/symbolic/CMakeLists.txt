# tests of the symbolic controllers (synth/symbolic_*.hpp, io/symbolic_file.hpp, mnemo execute)
mnemo_test(test_symbolic_agreement SOURCES test_agreement.cpp DEPS mnemo_synth mnemo_io mnemo_explicit)
mnemo_test(test_symbolic_cli SOURCES test_symbolic_cli.cpp DEPS mnemo_io nlohmann_json::nlohmann_json)
add_dependencies(test_symbolic_cli mnemo)
