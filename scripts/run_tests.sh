#!/usr/bin/env bash
# The test run behind `make test`: catkin_lint on every package, every gtest/rostest/launch check that
# the packages register (catkin_make run_tests), the simulated lake launched from the install space,
# a short bounded fuzz run of every protocol parser,
# then one summary line `N passed, M failed` counted from the JUnit XML of all of them.
set -o pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
source devel/setup.bash
results=build/test_results
rm -rf "$results"
mkdir -p "$results/catkin_lint"

# 1. catkin_lint, one JUnit test case per package.
python3 scripts/lint_junit.py "$results/catkin_lint/catkin_lint.xml" src/*/

# 2. gtest, rostest and roslaunch file checks registered by the packages. `-k` keeps going past a
#    test target that fails to build; such a failure is counted as a failed test case below. The
#    test executables build in parallel; the tests then run one at a time, because the system
#    tests serve the simulated instruments on fixed 127.0.0.1 ports (as the vehicle's devices are).
make -C build -k -j"${JOBS:-2}" tests > build/run_tests.log 2>&1
brc=$?
make -C build -k -j1 run_tests >> build/run_tests.log 2>&1
rc=$?
[ $rc -eq 0 ] && rc=$brc
if [ $rc -ne 0 ]; then
  echo "run_tests: make run_tests exited $rc (see build/run_tests.log)"
  grep -E "error:|Error [0-9]" build/run_tests.log | head -n 20
  mkdir -p "$results/build"
  python3 scripts/junit_fail.py "$results/build/run_tests_build.xml" run_tests_build \
    test_targets_build build/run_tests.log
fi

# 3. The simulated lake from the install space (catkin_make install; roslaunch endurance_mission).
mkdir -p "$results/install_space"
if ! bash scripts/test_install_space.sh "$results/install_space/install_space.xml"; then
  echo "install_space: failed (see build/install_space.log, build/install_space_roslaunch.log)"
  # A run that broke before writing its report still counts, as a failed case.
  [ -s "$results/install_space/install_space.xml" ] ||
    python3 scripts/junit_fail.py "$results/install_space/install_space.xml" install_space \
      install_space build/install_space.log
fi

# 4. A short fuzz run of every parser (longer runs: `make fuzz`).
if [ -x src/endurance_driver/fuzz/run_fuzz.sh ]; then
  bash src/endurance_driver/fuzz/run_fuzz.sh "${FUZZ_TEST_SECONDS:-5}" "$PWD/build/fuzz_short" \
    > build/fuzz_short.log 2>&1
  frc=$?
  mkdir -p "$results/fuzz"
  if [ $frc -ne 0 ]; then
    echo "fuzz: run_fuzz.sh exited $frc (see build/fuzz_short.log)"
    python3 scripts/junit_fail.py "$results/fuzz/run_fuzz.xml" fuzz run_fuzz build/fuzz_short.log
  fi
  cp build/fuzz_short/*.xml "$results/fuzz/" 2>/dev/null || true
fi

catkin_test_results --verbose "$results" > build/catkin_test_results.log 2>&1
grep -E "^(Summary|[^ ].*: [0-9]+ tests)" build/catkin_test_results.log | tail -n 3 || true
python3 scripts/junit_summary.py "$results"
