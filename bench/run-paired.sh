#!/usr/bin/env bash
# Two engine variants side by side: the way to measure a change for speed on this kind of machine.
#
#   bash bench/run-paired.sh [--reps N] [--timeout S] "A" "B" SPEC...
#
# A and B are each a mnemo-bench command line without the spec ("build/bench/mnemo-bench",
# "/tmp/old/mnemo-bench --cluster-nodes 500"). For every spec and repetition, A and B run at the
# same time, one per core, so both see the same machine; the table gives each one's seconds and
# B's over A's, then the median ratio per spec. Why: on these 2-core virtual machines one binary on
# one spec ran 12.6, 15.5 and 19.8 s in three runs one after the other (moving_obstacle_48x48_19),
# so runs taken at different moments compare the machine, not the engine. Runs taken together
# still vary: the same binary as A and as B gave B/A 0.73 to 1.29 over four pairs on
# factory_assembly_5x5_2_0. So take several repetitions (which one starts first alternates) and
# trust only medians well away from 1, say below 0.8 or above 1.25; beside them,
# `mnemo-bench SPEC --stats` prints bdd.produced_nodes, BuDDy's count of nodes made, which is the
# same on every run of one binary (it leaves out reordering and cache misses, and a change that
# only keeps one more BDD alive can still move it 2x through what sifting then finds).
set -u
reps=3 limit=300
while [ $# -gt 0 ]; do
  case "$1" in
    --reps) reps=$2; shift ;;
    --timeout) limit=$2; shift ;;
    *) break ;;
  esac
  shift
done
[ $# -ge 3 ] || { echo "usage: run-paired.sh [--reps N] [--timeout S] \"A\" \"B\" SPEC..." >&2; exit 2; }
a=$1 b=$2
shift 2
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

seconds() { grep -o ' seconds=[0-9.]*' "$1" | head -1 | cut -d= -f2; }
printf "%-45s %4s %10s %10s %7s\n" spec rep A_s B_s B/A
for spec in "$@"; do
  ratios=()
  for rep in $(seq "$reps"); do
    # Word splitting of $a and $b is wanted: each is a command with its flags.
    if [ $((rep % 2)) = 1 ]; then
      timeout "$limit" $a "$spec" >"$out/a" 2>/dev/null & pa=$!
      timeout "$limit" $b "$spec" >"$out/b" 2>/dev/null & pb=$!
    else
      timeout "$limit" $b "$spec" >"$out/b" 2>/dev/null & pb=$!
      timeout "$limit" $a "$spec" >"$out/a" 2>/dev/null & pa=$!
    fi
    wait $pa $pb
    sa=$(seconds "$out/a") sb=$(seconds "$out/b")
    ratio=-
    if [ -n "$sa" ] && [ -n "$sb" ]; then
      ratio=$(awk -v x="$sa" -v y="$sb" 'BEGIN { printf "%.2f", (x > 0 ? y / x : 0) }')
      ratios+=("$ratio")
    fi
    printf "%-45s %4s %10s %10s %7s\n" "$(basename "$spec" .slugsin)" "$rep" "${sa:-timeout}" "${sb:-timeout}" "$ratio"
  done
  if [ ${#ratios[@]} -gt 0 ]; then
    median=$(printf "%s\n" "${ratios[@]}" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2) }')
    printf "%-45s %4s %10s %10s %7s\n" "$(basename "$spec" .slugsin)" median "" "" "$median"
  fi
done
