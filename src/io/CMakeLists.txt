mnemo_library(mnemo_io
  SOURCES text_file.cpp slugsin.cpp
  DEPS mnemo_gr1 mnemo_automaton nlohmann_json::nlohmann_json fmt::fmt)
