#!/usr/bin/env bash
# The test run behind `make test`: catkin_lint on every package, every gtest/rostest/launch check that
# the packages register (catkin_make run_tests), a short bounded fuzz run of every protocol parser,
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

# 2. gtest, rostest and roslaunch file checks registered by the packages.
catkin_make -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"${JOBS:-2}" run_tests > build/run_tests.log 2>&1
rc=$?
if [ $rc -ne 0 ]; then
  echo "run_tests: catkin_make run_tests exited $rc (see build/run_tests.log)"
  tail -n 40 build/run_tests.log
fi

# 3. A short fuzz run of every parser (longer runs: `make fuzz`).
if [ -x src/endurance_driver/fuzz/run_fuzz.sh ]; then
  bash src/endurance_driver/fuzz/run_fuzz.sh "${FUZZ_TEST_SECONDS:-5}" "$PWD/build/fuzz_short" \
    > build/fuzz_short.log 2>&1 || echo "fuzz: run_fuzz.sh failed (see build/fuzz_short.log)"
  mkdir -p "$results/fuzz"
  cp build/fuzz_short/*.xml "$results/fuzz/" 2>/dev/null || true
fi

catkin_test_results --verbose "$results" > build/catkin_test_results.log 2>&1
grep -E "^(Summary|[^ ].*: [0-9]+ tests)" build/catkin_test_results.log | tail -n 3 || true
python3 scripts/junit_summary.py "$results"
