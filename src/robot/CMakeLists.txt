# The robot bridge: the executor's handlers over real robots (rosbridge v2, a native ROS 1 node, JSON
# lines) and the built-in simulator in real time. Above exec/ and sim/; knows nothing of the faces.
find_package(Threads REQUIRED)
# ROS 1's serialization read by a message definition: no ROS needed, so always built and tested.
mnemo_library(mnemo_ros1_json SOURCES ros1_message_json.cpp DEPS nlohmann_json::nlohmann_json)
mnemo_library(mnemo_robot
  SOURCES calibration.cpp robot_config.cpp rosbridge_client.cpp topic_robot.cpp sim_robot.cpp line_channel.cpp jsonl_robot.cpp make_robot.cpp robot_run.cpp run_bag.cpp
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
# rosbag's own .pc file asks for pluginlib's, which Debian's pluginlib-dev (shared with ROS 2, in
# ament's layout) lacks: rosbag's libraries and the headers its bag.h reaches are found by name.
set(MNEMO_ROSBAG_INCLUDE_DIRS "")
foreach(header pluginlib/class_loader.hpp class_loader/multi_library_class_loader.hpp ament_index_cpp/get_resource.hpp rcpputils/shared_library.hpp rcutils/logging_macros.h)
  string(REGEX REPLACE "/.*" "" pkg "${header}")
  find_path(MNEMO_${pkg}_INCLUDE_DIR ${header} PATH_SUFFIXES ${pkg})
  list(APPEND MNEMO_ROSBAG_INCLUDE_DIRS ${MNEMO_${pkg}_INCLUDE_DIR})
endforeach()
find_library(ROSBAG_STORAGE_LIBRARY rosbag_storage)
find_library(ROSLZ4_LIBRARY roslz4)
find_library(CONSOLE_BRIDGE_LIBRARY console_bridge)
find_library(CLASS_LOADER_LIBRARY class_loader)
find_path(ROSBAG_INCLUDE_DIR rosbag/bag.h)
if(ROS1_FOUND AND (NOT ROSBAG_STORAGE_LIBRARY OR NOT ROSLZ4_LIBRARY OR NOT CONSOLE_BRIDGE_LIBRARY OR NOT CLASS_LOADER_LIBRARY
                   OR NOT ROSBAG_INCLUDE_DIR OR "${MNEMO_ROSBAG_INCLUDE_DIRS}" MATCHES "NOTFOUND"))
  message(STATUS "mnemo: librosbag-dev not found: the ros1 transport needs it too (mnemo run --bag)")
  set(ROS1_FOUND OFF)
endif()
if(ROS1_FOUND)
  message(STATUS "mnemo: ROS 1 found (roscpp ${ROS1_roscpp_VERSION}): building the ros1 transport")
  mnemo_library(mnemo_robot_ros1 SOURCES ros1_link.cpp ros1_bag.cpp DEPS mnemo_ros1_json PkgConfig::ROS1 nlohmann_json::nlohmann_json Threads::Threads)
  # ROS 1's generated messages use std::allocator<void>::rebind, which C++20 removed: these files are
  # C++17; their headers (ros1_link.hpp, ros1_bag.hpp) keep every ROS type out of the rest of mnemo.
  set_target_properties(mnemo_robot_ros1 PROPERTIES CXX_STANDARD 17)
  target_include_directories(mnemo_robot_ros1 SYSTEM PRIVATE ${MNEMO_ROSBAG_INCLUDE_DIRS})
  target_link_libraries(mnemo_robot_ros1 PUBLIC ${ROSBAG_STORAGE_LIBRARY} ${ROSLZ4_LIBRARY} ${CONSOLE_BRIDGE_LIBRARY} ${CLASS_LOADER_LIBRARY})
  target_link_libraries(mnemo_robot PRIVATE mnemo_robot_ros1)
  target_compile_definitions(mnemo_robot PRIVATE MNEMO_ROS1)
else()
  message(STATUS "mnemo: ROS 1 not found (roscpp, actionlib, topic_tools, move_base_msgs: libroscpp-dev libactionlib-dev "
                 "libtopic-tools-dev libmove-base-msgs-dev libstd-srvs-dev librosbag-dev): the ros1 transport is left out, its tests skip")
endif()
