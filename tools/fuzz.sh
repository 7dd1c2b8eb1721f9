#!/usr/bin/env bash
# `make fuzz`: build the libFuzzer targets of fuzz/ with clang-14 (instrumented, ASan + UBSan) in
# their own build folder, generate seed corpora from the sample families, and run every target
# for FUZZ_SECONDS seconds one after the other. Prints executions, executions per second and
# coverage per target; fails when any target reports a crash, leak, timeout or sanitizer error
# (the reproducer is kept in FUZZ_OUT/crashes/<target>/). See docs/FUZZING.md.
set -euo pipefail
BUILD=${BUILD:-build}
FUZZ_BUILD=${FUZZ_BUILD:-build-fuzz}
FUZZ_SECONDS=${FUZZ_SECONDS:-60}
FUZZ_OUT=${FUZZ_OUT:-$FUZZ_BUILD/fuzz-runs}
FUZZ_TARGETS=${FUZZ_TARGETS:-off obj ply stl gltf seg label_csv manifest synth_script server_request}
JOBS=${JOBS:-2}
CMAKE_FLAGS=${CMAKE_FLAGS:-}

cmake -S . -B "$FUZZ_BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 \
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
status=0
printf '%-14s %12s %10s %8s %8s  %s\n' target executions exec/s cov ft result
for t in $FUZZ_TARGETS; do
  corpus=$FUZZ_OUT/corpus/$t
  crashes=$FUZZ_OUT/crashes/$t
  log=$FUZZ_OUT/$t.log
  mkdir -p "$corpus" "$crashes"
  dict=$(dict_of "$t")
  result=ok
  if ! "$FUZZ_BUILD/fuzz/fuzz_$t" -max_total_time="$FUZZ_SECONDS" -max_len=65536 -timeout=10 \
      -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1 \
      -artifact_prefix="$crashes/" ${dict:+-dict=$dict} "$corpus" "$FUZZ_OUT/seeds/$t" \
      >"$log" 2>&1; then
    result="FAILED (see $log)"
    status=1
  fi
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  speed=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  printf '%-14s %12s %10s %8s %8s  %s\n' "fuzz_$t" "${execs:-?}" "${speed:-?}" "${cov:-?}" \
    "${ft:-?}" "$result"
done
exit $status
