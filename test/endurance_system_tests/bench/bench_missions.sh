#!/usr/bin/env bash
# Whole missions through `make run`'s path (scripts/run_mission.sh: the simulated lake, every driver
# over its real transport, the navigation filter, the controller behind the watchdog, the profiler,
# docking and the executive), headless:
#   - MISSIONS (default 10) randomised profiling missions of 2-4 points within 60 m of the hole
#     (bench seeds from 5000; the simulator has no water currents to randomise), asked for RTF 4
#     with the lake paced by the upward camera (0.25 s, as the mission tests; ~3.5 x here), each with
#     a DVL-bubble fault switched on for 30 s at a random time of its first transit;
#     BENCH mission_success_pct (DONE with every point cast), mission_return_error_m (navigation
#     against the simulator's truth when the ascent's search starts; mean and worst),
#     mission_minutes (simulated, mean);
#   - BENCH sim_realtime_factor: the default mission at RTF=0 (as fast as the machine allows) for
#     RTF_WALL seconds of wall clock (default 120), simulated time / wall time.
cd "$(dirname "$0")/../../.."
source scripts/env.sh
source devel/setup.bash
set -u  # after the ROS setup scripts, which read unset variables
missions=${MISSIONS:-10}
out=build/bench/missions
rm -rf "$out"; mkdir -p "$out"
ok=0; n=0; errors=(); minutes=()
for i in $(seq 0 $((missions - 1))); do
  seed=$((5000 + i))
  file="$out/mission_$seed.yaml"
  /usr/bin/python3 - "$seed" "$file" <<'PY'
import math, random, sys
rng = random.Random(int(sys.argv[1]))
n = rng.randint(2, 4)
pts = []
while len(pts) < n:
    r, a = rng.uniform(20.0, 60.0), rng.uniform(-math.pi, math.pi)
    p = (round(r * math.cos(a), 1), round(r * math.sin(a), 1))
    if all(math.hypot(p[0] - q[0], p[1] - q[1]) > 15.0 for q in pts):
        pts.append(p)
with open(sys.argv[2], "w") as f:
    f.write("name: bench_%s\ntransit: {depth: %.1f, speed: %.2f}\n" % (
        sys.argv[1], rng.uniform(4.5, 8.0), rng.uniform(0.3, 0.45)))
    f.write("cast: {target_height: 1.0, bottom_images: true, bin_size: 0.1}\npoints:\n")
    for p in pts:
        f.write("  - {x: %.1f, y: %.1f}\n" % p)
PY
  start=$(date +%s)
  RUN_DIR="$out/run_$seed" MISSION="$PWD/$file" RTF=${BENCH_RTF:-4} ROS_PORT=$((11500 + i % 50)) \
    LAUNCH_ARGS="pace_camera_lag:=${BENCH_PACE_CAMERA_LAG:-0.25}" \
    INJECT="dvl_bubbles:$((30 + seed % 60)):30" bash scripts/run_mission.sh > "$out/run_$seed.log" 2>&1
  summary="$out/run_$seed/summary.json"
  n=$((n + 1))
  if [ -f "$summary" ]; then
    read -r state casts points err mins < <(/usr/bin/python3 -c "
import json; s = json.load(open('$summary'))
e = s.get('nav_error_at_return_m'); print(s['state'], s.get('casts', 0), s.get('points', 0),
  'nan' if e is None else e, s.get('duration_s', 0) / 60.0)")
    [ "$state" = DONE ] && [ "$casts" = "$points" ] && ok=$((ok + 1))
    [ "$err" != nan ] && errors+=("$err")
    minutes+=("$mins")
    echo "bench_missions: seed $seed: $state, $casts/$points casts, return error $err m, $mins min, $(( $(date +%s) - start )) s wall" >&2
  else
    echo "bench_missions: seed $seed: no summary (see $out/run_$seed.log)" >&2
  fi
done
/usr/bin/python3 - "$ok" "$n" "${errors[*]:-}" "${minutes[*]:-}" <<'PY'
import sys
ok, n = int(sys.argv[1]), int(sys.argv[2])
errors = [float(x) for x in sys.argv[3].split()] if sys.argv[3] else []
minutes = [float(x) for x in sys.argv[4].split()] if sys.argv[4] else []
print("BENCH mission_success_pct %.1f %%" % (100.0 * ok / n if n else 0.0))
print("BENCH mission_runs %d count" % n)
if errors:
    print("BENCH mission_return_error_m %.2f m" % (sum(errors) / len(errors)))
    print("BENCH mission_return_error_max_m %.2f m" % max(errors))
if minutes:
    print("BENCH mission_minutes %.1f min" % (sum(minutes) / len(minutes)))
PY
# The real-time factor the whole stack reaches when the simulation is not paced.
wall=${RTF_WALL:-120}
export ROS_MASTER_URI=http://127.0.0.1:11599
setsid roslaunch -p 11599 launch/sim_mission.launch real_time_factor:=0 > "$out/rtf0.log" 2>&1 &
pid=$!
until rostopic list > /dev/null 2>&1; do sleep 0.5; done
t0=$(date +%s.%N)
s0=$(timeout 20 rostopic echo -n1 /clock/clock/secs 2>/dev/null | head -1)
sleep "$wall"
s1=$(timeout 20 rostopic echo -n1 /clock/clock/secs 2>/dev/null | head -1)
t1=$(date +%s.%N)
kill -INT -- -"$pid" 2>/dev/null; sleep 5; kill -KILL -- -"$pid" 2>/dev/null
/usr/bin/python3 -c "print('BENCH sim_realtime_factor %.2f x' % ((${s1:-0} - ${s0:-0}) / ($t1 - $t0)))"
