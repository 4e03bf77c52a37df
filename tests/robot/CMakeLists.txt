# Issue #17: the robot bridge. The stand-in robot (stand_in.*) is a real rosbridge v2 server on
# 127.0.0.1 with point-robot physics; every loop in these tests is bounded by a deadline.
find_package(Threads REQUIRED)
add_library(mnemo_stand_in STATIC stand_in.cpp)
target_include_directories(mnemo_stand_in PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mnemo_stand_in PUBLIC Boost::headers nlohmann_json::nlohmann_json Threads::Threads)

mnemo_test(robot_config_tests SOURCES test_robot_config.cpp DEPS mnemo_robot)
mnemo_test(robot_rosbridge_tests SOURCES test_rosbridge_client.cpp DEPS mnemo_robot mnemo_stand_in)

# `mnemo run` end to end over rosbridge: each test runs the restaurant for a few wall seconds.
mnemo_test(robot_run_tests SOURCES test_run_rosbridge.cpp DEPS mnemo_stand_in)
add_dependencies(robot_run_tests mnemo)

# The jsonl transport: the example Python robot as a child process, and a TCP robot in the test.
mnemo_test(robot_jsonl_tests SOURCES test_run_jsonl.cpp DEPS Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
add_dependencies(robot_jsonl_tests mnemo)

# The ros1 transport against a real rosmaster and a rospy move_base robot (issue #30); it skips,
# saying so, where mnemo was built without roscpp.
mnemo_test(robot_ros1_tests SOURCES test_run_ros1.cpp DEPS Boost::headers nlohmann_json::nlohmann_json Threads::Threads)
add_dependencies(robot_ros1_tests mnemo)
if(TARGET mnemo_robot_ros1)
  target_compile_definitions(robot_ros1_tests PRIVATE MNEMO_ROS1)
endif()

# ROS 1's serialization read by a message definition, against messages written by roscpp where it is.
mnemo_test(robot_ros1_json_tests SOURCES test_ros1_message_json.cpp DEPS mnemo_ros1_json)
