# The two commands of the README: `make demo` and `make test`. Both install
# the Debian dependencies when missing, configure and build.
BUILD_DIR ?= build
JOBS ?= 2
BUILD_TYPE ?= Release

.PHONY: all deps configure build demo test test-core bench baselines states format clean

all: build

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

demo: build
	./mrnav demo --out demo-output

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j$(JOBS)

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
	rm -rf $(BUILD_DIR) $(BUILD_DIR)-core demo-output
