# One static library per stage of the pipeline, so that each can be built and tested alone.
# Dependencies point downward only:
#   diag <- formula <- gr1 <- io, synth, explicit <- ltlmop <- english <- cli
function(mnemo_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
endfunction()

add_subdirectory(diag)
add_subdirectory(formula)
add_subdirectory(gr1)
add_subdirectory(automaton)
add_subdirectory(io)
add_subdirectory(synth)
add_subdirectory(explicit)
add_subdirectory(ltlmop)
add_subdirectory(english)
add_subdirectory(analysis)
add_subdirectory(cli)
add_subdirectory(exec)
add_subdirectory(sim)
add_subdirectory(draw)
