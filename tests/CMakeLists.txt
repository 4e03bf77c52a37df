include(GoogleTest)

# mnemo_test(NAME SOURCES a.cpp ... DEPS lib ... [SLOW])
# Every test gets the label "sanitize" (run again under ASan+UBSan by `make sanitize`) unless SLOW.
# Tests find shared data through the MNEMO_SHARED_DIR definition and skip where it is absent.
function(mnemo_test name)
  cmake_parse_arguments(ARG "SLOW" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  # tests/ for the helpers every folder shares ("support/cli_command.hpp", "support/shell.hpp")
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    MNEMO_SHARED_DIR="${MNEMO_SHARED_DIR}"
    MNEMO_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MNEMO_BINARY="$<TARGET_FILE:mnemo>")
  if(ARG_SLOW)
    set(labels slow)
  else()
    set(labels sanitize)
  endif()
  gtest_discover_tests(${name} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(core)
add_subdirectory(synth)
add_subdirectory(explicit)
add_subdirectory(cli)
add_subdirectory(ltlmop)
add_subdirectory(decompose)
add_subdirectory(english)
add_subdirectory(sim)
add_subdirectory(analysis)
add_subdirectory(studio)
add_subdirectory(robot)
add_subdirectory(studio-web)
add_subdirectory(symbolic)
add_subdirectory(docs)
