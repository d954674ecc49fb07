#!/usr/bin/env bash
# The soak (issue 18, README "Soak"): the shell game without end, generated games with fresh
# seeds, for MINUTES (default 60), in two set-ups side by side:
#   ros     roscore, `anchorlab ros` fed by anchorlab_soak_camera in real time (15 Hz qHD), and
#           a window in monitor mode attached (offscreen);
#   window  the window alone playing `--scenario games:SEED` (offscreen).
# Each process appends its figures once a minute (--stats: frames, skipped frames, per-stage
# times, resident memory, history size) to OUT/*.jsonl; plot.py draws them into OUT/soak.png and
# prints the verdict against the targets.
#
#   tests/soak/soak.sh [--minutes N] [--build DIR] [--out DIR] [--only ros|window]
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
minutes=60 build=$root/build out=$root/build/soak only=""
while [ $# -gt 0 ]; do
  case $1 in
    --minutes) minutes=$2; shift 2 ;;
    --build) build=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --only) only=$2; shift 2 ;;
    *) echo "soak.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
app=$build/app/anchorlab camera=$build/tests/soak/anchorlab_soak_camera
[ -x "$app" ] || { echo "soak.sh: $app is not built" >&2; exit 2; }
mkdir -p "$out" && rm -f "$out"/*.jsonl "$out"/*.log
export QT_QPA_PLATFORM=offscreen QT_QPA_OFFSCREEN_NO_GLX=1
pids=()
stop() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  for pid in "${pids[@]}"; do wait "$pid" 2>/dev/null; done
}
trap stop EXIT

if [ "$only" != window ]; then
  [ -x "$camera" ] || { echo "soak.sh: $camera is not built (needs ROS)" >&2; exit 2; }
  port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
  export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOSTNAME=127.0.0.1 ROS_LOG_DIR=$out/roslog
  roscore -p "$port" >"$out/roscore.log" 2>&1 & pids+=($!)
  until rostopic list >/dev/null 2>&1; do sleep 0.5; done
  "$app" ros --stats "$out/node.jsonl" >"$out/node.log" 2>&1 & pids+=($!)
  "$app" --monitor --stats "$out/monitor.jsonl" >"$out/monitor.log" 2>&1 & pids+=($!)
  # Seeds far from those the tracking figures are tuned on (1–30) and scored on (100001–100060).
  "$camera" --seed 500000 >"$out/camera.log" 2>&1 & pids+=($!)
fi
if [ "$only" != ros ]; then
  "$app" --scenario games:600000 --stats "$out/window.jsonl" >"$out/window.log" 2>&1 & pids+=($!)
fi
echo "soak.sh: running for $minutes minutes; figures in $out"
end=$(($(date +%s) + minutes * 60))
while [ "$(date +%s)" -lt "$end" ]; do
  for pid in "${pids[@]}"; do
    if ! kill -0 "$pid" 2>/dev/null; then
      echo "soak.sh: process $pid ended early; see the logs in $out" >&2
      exit 1
    fi
  done
  sleep 10
done
stop
trap - EXIT
for figures in "$out"/*.jsonl; do
  /usr/bin/python3 "$root/tests/app/validate_json.py" --jsonl \
    "$root/resources/schemas/run-stats.schema.json" "$figures" || exit 1
done
/usr/bin/python3 "$root/tests/soak/plot.py" "$out"
