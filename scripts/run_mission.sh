#!/usr/bin/env bash
# `make run`: the default simulated profiling mission from deploy to docked, headless unless RVIZ=1.
# Writes a run folder (runs/<UTC time>/): the bag of the field topics, the exported profiles (CSV +
# CF NetCDF), the sonar map (map/: map.bt, map_bathymetry.asc/.png, map_points.csv), the launch log,
# summary.json and the post-mission report (report/report.html); prints its path. Ctrl-C ends the
# mission cleanly and keeps everything recorded so far. LAUNCH_ARGS passes further arguments to
# sim_mission.launch (e.g. "pace_camera_lag:=0.25").
set -u
cd "$(dirname "$0")/.."
source scripts/env.sh
# catkin's environment hooks read variables that may be unset (ROS_DISTRO on a fresh shell).
set +u; source devel/setup.bash; set -u
rviz=${RVIZ:-0}; case "$rviz" in 1|true|yes) rviz=true;; *) rviz=false;; esac
rtf=${RTF:-1.0}
mission=${MISSION:-config/missions/default.yaml}
[[ "$mission" = /* ]] || mission="$(pwd)/$mission"
run_dir=${RUN_DIR:-runs/$(date -u +%Y%m%dT%H%M%SZ)}
mkdir -p "$run_dir"
run_dir=$(cd "$run_dir" && pwd)
echo "run folder: $run_dir"
export ROS_LOG_DIR="$run_dir/logs"
port=${ROS_PORT:-11311}
export ROS_MASTER_URI=http://127.0.0.1:$port
setsid roslaunch -p "$port" launch/sim_mission.launch rviz:=$rviz rviz_config:="${VIEW:-mission_overview}" \
  real_time_factor:="$rtf" map_dir:="$run_dir/map" \
  mission_file:="$mission" ${LAUNCH_ARGS:-} > "$run_dir/launch.log" 2>&1 &
launch_pid=$!
stop() {
  [ -n "${bag_pid:-}" ] && kill -INT -- -"$bag_pid" 2>/dev/null
  [ -n "${bag_pid:-}" ] && wait "$bag_pid" 2>/dev/null
  kill -INT -- -"$launch_pid" 2>/dev/null
  for _ in $(seq 1 30); do kill -0 "$launch_pid" 2>/dev/null || break; sleep 0.5; done
  kill -KILL -- -"$launch_pid" 2>/dev/null
}
trap 'echo "interrupted: saving what was recorded"; interrupted=1' INT TERM
interrupted=0
until rostopic list >/dev/null 2>&1; do sleep 0.5; kill -0 "$launch_pid" 2>/dev/null || break; done
# The field profile of launch/record.launch: what re-parses and re-navigates the mission, and what
# the mission decided (one file: export_profiles and the report read mission.bag).
setsid roslaunch launch/record.launch profile:=field split_mb:=0 bag:="$run_dir/mission.bag" \
  > "$run_dir/record.log" 2>&1 &
bag_pid=$!
# INJECT (simulation, e.g. "dvl_bubbles:60:30"): a fault switched on at a time of the mission.
inject=(); for f in ${INJECT:-}; do inject+=(--inject "$f"); done
rosrun endurance_mission mission_monitor --summary "$run_dir/summary.json" --timeout 300 "${inject[@]}"
status=$?
# The sonar map's products (.bt, bathymetry grid and image, points) into the run folder.
timeout 60 rosservice call /mapping/save > "$run_dir/map_save.log" 2>&1 \
  && echo "map: $run_dir/map ($(ls "$run_dir/map" 2>/dev/null | wc -l) files)"
stop
trap - INT TERM
if ls "$run_dir"/mission.bag* >/dev/null 2>&1; then
  # (mission.bag.active: a recording that was not closed; the report reindexes a copy of it)
  bag=$(ls "$run_dir"/mission.bag "$run_dir"/mission.bag.active 2>/dev/null | head -1)
  rosrun endurance_sonde export_profiles --bag "$bag" --out "$run_dir/profiles" \
    > "$run_dir/export.log" 2>&1 && echo "profiles: $run_dir/profiles ($(ls "$run_dir/profiles" | wc -l) files)"
  # The post-mission report: report/report.html, its figures and numbers.csv.
  rosrun endurance_mission report --bag "$bag" --out "$run_dir/report" --map "$run_dir/map" \
    > "$run_dir/report.log" 2>&1
  tail -n 1 "$run_dir/report.log"
fi
echo "run folder: $run_dir"
exit $status
