<!-- The restaurant's point robot (point_robot_ros1.py) as a ROS 1 graph:
       ROS_PACKAGE_PATH=$PWD/examples/robots roslaunch mnemo_robots point_robot_ros1.launch
     (roslaunch starts a master on ROS_MASTER_URI's port when none runs), then
       mnemo run examples/restaurant/restaurant.spec (robot: examples/robots/ros1_move_base.json)
     A real robot launches move_base, amcl and its sensors' nodes instead. -->
<launch>
  <arg name="speed" default="24" doc="map units a second (the map's diagonal over 30 s)" />
  <node name="point_robot" pkg="mnemo_robots" type="point_robot_ros1.py" output="screen"
        launch-prefix="/usr/bin/python3"
        args="525 339 $(arg speed) --window truck 1 1.5 --window customer 40 41 --pulse order 1 0.3 0.2 --action wear_tux" />
</launch>
