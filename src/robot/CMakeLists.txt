# The robot bridge: the executor's handlers over real robots (rosbridge v2, JSON lines) and the
# built-in simulator in real time. Above exec/ and sim/; knows nothing of the faces.
find_package(Threads REQUIRED)
mnemo_library(mnemo_robot
  SOURCES calibration.cpp robot_config.cpp rosbridge_client.cpp rosbridge_robot.cpp sim_robot.cpp line_channel.cpp jsonl_robot.cpp make_robot.cpp robot_run.cpp
  DEPS mnemo_sim mnemo_exec Boost::headers nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
