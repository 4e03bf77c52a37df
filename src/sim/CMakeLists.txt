mnemo_library(mnemo_sim
  SOURCES geometry.cpp motion_planner.cpp robot.cpp located_json.cpp scenario.cpp simulate.cpp report.cpp
  DEPS mnemo_exec mnemo_io Boost::headers nlohmann_json::nlohmann_json fmt::fmt)
