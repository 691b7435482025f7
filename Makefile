# ENDURANCE autonomy stack: the two commands a newcomer needs are `make run` and `make test`.
# Every target first installs the Debian packages listed in debian-packages.txt (quiet when present).
SHELL := /bin/bash
ROOT := $(CURDIR)
JOBS ?= 2
RVIZ ?= 0
VIEW ?= overview
RTF ?= 1.0
FUZZ_SECONDS ?= 60

.PHONY: all deps build test run bench fuzz format lint clean

all: build

deps:
	@bash scripts/deps.sh

build: deps
	@JOBS=$(JOBS) bash scripts/build.sh

# Lint, unit tests (gtest), node tests (rostest), launch-file checks, a short fuzz run and the
# system tests; ends with one line `N passed, M failed`.
test: build
	@bash scripts/run_tests.sh

# The default simulated mission (launch/sim.launch): the lake, its instruments, the drivers, the
# navigation filter, the controller and docking. RVIZ=1 opens rviz on VIEW (overview,
# melt_hole_approach or profiling); RTF sets the real-time factor.
run: build
	@source scripts/env.sh && source devel/setup.bash && \
	  roslaunch launch/sim.launch rviz:=$(if $(filter 1 true yes,$(RVIZ)),true,false) rviz_config:=$(VIEW) real_time_factor:=$(RTF)

# Benchmarks: every figure on its own line as `BENCH <name> <value> <unit>`. Never part of `make test`.
bench: build
	@bash scripts/run_bench.sh

# Longer libFuzzer runs of every protocol parser (FUZZ_SECONDS each).
fuzz: deps
	@bash src/endurance_driver/fuzz/run_fuzz.sh $(FUZZ_SECONDS) $(ROOT)/build/fuzz

format:
	@find src -name '*.h' -o -name '*.cpp' | xargs clang-format -i

# catkin_lint on every package, and the arrow rule of docs/ARCHITECTURE.md: only
# endurance_system_tests may depend on endurance_sim.
lint: deps
	@source scripts/env.sh && for p in src/*/; do catkin_lint -W2 --strict $$p || exit 1; done
	@status=0; for f in src/*/package.xml; do \
	  pkg=$$(basename $$(dirname $$f)); \
	  [ "$$pkg" = endurance_system_tests ] && continue; \
	  if grep -Eq '<([a-z_]+_)?depend>[[:space:]]*endurance_sim[[:space:]]*</' $$f; then \
	    echo "lint: $$pkg depends on endurance_sim (only endurance_system_tests may)"; status=1; \
	  fi; \
	done; exit $$status

clean:
	rm -rf build devel build.log
