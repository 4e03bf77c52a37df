#!/usr/bin/env bash
# The main job of `make run`: the paper's restaurant end to end. Compile the English task
# (examples/restaurant/restaurant.spec, Listing 2), synthesize its controller, check it, run it on the
# simulated robot through the paper's story (examples/restaurant/story.json), and write the trace and
# both pictures into out/restaurant/. The same task without the stay-there conditions runs next to
# it, into out/restaurant-forgetful/, with a momentary order the robot forgets. Last, a short second
# job: examples/locatives (issue #6), a robot kept out of the region between A and B and away from
# a pond on a decomposed map, into out/locatives/.
set -euo pipefail
cd "$(dirname "$0")/.."
mnemo="${1:-build/mnemo}"
task=examples/restaurant/restaurant.spec
out=out/restaurant
mkdir -p "$out"

echo "== compile: $task"
"$mnemo" compile "$task" --slugsin "$out/restaurant.slugsin" --explain > "$out/explain.txt"
echo "== synthesize (robotics semantics, as LTLMoP)"
"$mnemo" synth "$task" --aut "$out/restaurant.aut" --dot "$out/restaurant.dot"
"$mnemo" verify "$task" "$out/restaurant.aut"
echo "== simulate the paper's story (examples/restaurant/story.json)"
"$mnemo" simulate "$task" --scenario examples/restaurant/story.json --out "$out"
echo "== the same task without the stay-there conditions, with a momentary order during motion"
"$mnemo" simulate "$task" --no-stay-there --scenario examples/restaurant/order_pulse.json \
  --out out/restaurant-forgetful | grep -v '^goal'
echo "== locatives: never between A and B, never within 30 of the pond (examples/locatives)"
mkdir -p out/locatives
"$mnemo" compile examples/locatives/locatives.spec --explain > out/locatives/explain.txt
"$mnemo" simulate examples/locatives/locatives.spec --scenario examples/locatives/scenario.json --out out/locatives
echo
echo "main job: done. Pictures: $out/map.svg and $out/timeline.svg (the forgetful run: out/restaurant-forgetful/);"
echo "          trace $out/trace.jsonl, controller $out/restaurant.aut, the compiled task $out/explain.txt;"
echo "          the locatives: out/locatives/map.svg (original regions, pieces, locative areas, the path around the gap)"
