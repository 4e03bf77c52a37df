# tests of src/synth (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_synth_semantics SOURCES test_semantics.cpp DEPS mnemo_synth mnemo_io)
mnemo_test(test_synth_corpus SOURCES test_corpus_verdicts.cpp DEPS mnemo_synth mnemo_io)
