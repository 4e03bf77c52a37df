mnemo_library(mnemo_automaton
  SOURCES explicit_strategy.cpp
  DEPS)
