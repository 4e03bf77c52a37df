#!/usr/bin/env bash
# Issue #27: the cost of the eager strategy. For every realizable spec slugs solves within 3 s
# (../shared/bench/slugs-reference.tsv), amba_04, lift50 and the restaurant, `mnemo synth --stats`
# with each strategy: synthesis seconds (the whole run), the explicit controller's states (when it
# has at most MAX states and transitions) and the symbolic controller's BDD nodes, one TSV row per
# spec and strategy. Usage: bash bench/run-strategies.sh [build/mnemo] [MAX] > strategies.tsv
set -u
MNEMO=${1:-build/mnemo}
MAX=${2:-5000000}
SHARED=${MNEMO_SHARED_DIR:-$(dirname "$0")/../../shared}
REF=$SHARED/bench/slugs-reference.tsv
specs=$(awk -F'\t' 'NR > 1 && $2 == "realizable" && $3 !~ />/ && $3 + 0 <= 3 { print $1 }' "$REF")
specs="amba/amba_04.slugsin gr1c/lift50.slugsin $specs"
stat() { grep -m1 "^stat $1 " "$2" | awk '{ print $3 }'; }
printf 'spec\tstrategy\tseconds\tstates\tsymbolic_nodes\n'
for s in RESTAURANT $specs; do
  path=$SHARED/bench/slugsin/$s
  [ "$s" = RESTAURANT ] && path=$(dirname "$0")/../examples/restaurant/restaurant.spec
  for strategy in standard eager; do
    out=$(mktemp)
    start=$(date +%s.%N)
    timeout 120 "$MNEMO" synth "$path" --stats --strategy "$strategy" --symbolic /dev/null >/dev/null 2>"$out"
    seconds=$(echo "$(date +%s.%N) - $start" | bc)
    nodes=$(stat symbolic.nodes "$out")
    timeout 120 "$MNEMO" synth "$path" --stats --strategy "$strategy" --aut /dev/null --max-controller-size "$MAX" >/dev/null 2>"$out"
    states=$(stat controller.states "$out")
    printf '%s\t%s\t%.2f\t%s\t%s\n' "$s" "$strategy" "$seconds" "${states:--}" "${nodes:--}"
    rm -f "$out"
  done
done
