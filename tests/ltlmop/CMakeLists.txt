# tests of src/ltlmop (see tests/CMakeLists.txt for mnemo_test)
