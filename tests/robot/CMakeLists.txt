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
