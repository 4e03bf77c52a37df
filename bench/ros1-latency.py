#!/usr/bin/python3
"""The ros1 transport's figures on a real ROS master (issue #30; docs/robots.md, "Figures").

    bench/ros1-latency.py MNEMO_BINARY [--duration S] [--out DIR]
    bench/ros1-latency.py --analyse DIR      (the figures of a run already made into DIR)

Starts rosmaster on a free port of 127.0.0.1 and examples/robots/point_robot_ros1.py (a rospy
move_base robot whose customer and order pulses recur all run long), runs the restaurant on it with
`mnemo run --bag`, and reads the bag and the robot's events back:

- sensor -> step: from the robot's publishing a changed sensor (its wall clock) to the stamp of the
  controller's step that first reads the change (the bag's /mnemo/prop/NAME, stamped with the wall
  clock when the step was taken, after its goal was sent);
- step -> goal: from the step's sending the goal (actionlib's SimpleActionClient stamps the goal id
  then, inside the step) to the action server's execute callback for it (the goal on the wire,
  decoded and accepted by actionlib), for every goal of the run;
- mnemo's CPU: its user + system time over the wall time of the run (wait4's rusage);
- the memory over ROS 1: each order pulse the controller read while the robot was moving (its
  target another region than its own), whether the memory m_order_kitchen was set by it and the
  robot then arrived in the kitchen (none forgotten: the simulator's memory test, on a real graph).
Both clocks are the one machine's. The load average before and after is printed with the figures.
"""
import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time

import rosbag

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def percentile(xs, q):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(q * (len(xs) - 1))))] if xs else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("mnemo", nargs="?")
    ap.add_argument("--duration", type=float, default=600)
    ap.add_argument("--out", default=None)
    ap.add_argument("--analyse", default=None)
    a = ap.parse_args()
    if a.analyse:
        print(json.dumps(analyse(a.analyse), indent=1))
        return
    out = a.out or tempfile.mkdtemp(prefix="mnemo-ros1-bench-")
    os.makedirs(out, exist_ok=True)
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_HOSTNAME="127.0.0.1", ROS_HOME=out)
    load_before = open("/proc/loadavg").read().split()[:3]
    master = subprocess.Popen(["/usr/bin/python3", "/usr/bin/rosmaster", "--core", "-p", str(port)], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    robot = None
    try:
        for _ in range(200):
            try:
                socket.create_connection(("127.0.0.1", port), 0.1).close()
                break
            except OSError:
                time.sleep(0.05)
        events = os.path.join(out, "events.jsonl")
        robot = subprocess.Popen(["/usr/bin/python3", os.path.join(ROOT, "examples/robots/point_robot_ros1.py"), "525", "339", "150",
                                  "--window", "truck", "1", "1.5", "--every", "customer", "20", "2", "0.5",
                                  "--every", "order", "20", "12", "0.3", "--action", "wear_tux", "--events", events],
                                 env=env, stdout=subprocess.DEVNULL, stderr=open(os.path.join(out, "robot.err"), "w"))
        robot_json = os.path.join(out, "ROBOT.json")
        with open(robot_json, "w") as f:
            json.dump({"transport": "ros1", "master_uri": env["ROS_MASTER_URI"],
                       "sensors": {"truck": {"topic": "/truck"}, "customer": {"topic": "/customer"},
                                   "order": {"topic": "/order", "timeout_s": 0}},
                       "actions": {"wear_tux": {"topic": "/wear_tux"}}, "motion": {"action": "/move_base"}}, f)
        bag = os.path.join(out, "run.bag")
        started = time.time()
        run = subprocess.Popen([a.mnemo, "run", os.path.join(ROOT, "examples/restaurant/restaurant.spec"), "--robot", robot_json,
                                "--out", os.path.join(out, "run"), "--duration", str(a.duration), "--bag", bag,
                                "--on-violation", "wait"], env=env, stdout=subprocess.DEVNULL,
                               stderr=open(os.path.join(out, "run.err"), "w"))
        _, status, usage = os.wait4(run.pid, 0)
        wall = time.time() - started
    finally:
        for p in (robot, master):
            if p:
                p.terminate()
                p.wait(10)
    load_after = open("/proc/loadavg").read().split()[:3]
    if status != 0:
        sys.exit(f"mnemo run failed ({status}); see {out}/run.err")
    figures = {"run_seconds": round(wall, 1), "cores": os.cpu_count(), "load_before": load_before, "load_after": load_after,
               "mnemo_cpu_percent": round(100 * (usage.ru_utime + usage.ru_stime) / wall, 1),
               "mnemo_max_rss_mb": round(usage.ru_maxrss / 1024, 1)}
    figures.update(analyse(out))
    print(json.dumps(figures, indent=1))


def analyse(out):
    events, bag = os.path.join(out, "events.jsonl"), os.path.join(out, "run.bag")

    ev = [json.loads(line) for line in open(events)]
    sensed = [e for e in ev if e["event"] == "sensor"]
    goals = [e for e in ev if e["event"] == "goal"]
    to_goal = [g["t"] - g["sent"] for g in goals]
    to_step = []
    seen = set()
    orders_read = 0
    region = target = None
    pulses = []  # order pulses read while moving: [stamp, memory set after it, kitchen reached after it]
    with rosbag.Bag(bag) as b:
        for topic, msg, t in b.read_messages():
            stamp = t.to_sec()
            if topic == "/mnemo/region":
                region = msg.data
                if region == "kitchen":
                    for p in pulses:
                        p[2] = p[2] or p[1]
            elif topic == "/mnemo/target":
                target = msg.data
            elif topic == "/mnemo/prop/m_order_kitchen" and msg.data:
                for p in pulses:
                    p[1] = True
            elif topic == "/mnemo/prop/order" and msg.data and target and target != region:
                pulses.append([stamp, False, False])
            for name in ("customer", "order"):
                if topic == f"/mnemo/prop/{name}" and topic not in seen:
                    seen.add(topic)  # the first is the value at the start, not a change
                elif topic == f"/mnemo/prop/{name}":
                    before = [e["t"] for e in sensed if e["name"] == name and e["value"] == msg.data and e["t"] <= stamp]
                    if before:
                        to_step.append(stamp - before[-1])
                    orders_read += 1 if name == "order" and msg.data else 0
    summary = json.loads(open(os.path.join(out, "run", "summary.json")).read())
    kitchen = sum(1 for x in summary["arrivals"] if x["region"] == "kitchen")
    ms = lambda xs, q: round(1000 * percentile(xs, q), 1)
    return {
        "sensor_to_step_ms": {"n": len(to_step), "median": ms(to_step, 0.5), "p99": ms(to_step, 0.99), "max": ms(to_step, 1)},
        "step_to_goal_ms": {"n": len(to_goal), "median": ms(to_goal, 0.5), "p99": ms(to_goal, 0.99), "max": ms(to_goal, 1)},
        "order_pulses_published": sum(1 for e in sensed if e["name"] == "order" and e["value"]),
        "order_pulses_read": orders_read, "kitchen_arrivals": kitchen,
        "order_pulses_read_in_motion": len(pulses), "of_those_remembered_and_served": sum(1 for p in pulses if p[1] and p[2]),
        "goals": len(goals), "out": out}


if __name__ == "__main__":
    main()
