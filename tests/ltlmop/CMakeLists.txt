# tests of src/ltlmop (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_ltlmop_spec_file SOURCES test_spec_file.cpp DEPS mnemo_ltlmop)
mnemo_test(test_ltlmop_region_map SOURCES test_region_map.cpp DEPS mnemo_ltlmop)
mnemo_test(test_ltlmop_region_encoding SOURCES test_region_encoding.cpp DEPS mnemo_ltlmop)
