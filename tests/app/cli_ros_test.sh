#!/usr/bin/env bash
# ROS as a user runs it: export and --bag, run --ros and the window on --ros against a real
# roscore on a free loopback port, and record --ros.
# Usage: $0 ANCHORLAB MAKE_TEST_MODELS PYTHON3 SOURCE_DIR
set -u
anchorlab=$1 make_models=$2 python=$3 source_dir=$4
# shellcheck source=cli_support.sh
. "$(dirname "${BASH_SOURCE[0]}")/cli_support.sh"

# export and --bag: a scenario written as kinect2_bridge would publish it plays back exactly as
# the direct run does; bags that are not bags, or lack the topics, are one line.
"$anchorlab" export --scenario simple-occlusion --frames 45 --bag "$work/so.bag" >"$work/export.out" 2>&1
check "export exits 0" [ $? -eq 0 ]
check "export says what it wrote" contains "$work/export.out" "wrote 45 frames of builtin:simple-occlusion"
"$anchorlab" run --bag "$work/so.bag" --no-reasoning --report "$work/bag.json" >"$work/bag.out" 2>&1
check "run --bag exits 0" [ $? -eq 0 ]
check "bag report matches its schema" validate run-report.schema.json "$work/bag.json"
"$anchorlab" run --scenario simple-occlusion --no-reasoning --report "$work/direct.json" >/dev/null 2>&1
check "the bag gives the direct run's anchors, frame for frame" "$python" -c "
import json, sys
bag = json.load(open('$work/bag.json')); direct = json.load(open('$work/direct.json'))
assert bag['input']['kind'] == 'bag', bag['input']
b = bag['frames']; d = direct['frames'][:len(b)]
assert len(b) == 45, len(b)
decided = lambda f: [(p['anchor'], p['action']) for p in f['percepts']]
placed = lambda f: [(a['id'], [round(v, 6) for v in a['position']]) for a in f['anchors']]
sys.exit(0 if all(decided(x) == decided(y) and placed(x) == placed(y) for x, y in zip(b, d)) else 1)"
rm -f "$work/so.bag"
printf 'not a bag' >"$work/junk.bag"
"$anchorlab" run --bag "$work/junk.bag" --report "$work/junk_bag.json" >/dev/null 2>"$work/err"
check "junk bag: exit 1" [ $? -eq 1 ]
check "junk bag: one line naming it" sh -c "grep -qF '$work/junk.bag' '$work/err' && [ \$(wc -l <'$work/err') -eq 1 ]"
check "junk bag: no report" [ ! -e "$work/junk_bag.json" ]
"$anchorlab" export --scenario simple-occlusion --frames 1 --kinect2-base /other --bag "$work/other.bag" >/dev/null 2>&1
"$anchorlab" run --bag "$work/other.bag" >/dev/null 2>"$work/err"
check "bag without the topics: says what it holds" contains "$work/err" "it holds /other/qhd/camera_info"
"$anchorlab" run --bag "$work/other.bag" --resolution 4k >/dev/null 2>"$work/err"
check "bag with a bad resolution: says so" contains "$work/err" "expected sd, qhd or hd"

# --ros: live kinect2_bridge topics from a real roscore on a free loopback port, with
# `rosbag play` of an exported bag as the camera; the run ends after --ros-timeout quiet seconds.
# The player waits until every topic it plays has a subscriber (a fixed delay lost frames on a
# loaded machine) and stays after its last message (-k; on exit it drops clouds not yet sent)
# until stop_player.
play_bag() {  # play_bag BAG [--topics T...]: in the background, as $player_pid
  rosbag play -q -k --wait-for-subscribers -r 0.25 "$@" >/dev/null 2>&1 &
  player_pid=$!
}
stop_player() { kill -INT "$player_pid" 2>/dev/null; wait "$player_pid" 2>/dev/null; }
# How many nodes the master lists as publishing / subscribing TOPIC.
publishers_of() { rostopic info "$1" 2>/dev/null | sed -n '/^Publishers:/,/^Subscribers:/p' | grep -c '^ \* '; }
subscribers_of() { rostopic info "$1" 2>/dev/null | sed -n '/^Subscribers:/,$p' | grep -c '^ \* '; }
wait_until() {  # wait_until SECONDS COMMAND...: polls COMMAND until it succeeds, or fails after SECONDS
  local deadline=$((SECONDS + $1)); shift
  until "$@"; do [ "$SECONDS" -ge "$deadline" ] && return 1; sleep 0.2; done
}
port=$("$python" -c "import socket; s=socket.socket(); s.bind(('127.0.0.1', 0)); print(s.getsockname()[1])")
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOME="$work/ros" ROS_LOG_DIR="$work/ros"
"$anchorlab" export --scenario simple-occlusion --frames 6 --bag "$work/live.bag" >/dev/null 2>&1
setsid roscore -p "$port" >"$work/roscore.log" 2>&1 &
roscore_pid=$!
"$anchorlab" run --ros --ros-timeout 15 --no-reasoning --report "$work/live.json" >"$work/live.out" 2>&1 &
run_pid=$!
play_bag "$work/live.bag" --topics /kinect2/qhd/points /kinect2/qhd/image_color_rect \
  /kinect2/qhd/image_depth_rect /kinect2/qhd/camera_info
wait "$run_pid"
check "run --ros exits 0" [ $? -eq 0 ]
stop_player
check "run --ros report matches its schema" validate run-report.schema.json "$work/live.json"
check "run --ros anchored the live frames" "$python" -c "
import json, sys; r = json.load(open('$work/live.json'))
sys.exit(0 if r['input']['kind'] == 'ros' and len(r['frames']) >= 2 and r['summary']['anchors'] >= 2 else 1)"
# The window on live topics: it starts its own `anchorlab ros` node and monitors it; the
# screenshot and the exported anchors are of a live frame, and the node goes with the window.
"$anchorlab" export --scenario simple-occlusion --frames 30 --bag "$work/window.bag" >/dev/null 2>&1
QT_QPA_PLATFORM=offscreen timeout 300 "$anchorlab" --ros --no-reasoning --screenshot "$work/live.png" \
  --after 0.1 --export-anchors "$work/live-anchors.json" >"$work/window-ros.out" 2>&1 &
window_pid=$!
# The window itself is timeout's child; its node's namespace carries the window's PID.
window_app=
for _ in $(seq 50); do
  window_app=$(pgrep -P "$window_pid" -x anchorlab) && break
  sleep 0.2
done
# The window's monitor subscribes to the camera as well, and --wait-for-subscribers is content
# with it alone; the node, a process of its own, starts slower, so the bag waits until the node
# listens to the camera and the window to the node. Under a second build a node still lost
# messages (kCameraQueue in ros/anchorlab/ros/ros_topic_source.cpp): on 24 December 2026 it had
# only the sixth of six frames, whose stream time is then 0, before the screenshot's 0.1 s, and
# the window waited for ever (stamps never go back, so playing the bag again did not help). So
# this camera sends 30 frames, one second.
window_node_ready() {
  [ "$(subscribers_of /kinect2/qhd/points)" -ge 2 ] &&
    [ "$(publishers_of "/anchorlab_window_$window_app/snapshot")" -ge 1 ] &&
    [ "$(subscribers_of "/anchorlab_window_$window_app/snapshot")" -ge 1 ]
}
check "the window's node subscribes to the camera and the window to the node" wait_until 90 window_node_ready
play_bag "$work/window.bag" --topics /kinect2/qhd/points /kinect2/qhd/image_color_rect \
  /kinect2/qhd/image_depth_rect /kinect2/qhd/camera_info
wait "$window_pid"
window_code=$?
check "the window on --ros exits 0 after its screenshot" [ $window_code -eq 0 ]
[ $window_code -eq 0 ] || { echo "  the window (exit $window_code) said:"; sed 's/^/    /' "$work/window-ros.out"; }
stop_player
check "the window on --ros saved a PNG" [ -s "$work/live.png" ]
check "the window on --ros exported the live anchors" validate anchors.schema.json "$work/live-anchors.json"
# [/] keeps pgrep -f from matching the shell that runs it (its command line holds the pattern).
check "the window's node went with it" sh -c "[ -n '$window_app' ] && ! pgrep -f '[/]anchorlab_window_$window_app' >/dev/null"

# record --ros: the live topics (and /tf_static) to a bag that plays back with the frames
# recorded; Ctrl+C stops it and keeps what it wrote; a bag that cannot be written is one line
# naming it.
"$anchorlab" record --ros --frames 6 --ros-timeout 30 --out "$work/recorded.bag" >"$work/record_ros.out" 2>"$work/record_ros.err" &
record_pid=$!
play_bag "$work/live.bag"
wait "$record_pid"
check "record --ros exits 0" [ $? -eq 0 ]
stop_player
check "record --ros says what it recorded" contains "$work/record_ros.out" "recorded 6 frames, 25 messages to $work/recorded.bag: "
"$anchorlab" run --bag "$work/recorded.bag" --no-reasoning --report "$work/recorded.json" >/dev/null 2>&1
check "run --bag of the recorded bag: its 6 frames" "$python" -c "
import json, sys; r = json.load(open('$work/recorded.json'))
sys.exit(0 if r['input']['kind'] == 'bag' and len(r['frames']) == 6 else 1)"
"$anchorlab" record --ros --ros-timeout 30 --out "$work/interrupted.bag" >"$work/interrupted.out" 2>"$work/interrupted.err" &
record_pid=$!
play_bag "$work/live.bag"
for _ in $(seq 100); do grep -q "^anchorlab record: recording$" "$work/interrupted.err" && break; sleep 0.2; done
sleep 3
kill -INT "$record_pid"
wait "$record_pid"
check "record --ros stops on Ctrl+C with exit 0" [ $? -eq 0 ]
stop_player
check "record --ros on Ctrl+C says it stopped" contains "$work/interrupted.out" "ended: stopped"
check "record --ros on Ctrl+C leaves no .active file" [ ! -e "$work/interrupted.bag.active" ]
recorded=$(sed -n 's/^recorded \([0-9]*\) frames.*/\1/p' "$work/interrupted.out")
"$anchorlab" run --bag "$work/interrupted.bag" --no-reasoning --report "$work/interrupted.json" >/dev/null 2>&1
check "run --bag of the interrupted recording: the frames it recorded" "$python" -c "
import json, sys; r = json.load(open('$work/interrupted.json'))
sys.exit(0 if len(r['frames']) == int('${recorded:-0}') >= 1 else 1)"
"$anchorlab" record --ros --out "$work/no-such-dir/out.bag" >/dev/null 2>"$work/err"
check "record --ros to an unwritable bag: exit 1" [ $? -eq 1 ]
check "record --ros to an unwritable bag: one line naming it" sh -c "grep -qF '$work/no-such-dir/out.bag' '$work/err' && [ \$(wc -l <'$work/err') -eq 1 ]"
kill -INT -- -"$roscore_pid" 2>/dev/null; wait "$roscore_pid" 2>/dev/null
rm -f "$work/recorded.bag" "$work/interrupted.bag"
unset ROS_MASTER_URI ROS_IP ROS_HOME ROS_LOG_DIR
rm -f "$work/live.bag"


finish
