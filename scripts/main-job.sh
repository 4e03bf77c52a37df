#!/usr/bin/env bash
# The main job of `make run`: synthesize the example specification end to end, check the
# controller, and say where the files are. (Until the restaurant pipeline from structured English
# exists, the example is examples/alarm_memory.slugsin.)
set -euo pipefail
cd "$(dirname "$0")/.."
mnemo="${1:-build/mnemo}"
spec=examples/alarm_memory.slugsin
mkdir -p out

echo "main job: $mnemo synth $spec"
"$mnemo" synth "$spec" --aut out/example.aut --json out/example.json --dot out/example.dot --stats 2> out/example.stats
grep -v '^stat ' out/example.stats || true
"$mnemo" verify "$spec" out/example.aut
echo "main job: controller in out/example.aut (also out/example.json, out/example.dot;"
echo "          'dot -Tsvg out/example.dot > out/example.svg' draws it), figures in out/example.stats"
