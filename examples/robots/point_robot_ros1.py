#!/usr/bin/env python3
"""A point robot as a ROS 1 node (rospy), for `mnemo run` with "transport": "ros1".

It is what a move_base robot shows the graph: a real actionlib SimpleActionServer `move_base`
(move_base_msgs/MoveBaseAction) that drives the point toward the goal at constant speed and reports
success on arrival, honours cancel (preempted) and a new goal (the old one preempted); the pose on
/amcl_pose (geometry_msgs/PoseWithCovarianceStamped, frame map); goals on /move_base_simple/goal
too; sensors as std_msgs/Bool topics, true in their windows; actions subscribed as std_msgs/Bool.

    point_robot_ros1.py X Y SPEED [--sensor NAME]... [--window NAME FROM TO]...
                        [--pulse NAME GOAL DELAY LENGTH]... [--every NAME PERIOD OFFSET LENGTH]...
                        [--action NAME]... [--events FILE]

--window: NAME is true from FROM to TO seconds after the node started; --pulse: true for LENGTH
seconds, DELAY seconds after the GOAL-th goal (1: the first) was accepted; --every: true for LENGTH
seconds every PERIOD seconds from OFFSET on (long runs). --events writes one JSON object a line of
what the robot was told (goals, cancels, preemptions, arrivals, action values) and of each change
of a sensor it publishes, with the wall time (the latency figures of docs/robots.md use them).
"""
import argparse
import json
import math
import threading
import time

import actionlib
import rospy
from actionlib_msgs.msg import GoalID
from geometry_msgs.msg import PoseStamped, PoseWithCovarianceStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseResult
from std_msgs.msg import Bool

parser = argparse.ArgumentParser()
parser.add_argument("x", type=float)
parser.add_argument("y", type=float)
parser.add_argument("speed", type=float)
parser.add_argument("--sensor", action="append", default=[])
parser.add_argument("--window", nargs=3, action="append", default=[])
parser.add_argument("--pulse", nargs=4, action="append", default=[])
parser.add_argument("--every", nargs=4, action="append", default=[])
parser.add_argument("--action", action="append", default=[])
parser.add_argument("--events")
args = parser.parse_args(rospy.myargv()[1:])

lock = threading.Lock()
state = {"x": args.x, "y": args.y, "target": None, "goals": 0, "goal_times": []}
events = open(args.events, "a", buffering=1) if args.events else None


def event(kind, **fields):
    if events:
        events.write(json.dumps(dict(event=kind, t=time.time(), **fields)) + "\n")


def step_toward(tx, ty, dt):
    """Moves the point toward (tx, ty) for dt seconds; True on arrival."""
    with lock:
        dx, dy = tx - state["x"], ty - state["y"]
        d = math.hypot(dx, dy)
        step = min(d, args.speed * dt)
        if d > 0:
            state["x"] += dx / d * step
            state["y"] += dy / d * step
        return d <= args.speed * dt


def execute(goal):
    p = goal.target_pose.pose.position
    with lock:
        state["goals"] += 1
        state["goal_times"].append(time.time())
        n = state["goals"]
    # actionlib's client stamps the goal's id when it sends it: the goal's time on the wire
    sent = server.current_goal.get_goal_id().stamp.to_sec()
    event("goal", n=n, x=p.x, y=p.y, frame=goal.target_pose.header.frame_id, sent=sent)
    rate = rospy.Rate(50)
    while not rospy.is_shutdown():
        if server.is_preempt_requested():
            # a cancel, or a new goal waiting: say which by whether a new goal is there
            event("preempted", n=n, new_goal=server.is_new_goal_available())
            server.set_preempted()
            return
        if step_toward(p.x, p.y, 0.02):
            event("succeeded", n=n)
            server.set_succeeded(MoveBaseResult())
            return
        rate.sleep()


def simple_goal(msg):
    with lock:
        state["target"] = (msg.pose.position.x, msg.pose.position.y)
    event("simple_goal", x=msg.pose.position.x, y=msg.pose.position.y)


def cancel_simple(msg):
    # move_base withdraws its goal, one sent on /move_base_simple/goal too, on an empty GoalID
    with lock:
        had = state["target"] is not None
        state["target"] = None
    event("cancel", id=msg.id, moving=had)


def action_value(name):
    return lambda msg: event("action", name=name, value=msg.data)


rospy.init_node("point_robot", disable_signals=False)
start = time.time()
server = actionlib.SimpleActionServer("move_base", MoveBaseAction, execute_cb=execute, auto_start=False)
server.start()
rospy.Subscriber("/move_base_simple/goal", PoseStamped, simple_goal)
rospy.Subscriber("/move_base/cancel", GoalID, cancel_simple)
for name in args.action:
    rospy.Subscriber("/" + name, Bool, action_value(name))
pose_pub = rospy.Publisher("/amcl_pose", PoseWithCovarianceStamped, queue_size=1)
sensors = sorted(set(args.sensor) | {w[0] for w in args.window} | {p[0] for p in args.pulse} | {e[0] for e in args.every})
sensor_pubs = {s: rospy.Publisher("/" + s, Bool, queue_size=1) for s in sensors}


def sensed(name, now):
    for s, a, b in args.window:
        if s == name and start + float(a) <= now < start + float(b):
            return True
    for s, period, offset, length in args.every:
        if s == name and now >= start + float(offset) and (now - start - float(offset)) % float(period) < float(length):
            return True
    with lock:
        times = list(state["goal_times"])
    for s, g, delay, length in args.pulse:
        g = int(g)
        if s == name and len(times) >= g and times[g - 1] + float(delay) <= now < times[g - 1] + float(delay) + float(length):
            return True
    return False


last_sensed = {}
rate = rospy.Rate(50)
while not rospy.is_shutdown():
    with lock:
        target = state["target"]
    if target and step_toward(target[0], target[1], 0.02):
        with lock:
            state["target"] = None
    msg = PoseWithCovarianceStamped()
    msg.header.stamp = rospy.Time.now()
    msg.header.frame_id = "map"
    with lock:
        msg.pose.pose.position.x, msg.pose.pose.position.y = state["x"], state["y"]
    msg.pose.pose.orientation.w = 1.0
    pose_pub.publish(msg)
    now = time.time()
    for s, pub in sensor_pubs.items():
        value = sensed(s, now)
        pub.publish(Bool(value))
        if last_sensed.get(s) != value:
            last_sensed[s] = value
            event("sensor", name=s, value=value)
    try:
        rate.sleep()
    except rospy.ROSInterruptException:
        break
