#!/usr/bin/env python3
"""A point robot for mnemo's jsonl transport (docs/robots.md): one JSON request a line on stdin,
one JSON answer a line on stdout. Usage: point_robot.py X Y SPEED [SENSOR FROM TO]...
starts at (X, Y), drives at SPEED units a second, and senses SENSOR from FROM to TO (run time)."""
import json, math, sys

x, y, speed = (float(a) for a in sys.argv[1:4])
windows = [(sys.argv[i], float(sys.argv[i + 1]), float(sys.argv[i + 2])) for i in range(4, len(sys.argv), 3)]
for line in sys.stdin:
    req, answer = json.loads(line), {}
    if req["op"] == "pose":
        answer = {"x": x, "y": y}
    elif req["op"] == "read":
        answer = {"value": any(s == req["sensor"] and a <= req["t"] < b for s, a, b in windows)}
    elif req["op"] == "goto":  # drive toward the point for dt seconds, stopping on it
        dx, dy = req["x"] - x, req["y"] - y
        d = math.hypot(dx, dy)
        step = min(d, speed * req["dt"])
        if d > 0:
            x, y = x + dx / d * step, y + dy / d * step
    print(json.dumps(answer), flush=True)  # "set" and "stop" need nothing from a point
