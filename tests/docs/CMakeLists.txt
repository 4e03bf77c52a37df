# tests of the docs (see tests/CMakeLists.txt for mnemo_test): every command shown in docs/*.md runs
# with the built `mnemo` and prints what the document shows; README's exit codes match --help;
# docs/architecture.md names real folders and its layers hold for every #include of src/.
mnemo_test(test_docs SOURCES doc_blocks.cpp test_docs.cpp test_exit_codes.cpp test_architecture.cpp)
add_dependencies(test_docs mnemo)
# GCC 12 under ASan/UBSan sees a false 'maybe uninitialized' inside std::regex's std::function
# (libstdc++'s own code, as for Boost in src/decompose); the Release build has no such warning.
target_compile_options(test_docs PRIVATE -Wno-maybe-uninitialized)
