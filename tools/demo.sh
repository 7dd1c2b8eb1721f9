#!/usr/bin/env bash
# The main job on the built-in sample collection: generate -> import -> info (-> analyze -> relations
# -> synthesize -> serve, as those stages land). Never waits for input when SERVE=0.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
SERVE=${SERVE:-1}
PS="$BUILD/apps/partsynth/partsynth"
OUT=demo-out
mkdir -p "$OUT"

echo "== partsynth demo: sample chairs -> import -> info =="
"$PS" sample --family chairs --count 400 --seed 1 -o "$OUT/chairs" --force
rm -f "$OUT/chairs.psdb"
"$PS" import "$OUT/chairs" -o "$OUT/chairs.psdb"
"$PS" info "$OUT/chairs.psdb"
if [ -x "$PS" ] && "$PS" analyze --help >/dev/null 2>&1; then
  echo "== analyze (part graphs, spatial features, relations) =="
  "$PS" analyze "$OUT/chairs.psdb"
  "$PS" relations "$OUT/chairs.psdb"
fi
echo "== done: outputs in $OUT/ =="
