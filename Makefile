# ENDURANCE autonomy stack: the two commands a newcomer needs are `make run` and `make test`.
# Every target first installs the Debian packages listed in debian-packages.txt (quiet when present).
SHELL := /bin/bash
ROOT := $(CURDIR)
JOBS ?= 2
RVIZ ?= 0
VIEW ?= mission_overview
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

# The default simulated profiling mission (launch/sim_mission.launch: the lake, its instruments,
# the drivers, the navigation filter, the controller, the profiler, docking and the mission
# executive flying config/missions/default.yaml), from deploy to docked. RVIZ=1 shows it live in
# rviz/mission_overview.rviz (VIEW picks another), RTF sets the real-time factor (0: as fast as
# the machine allows), MISSION another mission file, LAUNCH_ARGS further launch arguments. Writes
# and prints a run folder under runs/.
run: build
	@RVIZ=$(RVIZ) RTF=$(RTF) VIEW=$(VIEW) bash scripts/run_mission.sh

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
