#!/usr/bin/env bash
# The slugsin benchmark: mnemo's GR(1) engine against slugs' reference figures on the 118 specs of
# shared/bench/slugsin/ (realizability only, standard semantics, 60 s timeout each).
#
#   bash bench/run-slugsin.sh [DRIVER] [--extract] [--only REGEX] [--cpu-limit] [--jobs N]
#
# DRIVER is mnemo-bench, or the mnemo command (then mnemo-bench next to it, in bench/ of the same
# build folder, is used when present; otherwise `mnemo synth SPEC --realizability-only`).
# --extract also times controller extraction on the realizable specs that finish.
# --cpu-limit makes the 60 s a limit on CPU seconds (ulimit -t; wall stops at 5x that), for a
# machine shared with other work, where wall seconds say more about the load than the engine.
# --jobs N races N engine configurations in N processes (synth/portfolio.hpp; mnemo-bench only):
# CPU and peak memory are then summed over the processes, and since ulimit -t limits each process
# on its own, measure it with the wall limit on an otherwise idle machine.
# Prints a table, then the totals the engine's targets are stated in.
set -u
here=$(cd "$(dirname "$0")" && pwd)
shared=${MNEMO_SHARED_DIR:-$here/../../shared}
corpus=$shared/bench/slugsin
reference=$shared/bench/slugs-reference.tsv
limit=${MNEMO_BENCH_TIMEOUT:-60}

driver="" extract=0 only="" cpu_limit=0 jobs=1
while [ $# -gt 0 ]; do
  case "$1" in
    --extract) extract=1 ;;
    --only) only=$2; shift ;;
    --cpu-limit) cpu_limit=1 ;;
    --jobs) jobs=$2; shift ;;
    *) driver=$1 ;;
  esac
  shift
done
[ -n "$driver" ] || driver=$here/../build/mnemo
mode=cli
if [ "$(basename "$driver")" = mnemo-bench ]; then mode=bench
elif [ -x "$(dirname "$driver")/bench/mnemo-bench" ]; then driver=$(dirname "$driver")/bench/mnemo-bench; mode=bench
fi
[ -x "$driver" ] || { echo "run-slugsin.sh: no driver at $driver (build first)" >&2; exit 2; }
[ -f "$reference" ] || { echo "run-slugsin.sh: no reference at $reference" >&2; exit 2; }

# One run: prints "verdict seconds peak_mib extraction_seconds states cpu_seconds" ("-" where not
# measured). CPU seconds are shown beside wall seconds because the machine may be shared.
limited() {
  if [ $cpu_limit = 1 ]; then (ulimit -t "$limit"; exec timeout $((5 * limit)) "$@"); else timeout "$limit" "$@"; fi
}
run_one() {
  local spec=$1 out rc verdict seconds mib
  if [ $mode = bench ]; then
    local flags="--jobs $jobs"
    [ $extract = 1 ] && flags="$flags --extract"
    out=$(limited "$driver" "$spec" $flags 2>/dev/null); rc=$?
    if [ $rc -ge 124 ] || [ -z "$out" ]; then echo "timeout - - - - -"; return; fi
    verdict=$(sed -n 's/^RESULT: \([a-z]*\).*/\1/p' <<<"$out")
    seconds=$(grep -o ' seconds=[0-9.]*' <<<"$out" | head -1 | cut -d= -f2)
    mib=$(grep -o 'peak_mib=[0-9.]*' <<<"$out" | tail -1 | cut -d= -f2)
    local with=$(grep -o ' extraction_seconds=[0-9.]*' <<<"$out" | cut -d= -f2)
    local states=$(grep -o 'states=[0-9]*' <<<"$out" | cut -d= -f2)
    local cpu=$(grep -o 'cpu=[0-9.]*' <<<"$out" | head -1 | cut -d= -f2)
    echo "$verdict $seconds $mib ${with:--} ${states:--} ${cpu:--}"
  else
    local tmp; tmp=$(mktemp)
    out=$(limited /usr/bin/time -f '%e %M' -o "$tmp" "$driver" synth "$spec" --realizability-only 2>/dev/null); rc=$?
    read -r seconds kib < "$tmp"; rm -f "$tmp"
    verdict=$(sed -n 's/^RESULT: \([a-z]*\).*/\1/p' <<<"$out")
    if [ $rc -ge 124 ] || [ -z "$verdict" ]; then echo "timeout - - - - -"; return; fi
    echo "$verdict $seconds $(awk -v k="$kib" 'BEGIN{printf "%.1f", k/1024}') - - -"
  fi
}

printf '%-72s %-12s %8s %-12s %8s %8s %8s %9s %8s\n' spec slugs s mnemo s cpu_s MiB extract_s states
awk 'NR>1' "$reference" | sort | {
  slugs_total=0 mnemo_total=0 solved=0 hard=0 hard_done=0 mismatches=0 slower=0
  ext_total=0 real_total=0 ext_count=0 worst_ratio=0 max_mib=0 cpu_total=0 cpu_solved=0
  while IFS=$'\t' read -r spec sv ss; do
    [ -n "$only" ] && ! grep -Eq "$only" <<<"$spec" && continue
    read -r mv ms mib with states cpu <<<"$(run_one "$corpus/$spec")"
    if [ "$cpu" != "-" ] && [ -n "$cpu" ]; then cpu_total=$(awk -v a="$cpu_total" -v b="$cpu" 'BEGIN{print a+b}'); fi
    ext="-"
    if [ "$with" != "-" ] && [ -n "$with" ]; then
      ext=$with
      ext_total=$(awk -v a="$ext_total" -v b="$with" 'BEGIN{print a+b}')
      real_total=$(awk -v a="$real_total" -v b="$ms" 'BEGIN{print a+b}')
      ext_count=$((ext_count + 1))
      worst_ratio=$(awk -v w="$worst_ratio" -v e="$with" -v s="$ms" 'BEGIN{r=(s>0.01?e/s:0); print (r>w?r:w)}')
    fi
    printf '%-72s %-12s %8s %-12s %8s %8s %8s %9s %8s\n' "$spec" "$sv" "$ss" "$mv" "$ms" "${cpu:--}" "$mib" "$ext" "${states:--}"
    [ "$mib" != "-" ] && max_mib=$(awk -v a="$max_mib" -v b="$mib" 'BEGIN{print (b>a?b:a)}')
    if [ "$ss" = ">60" ]; then
      hard=$((hard + 1))
      [ "$mv" != timeout ] && hard_done=$((hard_done + 1))
    else
      solved=$((solved + 1))
      slugs_total=$(awk -v a="$slugs_total" -v b="$ss" 'BEGIN{print a+b}')
      if [ "$mv" = timeout ]; then
        mnemo_total=$(awk -v a="$mnemo_total" -v b="$limit" 'BEGIN{print a+b}'); slower=$((slower + 1))
      else
        mnemo_total=$(awk -v a="$mnemo_total" -v b="$ms" 'BEGIN{print a+b}')
        cpu_solved=$(awk -v a="$cpu_solved" -v b="${cpu/-/0}" 'BEGIN{print a+b}')
        awk -v m="$ms" -v s="$ss" 'BEGIN{exit !(m>s)}' && slower=$((slower + 1))
      fi
    fi
    if [ "$mv" != timeout ] && { [ "$sv" = realizable ] || [ "$sv" = unrealizable ]; } && [ "$mv" != "$sv" ]; then
      mismatches=$((mismatches + 1)); echo "  MISMATCH: $spec slugs=$sv mnemo=$mv"
    fi
  done
  echo
  echo "slugs-solved specs: $solved; slugs total ${slugs_total} s; mnemo total ${mnemo_total} s" \
       "(ratio $(awk -v m="$mnemo_total" -v s="$slugs_total" 'BEGIN{if (s>0) printf "%.3f", m/s; else print "-"}'); target <= 0.2)"
  echo "slower than slugs (or timed out): $slower of $solved; mnemo CPU seconds on them ${cpu_solved}" \
       "(CPU ratio $(awk -v m="$cpu_solved" -v s="$slugs_total" 'BEGIN{if (s>0) printf "%.3f", m/s; else print "-"}')), over all answered specs ${cpu_total}"
  echo "machine load at the end: $(cut -d' ' -f1-3 /proc/loadavg) (slugs' figures were taken on an idle machine)"
  echo "specs slugs did not solve in 60 s: $hard; mnemo verdicts within ${limit} s: $hard_done (target >= 20 of 26)"
  echo "verdict mismatches: $mismatches"
  echo "largest peak memory: ${max_mib} MiB (slugs: 44-152 MiB)"
  if [ $ext_count -gt 0 ]; then
    echo "extraction: $ext_count realizable specs; realizability ${real_total} s, extraction ${ext_total} s" \
         "(ratio $(awk -v e="$ext_total" -v r="$real_total" 'BEGIN{if (r>0) printf "%.2f", e/r; else print "-"}'); worst single spec (over 0.01 s) ${worst_ratio}; target <= 2)"
  fi
}
