"""Parameters of the core's dataclasses as ROS private parameters: one naming rule, one reader.

Every node reads the parameters of the core objects it runs (``ExplorerParams``,
``IFEParams``, ``NavigatorParams``, ...) through :func:`read`, so that a parameter's name,
type and default are the dataclass field's and are written in one place. The ROS name of a
field is its name without the unit suffix (``goal_clearance_m`` -> ``~goal_clearance``, as
move_base's ``xy_goal_tolerance`` or explore_lite's ``progress_timeout``; the unit is in
docs/ros_api.md and the yaml), unless the dataclass names it otherwise in a class-level
``ROS_NAMES`` dict (where two fields would get one name, or an older name is kept). A field
that is itself a dataclass is read under ``<name>/``.

ROS-free: :func:`read` takes the getter (``rospy.get_param`` in a node, ``dict.get`` in a
test).
"""

from __future__ import annotations

import dataclasses
from typing import Any, Callable, List, Tuple

UNIT_SUFFIXES = ("_m", "_s", "_rad", "_deg", "_hz", "_px")


def ros_name(cls, field_name: str) -> str:
    """The private parameter name (without ``~``) of ``cls``'s field ``field_name``."""
    names = getattr(cls, "ROS_NAMES", {})
    if field_name in names:
        return names[field_name]
    for suffix in UNIT_SUFFIXES:
        if field_name.endswith(suffix) and len(field_name) > len(suffix):
            return field_name[: -len(suffix)]
    return field_name


def _default(f: dataclasses.Field):
    if f.default is not dataclasses.MISSING:
        return f.default
    if f.default_factory is not dataclasses.MISSING:   # type: ignore[misc]
        return f.default_factory()                      # type: ignore[misc]
    raise TypeError(f"field {f.name} has no default: it cannot be a parameter")


def ros_names(cls, prefix: str = "") -> List[Tuple[str, str]]:
    """[(``~<prefix><ros name>``, field path)] of every field of ``cls``, nested dataclasses
    expanded; raises ValueError when two fields get one name."""
    out: List[Tuple[str, str]] = []
    for f in dataclasses.fields(cls):
        name = ros_name(cls, f.name)
        default = _default(f)
        if dataclasses.is_dataclass(default):
            out += [(n, f"{f.name}.{path}") for n, path in ros_names(type(default), f"{prefix}{name}/")]
        else:
            out.append((f"~{prefix}{name}", f.name))
    seen = set()
    for n, _ in out:
        if n in seen:
            raise ValueError(f"{cls.__name__}: two fields are read as the parameter {n}")
        seen.add(n)
    return out


def _cast(name: str, value: Any, default: Any) -> Any:
    if default is None or value is None:
        return value
    try:
        if isinstance(default, bool):
            if not isinstance(value, (bool, int)):
                raise ValueError
            return bool(value)
        if isinstance(default, (int, float, str)):
            if isinstance(default, (int, float)) and isinstance(value, (str, bool)):
                raise ValueError
            return type(default)(value)
        if isinstance(default, tuple):
            if isinstance(value, (str, bytes)) or not hasattr(value, "__iter__"):
                raise ValueError
            items = list(value)
            kind = type(default[0]) if default else (lambda v: v)
            return tuple(kind(v) for v in items)
    except (TypeError, ValueError):
        raise ValueError(f"parameter {name}: expected {type(default).__name__} "
                         f"(default {default!r}), got {value!r}") from None
    return value


def read(cls, get: Callable[[str, Any], Any], prefix: str = ""):
    """An instance of the dataclass ``cls`` with every field read as ``get(~<prefix><ros
    name>, default)`` and cast to its default's type (a tuple from a list); raises
    ValueError naming the parameter when a value has the wrong type."""
    values = {}
    for f in dataclasses.fields(cls):
        name, default = ros_name(cls, f.name), _default(f)
        if dataclasses.is_dataclass(default):
            values[f.name] = read(type(default), get, f"{prefix}{name}/")
            continue
        full = f"~{prefix}{name}"
        values[f.name] = _cast(full, get(full, list(default) if isinstance(default, tuple) else default),
                               default)
    return cls(**values)
