"""placard_discovery.params: the core dataclasses as ROS private parameters."""

from dataclasses import dataclass, field
from typing import Optional, Tuple

import pytest

from placard_discovery import params


@dataclass
class Inner:
    gain: float = 2.0
    dt_s: float = 0.05


@dataclass
class Outer:
    radius_m: float = 0.5
    angle_rad: float = 0.1
    angle_deg: float = 30.0
    cells: int = 10
    on: bool = True
    rule: str = "nearest"
    angles_deg: Tuple[float, ...] = (15.0, 30.0)
    limit: Optional[int] = None
    inner: Inner = field(default_factory=Inner)

    ROS_NAMES = {"angle_rad": "angle_tolerance", "angle_deg": "angle_step"}


def test_names_lose_their_unit_suffix_and_nest_under_their_field():
    names = [n for n, _ in params.ros_names(Outer)]
    assert names == ["~radius", "~angle_tolerance", "~angle_step", "~cells", "~on", "~rule", "~angles",
                     "~limit", "~inner/gain", "~inner/dt"]
    assert params.ros_names(Inner, "wd/")[1] == ("~wd/dt", "dt_s")


def test_two_fields_with_one_name_are_refused():
    @dataclass
    class Clash:
        progress_m: float = 0.1
        progress_rad: float = 0.1
    with pytest.raises(ValueError, match="~progress"):
        params.ros_names(Clash)


def test_read_takes_defaults_casts_and_names_a_wrong_type():
    assert params.read(Outer, {}.get) == Outer()
    got = params.read(Outer, {"~radius": 1, "~angles": [5, 10], "~inner/gain": 3, "~limit": 7, "~on": False}.get)
    assert got.radius_m == 1.0 and isinstance(got.radius_m, float)
    assert got.angles_deg == (5.0, 10.0) and got.inner.gain == 3.0 and got.limit == 7 and got.on is False
    with pytest.raises(ValueError, match="~radius: expected float"):
        params.read(Outer, {"~radius": "far"}.get)
    with pytest.raises(ValueError, match="~on: expected bool"):
        params.read(Outer, {"~on": "yes"}.get)
    with pytest.raises(ValueError, match="~angles"):
        params.read(Outer, {"~angles": 5.0}.get)


def test_the_nodes_core_parameters_have_one_name_each():
    from placard_discovery.discovery.interruptable_exploration import IFEParams
    from placard_discovery.discovery.wall_scanning import WallScanParams
    from placard_discovery.exploration.explorer import ExplorerParams
    from placard_discovery.navigation import NavigatorParams
    for cls in (IFEParams, WallScanParams, ExplorerParams, NavigatorParams):
        assert params.read(cls, {}.get) == cls()
    nav = dict(params.ros_names(NavigatorParams))
    assert nav["~progress_min_dist"] == "progress_min_m" and nav["~controller/xy_goal_tolerance"] == "controller.xy_goal_tolerance_m"
