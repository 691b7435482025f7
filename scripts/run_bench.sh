#!/usr/bin/env bash
# `make bench`: runs every bench_* executable the packages build and the scenario benchmarks under
# test/bench/, and prints each figure on its own line `BENCH <name> <value> <unit>`.
set -o pipefail
cd "$(dirname "$0")/.."
source scripts/env.sh
source devel/setup.bash
out=build/bench
mkdir -p "$out"
status=0
# Frames for the docking detector benchmark come from the simulator's camera renderer: the harder
# camera (config/sim_camera_hard.yaml) on the wandering ascents, render seed 2 (the bench seed;
# the tracker was tuned on seed 1, never on 2).
if [ -x devel/lib/endurance_sim/render_frames ]; then
  export ENDURANCE_DOCK_FRAMES="$PWD/$out/dock_frames"
  rm -rf "$ENDURANCE_DOCK_FRAMES"
  devel/lib/endurance_sim/render_frames --out "$ENDURANCE_DOCK_FRAMES" --ascents 12 --rate 0 \
    --duration 10 --seed 2 --scene config/sim_camera_hard.yaml --path wander \
    > "$out/render_frames.log" 2>&1 \
    || echo "bench: render_frames failed (see $out/render_frames.log)" >&2
fi
for exe in devel/lib/*/bench_*; do
  [ -x "$exe" ] || continue
  name=$(basename "$exe")
  echo "bench: $exe" >&2
  if ! "$exe" > "$out/$name.log" 2> "$out/$name.err"; then
    echo "bench: $name failed (see $out/$name.err)" >&2
    status=1
  fi
  grep -E '^BENCH ' "$out/$name.log" || true
done
# The benchmarks the READMEs' figures come from: a missing one is a failure, not a silent skip.
for exe in devel/lib/endurance_dock/bench_dock devel/lib/endurance_system_tests/bench_dock_dynamics \
  devel/lib/endurance_system_tests/bench_nav_missions devel/lib/endurance_mapping/bench_octomap_insert; do
  [ -x "$exe" ] || { echo "bench: $exe was not built" >&2; status=1; }
done
for script in test/bench/*.sh test/endurance_system_tests/bench/*.sh; do
  [ -f "$script" ] || continue
  bash "$script" || status=1
done
exit $status
