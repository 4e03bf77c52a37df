mnemo_library(mnemo_explicit
  SOURCES ternary.cpp cover_search.cpp oracle.cpp fair_cycles.cpp verifier.cpp random_spec.cpp
  DEPS mnemo_gr1 mnemo_automaton)
