# tests of src/decompose (see tests/CMakeLists.txt for mnemo_test)
mnemo_test(test_decompose SOURCES oracle.cpp test_corpus.cpp test_random.cpp test_errors.cpp test_piece_check.cpp DEPS mnemo_decompose)
target_include_directories(test_decompose PRIVATE ${CMAKE_SOURCE_DIR}/tests)
# As in src/decompose: GCC 12's false maybe-uninitialized inside Boost.Geometry's overlay.
target_compile_options(test_decompose PRIVATE -Wno-maybe-uninitialized)
# convexify: True, the convex pieces checked by their own cross-product test and the oracle.
mnemo_test(test_decompose_convex SOURCES oracle.cpp test_convex.cpp DEPS mnemo_decompose)
target_include_directories(test_decompose_convex PRIVATE ${CMAKE_SOURCE_DIR}/tests)
target_compile_options(test_decompose_convex PRIVATE -Wno-maybe-uninitialized)
