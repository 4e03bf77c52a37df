# The robot bridge: the executor's handlers over real robots (rosbridge v2, a native ROS 1 node, JSON
# lines) and the built-in simulator in real time. Above exec/ and sim/; knows nothing of the faces.
find_package(Threads REQUIRED)
# ROS 1's serialization read by a message definition: no ROS needed, so always built and tested.
mnemo_library(mnemo_ros1_json SOURCES ros1_message_json.cpp DEPS nlohmann_json::nlohmann_json)
mnemo_library(mnemo_robot
  SOURCES calibration.cpp robot_config.cpp rosbridge_client.cpp topic_robot.cpp sim_robot.cpp line_channel.cpp jsonl_robot.cpp make_robot.cpp robot_run.cpp
  DEPS mnemo_sim mnemo_exec Boost::headers nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)

# The ros1 transport links roscpp where Debian's ROS 1 packages are (scripts/install-deps.sh test
# installs them; `make run` does not): everything else builds without them. Their headers come in as
# system headers (an imported target's), so that their warnings are not mnemo's errors.
option(MNEMO_ROS1 "Build the ros1 transport when roscpp is found" ON)
if(MNEMO_ROS1)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    pkg_check_modules(ROS1 QUIET IMPORTED_TARGET roscpp actionlib topic_tools actionlib_msgs move_base_msgs geometry_msgs std_msgs std_srvs)
  endif()
endif()
if(ROS1_FOUND)
  message(STATUS "mnemo: ROS 1 found (roscpp ${ROS1_roscpp_VERSION}): building the ros1 transport")
  mnemo_library(mnemo_robot_ros1 SOURCES ros1_link.cpp DEPS mnemo_ros1_json PkgConfig::ROS1 nlohmann_json::nlohmann_json Threads::Threads)
  # ROS 1's generated messages use std::allocator<void>::rebind, which C++20 removed: this one file is
  # C++17; its header (ros1_link.hpp) keeps every ROS type out of the rest of mnemo.
  set_target_properties(mnemo_robot_ros1 PROPERTIES CXX_STANDARD 17)
  target_link_libraries(mnemo_robot PRIVATE mnemo_robot_ros1)
  target_compile_definitions(mnemo_robot PRIVATE MNEMO_ROS1)
else()
  message(STATUS "mnemo: ROS 1 not found (roscpp, actionlib, topic_tools, move_base_msgs: libroscpp-dev libactionlib-dev "
                 "libtopic-tools-dev libmove-base-msgs-dev libstd-srvs-dev): the ros1 transport is left out, its tests skip")
endif()
