#!/usr/bin/env bash
# Set up everything placard_discovery needs on a fresh Debian 12 machine, then build the
# catkin workspace at .ws/. Idempotent: a second run checks, finds nothing to do, and
# only re-runs catkin_make (seconds).
#
#   tools/setup.sh            Debian packages, .venv, build
#   tools/setup.sh --no-build packages and .venv only
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
VENV="$ROOT/.venv"
WS="$ROOT/.ws"
log() { printf '[setup] %s\n' "$*"; }

# --- 1. Debian packages (ROS from Debian's own ros-* packages; no setup.bash to source)
DEB_PACKAGES=(
  build-essential cmake pkg-config python3-dev python3-venv python3-pip
  ros-core-dev catkin python3-catkin-pkg ros-message-generation ros-message-runtime
  python3-rospy python3-rostest librostest-dev python3-roslaunch rosbash python3-rosunit
  python3-rospkg python3-rosgraph python3-rosservice python3-rostopic python3-rosnode
  libtf2-ros-dev python3-tf2-ros python3-tf2-geometry-msgs python3-message-filters python3-rosgraph-msgs
  libactionlib-dev python3-actionlib python3-rosbag python3-tf2-msgs
  libmove-base-msgs-dev python3-move-base-msgs ros-move-base-msgs
  libmap-msgs-dev python3-map-msgs ros-map-msgs python3-std-srvs ros-std-srvs
  libnav-msgs-dev python3-nav-msgs ros-nav-msgs libsensor-msgs-dev python3-sensor-msgs ros-sensor-msgs
  libgeometry-msgs-dev python3-geometry-msgs ros-geometry-msgs
  libvisualization-msgs-dev python3-visualization-msgs ros-visualization-msgs
  libstd-msgs-dev python3-std-msgs ros-std-msgs libactionlib-msgs-dev python3-actionlib-msgs
  python3-cv-bridge libcv-bridge-dev libopencv-dev python3-opencv libeigen3-dev
  pybind11-dev liboctomap-dev libgtest-dev googletest
  tesseract-ocr tesseract-ocr-eng
  libegl1 libegl-mesa0 libgl1-mesa-dri libgles2 libglvnd0
  python3-numpy python3-scipy python3-yaml python3-pytest python3-matplotlib python3-pil python3-tqdm
  rviz xvfb xauth imagemagick xdotool
)
missing=()
while read -r pkg status; do
  [ "$status" = "installed" ] || missing+=("$pkg")
done < <(dpkg-query -W -f='${Package} ${db:Status-Status}\n' "${DEB_PACKAGES[@]}" 2>/dev/null || true)
# dpkg-query prints nothing for packages it has never heard of
for pkg in "${DEB_PACKAGES[@]}"; do
  dpkg-query -W -f='${db:Status-Status}' "$pkg" 2>/dev/null | grep -qx installed || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  mapfile -t missing < <(printf '%s\n' "${missing[@]}" | sort -u)
  log "installing ${#missing[@]} Debian packages: ${missing[*]}"
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  log "Debian packages: all present"
fi

# --- 2. The virtual environment for PyPI packages, from Debian's Python (not pyenv's)
# requirements-ray.txt: Ray, for `evaluate --backend ray` only (the package runs without it;
# PLACARD_DISCOVERY_NO_RAY=1 skips it)
RAY_REQ=requirements-ray.txt
[ "${PLACARD_DISCOVERY_NO_RAY:-0}" = "1" ] && RAY_REQ=/dev/null
stamp_of() { cat requirements.txt requirements-nodeps.txt constraints.txt "$RAY_REQ" | sha256sum | cut -d' ' -f1; }
if [ ! -x "$VENV/bin/python3" ]; then
  log "creating $VENV from /usr/bin/python3 --system-site-packages"
  /usr/bin/python3 -m venv --system-site-packages "$VENV"
fi
if [ "$(cat "$VENV/.requirements.sha256" 2>/dev/null)" != "$(stamp_of)" ]; then
  log "installing PyPI packages (requirements.txt, constraints.txt keeps Debian's numpy and cv2)"
  "$VENV/bin/pip" install -q --disable-pip-version-check -r requirements.txt -c constraints.txt
  "$VENV/bin/pip" install -q --disable-pip-version-check --no-deps -r requirements-nodeps.txt
  [ "$RAY_REQ" = /dev/null ] || "$VENV/bin/pip" install -q --disable-pip-version-check -r "$RAY_REQ" -c constraints.txt
  stamp_of > "$VENV/.requirements.sha256"
else
  log "virtual environment: up to date"
fi
"$VENV/bin/python3" -c "import numpy, cv2, rospy, onnxruntime, rapidocr_onnxruntime; assert numpy.__version__.startswith('1.'), numpy.__version__" \
  || { echo "[setup] error: the virtual environment does not see Debian's numpy 1.x, cv2, rospy and onnxruntime" >&2; exit 1; }

[ "${1:-}" = "--no-build" ] && exit 0

# --- 3. The catkin workspace at .ws/. Its src/placard_discovery is a folder of links to
# this repository's top-level entries (all but the dot-folders, build/ and results/):
# a single link to the repository itself would put .ws/ and .venv/ inside the package,
# and rosrun, which searches the package folder with `find -L`, would then find every
# executable several times over (and loop through the link).
PKG="$WS/src/placard_discovery"
[ -L "$PKG" ] && rm "$PKG"   # an older layout
mkdir -p "$PKG"
for entry in "$ROOT"/*; do
  name=$(basename "$entry")
  case "$name" in build|results) continue ;; esac
  [ "$(readlink "$PKG/$name" 2>/dev/null)" = "$entry" ] || ln -sfn "$entry" "$PKG/$name"
done
for link in "$PKG"/*; do   # entries removed from the repository
  [ -e "$link" ] || rm -f "$link"
done
[ -e "$WS/src/CMakeLists.txt" ] || ln -sfn /usr/share/catkin/cmake/toplevel.cmake "$WS/src/CMakeLists.txt"
log "building the workspace (catkin_make)"
# One build at a time in this tree (several shells may run make at once).
exec 9>"$WS/.build.lock"
flock 9
( cd "$WS" && catkin_make -j"$(nproc)" -DPYTHON_EXECUTABLE="$VENV/bin/python3" -DPD_VENV="$VENV" \
    -DCMAKE_BUILD_TYPE=Release -DCATKIN_ENABLE_TESTING=ON > "$WS/build.log" 2>&1 ) \
  || { tail -n 60 "$WS/build.log" >&2; echo "[setup] error: catkin_make failed, full log: $WS/build.log" >&2; exit 1; }
log "ready: source .ws/devel/setup.bash"
