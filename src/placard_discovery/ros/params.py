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
