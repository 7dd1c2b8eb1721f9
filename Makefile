# partsynth — two commands: `make demo` and `make test`. Both install what is missing first.
#   make demo  installs and builds only what the demo runs (the partsynth binary: no tests, no
#              benchmarks, no CGAL, GoogleTest, Google Benchmark or Chromium), then runs it.
#   make test  installs and builds everything and runs every test.
BUILD  ?= build
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
WERROR ?= OFF
SERVE  ?= 1
CMAKE_FLAGS ?=
CMAKE_CONFIGURE = cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPARTSYNTH_WERROR=$(WERROR)
FUZZ_SECONDS ?= 60
FUZZ_JOBS ?= 1
# apt-get through sudo when not root (as tools/install-deps.sh does).
SUDO := $(shell [ "$$(id -u)" -eq 0 ] || echo sudo)

.PHONY: all deps deps-demo configure configure-demo build build-demo test demo bench sanitize fuzz lint clean

all: build

deps:
	@bash tools/install-deps.sh all

deps-demo:
	@bash tools/install-deps.sh demo

configure: deps
	$(CMAKE_CONFIGURE) -DPARTSYNTH_BUILD_TESTS=ON -DPARTSYNTH_BUILD_BENCH=ON $(CMAKE_FLAGS)

configure-demo: deps-demo
	$(CMAKE_CONFIGURE) -DPARTSYNTH_BUILD_TESTS=OFF -DPARTSYNTH_BUILD_BENCH=OFF $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

build-demo: configure-demo
	cmake --build $(BUILD) -j$(JOBS) --target partsynth

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 900

demo: build-demo
	@SERVE=$(SERVE) BUILD=$(BUILD) bash tools/demo.sh

# Every C++ test under AddressSanitizer + UndefinedBehaviorSanitizer (+ leaks), in a Debug-like
# build (-O1 with line tables only (-g1: the reports' stack traces keep file:line, the compile is
# 22 % cheaper than -g), assertions on, floating-point traps in every test program:
# tests/support/fp_traps.cpp); CI runs it after `test` (.ci/run). Left out, because they run no
# instrumented C++ of their own and `make test` runs them: the browser tests (e2e_*: Chromium
# against the binary, they test the page) and the viewer's JavaScript unit tests (web_unit). The
# Python module is not built here (an extension under ASan cannot load into Debian's
# uninstrumented python3 without an LD_PRELOAD of libasan), so its python_* tests do not exist in
# this tree. No benchmarks. Never with -Werror: GCC 12 at -O1 with ASan reports a false
# -Wmaybe-uninitialized inside std::regex. One test is made cheaper, not dropped: the PSB
# benchmark segments every 10th mesh (PARTSYNTH_PSB_EVERY; `make test` runs all 200).
# Timings and findings: docs/BENCHMARKS.md "Sanitizer pass".
SANITIZE_BUILD ?= build-sanitize
sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1" \
	  -DPARTSYNTH_SANITIZE=address,undefined -DPARTSYNTH_BUILD_BENCH=OFF \
	  -DPARTSYNTH_WERROR=OFF $(CMAKE_FLAGS)
	cmake --build $(SANITIZE_BUILD) -j$(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 PARTSYNTH_PSB_EVERY=10 \
	  ctest --output-on-failure -j$(JOBS) --timeout 1800 -E '^(e2e_|web_unit$$)'

bench: build
	@BUILD=$(BUILD) bash tools/bench.sh

# libFuzzer targets (fuzz/, docs/FUZZING.md): each runs FUZZ_SECONDS seconds, FUZZ_JOBS at a time;
# fails on any crash.
fuzz: build
	@command -v clang++-14 >/dev/null && dpkg -s libfuzzer-14-dev >/dev/null 2>&1 || \
	  ($(SUDO) apt-get update && $(SUDO) apt-get install -y clang-14 libfuzzer-14-dev)
	@BUILD=$(BUILD) JOBS=$(JOBS) FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_JOBS=$(FUZZ_JOBS) bash tools/fuzz.sh

# clang-format, clang-tidy (naming, bugprone, performance) and ESLint: tools/lint.sh reports, it
# changes nothing. LINT_CHANGED=1 checks only the files changed against main.
lint:
	@BUILD=$(BUILD) bash tools/lint.sh

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD)
