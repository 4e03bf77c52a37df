# tests of src/english (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_english_table1 SOURCES test_table1.cpp DEPS mnemo_english)
mnemo_test(test_english_pipeline SOURCES test_pipeline.cpp DEPS mnemo_english)
mnemo_test(test_english_base_grammar SOURCES test_base_grammar.cpp DEPS mnemo_english)
