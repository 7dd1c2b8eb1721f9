#!/usr/bin/env bash
# Co-analysis accuracy on the built-in families (docs/BENCHMARKS.md "Co-analysis on real
# collections"): for each family, clean and messy, sample → import (labels withheld) →
# `coanalyze --clusters K` (K = the family's label count) and `--clusters auto` → eval --gt.
# One line per run: family, variant, clusters asked, labels found, accuracy, degenerate, seconds.
#   tools/coanalysis-bench.sh [COUNT] [FAMILY ...]     (default: 200, all four families)
# Environment: BUILD (default build), WORK (scratch folder, default a temporary one),
#   VARIANTS (default "clean messy"), MODES (default "K auto"), EXTRA (more coanalyze options).
set -euo pipefail
cd "$(dirname "$0")/.."
B=${BUILD:-build}/apps/partsynth/partsynth
[ -x "$B" ] || { echo "coanalysis-bench: $B not built (make build)" >&2; exit 2; }
count=${1:-200}
shift || true
families=("$@")
[ ${#families[@]} -gt 0 ] || families=(chairs vases candelabra airplanes)
WORK=${WORK:-$(mktemp -d)}
printf '%-11s %-6s %-5s %6s %9s %-10s %8s\n' family data asked found accuracy degenerate seconds
for fam in "${families[@]}"; do
  case "$fam" in airplanes) k=5 ;; *) k=4 ;; esac
  for variant in ${VARIANTS:-clean messy}; do
    d="$WORK/$fam-$variant-$count"
    if [ ! -f "$d.psdb" ]; then
      rm -rf "$d"
      flag=""
      [ "$variant" = messy ] && flag="--messy"
      "$B" sample --family "$fam" --count "$count" $flag -o "$d" --quiet > /dev/null 2>> "$WORK/log"
      "$B" import "$d" -o "$d.psdb" --no-labels --quiet > /dev/null 2>> "$WORK/log"
    fi
    for mode in ${MODES:-K auto}; do
      asked=$k
      [ "$mode" = auto ] && asked=auto
      t0=$(date +%s.%N)
      # shellcheck disable=SC2086
      "$B" coanalyze "$d.psdb" --clusters "$asked" ${EXTRA:-} --json --quiet > "$WORK/co.json" 2>> "$WORK/log"
      t1=$(date +%s.%N)
      "$B" eval "$d.psdb" --gt "$d/gt" --json > "$WORK/eval.json"
      python3 - "$WORK/co.json" "$WORK/eval.json" "$fam" "$variant" "$asked" "$t0" "$t1" <<'PY'
import json, sys
co, ev = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
print(f"{sys.argv[3]:<11} {sys.argv[4]:<6} {sys.argv[5]:<5} {len(co['labels']):>6} "
      f"{100 * ev['overall']:>8.2f}% {str(co.get('degenerate', False)).lower():<10} "
      f"{float(sys.argv[7]) - float(sys.argv[6]):>8.1f}")
PY
    done
  done
done
