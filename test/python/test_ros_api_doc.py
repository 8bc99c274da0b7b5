"""docs/ros_api.md lists every private parameter each node reads, and no other.

The scripts are read as text (no ROS). For each script in
scripts/ but the placard-discovery command, the parameters are the literal names of its
``get_param("~name", ...)`` calls plus the dynamic ones, expanded as the script expands
them:
- the mapper's ``get_param("~" + name, ...)`` passed to ``mapper_params``: every key of
  PARAM_NAMES in placard_discovery/mapping/octomap_mapper.py;
- ``param_or_alias("name", "alias", ...)`` (placard_discovery/ros/params.py): both;
- ``read_params(Cls[, "prefix/"])`` (placard_discovery/ros/params.py): the names
  ``placard_discovery.params.ros_names`` gives the core dataclass ``Cls`` (the one place
  that rule is written, imported here: the package's core needs no ROS);
- the sim's ``get_param("~frames/" + k, v) for k, v in ((...), ...)``: the tuple's keys.
A dynamic call none of these expands fails the test, so a new one cannot slip by unread.
Each parameter must be an item ``- `~name` (...`` under ``### Parameters`` of the node's
``## <script name>`` section.
"""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SCRIPTS = ROOT / "scripts"
SRC = ROOT / "src" / "placard_discovery"
DOC = ROOT / "docs" / "ros_api.md"
NOT_NODES = {"placard-discovery"}

LITERAL = re.compile(r'get_param\(\s*"(~[^"]*)"\s*[,)]')
DYNAMIC = re.compile(r'get_param\(\s*"(~[^"]*)"\s*\+\s*')
ITEM = re.compile(r"^- `(~[^`]+)` \(", re.M)
ALIASED = re.compile(r'\bparam_or_alias\(\s*"([^"]+)"\s*,\s*"([^"]+)"')  # our name, another package's
CORE_READ = re.compile(r'(?<!def )\bread_params\(\s*(\w+)\s*(?:,\s*"([^"]*)")?\s*\)')


def node_scripts():
    return sorted(p for p in SCRIPTS.iterdir() if p.is_file() and p.name not in NOT_NODES)


def param_names_keys():
    """The keys of PARAM_NAMES in octomap_mapper.py."""
    text = (SRC / "mapping" / "octomap_mapper.py").read_text()
    body = re.search(r"^PARAM_NAMES\b[^{]*\{(.*?)^\}", text, re.S | re.M)
    assert body, "PARAM_NAMES not found in octomap_mapper.py"
    keys = re.findall(r'^\s*"([^"]+)"\s*:', body.group(1), re.M)
    assert keys, "PARAM_NAMES has no keys"
    return keys


def expand(script, text, m):
    """The names a dynamic get_param call reads, or an assertion naming the call."""
    prefix = m.group(1)
    line_start = text.rfind("\n", 0, m.start()) + 1
    before = text[line_start:m.start()]
    rest = text[m.end():]
    if prefix == "~" and re.match(r"name\s*,", rest) and "mapper_params(lambda name" in before:
        return ["~" + k for k in param_names_keys()]
    loop = re.match(r'(\w+)\s*,[^)]*\)\s*for\s+(\w+)\s*,\s*\w+\s+in\s+\((.*?)\)\s*\}', rest, re.S)
    if loop and loop.group(1) == loop.group(2):
        keys = re.findall(r'\(\s*"([^"]+)"\s*,', loop.group(3))
        assert keys, "%s: no keys in the loop of %r" % (script.name, prefix)
        return [prefix + k for k in keys]
    line_no = text.count("\n", 0, m.start()) + 1
    raise AssertionError("%s:%d: a get_param(%r + ...) this test cannot expand; teach it how"
                         % (script.name, line_no, prefix))


def core_class(name):
    """The class ``name`` of the module under src/placard_discovery that defines it."""
    import importlib
    for path in sorted(SRC.rglob("*.py")):
        if re.search(r"^class %s\b" % re.escape(name), path.read_text(), re.M):
            module = ".".join(("placard_discovery",) + path.relative_to(SRC).with_suffix("").parts)
            return getattr(importlib.import_module(module), name)
    raise AssertionError("class %s not found under src/placard_discovery" % name)


def params_read(script):
    from placard_discovery import params
    text = script.read_text()
    names = set(LITERAL.findall(text))
    for ours, theirs in ALIASED.findall(text):
        names.update(("~" + ours, "~" + theirs))
    for cls, prefix in CORE_READ.findall(text):
        names.update(n for n, _ in params.ros_names(core_class(cls), prefix))
    for m in DYNAMIC.finditer(text):
        names.update(expand(script, text, m))
    return names


def doc_sections():
    """{node name: the text of its ``### Parameters`` subsection} from docs/ros_api.md."""
    text = DOC.read_text()
    sections = {}
    for m in re.finditer(r"^## (\S+)[ \t]*\n(.*?)(?=^## |\Z)", text, re.S | re.M):
        params = re.search(r"^### Parameters[ \t]*\n(.*?)(?=^### |\Z)", m.group(2), re.S | re.M)
        sections[m.group(1)] = params.group(1) if params else ""
    return sections


def test_every_parameter_a_node_reads_is_documented():
    sections = doc_sections()
    missing = []
    for script in node_scripts():
        read = params_read(script)
        assert read, "%s: no parameter found; has the way it reads them changed?" % script.name
        assert script.name in sections, "docs/ros_api.md has no '## %s' section" % script.name
        documented = set(ITEM.findall(sections[script.name]))
        missing += ["%s: %s" % (script.name, n) for n in sorted(read - documented)]
    assert not missing, "not under '### Parameters' in docs/ros_api.md:\n" + "\n".join(missing)


def test_every_documented_parameter_is_read():
    sections = doc_sections()
    extra = []
    for script in node_scripts():
        documented = set(ITEM.findall(sections.get(script.name, "")))
        extra += ["%s: %s" % (script.name, n) for n in sorted(documented - params_read(script))]
    assert not extra, "in docs/ros_api.md but not read by the node:\n" + "\n".join(extra)


def test_the_expansions_find_what_the_code_defines():
    """The mapper's table and the core reader give the parameters of the core."""
    mapper = params_read(SCRIPTS / "mapper")
    assert {"~sensor_model/max_range", "~bounds/max_y", "~grow_margin", "~frame_id"} <= mapper
    navigator = params_read(SCRIPTS / "navigator")
    assert {"~cost_weight", "~unknown_is_obstacle", "~controller/max_linear_vel",
            "~controller/collision_dt", "~progress_min_dist", "~inflation/lethal_threshold"} <= navigator
    assert "~controller" not in navigator
    assert {"~goal_clearance", "~min_blob_cells", "~frequency", "~planner_frequency"} <= params_read(SCRIPTS / "explorer")
    assert {"~confirm_frames", "~oblique_angles", "~wd/scan", "~wd/spacing"} <= params_read(SCRIPTS / "discovery")
    assert {"~frames/map", "~frames/optical"} <= params_read(SCRIPTS / "sim")


# Parameters a node's yaml cannot hold, as they have no default value (shown as a comment).
NO_DEFAULT = {"sim": {"~start"}}


def yaml_params(path):
    """{~name: value} of a config/*.yaml, nested keys joined with '/'."""
    import yaml

    def flat(d, pre=""):
        out = {}
        for k, v in d.items():
            if isinstance(v, dict):
                out.update(flat(v, pre + k + "/"))
            else:
                out["~" + pre + k] = v
        return out
    return flat(yaml.safe_load(path.read_text()) or {})


def test_every_yaml_lists_every_parameter_of_its_node():
    configs = sorted((ROOT / "config").glob("*.yaml"))
    assert configs
    bad = []
    for path in configs:
        script = SCRIPTS / path.stem
        assert script.is_file(), "config/%s: no node %s in scripts/" % (path.name, path.stem)
        # an alias is not listed: set, it would override our name's line
        aliases = {"~" + theirs for _, theirs in ALIASED.findall(script.read_text())}
        listed, read = set(yaml_params(path)), params_read(script) - NO_DEFAULT.get(path.stem, set()) - aliases
        bad += ["%s: %s not listed" % (path.name, n) for n in sorted(read - listed)]
        bad += ["%s: %s not read" % (path.name, n) for n in sorted(listed - read)]
    assert not bad, "\n".join(bad)


def test_the_yaml_values_of_core_parameters_are_the_core_defaults():
    """A yaml lists the defaults: for the parameters read from a core dataclass, its own."""
    import dataclasses

    from placard_discovery import params
    wrong = []
    for path in sorted((ROOT / "config").glob("*.yaml")):
        listed = yaml_params(path)
        for cls_name, prefix in CORE_READ.findall((SCRIPTS / path.stem).read_text()):
            cls = core_class(cls_name)
            defaults = params.read(cls, lambda _n, d: d, prefix)
            for name, field_path in params.ros_names(cls, prefix):
                value = defaults
                for part in field_path.split("."):
                    value = getattr(value, part)
                value = list(value) if isinstance(value, tuple) else value
                if value is None:     # the parameter server has no null: the yaml says -1
                    value = -1
                if name in listed and listed[name] != value and not (
                        isinstance(value, float) and abs(listed[name] - value) < 1e-9):
                    wrong.append("%s: %s is %r, the default %r" % (path.name, name, listed[name], value))
            assert dataclasses.is_dataclass(cls)
    assert not wrong, "\n".join(wrong)


def test_every_launch_arg_a_user_can_set_has_a_doc():
    """roslaunch --ros-args prints each arg's doc=; an arg with a default is one a user can
    set, so it must say what it is (an arg with value= is derived and cannot be set)."""
    import xml.etree.ElementTree as ET
    undocumented = []
    for launch in sorted((ROOT / "launch").glob("*.launch")):
        for arg in ET.parse(launch).getroot().findall("arg"):
            if "value" not in arg.attrib and not arg.get("doc", "").strip():
                undocumented.append(f"{launch.name}: {arg.get('name')}")
    assert not undocumented, undocumented
