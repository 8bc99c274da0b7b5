"""Every module that scripts/ and src/ import is declared: a ROS package or a system
library in package.xml (its rosdep key), or a PyPI package in requirements*.txt (what
tools/setup.sh installs into the virtual environment). The standard library and this
package are exempt. A module this table does not know fails the test, so a new import
cannot slip by without its dependency."""

import ast
import re
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

# Python module -> rosdep key of package.xml (a ROS package's module is its name)
ROSDEP = {"yaml": "python3-yaml", "numpy": "python3-numpy", "cv2": "python3-opencv",
          "rospkg": "python3-rospkg", "scipy": "python3-scipy", "matplotlib": "python3-matplotlib",
          "PIL": "python3-pil"}
ROS_PACKAGES = {"rospy", "rosbag", "rosgraph", "roslaunch", "rostest", "actionlib", "tf2_ros",
                "tf2_geometry_msgs", "message_filters", "std_msgs", "geometry_msgs", "sensor_msgs",
                "nav_msgs", "map_msgs", "visualization_msgs", "actionlib_msgs", "move_base_msgs",
                "std_srvs", "rosgraph_msgs", "tf2_msgs"}
# Python module -> PyPI name in requirements*.txt
PYPI = {"torch": "torch", "mujoco": "mujoco", "pytesseract": "pytesseract", "tqdm": "tqdm",
        "onnxruntime": "onnxruntime", "pyclipper": "pyclipper", "shapely": "shapely",
        "rapidocr_onnxruntime": "rapidocr_onnxruntime", "ray": "ray", "small_gicp": "small_gicp",
        "gtsam": "gtsam"}
OWN = {"placard_discovery"}


def sources():
    scripts = [p for p in (ROOT / "scripts").iterdir() if p.is_file()]
    return sorted(scripts + list((ROOT / "src" / "placard_discovery").rglob("*.py")))


def imported(path):
    """Top-level names of every absolute import in a file."""
    tree = ast.parse(path.read_text(encoding="utf-8"), str(path))
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name.split(".")[0] for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module.split(".")[0])
    return names


def declared():
    root = ET.parse(ROOT / "package.xml").getroot()
    keys = {e.text.strip() for e in root if e.tag in ("depend", "exec_depend", "build_export_depend")}
    pypi = set()
    for req in ROOT.glob("requirements*.txt"):
        for line in req.read_text().splitlines():
            m = re.match(r"\s*([A-Za-z0-9_.\-]+)", line)
            if m and not line.lstrip().startswith("#"):
                pypi.add(m.group(1).lower())
    return keys, pypi


def test_every_import_of_scripts_and_src_is_declared():
    keys, pypi = declared()
    missing, unknown = [], []
    for path in sources():
        for name in sorted(imported(path)):
            if name in sys.stdlib_module_names or name in OWN or name == "__future__":
                continue
            where = path.relative_to(ROOT)
            if name in ROS_PACKAGES or name in ROSDEP:
                key = ROSDEP.get(name, name)
                if key not in keys:
                    missing.append(f"{where}: {name} (package.xml: <exec_depend>{key}</exec_depend>)")
            elif name in PYPI:
                if PYPI[name].lower() not in pypi:
                    missing.append(f"{where}: {name} (requirements.txt: {PYPI[name]})")
            else:
                unknown.append(f"{where}: {name}")
    assert not unknown, "modules this test does not know (add them to its tables):\n" + "\n".join(unknown)
    assert not missing, "imported but not declared:\n" + "\n".join(missing)
