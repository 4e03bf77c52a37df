add_library(mnemo_automaton INTERFACE)
target_include_directories(mnemo_automaton INTERFACE ${CMAKE_SOURCE_DIR}/src)
