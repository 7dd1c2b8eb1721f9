#!/usr/bin/env bash
# The main job on the built-in sample collection: generate -> import -> info (-> analyze -> relations
# -> synthesize -> serve). SERVE=1 (default) ends by serving the viewer in the foreground;
# SERVE=0 never waits for input.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
SERVE=${SERVE:-1}
PS="$BUILD/apps/partsynth/partsynth"
OUT=demo-out
mkdir -p "$OUT"

echo "== partsynth demo: sample chairs -> import -> analyze -> relations =="
"$PS" sample --family chairs --count 400 --seed 1 -o "$OUT/chairs" --force
rm -f "$OUT/chairs.psdb"
"$PS" import "$OUT/chairs" -o "$OUT/chairs.psdb"
"$PS" info "$OUT/chairs.psdb"
echo "== analyze (part graphs, contacts, symmetries, spatial features, relation PCA) =="
"$PS" analyze "$OUT/chairs.psdb"
"$PS" relations "$OUT/chairs.psdb"
"$PS" relations "$OUT/chairs.psdb" --plot "$OUT/plots" >/dev/null
echo "(scatter plots of every relation in $OUT/plots/)"
if "$PS" synth --help >/dev/null 2>&1 && [ -f docs/examples/chair.json ]; then
  echo "== synthesize a chair from docs/examples/chair.json =="
  "$PS" synth "$OUT/chairs.psdb" --script docs/examples/chair.json -o "$OUT/synthesized-chair.glb"
fi
echo "== done: outputs in $OUT/ =="
if [ "$SERVE" = 1 ]; then
  # serve prints "serving http://127.0.0.1:8080/?token=..." (a fresh access token every start):
  # that whole URL is the one to open (docs/API.md "Trust model").
  echo "== browse the collection: open the URL on the next line (Ctrl-C stops the server) =="
  exec "$PS" serve "$OUT/chairs.psdb" --port 8080
fi
