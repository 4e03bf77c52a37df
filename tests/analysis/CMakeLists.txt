# tests of src/analysis (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_analysis_unsynth SOURCES test_unsynth_cases.cpp DEPS mnemo_analysis)
mnemo_test(test_analysis_random SOURCES test_random.cpp DEPS mnemo_analysis mnemo_explicit)
