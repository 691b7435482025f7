#!/usr/bin/env bash
# Builds the workspace with catkin_make. On a fresh build directory catkin records the PYTHONPATH of
# the configuring shell in devel/setup_cached.sh; Python rostests need the workspace's own message
# modules on it, so a fresh configure is repeated once with devel/setup.bash sourced.
set -o pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
jobs=${JOBS:-2}
# Packages build with -Wall -Wextra -Werror. GCC 12 at -O2/-O3 reports false 'maybe-uninitialized'
# warnings inside Eigen's vectorised expression templates; they stay visible as warnings.
args=(-DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON
      -DCATKIN_WHITELIST_PACKAGES= -DCATKIN_BLACKLIST_PACKAGES=
      "-DCMAKE_CXX_FLAGS=-Wno-error=maybe-uninitialized")
fresh=0
[ -f build/CMakeCache.txt ] && [ -f devel/setup.bash ] || fresh=1
[ -f devel/setup.bash ] && source devel/setup.bash
if ! catkin_make "${args[@]}" -j"$jobs" > build.log 2>&1; then
  tail -n 60 build.log
  echo "build failed: see build.log"
  exit 1
fi
if [ $fresh -eq 1 ]; then
  source devel/setup.bash
  if ! catkin_make --force-cmake "${args[@]}" -j"$jobs" >> build.log 2>&1; then
    tail -n 60 build.log
    echo "build failed: see build.log"
    exit 1
  fi
fi
echo "build: ok (log in build.log)"
