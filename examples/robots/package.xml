<?xml version="1.0"?>
<!-- examples/robots/ as a ROS 1 package, so that roslaunch finds point_robot_ros1.py:
     ROS_PACKAGE_PATH=examples/robots roslaunch mnemo_robots point_robot_ros1.launch -->
<package format="2">
  <name>mnemo_robots</name>
  <version>0.1.0</version>
  <description>mnemo's example robots: a rospy point robot with a move_base action server</description>
  <maintainer email="mnemo@localhost">mnemo</maintainer>
  <license>MIT</license>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
</package>
