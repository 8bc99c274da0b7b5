"""Mapping: the OctoMap mapper (C++ core ``_core.OctoMapper``) and the inflated costmap
(``_core.inflate``), with the ROS-agnostic helpers their nodes use."""
