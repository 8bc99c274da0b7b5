"""A simulated run as a robot's rosbag: ``placard-discovery sim bag``.

The in-process runner (the same objects as the ROS graph) runs a trial; every frame its
camera renders and every control step of the base are written with Debian's
python3-rosbag under the topics a TurtleBot-class robot's drivers publish, which are
robot.launch's defaults: ``/camera/rgb/image_raw`` (rgb8) and ``/camera/rgb/camera_info``,
``/camera/depth_registered/image`` (32FC1 [m], registered to the colour image) and its
``camera_info``, ``/odom`` and ``/tf`` (``odom -> base_link``: the simulated wheel
odometry's; the SLAM's ``map -> odom``: what brings it onto the simulator's truth) and
``/tf_static`` (``base_link -> camera_link -> camera_rgb_optical_frame``). ``rosbag play --clock`` of the file drives robot.launch with
no simulator on the graph (test/rostest/bag_replay.test)."""

from __future__ import annotations

from typing import Dict

FRAMES = {"map": "map", "odom": "odom", "base": "base_link", "camera": "camera_link",
          "optical": "camera_rgb_optical_frame"}
TOPICS = {"rgb": "/camera/rgb/image_raw", "rgb_info": "/camera/rgb/camera_info",
          "depth": "/camera/depth_registered/image", "depth_info": "/camera/depth_registered/camera_info",
          "odom": "/odom"}


class BagWriter:
    """Writes a Simulator's camera frames, odometry and tf into an open rosbag.Bag."""

    def __init__(self, bag, sim):
        from placard_discovery.localization import make_localizer
        self.bag, self.sim = bag, sim
        # map -> odom as a robot's SLAM would publish it: here the truth's
        self.localizer = make_localizer("ground_truth", lambda: sim.pose)
        self.n_frames = 0
        self.static_written = False

    def _stamp(self):
        import rospy
        return rospy.Time.from_sec(max(self.sim.time, 1e-3))

    def base(self) -> None:
        """/odom and /tf at the simulator's time (and /tf_static once)."""
        from tf2_msgs.msg import TFMessage

        from placard_discovery.ros.sim_msgs import base_transforms, sim_odometry_msg, static_transforms
        sim, f, stamp = self.sim, FRAMES, self._stamp()
        if not self.static_written:
            # latched, as rosbag record keeps it: rosbag play then latches it again, and a
            # node that subscribes after the first instant still gets the static frames
            msg = TFMessage(transforms=static_transforms(sim, f, stamp))
            self.bag.write("/tf_static", msg, stamp, connection_header={
                "topic": "/tf_static", "type": msg._type, "md5sum": msg._md5sum,
                "message_definition": msg._full_text, "callerid": "/sim", "latching": "1"})
            self.static_written = True
        self.localizer.update(sim.time, sim.T_odom_base())
        self.bag.write("/tf", TFMessage(transforms=base_transforms(sim, f, stamp, self.localizer.T_map_odom)), stamp)
        self.bag.write(TOPICS["odom"], sim_odometry_msg(sim, stamp, f), stamp)

    def camera(self, frame) -> None:
        """One rendered frame (the camera's raw image, through its lens)."""
        from std_msgs.msg import Header

        from placard_discovery.ros.sim_msgs import camera_msgs
        stamp = self._stamp()
        msgs = camera_msgs(frame, Header(stamp=stamp, frame_id=FRAMES["optical"]))
        for key, msg in zip(("rgb", "rgb_info", "depth", "depth_info"), msgs):
            self.bag.write(TOPICS[key], msg, stamp)
        self.n_frames += 1


def record_trial(config, path: str) -> Dict:
    """Run the trial of ``config`` (a RunConfig; its time limit is the recording's length)
    and write it to the bag ``path`` (LZ4-compressed). Returns the trial's metrics with
    the bag's ``frames`` and ``bag``."""
    import rosbag

    from placard_discovery.discovery.runner import Trial
    trial = Trial(config)
    sim = trial.sim
    with rosbag.Bag(path, "w", compression=rosbag.Compression.LZ4) as bag:
        writer = BagWriter(bag, sim)
        render, step = sim.render, sim.step

        def rendered():
            frame = render()
            writer.camera(frame)
            return frame

        def stepped(dt, v=0.0, omega=0.0):
            hit = step(dt, v, omega)
            writer.base()
            return hit

        sim.render, sim.step = rendered, stepped
        writer.base()
        metrics = trial.run()
    return {**metrics, "bag": path, "frames": writer.n_frames}
