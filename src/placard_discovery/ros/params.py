"""A node's core parameters: :func:`placard_discovery.params.read` on the parameter server."""

from __future__ import annotations

import rospy

from placard_discovery import params


def read_params(cls, prefix: str = ""):
    """The dataclass ``cls`` with every field read from its private parameter (names:
    :mod:`placard_discovery.params`); a value of the wrong type is logged as fatal, naming
    the parameter, and the node exits with status 2 (under respawn it would fail again)."""
    try:
        return params.read(cls, rospy.get_param, prefix)
    except ValueError as e:
        rospy.logfatal("%s: %s", rospy.get_name(), e)
        raise SystemExit(2) from None


def param_or_alias(name: str, alias: str, default):
    """~alias (another package's name for the parameter, e.g. explore_lite's) when it is
    set, else ~name, else default. The alias wins because config/*.yaml sets every one of
    our names to its default; when both are set and differ, a warning says so."""
    value = rospy.get_param("~" + name, None)
    other = rospy.get_param("~" + alias, None)
    if other is None:
        return default if value is None else value
    if value is not None and other != value:
        rospy.logwarn("%s: ~%s (%s) overrides ~%s (%s)", rospy.get_name(), alias, other, name, value)
    return other
