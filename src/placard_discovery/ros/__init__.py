"""ROS glue: message conversions and helpers shared by the nodes in scripts/.

Everything ROS-specific lives here so that the rest of the package imports without a
ROS environment.
"""
