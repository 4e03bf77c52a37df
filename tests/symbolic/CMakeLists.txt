# tests of the symbolic controllers (synth/symbolic_*.hpp, io/symbolic_file.hpp, mnemo execute)
mnemo_test(test_symbolic_agreement SOURCES test_agreement.cpp DEPS mnemo_synth mnemo_io mnemo_explicit)
