# tests of src/english (see tests/CMakeLists.txt for mnemo_test)
