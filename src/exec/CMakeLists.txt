mnemo_library(mnemo_exec
  SOURCES execution_model.cpp executor.cpp fast_slow_tick.cpp completion.cpp monitor.cpp run.cpp run_recorder.cpp
  DEPS mnemo_gr1 mnemo_automaton mnemo_diag)

# The adapter from the compiler's output, apart so that the executor does not need the compiler.
mnemo_library(mnemo_exec_task
  SOURCES task_model.cpp
  DEPS mnemo_exec mnemo_english)
