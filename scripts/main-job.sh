#!/usr/bin/env bash
# The main job of `make run`: synthesize the example specification end to end.
set -euo pipefail
mnemo="${1:-build/mnemo}"
echo "main job: not yet defined"
