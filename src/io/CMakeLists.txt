mnemo_library(mnemo_io
  SOURCES text_file.cpp slugsin.cpp aut.cpp controller_json.cpp dot.cpp symbolic_file.cpp
  DEPS mnemo_gr1 mnemo_automaton nlohmann_json::nlohmann_json fmt::fmt)
