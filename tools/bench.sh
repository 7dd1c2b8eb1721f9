#!/usr/bin/env bash
# Run every benchmark program (results belong in docs/BENCHMARKS.md with machine and date).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build}
for b in "$BUILD"/bench/*_bench; do
  [ -x "$b" ] || continue
  echo "== $b"
  "$b" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
done
# Load and soak of `partsynth serve` (not a Google Benchmark program): 50 clients for 30 s.
if [ -x "$BUILD/tests/server_load" ]; then
  echo "== $BUILD/tests/server_load"
  "$BUILD/tests/server_load" --binary "$BUILD/apps/partsynth/partsynth" --seconds 30 --clients 50 \
    --slow 12 --shapes 60 --bound-ms 1000 --scratch "$BUILD/bench-scratch/server-load"
fi
# The Python module's array round trip (python/bench/arrays_bench.py), when the module is built.
if [ -d "$BUILD/python/partsynth" ]; then
  echo "== python/bench/arrays_bench.py"
  PYTHONPATH="$BUILD/python" /usr/bin/python3 python/bench/arrays_bench.py
fi
