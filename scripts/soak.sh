#!/usr/bin/env bash
# Soak test of the closed loop (docs/faults.md, "Long runs"): N seeded walled episodes per planner
# through the hpomdp tool, at each of the episode counts given, checking that
#   - the tool exits 0 and its summary.json covers every run (runs == N, not interrupted);
#   - every run wrote its trajectory CSV and no CSV or summary holds a NaN or an Inf;
# and reporting each experiment's wall time and peak resident memory (/usr/bin/time -v), so that
# memory at 100 and at 1000 episodes can be compared (flat memory: a leak grows with N).
#   bash scripts/soak.sh [--planners "direct hierarchical"] [--counts "100 1000"] [--seed S]
#                        [--threads K] [--tool PATH] [--out DIR]
# Defaults: both planners, counts "100 1000", seed 1, 1 thread, build/release/tools/hpomdp/hpomdp,
# out build/soak. Not part of CI (1000 hierarchical episodes take about an hour). Prints one line
# per experiment and a table at the end; exits 1 at the first failed check.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
planners="direct hierarchical"
counts="100 1000"
seed=1
threads=1
tool=$root/build/release/tools/hpomdp/hpomdp
out=$root/build/soak
while [ $# -gt 0 ]; do
  case $1 in
    --planners) planners=$2; shift 2 ;;
    --counts) counts=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --threads) threads=$2; shift 2 ;;
    --tool) tool=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "soak: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[ -x "$tool" ] || { echo "soak: no tool at $tool (build the hpomdp target first)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "soak: /usr/bin/time (GNU time) is needed for peak memory" >&2; exit 2; }

fail() { echo "soak: FAILED: $*" >&2; exit 1; }
mkdir -p "$out"
table=()
for planner in $planners; do
  for n in $counts; do
    dir=$out/$planner-$n
    rm -rf "$dir"
    start=$SECONDS
    status=0
    /usr/bin/time -v -o "$dir.time" "$tool" run walled --planner "$planner" --runs "$n" \
      --seed "$seed" --threads "$threads" --out "$dir" --no-progress >"$dir.log" 2>&1 || status=$?
    if [ "$status" -ne 0 ]; then
      tail -n 20 "$dir.log"
      fail "$planner, $n runs: the tool exited with status $status"
    fi
    seconds=$((SECONDS - start))
    rss_kb=$(sed -n 's/^\s*Maximum resident set size (kbytes): //p' "$dir.time")
    summary=$dir/summary.json
    [ -f "$summary" ] || fail "$planner, $n runs: no summary.json"
    read -r runs successes interrupted < <(python3 -c '
import json, sys
j = json.load(open(sys.argv[1])); p = j["planners"][sys.argv[2]]
print(p["runs"], p["successes"], j.get("interrupted", False))' "$summary" "$planner")
    [ "$runs" = "$n" ] || fail "$planner: summary covers $runs runs, expected $n"
    [ "$interrupted" = "False" ] || fail "$planner, $n runs: summary says interrupted"
    csvs=$(find "$dir" -name "${planner}_run*.csv" | wc -l)
    [ "$csvs" = "$n" ] || fail "$planner: $csvs trajectory logs for $n runs"
    if grep -qiE '(^|[,: \[])-?(nan|inf)' "$summary" "$dir"/*.csv; then
      fail "$planner, $n runs: a NaN or Inf in the outputs ($(grep -liE '(^|[,: \[])-?(nan|inf)' \
        "$summary" "$dir"/*.csv | head -3 | tr '\n' ' '))"
    fi
    line=$(printf '%-12s %5d runs  %4d successes  %6d s  peak RSS %6.1f MB' "$planner" "$n" \
      "$successes" "$seconds" "$(awk -v kb="$rss_kb" 'BEGIN { print kb / 1024 }')")
    echo "soak: $line"
    table+=("$line")
  done
done
printf '\nsoak (walled, seed %s, %s thread(s)): every run recorded, no NaN/Inf\n' "$seed" "$threads"
printf '  %s\n' "${table[@]}"
