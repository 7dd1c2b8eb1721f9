#!/usr/bin/env bash
# Scale benchmark of the whole pipeline on built-in sample chairs (docs/BENCHMARKS.md "Scale"):
# for each collection size N: sample → import → coanalyze --clusters 4 --refine → eval → analyze,
# each step's wall time, CPU time (user + system: what an idle machine's wall time is bounded by,
# over the cores) and peak memory (GNU time), and the co-segmentation accuracy.
#   tools/scale-bench.sh [N ...]        (default: 100 400 1000)
# Environment: BUILD (default build), WORK (scratch folder, default a temporary one).
set -euo pipefail
cd "$(dirname "$0")/.."
B=${BUILD:-build}/apps/partsynth/partsynth
[ -x "$B" ] || { echo "scale-bench: $B not built (make build)" >&2; exit 2; }
[ -x /usr/bin/time ] || { echo "scale-bench: needs GNU time (apt-get install time)" >&2; exit 2; }
WORK=${WORK:-$(mktemp -d)}
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(100 400 1000)
printf '%-7s %-10s %9s %9s %9s\n' shapes step seconds cpu_s peak_MB
for n in "${sizes[@]}"; do
  d="$WORK/chairs$n"
  rm -rf "$d" "$d.psdb"
  step() {  # name, command...
    local name=$1; shift
    /usr/bin/time -f '%e %U %S %M' -o "$WORK/time" "$@" > "$WORK/out" 2> "$WORK/err" || {
      echo "scale-bench: $name failed:" >&2; cat "$WORK/err" >&2; exit 1; }
    read -r sec user sys kb < "$WORK/time"
    printf '%-7s %-10s %9s %9s %9d\n' "$n" "$name" "$sec" "$(awk -v u="$user" -v s="$sys" 'BEGIN { print u + s }')" $((kb / 1024))
  }
  step sample "$B" sample --family chairs --count "$n" -o "$d" --quiet
  step import "$B" import "$d" -o "$d.psdb" --no-labels --quiet
  step coanalyze "$B" coanalyze "$d.psdb" --clusters 4 --refine --quiet
  step eval "$B" eval "$d.psdb" --gt "$d/gt" --json
  acc=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["overall"])' "$WORK/out" 2>/dev/null || echo "?")
  echo "        accuracy $acc"
  step analyze "$B" analyze "$d.psdb" --quiet
done
