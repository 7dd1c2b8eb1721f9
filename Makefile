# partsynth — two commands: `make demo` and `make test`. Both install what is missing first.
BUILD  ?= build
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
WERROR ?= OFF
SERVE  ?= 1
CMAKE_FLAGS ?=
FUZZ_SECONDS ?= 60

.PHONY: all deps configure build test demo bench fuzz clean

all: build

deps:
	@bash tools/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPARTSYNTH_WERROR=$(WERROR) $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 900

demo: build
	@SERVE=$(SERVE) BUILD=$(BUILD) bash tools/demo.sh

bench: build
	@BUILD=$(BUILD) bash tools/bench.sh

# libFuzzer targets (fuzz/, docs/FUZZING.md): each runs FUZZ_SECONDS seconds; fails on any crash.
fuzz: build
	@command -v clang++-14 >/dev/null && dpkg -s libfuzzer-14-dev >/dev/null 2>&1 || \
	  (apt-get update && apt-get install -y clang-14 libfuzzer-14-dev)
	@BUILD=$(BUILD) JOBS=$(JOBS) FUZZ_SECONDS=$(FUZZ_SECONDS) bash tools/fuzz.sh

clean:
	rm -rf $(BUILD)
