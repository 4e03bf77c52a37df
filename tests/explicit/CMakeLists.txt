# tests of src/explicit (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_explicit_oracle SOURCES test_oracle.cpp DEPS mnemo_explicit mnemo_io)
mnemo_test(test_explicit_verifier SOURCES test_verifier.cpp DEPS mnemo_explicit mnemo_io)
mnemo_test(test_explicit_ternary_random SOURCES test_ternary_and_random.cpp DEPS mnemo_explicit)
