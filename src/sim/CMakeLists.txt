mnemo_library(mnemo_sim
  SOURCES geometry.cpp motion_planner.cpp robot.cpp located_json.cpp places.cpp scenario.cpp simulate.cpp report.cpp
          manual_sensors.cpp
  DEPS mnemo_exec mnemo_io mnemo_ltlmop Boost::headers nlohmann_json::nlohmann_json fmt::fmt)
# Boost 1.74's Geometry includes a deprecated header of its own; its pragma message is noise.
# NO_ROBUSTNESS as mnemo_decompose has it (PUBLIC there too): one program, one instantiation of
# Boost.Geometry's algorithms, and the map's own vertices are not moved by rescaling.
target_compile_definitions(mnemo_sim PUBLIC BOOST_ALLOW_DEPRECATED_HEADERS BOOST_GEOMETRY_NO_ROBUSTNESS)
