mnemo_library(mnemo_exec
  SOURCES execution_model.cpp executor.cpp monitor.cpp
  DEPS mnemo_gr1 mnemo_automaton mnemo_diag)
