# The two commands of the README: `make demo` and `make test`. Both install
# the Debian dependencies when missing, configure and build.
BUILD_DIR ?= build
JOBS ?= 2
BUILD_TYPE ?= Release

.PHONY: all deps configure build demo test test-stages test-main test-core test-asan test-tsan test-fuzz bench baselines states format clean

all: build

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

build: configure
	./scripts/timed-stage.sh "build ($(BUILD_DIR))" cmake --build $(BUILD_DIR) -j$(JOBS)

demo: build
	./mrnav demo --out demo-output

# The whole suite: the main ctest, then the sanitizer build of the core and
# VTK-level tests, then the ThreadSanitizer build of the multi-threaded
# tests, then the fuzz targets, one after the other (also under make -j).
# Each stage stops `make` on a failure or a finding.
test:
	@./scripts/timed-stage.sh "make test" $(MAKE) --no-print-directory test-stages

test-stages:
	@./scripts/timed-stage.sh "stage test-main" $(MAKE) --no-print-directory test-main
	@./scripts/timed-stage.sh "stage test-asan" $(MAKE) --no-print-directory test-asan
	@./scripts/timed-stage.sh "stage test-tsan" $(MAKE) --no-print-directory test-tsan
	@./scripts/timed-stage.sh "stage test-fuzz" $(MAKE) --no-print-directory test-fuzz
	@echo "==== test: main suite, sanitizers and fuzzing passed ===="

test-main: build
	@echo "==== test: main suite ($(BUILD_DIR)) ===="
	./scripts/timed-stage.sh "tests ($(BUILD_DIR))" ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

# AddressSanitizer + UBSan on the core (label core), navigator (label
# navigator) and VTK-level (label vtk) tests, in its own build folder, with leak detection. ParaView and VTK are
# not instrumented. verify_asan_link_order=0: the vtk tests preload the
# expat shim (uninstrumented), which then precedes the ASan runtime in the
# library list.
ASAN_BUILD_DIR ?= build-asan
SANITIZER_ENV = \
  ASAN_OPTIONS=detect_leaks=1:verify_asan_link_order=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

test-asan: deps
	@echo "==== test: AddressSanitizer + UBSan, core and vtk tests ($(ASAN_BUILD_DIR)) ===="
	cmake -S . -B $(ASAN_BUILD_DIR) -DMRNAV_SANITIZE=ON -DMRNAV_BUILD_BENCHMARKS=OFF \
	  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1"
	$(SANITIZER_ENV) ./scripts/timed-stage.sh "build ($(ASAN_BUILD_DIR))" cmake --build $(ASAN_BUILD_DIR) -j$(JOBS) --target mrnav_sanitized_tests
	$(SANITIZER_ENV) ./scripts/timed-stage.sh "tests ($(ASAN_BUILD_DIR))" ctest --test-dir $(ASAN_BUILD_DIR) --output-on-failure -j$(JOBS) -L 'core|vtk|navigator'

# ThreadSanitizer on the tests labelled threads (the core tests listed in
# mrnav_threaded_core_tests in tests/core/CMakeLists.txt, and tests/navigator's
# so labelled), in its own build folder without the plugin. A race report
# fails its test (halt_on_error). The build runs the test programs too
# (gtest_discover_tests), hence the options there. --no-tests=error: a label
# that matches nothing would pass as "No tests were found".
TSAN_BUILD_DIR ?= build-tsan
TSAN_ENV = TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1

test-tsan: deps
	@echo "==== test: ThreadSanitizer, threads tests ($(TSAN_BUILD_DIR)) ===="
	cmake -S . -B $(TSAN_BUILD_DIR) -DMRNAV_TSAN=ON -DMRNAV_BUILD_PLUGIN=OFF -DMRNAV_BUILD_BENCHMARKS=OFF \
	  -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g1"
	$(TSAN_ENV) ./scripts/timed-stage.sh "build ($(TSAN_BUILD_DIR))" cmake --build $(TSAN_BUILD_DIR) -j$(JOBS) --target mrnav_tsan_tests
	$(TSAN_ENV) ./scripts/timed-stage.sh "tests ($(TSAN_BUILD_DIR))" ctest --test-dir $(TSAN_BUILD_DIR) --output-on-failure --no-tests=error -j$(JOBS) -L threads

# libFuzzer targets (tests/fuzz) in their own clang build of the core: each
# one's corpus is run once (ctest, label fuzz), then each is fuzzed for
# FUZZ_SECONDS, JOBS targets at a time (scripts/run-fuzz.sh). A crash, a
# sanitizer report, a broken invariant or a hang (over 10 s on one input)
# fails the stage once every target has run; the input is left in
# $(FUZZ_BUILD_DIR)/artifacts/.
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_SECONDS ?= 45
FUZZ_ENV = \
  ASAN_OPTIONS=abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1

test-fuzz: deps
	@echo "==== test: fuzz targets ($(FUZZ_BUILD_DIR), $(FUZZ_SECONDS) s each) ===="
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD_DIR) -DMRNAV_FUZZ=ON -DMRNAV_BUILD_PLUGIN=OFF \
	  -DMRNAV_BUILD_BENCHMARKS=OFF -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O2 -g1"
	./scripts/timed-stage.sh "build ($(FUZZ_BUILD_DIR))" cmake --build $(FUZZ_BUILD_DIR) -j$(JOBS) --target mrnav_fuzz_targets
	$(FUZZ_ENV) ./scripts/timed-stage.sh "corpus runs ($(FUZZ_BUILD_DIR))" ctest --test-dir $(FUZZ_BUILD_DIR) --output-on-failure -L fuzz
	$(FUZZ_ENV) ./scripts/timed-stage.sh "fuzzing ($(FUZZ_BUILD_DIR))" ./scripts/run-fuzz.sh $(FUZZ_BUILD_DIR) $(FUZZ_SECONDS) $(JOBS)

# After an intended change of the pictures: rewrite tests/baselines/*.png
# from this machine's renders (then look at each one before committing).
baselines: build
	MRNAV_UPDATE_BASELINES=1 ctest --test-dir $(BUILD_DIR) --output-on-failure -L 'render|states'

# Rewrite states/*.pvsm (plan-aorta needs ../shared/data).
states: build
	./mrnav exec --render states/make_states.py

# The VTK-free core alone: no ParaView needed.
test-core: deps
	cmake -S . -B $(BUILD_DIR)-core -DMRNAV_BUILD_PLUGIN=OFF -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)
	cmake --build $(BUILD_DIR)-core -j$(JOBS)
	ctest --test-dir $(BUILD_DIR)-core --output-on-failure -L core

bench: build
	@for b in $(BUILD_DIR)/bin/bench_*; do echo "== $$b"; $$b; done

format:
	git ls-files '*.h' '*.cxx' '*.cpp' '*.c' | xargs clang-format -i

clean:
	rm -rf $(BUILD_DIR) $(BUILD_DIR)-core $(ASAN_BUILD_DIR) $(TSAN_BUILD_DIR) $(FUZZ_BUILD_DIR) demo-output
