#!/usr/bin/env bash
# Reproduces docs/images/rviz.png: sim_ife.launch on office_small with rviz:=true under
# Xvfb (software OpenGL), a screenshot of the rviz window once PLACARDS placards are
# registered and the detector sees one (the map, frontiers, plan, camera image with
# detections, semantic markers).
#   bash tools/rviz_screenshot.sh [OUT.png]      (PLACARDS=4, RTF=1.0 by default)
# Needs the Debian packages rviz xvfb xauth imagemagick xdotool (tools/setup.sh installs them).
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="$(realpath -m "${1:-docs/images/rviz.png}")"
PLACARDS="${PLACARDS:-4}"
RTF="${RTF:-1.0}"
PORT="${PORT:-11499}"
TMP="$(mktemp -d)"
set +u; source .ws/devel/setup.bash; set -u
export OMP_NUM_THREADS=1 ROS_MASTER_URI="http://localhost:$PORT" ROS_HOME="$TMP/ros" PORT RTF TMP OUT PLACARDS
export LIBGL_ALWAYS_SOFTWARE=1
mkdir -p "$(dirname "$OUT")"

# shellcheck disable=SC2016
xvfb-run -a -s "-screen 0 1600x1000x24" bash -c '
  set -euo pipefail
  roslaunch -p "$PORT" placard_discovery sim_ife.launch world:=office_small rviz:=true \
      real_time_factor:="$RTF" camera_rate:=5 evaluator_required:=false out:="$TMP/run" \
      > "$TMP/launch.log" 2>&1 &
  launch=$!
  trap "kill -INT $launch 2>/dev/null; wait $launch 2>/dev/null || true" EXIT
  # wait for PLACARDS registered placards (at most 10 min)
  python3 - "$PLACARDS" <<"EOF"
import sys, rospy
from placard_discovery.msg import PlacardArray
rospy.init_node("rviz_screenshot_wait", anonymous=True)
n = int(sys.argv[1])
while not rospy.is_shutdown():
    try:
        msg = rospy.wait_for_message("/placards", PlacardArray, timeout=600)
    except rospy.ROSException:
        sys.exit("no placards in 10 min")
    print("placards:", [p.text for p in msg.placards], flush=True)
    if len(msg.placards) >= n:
        break
EOF
  # then a frame with a detection, so that the camera panel shows a box
  timeout 120 python3 - <<"EOF" || true
import rospy
from placard_discovery.msg import PlacardDetectionArray
rospy.init_node("rviz_screenshot_wait_detection", anonymous=True)
while not rospy.is_shutdown():
    if rospy.wait_for_message("/placards/detections", PlacardDetectionArray, timeout=120).detections:
        break
EOF
  sleep 0.5   # let rviz draw it
  win=$(xdotool search --onlyvisible --name "RViz" | head -n 1)
  import -window "${win:-root}" "$TMP/rviz_full.png"
  convert "$TMP/rviz_full.png" -resize "1400x1400>" -colors 256 PNG8:"$OUT"
'
ls -l "$OUT"
echo "launch log: $TMP/launch.log"
