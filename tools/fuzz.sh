#!/usr/bin/env bash
# `make fuzz`: build the libFuzzer targets of fuzz/ with clang-14 (instrumented, ASan + UBSan) in
# their own build folder, generate seed corpora from the sample families, and run every target
# for FUZZ_SECONDS seconds, FUZZ_JOBS at a time (default 1). Prints executions, executions per
# second and coverage per target; fails when any target reports a crash, leak, timeout or
# sanitizer error (the reproducer is kept in FUZZ_OUT/crashes/<target>/). See docs/FUZZING.md.
set -euo pipefail
BUILD=${BUILD:-build}
FUZZ_BUILD=${FUZZ_BUILD:-build-fuzz}
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
FUZZ_OUT=${FUZZ_OUT:-$FUZZ_BUILD/fuzz-runs}
FUZZ_TARGETS=${FUZZ_TARGETS:-off obj ply stl gltf seg label_csv manifest synth_script server_request}
JOBS=${JOBS:-2}
CMAKE_FLAGS=${CMAKE_FLAGS:-}

# -O1, as libFuzzer's own documentation builds its targets: a cheaper compile (CI builds this tree
# cold) for a fuzzing speed close to -O2's.
cmake -S . -B "$FUZZ_BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -DNDEBUG" \
  -DCMAKE_CXX_COMPILER=clang++-14 \
  -DPARTSYNTH_FUZZ=ON -DPARTSYNTH_BUILD_TESTS=OFF -DPARTSYNTH_BUILD_BENCH=OFF $CMAKE_FLAGS >/dev/null
cmake --build "$FUZZ_BUILD" -j"$JOBS" --target fuzzers
bash fuzz/make-seeds.sh "$BUILD/apps/partsynth/partsynth" "$FUZZ_OUT/seeds"

dict_of() {
  case $1 in
    off) echo fuzz/dicts/off.dict ;;
    obj) echo fuzz/dicts/obj.dict ;;
    ply) echo fuzz/dicts/ply.dict ;;
    stl) echo fuzz/dicts/stl.dict ;;
    gltf | manifest | synth_script) echo fuzz/dicts/json.dict ;;
    server_request) echo fuzz/dicts/http.dict ;;
    *) echo "" ;;
  esac
}

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
FUZZ_JOBS=${FUZZ_JOBS:-1}

# One target for FUZZ_SECONDS; writes its result line to FUZZ_OUT/<target>.result.
run_target() {
  local t=$1 corpus=$FUZZ_OUT/corpus/$1 crashes=$FUZZ_OUT/crashes/$1 log=$FUZZ_OUT/$1.log
  local dict result=ok execs speed cov ft
  mkdir -p "$corpus" "$crashes"
  dict=$(dict_of "$t")
  if ! "$FUZZ_BUILD/fuzz/fuzz_$t" -max_total_time="$FUZZ_SECONDS" -max_len=65536 -timeout=10 \
      -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1 \
      -artifact_prefix="$crashes/" ${dict:+-dict=$dict} "$corpus" "$FUZZ_OUT/seeds/$t" \
      >"$log" 2>&1; then
    result="FAILED (see $log)"
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf '%-14s %12s %10s %8s %8s  %s\n' "fuzz_$t" "${execs:-?}" "${speed:-?}" "${cov:-?}" \
    "${ft:-?}" "$result" >"$FUZZ_OUT/$t.result"
}

# FUZZ_JOBS targets at a time (each fuzzer is one process on one core; CI runs two).
printf '%-14s %12s %10s %8s %8s  %s\n' target executions exec/s cov ft result
running=0
for t in $FUZZ_TARGETS; do
  rm -f "$FUZZ_OUT/$t.result"
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$FUZZ_JOBS" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait
status=0
for t in $FUZZ_TARGETS; do
  if [ -f "$FUZZ_OUT/$t.result" ]; then
    cat "$FUZZ_OUT/$t.result"
  else
    echo "fuzz_$t: no result"
  fi
  if ! grep -q ' ok$' "$FUZZ_OUT/$t.result" 2>/dev/null; then
    status=1
    tail -40 "$FUZZ_OUT/$t.log" 2>/dev/null || true
  fi
done
exit $status
