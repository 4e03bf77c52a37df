# tests of src/synth (see tests/CMakeLists.txt for mnemo_test)
