"""Helpers of the navigation rostests (navigator, goto_placard): the two-room test map and
a unicycle robot driven by cmd_vel that broadcasts map -> base_link. Imported by the
*_node_test scripts beside it."""

import threading
import time

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from nav_msgs.msg import OccupancyGrid

from placard_discovery.navigation.local_costmap import integrate_unicycle
from placard_discovery.ros.navigation_msgs import quaternion_from_yaw

RES = 0.05


def world_grid():
    """8 x 5 m: a wall at x = 4 m with a 1 m door at y = 1.5..2.5 m; a closed 1.5 x 1.5 m
    room in the top-right corner."""
    g = np.zeros((100, 160), np.int8)
    g[0, :] = g[-1, :] = g[:, 0] = g[:, -1] = 100
    g[:, 80] = 100
    g[30:50, 80] = 0
    g[70:, 130] = 100
    g[70, 130:] = 100
    return g


class Robot:
    """A unicycle driven by /cmd_vel, broadcasting map -> base_link at 50 Hz."""

    def __init__(self, pose):
        self.pose = pose
        self.cmd = (0.0, 0.0)
        self.lock = threading.Lock()
        self.tf = tf2_ros.TransformBroadcaster()
        rospy.Subscriber("/cmd_vel", Twist, self.on_cmd, queue_size=1)
        threading.Thread(target=self.loop, daemon=True).start()

    def on_cmd(self, msg):
        with self.lock:
            self.cmd = (msg.linear.x, msg.angular.z)

    def loop(self):
        dt = 0.02
        while not rospy.is_shutdown():
            with self.lock:
                v = max(-0.5, min(0.5, self.cmd[0]))
                w = max(-1.0, min(1.0, self.cmd[1]))
                self.pose = integrate_unicycle(self.pose, v, w, dt)
                x, y, yaw = self.pose
            t = TransformStamped()
            t.header.stamp = rospy.Time.now()
            t.header.frame_id, t.child_frame_id = "map", "base_link"
            t.transform.translation.x, t.transform.translation.y = x, y
            t.transform.rotation = quaternion_from_yaw(yaw)
            self.tf.sendTransform(t)
            time.sleep(dt)


def map_msg(grid):
    """A latched-ready OccupancyGrid of grid in map at RES."""
    msg = OccupancyGrid()
    msg.header.frame_id = "map"
    msg.info.resolution = RES
    msg.info.width, msg.info.height = grid.shape[1], grid.shape[0]
    msg.info.origin.orientation.w = 1.0
    msg.data = grid.ravel().tolist()
    return msg
