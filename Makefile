# nspg: one-command set-up, build, demo and tests.
#   make demo            install what is missing, build, run the default scenario
#   make test            install what is missing, build, run the test suite
#   make test-sanitize   the same tests under AddressSanitizer + UBSan
#   make bench           build and run the benchmarks
#   make experiments     the paper's experiments (docs/benchmarks.md)
JOBS ?= $(shell nproc)
BUILD ?= build
BUILD_TYPE ?= Release
VENV := .venv
CMEEL_PREFIX = $(shell $(VENV)/bin/cmeel cmake)

.PHONY: all deps venv configure build demo test test-sanitize bench experiments format format-check clean viewer-deps

all: build

deps:
	@scripts/install-system-deps.sh

venv: deps
	@scripts/setup-venv.sh

configure: venv
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) \
	  -DCMAKE_PREFIX_PATH="$(CMEEL_PREFIX)" $(CMAKE_ARGS) > $(BUILD).configure.log || \
	  { cat $(BUILD).configure.log; exit 1; }

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The main job on the shipped default scenario: CENTAURO rolling through the 0.7 m corridor.
DEMO_SCENARIO ?= scenarios/centauro_corridor.yaml
DEMO_OUT ?= $(BUILD)/demo
demo: build
	$(BUILD)/nspg run $(DEMO_SCENARIO) --out $(DEMO_OUT)

# The viewer's npm packages (three.js, esbuild, playwright-core), exactly as locked.
viewer-deps: deps viewer/node_modules/.stamp

viewer/node_modules/.stamp: viewer/package.json viewer/package-lock.json | deps
	cd viewer && npm ci --no-audit --no-fund
	@touch $@

# ctest's skips are reported, and fail the suite unless tests/allowed_skips.txt allows them.
test: build viewer-deps
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) --output-junit ctest-junit.xml
	@tests/check_skips.py $(BUILD)/ctest-junit.xml release

# LeakSanitizer suppressions: leaks inside third-party libraries (see tests/lsan.supp).
test-sanitize: viewer-deps
	@$(MAKE) --no-print-directory build BUILD=build-sanitize BUILD_TYPE=RelWithDebInfo \
	  CMAKE_ARGS="-DNSPG_SANITIZE=ON -DNSPG_BUILD_BENCHMARKS=OFF -DNSPG_TEST_CACHE_DIR=$(CURDIR)/$(BUILD)/test-cache"
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest --test-dir build-sanitize --output-on-failure -j $(JOBS) --output-junit ctest-junit.xml
	@tests/check_skips.py build-sanitize/ctest-junit.xml sanitize

# The Google Benchmark programs, then the programs that print tables (bench_experiments is
# `make experiments`).
BENCH_TABLES = bench_run bench_batch bench_interrupt bench_hard bench_plan bench_robots bench_transitions
bench: build
	@for b in $(BUILD)/bench/bench_*; do \
	  case " $(BENCH_TABLES) bench_experiments " in *" $$(basename $$b) "*) continue;; esac; \
	  echo "== $$b"; $$b --benchmark_min_time=0.2 || exit 1; done
	@for t in $(BENCH_TABLES); do echo "== $(BUILD)/bench/$$t"; $(BUILD)/bench/$$t || exit 1; done

# The paper's experiments (§6, Tables 2-4) on the shipped scenarios: about an hour.
experiments: build
	$(BUILD)/bench/bench_experiments --seeds 10

format:
	@find include src apps tests bench python -name '*.hpp' -o -name '*.cpp' | xargs clang-format -i

format-check:
	@find include src apps tests bench python -name '*.hpp' -o -name '*.cpp' | xargs clang-format --dry-run --Werror

clean:
	rm -rf build build-sanitize build.configure.log build-sanitize.configure.log
