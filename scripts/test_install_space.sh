#!/usr/bin/env bash
# Installs the workspace (catkin_make install into ./install) and brings the simulated lake up
# from the install space alone: `roslaunch endurance_mission sim.launch` with install/setup.bash
# sourced, checked by test/endurance_system_tests/scripts/check_install_space.py, which writes
# the JUnit XML given as $1. Run by scripts/run_tests.sh after the catkin tests (the simulator's
# instruments use fixed 127.0.0.1 ports, so no other simulated lake may run at the same time).
set -o pipefail
out=$(realpath -m "$1")  # absolute: the launch below runs from /tmp
cd "$(dirname "$0")/.."
source scripts/env.sh
log=build/install_space.log
if ! make -C build install -j"${JOBS:-2}" > "$log" 2>&1; then
  python3 scripts/junit_fail.py "$out" install_space catkin_make_install "$log"
  exit 1
fi
checker=$PWD/test/endurance_system_tests/scripts/check_install_space.py
(
  # A shell that knows only the install space (no devel, no source tree on the package path).
  unset ROS_PACKAGE_PATH CMAKE_PREFIX_PATH LD_LIBRARY_PATH PYTHONPATH PKG_CONFIG_PATH
  source install/setup.bash
  export ENDURANCE_INSTALL_SPACE=$PWD/install
  export ROS_MASTER_URI=http://127.0.0.1:11391
  cd /tmp
  # A session of its own, so that the whole launch (roslaunch and every node it started) is
  # ended together: a background job of a non-interactive shell ignores SIGINT, and a SIGKILL of
  # roslaunch alone would leave its nodes running on the instruments' ports.
  setsid roslaunch -p 11391 endurance_mission sim.launch docking:=false real_time_factor:=2 \
    > "$OLDPWD/build/install_space_roslaunch.log" 2>&1 &
  launch=$!
  python3 "$checker" "$out" >> "$OLDPWD/$log" 2>&1
  rc=$?
  kill -TERM -- -$launch 2>/dev/null
  for _ in $(seq 1 30); do kill -0 -- -$launch 2>/dev/null || break; sleep 1; done
  kill -KILL -- -$launch 2>/dev/null
  wait $launch 2>/dev/null
  exit $rc
)
