#!/usr/bin/env bash
# Symbolic controllers (issue 18): for every realizable spec of shared/bench/slugsin/ that mnemo
# decides within the limit, the time to a runnable symbolic controller (synth --symbolic, the file
# written) against the realizability time (synth --realizability-only), the file's size, the time
# to load it in a fresh process, and a step's cost (execute --env random: drawing the inputs,
# computing the move, writing its line; mean over the steps of 5 seeds, at most 200 steps each,
# since runs end where the controller leaves the environment no input).
#
#   bash bench/run-symbolic.sh MNEMO [--timeout S] [--only REGEX]
#
# slugs' --symbolicStrategy times are not in shared/bench/slugs-reference.tsv, so they are not compared.
set -u
[ $# -ge 1 ] || { echo "usage: run-symbolic.sh MNEMO [--timeout S] [--only REGEX]" >&2; exit 2; }
mnemo=$1; shift
limit=60 only=.
while [ $# -gt 0 ]; do
  case "$1" in
    --timeout) limit=$2; shift ;;
    --only) only=$2; shift ;;
  esac
  shift
done
here=$(cd "$(dirname "$0")" && pwd)
shared=${MNEMO_SHARED_DIR:-$here/../../shared}
corpus=$shared/bench/slugsin
[ -d "$corpus" ] || { echo "no corpus at $corpus" >&2; exit 2; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
calc() { awk "BEGIN { print $1 }"; }
stat() { sed -n "s/^stat $1 //p" "$2" | head -1; }
printf "%-58s %9s %9s %6s %10s %8s %7s %11s\n" spec real_s symb_s ratio file_bytes load_s steps step_ms
for spec in $(cd "$corpus" && find . -name '*.slugsin' | sed 's|^\./||' | sort | grep -E "$only"); do
  start=$(date +%s.%N)
  if ! timeout "$limit" "$mnemo" synth "$corpus/$spec" --realizability-only > /dev/null 2>&1; then
    continue  # unrealizable, or not decided within the limit
  fi
  real=$(calc "$(date +%s.%N) - $start")
  start=$(date +%s.%N)
  timeout $((limit * 2)) "$mnemo" synth "$corpus/$spec" --symbolic "$tmp/c.sym" --stats > /dev/null 2> "$tmp/s.err" || {
    printf "%-58s %9.3f %9s\n" "$spec" "$real" "timeout"; continue; }
  symb=$(calc "$(date +%s.%N) - $start")
  bytes=$(stat symbolic.file_bytes "$tmp/s.err")
  steps=0 total=0 load=0
  for seed in 1 2 3 4 5; do
    timeout 120 "$mnemo" execute "$tmp/c.sym" --env random --steps 200 --seed $seed --stats > /dev/null 2> "$tmp/e.err" || continue
    n=$(stat execute.steps "$tmp/e.err"); mean=$(stat execute.step_seconds_mean "$tmp/e.err")
    load=$(stat execute.load_seconds "$tmp/e.err")
    steps=$((steps + n)); total=$(calc "$total + $n * $mean")
  done
  step_ms=$( [ "$steps" -gt 0 ] && calc "1000 * $total / $steps" || echo 0)
  # Both wall times of the whole command (start, parse, fixpoint; the export and the file too);
  # ratio: symb_s / (real_s + 0.1 s), the issue's target being at most 2.
  printf "%-58s %9.3f %9.3f %6.2f %10s %8.3f %7s %11.4f\n" "$spec" "$real" "$symb" "$(calc "$symb / ($real + 0.1)")" \
    "$bytes" "$load" "$steps" "$step_ms"
done
