"""Navigation ("DriveToPose"): the global planner (C++ A* on the inflated costmap), the
regulated pure pursuit controller and the ``Navigator`` that ties them together with
replanning, recovery and failure. ROS-free; the ``navigator`` node serves it as
``move_base``."""

from placard_discovery.navigation.global_planner import GlobalPlanner, Plan
from placard_discovery.navigation.navigator import NavCommand, Navigator, NavigatorParams, NavStatus
from placard_discovery.navigation.regulated_pure_pursuit import ControllerParams, RegulatedPurePursuit

__all__ = ["GlobalPlanner", "Plan", "NavCommand", "Navigator", "NavigatorParams", "NavStatus",
           "ControllerParams", "RegulatedPurePursuit"]
