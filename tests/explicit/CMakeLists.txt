# tests of src/explicit (see tests/CMakeLists.txt for mnemo_test)
