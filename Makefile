# The README's quick start: `make demo` and `make test`. Everything else is CMake underneath.
PRESET ?= release
BUILD_DIR := build/$(PRESET)
JOBS ?= $(shell nproc)
DEMO_SCENARIO ?= scenarios/paper_a.yaml
DEMO_CONTROLLER ?= autopath

.PHONY: all setup configure build test test-fast safety demo bench regression check-fresh clean

all: build

setup:
	@bash scripts/setup-debian.sh

configure: setup
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# Every test, the safety suite included.
test: build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

# Issue 12's safety suite on MuJoCo alone (ctest label `safety`).
safety: build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS) -L safety

# Unit tests only (no closed-loop runs, no render checks).
test-fast: build
	@ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS) -L unit

demo: build
	@mkdir -p renders
	$(BUILD_DIR)/src/cli/autopath run $(DEMO_SCENARIO) --controller $(DEMO_CONTROLLER) --out renders/demo \
	  --video renders/demo.mp4

# suites/regression.yaml on every core, videos of the failed cases, the review page in
# renders/suites/regression/index.html; BASELINE=DIR diffs against an earlier run (README "Regression suites").
REGRESSION_OUT ?= renders/suites/regression
regression: build
	$(BUILD_DIR)/src/cli/autopath suite run suites/regression.yaml --jobs $(JOBS) --video failed \
	  --out $(REGRESSION_OUT) --junit $(REGRESSION_OUT)/junit.xml $(if $(BASELINE),--baseline $(BASELINE))

bench: build
	$(BUILD_DIR)/tests/bench/autopath_bench_plant
	$(BUILD_DIR)/tests/sim/autopath_bench_closed_loop
	$(BUILD_DIR)/tests/mpc/autopath_bench_mpc
	$(BUILD_DIR)/tests/render/autopath_bench_render

# `make demo` and `make test` from a clone of HEAD in a minimal Debian 12 root (root; scripts/check-fresh.sh).
check-fresh:
	@bash scripts/check-fresh.sh

clean:
	rm -rf build
