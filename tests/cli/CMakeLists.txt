# tests of src/cli (see tests/CMakeLists.txt for mnemo_test)
