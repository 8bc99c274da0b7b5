"""docs/ros_api.md lists every private parameter each node reads, and no other.

Everything is read as text (no ROS, no import of the package). For each script in
scripts/ but the placard-discovery command, the parameters are the literal names of its
``get_param("~name", ...)`` calls plus the dynamic ones, expanded as the script expands
them:
- the mapper's ``get_param("~" + name, ...)`` passed to ``mapper_params``: every key of
  PARAM_NAMES in placard_discovery/mapping/octomap_mapper.py;
- the navigator's ``get_param("~" + prefix + f.name, ...)`` in ``read_params``: every
  field of each dataclass it is called with (``read_params(NavigatorParams)``,
  ``read_params(ControllerParams, "controller/")``), but the nested ``controller``;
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


def dataclass_fields(cls):
    """Field names of the dataclass ``cls`` defined somewhere under src/placard_discovery."""
    for path in sorted(SRC.rglob("*.py")):
        text = path.read_text()
        m = re.search(r"^@dataclass\b.*\nclass %s\b[^\n]*:\n" % re.escape(cls), text, re.M)
        if not m:
            continue
        body = []
        for line in text[m.end():].splitlines():
            if line.strip() and not line.startswith((" ", "\t")):
                break
            body.append(line)
        fields = re.findall(r"^    ([a-z_]\w*)\s*:", "\n".join(body), re.M)
        assert fields, "dataclass %s has no fields" % cls
        return fields
    raise AssertionError("dataclass %s not found under src/placard_discovery" % cls)


def expand(script, text, m):
    """The names a dynamic get_param call reads, or an assertion naming the call."""
    prefix = m.group(1)
    line_start = text.rfind("\n", 0, m.start()) + 1
    before = text[line_start:m.start()]
    rest = text[m.end():]
    if prefix == "~" and re.match(r"name\s*,", rest) and "mapper_params(lambda name" in before:
        return ["~" + k for k in param_names_keys()]
    if prefix == "~" and re.match(r"prefix\s*\+\s*f\.name\b", rest):
        names = []
        calls = re.findall(r'(?<!def )\bread_params\(\s*(\w+)\s*(?:,\s*"([^"]*)")?\s*\)', text)
        assert calls, "%s: read_params is never called" % script.name
        for cls, pre in calls:
            names += ["~" + pre + f for f in dataclass_fields(cls) if f != "controller"]
        return names
    loop = re.match(r'(\w+)\s*,[^)]*\)\s*for\s+(\w+)\s*,\s*\w+\s+in\s+\((.*?)\)\s*\}', rest, re.S)
    if loop and loop.group(1) == loop.group(2):
        keys = re.findall(r'\(\s*"([^"]+)"\s*,', loop.group(3))
        assert keys, "%s: no keys in the loop of %r" % (script.name, prefix)
        return [prefix + k for k in keys]
    line_no = text.count("\n", 0, m.start()) + 1
    raise AssertionError("%s:%d: a get_param(%r + ...) this test cannot expand; teach it how"
                         % (script.name, line_no, prefix))


def params_read(script):
    text = script.read_text()
    names = set(LITERAL.findall(text))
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
    """The mapper's and the navigator's helpers give the parameters of the core."""
    mapper = params_read(SCRIPTS / "mapper")
    assert {"~sensor_model/max_range", "~bounds/max_y", "~grow_margin", "~frame_id"} <= mapper
    navigator = params_read(SCRIPTS / "navigator")
    assert {"~cost_weight", "~unknown_is_obstacle", "~controller/max_linear_vel",
            "~controller/collision_dt_s", "~inflation/lethal_threshold"} <= navigator
    assert "~controller" not in navigator
    assert {"~frames/map", "~frames/optical"} <= params_read(SCRIPTS / "sim")
