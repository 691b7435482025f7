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
# The post-mission report: wall-clock seconds per hour of mission, on the newest run folder's bag
# (make run), else the test's mission excerpt; REPORT_BENCH_BAG picks another.
report_bag=${REPORT_BENCH_BAG:-$(ls -t runs/*/mission.bag 2>/dev/null | head -1)}
[ -n "$report_bag" ] || report_bag=src/endurance_mission/test/data/mission_excerpt.bag
if [ -f "$report_bag" ]; then
  echo "bench: report on $report_bag" >&2
  rm -rf "$out/report"
  start=$(date +%s.%N)
  if rosrun endurance_mission report --bag "$report_bag" --out "$out/report" > "$out/report.log" 2>&1; then
    end=$(date +%s.%N)
    python3 - "$start" "$end" "$out/report/summary.csv" <<'PY'
import csv, sys
start, end, path = float(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
s = {r["name"]: r["value"] for r in csv.DictReader(open(path))}
hours = float(s.get("duration") or s["nav_duration"]) / 3600.0
print("BENCH report_seconds_per_hour_of_mission %.1f s" % ((end - start) / hours))
PY
  else
    echo "bench: report failed (see $out/report.log)" >&2
    status=1
  fi
fi
for script in test/bench/*.sh test/endurance_system_tests/bench/*.sh; do
  [ -f "$script" ] || continue
  bash "$script" || status=1
done
exit $status
