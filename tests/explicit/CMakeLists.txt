# tests of src/explicit (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_explicit_oracle SOURCES test_oracle.cpp DEPS mnemo_explicit mnemo_io)
mnemo_test(test_explicit_verifier SOURCES test_verifier.cpp DEPS mnemo_explicit mnemo_io)
mnemo_test(test_explicit_ternary_random SOURCES test_ternary_and_random.cpp DEPS mnemo_explicit)
mnemo_test(test_explicit_differential SOURCES test_differential.cpp DEPS mnemo_explicit mnemo_synth mnemo_io)
# Synthesizes and verifies 52 corpus controllers: kept out of the sanitizer run.
mnemo_test(test_explicit_corpus_controllers SOURCES test_corpus_controllers.cpp DEPS mnemo_explicit mnemo_synth mnemo_io SLOW)
# Issue #27: eager controllers verified, and never waiting where progress can be forced.
mnemo_test(test_explicit_eager SOURCES test_eager.cpp DEPS mnemo_explicit mnemo_synth mnemo_io)
mnemo_test(test_explicit_eager_cost SOURCES test_eager_cost.cpp DEPS mnemo_explicit mnemo_synth mnemo_io)
