"""The DiscoveryPort of the ROS graph (see placard_discovery.discovery.port).

The discovery node's strategy (IFE, WD or FE, the same classes the in-process runner
uses) reaches the rest of the graph only through this class:

- exploration: the explorer's ``~interrupt`` / ``~resume`` services and ``~status``;
- driving: the ``move_base`` action (our navigator or a robot's own move_base), through
  :class:`~placard_discovery.ros.move_base_client.MoveBaseClient` (a goal never
  acknowledged fails);
- scanning: the scanner's ``~scan`` service; passive detections from
  ``/placards/detections`` matched by stamp to the depth frames;
- the semantic map: observations published on ``/placards/observations``, registered
  placards read back from ``/placards``; an observation ``/placards`` does not show within
  ``confirm_timeout`` is published again (:meth:`confirm_registrations`);
- the costmap: ``/map`` inflated in the core as the navigator does; the robot and camera
  poses from tf2.

rospy runs callbacks in several threads; every call into the strategy holds one lock.
A drive's result is not delivered from actionlib's callback (which holds the goal's mutex
that ``cancel_goal()`` under that lock needs) but queued and handed over by
:meth:`deliver`, called from the node's tick. A drive pre-empted by anyone but this port
(an explorer goal, an operator's rviz goal) is a failed drive for the strategy. Calls to
the explorer's services give up after ``service_timeout``, the scanner's after
``scan_timeout``.
The explorer's interrupt carries this node's name as its owner. The port remembers whether
its strategy holds the explorer interrupted; when the explorer reports itself interrupted by
this node while the strategy does not hold it (a predecessor that died mid-scan, a resume
that was lost, an interrupt call that timed out and landed late), the node's tick resumes
it (:meth:`reconcile_exploration`), so no lost call leaves exploration paused for good.
"""

from __future__ import annotations

import collections
import math
import re
import threading
from typing import List, Optional

import numpy as np
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseGoal
from map_msgs.msg import OccupancyGridUpdate
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import CameraInfo, Image
from std_msgs.msg import Bool

from placard_discovery import _core
from placard_discovery.discovery.port import free_on_costmap
from placard_discovery.records import Detection, Frame, Observation
from placard_discovery.mapping.octomap_mapper import DepthFrameError, depth_to_metres, intrinsics
from placard_discovery.msg import ExplorationStatus, PlacardArray, PlacardDetectionArray
from placard_discovery.ros.conversions import observation_from_msg, observation_to_msg
from placard_discovery.ros.mapping import matrix_from_transform
from placard_discovery.ros.move_base_client import MoveBaseClient
from placard_discovery.ros.navigation_msgs import quaternion_from_yaw
from placard_discovery.srv import InterruptExploration, ScanPlacard


class RosDiscoveryPort:
    """DiscoveryPort over topics, services, an action and tf (module docstring)."""

    def __init__(self, params: dict):
        self.p = params
        self.lock = threading.RLock()
        self.strategy = None
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.inflation = _core.InflationParams(inscribed_radius=params["inscribed_radius"],
                                               inflation_radius=params["inflation_radius"],
                                               cost_scaling_factor=params["cost_scaling_factor"])
        self._costmap = None
        self._costmap_cells = None
        self._raw = None                              # /map cells with /map_updates applied
        self._raw_info = None                         # (resolution, origin x, origin y)
        self._explorer_msg = None                     # the explorer's latest status
        self._registered: List[np.ndarray] = []       # positions of /placards
        self._unconfirmed: List[list] = []            # [observation, published at [s], tries]
        self._depth = collections.deque(maxlen=30)    # (stamp, depth array, frame_id)
        self._info = None                             # latest depth camera_info
        self._latest_detections = (rospy.Time(0), [])
        self._owner = rospy.get_name()                # the interrupt's owner tag
        self._holding = False                         # the strategy holds the explorer interrupted
        self._resumed_at = -math.inf                  # [s] the last resume call

        ns = params["explorer_ns"]
        self.interrupt_srv = rospy.ServiceProxy(ns + "/interrupt", InterruptExploration)
        self.resume_srv = rospy.ServiceProxy(ns + "/resume", InterruptExploration)
        self.scan_srv = rospy.ServiceProxy(params["scan_service"], ScanPlacard)
        self.move_base = MoveBaseClient(params["move_base_action"])
        self.obs_pub = rospy.Publisher("placards/observations", PlacardArray, queue_size=10)
        # true while an active view is taken (scan, or WD's detection at a waypoint): the
        # evaluator counts those frames as active wall coverage
        self.active_pub = rospy.Publisher("~active_view", Bool, queue_size=2, latch=True)
        rospy.Subscriber(ns + "/status", ExplorationStatus, self._on_status, queue_size=1)
        rospy.Subscriber("placards", PlacardArray, self._on_placards, queue_size=1)
        rospy.Subscriber("map", OccupancyGrid, self._on_map, queue_size=1)
        rospy.Subscriber("map_updates", OccupancyGridUpdate, self._on_map_update, queue_size=10)
        rospy.Subscriber("depth/image", Image, self._on_depth, queue_size=2, buff_size=2 ** 24)
        rospy.Subscriber("depth/camera_info", CameraInfo, self._on_info, queue_size=1)
        rospy.Subscriber("placards/detections", PlacardDetectionArray, self._on_detections, queue_size=5)

    def attach(self, strategy) -> None:
        self.strategy = strategy

    # ------------------------------------------------------------------ subscriptions
    def _on_status(self, msg):
        self._explorer_msg = msg

    def _on_placards(self, msg):
        registered = [np.array([p.pose.pose.position.x, p.pose.pose.position.y,
                                p.pose.pose.position.z]) for p in msg.placards]
        with self.lock:
            self._registered = registered
            self._unconfirmed = [u for u in self._unconfirmed if not self._on_map_already(u[0], registered)]

    def _on_map_already(self, observation: Observation, registered) -> bool:
        return any(np.linalg.norm(q - observation.position) <= self.p["confirm_radius"] for q in registered)

    def _on_map(self, msg):
        cells = np.asarray(msg.data, dtype=np.int8)
        if cells.size != msg.info.width * msg.info.height:
            rospy.logwarn_throttle(10.0, "discovery: /map ignored: %d cells, info says %d x %d",
                                   cells.size, msg.info.width, msg.info.height)
            return
        cells = cells.reshape(msg.info.height, msg.info.width)
        o = msg.info.origin.position
        grid = _core.Grid2D(cells, msg.info.resolution, o.x, o.y)
        costmap = _core.inflate(grid, self.inflation)
        with self.lock:
            self._raw, self._raw_info = cells, (msg.info.resolution, o.x, o.y)
            self._costmap, self._costmap_cells = costmap, None

    def _on_map_update(self, msg):
        """The mapper's changed box between full maps (as the navigator's costmap and the
        runner's, which update every map frame): re-inflate only around it."""
        with self.lock:
            if self._raw is None:
                return
            h, w = self._raw.shape
            x0, y0, uw, uh = int(msg.x), int(msg.y), int(msg.width), int(msg.height)
            if uw * uh != len(msg.data) or uw <= 0 or uh <= 0 or x0 < 0 or y0 < 0 \
                    or x0 + uw > w or y0 + uh > h:
                rospy.logwarn_throttle(10.0, "discovery: /map_updates box does not fit the map; ignored")
                return
            self._raw = self._raw.copy()
            self._raw[y0:y0 + uh, x0:x0 + uw] = np.asarray(msg.data, np.int8).reshape(uh, uw)
            grid = _core.Grid2D(self._raw, *self._raw_info)
            costmap = _core.Grid2D(self._costmap.to_array(), *self._raw_info)
            _core.inflate_region(grid, _core.CellBox(x0, y0, x0 + uw - 1, y0 + uh - 1), costmap,
                                 self.inflation)
            self._costmap, self._costmap_cells = costmap, None

    def _on_info(self, msg):
        self._info = msg

    def _on_depth(self, msg):
        try:
            depth = depth_to_metres(msg.data, msg.width, msg.height, msg.step, msg.encoding,
                                    bool(msg.is_bigendian))
        except DepthFrameError as e:
            rospy.logwarn_throttle(10.0, "discovery: depth frame ignored: %s", e)
            return
        self._depth.append((msg.header.stamp, depth, msg.header.frame_id))

    def _on_detections(self, msg):
        dets = [Detection(d.x_min, d.y_min, d.x_max, d.y_max, d.score) for d in msg.detections]
        self._latest_detections = (msg.header.stamp, dets)
        if not dets or self.strategy is None:
            return
        frame = self._frame_at(msg.header.stamp)
        if frame is None:
            return
        with self.lock:
            self.strategy.on_detections(frame, dets)

    def _frame_at(self, stamp) -> Optional[Frame]:
        """The depth frame of the detections' image (nearest stamp within 0.15 s) with the
        camera pose from tf at that stamp."""
        info = self._info
        if info is None or not self._depth:
            rospy.logwarn_throttle(10.0, "discovery: no depth image or camera_info yet")
            return None
        best = min(tuple(self._depth), key=lambda d: abs((d[0] - stamp).to_sec()))
        if abs((best[0] - stamp).to_sec()) > 0.15:
            return None
        try:
            tf = self.tf_buffer.lookup_transform(self.p["global_frame"], best[2], best[0],
                                                 rospy.Duration(0.2))
        except (tf2_ros.LookupException, tf2_ros.ExtrapolationException,
                tf2_ros.ConnectivityException, tf2_ros.InvalidArgumentException) as e:
            rospy.logwarn_throttle(10.0, "discovery: no transform %s -> %s: %s",
                                   self.p["global_frame"], best[2], e)
            return None
        depth = best[1]
        try:
            K = intrinsics(info.K, (info.width, info.height), (depth.shape[1], depth.shape[0]))
        except DepthFrameError as e:
            rospy.logwarn_throttle(10.0, "discovery: depth frame ignored: %s", e)
            return None
        return Frame(stamp=best[0].to_sec(), rgb=None,  # the strategies use depth only
                     depth=depth, K=K, T_map_camera=matrix_from_transform(tf.transform))

    # ------------------------------------------------------------------ DiscoveryPort
    def now(self) -> float:
        return rospy.Time.now().to_sec()

    def robot_pose(self):
        tf = self.tf_buffer.lookup_transform(self.p["global_frame"], self.p["robot_base_frame"],
                                             rospy.Time(0), rospy.Duration(1.0))
        T = matrix_from_transform(tf.transform)
        return float(T[0, 3]), float(T[1, 3]), math.atan2(T[1, 0], T[0, 0])

    def costmap(self):
        with self.lock:
            c = self._costmap
            if c is None:
                return None
            if self._costmap_cells is None:
                self._costmap_cells = c.to_array()

            class View:
                cells, resolution, origin = self._costmap_cells, c.resolution, (c.origin_x, c.origin_y)
            return View

    def is_free(self, x: float, y: float) -> bool:
        return free_on_costmap(self.costmap(), x, y, self.p["free_threshold"])

    def _call(self, srv, timeout: Optional[float] = None, **request):
        """srv(**request), or None when it fails or does not answer within ``timeout``
        (default ``service_timeout``) [s]."""
        timeout = float(self.p.get("service_timeout", 10.0) if timeout is None else timeout)
        out: list = []

        def call():
            try:
                srv.wait_for_service(timeout=timeout)
                out.append(srv(**request))
            except (rospy.ServiceException, rospy.ROSException) as e:
                out.append(e)
        worker = threading.Thread(target=call, daemon=True)
        worker.start()
        worker.join(timeout)
        if not out:
            rospy.logwarn("discovery: %s did not answer in %.0f s", srv.resolved_name, timeout)
            return None
        if isinstance(out[0], Exception):
            rospy.logwarn("discovery: %s failed: %s", srv.resolved_name, out[0])
            return None
        return out[0]

    def _call_ok(self, srv, reason: str) -> bool:
        r = self._call(srv, reason=reason)
        return r is not None and bool(r.ok)

    def interrupt_exploration(self, reason: str) -> bool:
        self._holding = self._call_ok(self.interrupt_srv, f"{self._owner}: {reason}")
        return self._holding

    def resume_exploration(self) -> bool:
        self._holding = False
        self._resumed_at = rospy.Time.now().to_sec()
        return self._call_ok(self.resume_srv, self._owner)

    def reconcile_exploration(self, retry_s: float = 5.0) -> bool:
        """Resume the explorer when its status says it is interrupted by this node while
        the strategy does not hold it (module docstring). Call from the node's tick; acts on
        a status stamped after the last resume, at most every ``retry_s`` [s]. True when it
        resumed."""
        msg = self._explorer_msg
        if self._holding or msg is None or msg.state != ExplorationStatus.INTERRUPTED or \
                not msg.reason.startswith(self._owner + ":"):
            return False
        now = rospy.Time.now().to_sec()
        if msg.header.stamp.to_sec() <= self._resumed_at or now < self._resumed_at + retry_s:
            return False
        rospy.logwarn("discovery: the explorer is interrupted by this node (%s) but the strategy "
                      "does not hold it: resuming", msg.reason)
        return self.resume_exploration()

    def exploration_done(self) -> bool:
        msg = self._explorer_msg
        return msg is not None and msg.state == ExplorationStatus.DONE and self.move_base.active is None

    def drive_to(self, x: float, y: float, yaw: float) -> None:
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = self.p["global_frame"]
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
        goal.target_pose.pose.orientation = quaternion_from_yaw(yaw)
        if not self.move_base.wait_for_server(5.0):
            self.move_base.fail("no move_base action server")
            return
        self.move_base.send(goal)

    def deliver(self) -> None:
        """Hand the strategy the result of its drive, if one came (call with the lock held,
        from the node's tick). Results of drives this port replaced or cancelled are
        dropped (MoveBaseClient); a drive pre-empted by someone else failed."""
        result = self.move_base.take_result()
        if result is None or self.strategy is None:
            return
        status, text = result
        if status == GoalStatus.PREEMPTED:
            text = "pre-empted by another move_base client" + (f" ({text})" if text else "")
        self.strategy.on_drive_result(status == GoalStatus.SUCCEEDED, text or "")

    def cancel_drive(self) -> None:
        self.move_base.cancel()

    def scan(self, box=None) -> List[Observation]:
        self.active_pub.publish(Bool(data=True))
        try:
            r = self._call(self.scan_srv, timeout=float(self.p.get("scan_timeout", 60.0)))
        finally:
            self.active_pub.publish(Bool(data=False))
        if r is None or not r.success:
            return []
        # as the runner: only readings that match the room-number pattern are placards
        return [observation_from_msg(o) for o in r.observations
                if self.p.get("register_off_pattern") or re.fullmatch(self.p["text_pattern"], o.text)]

    def detect(self) -> List[Detection]:
        """Detections of an image taken after this call (waits up to 2 s)."""
        self.active_pub.publish(Bool(data=True))
        try:
            t0 = rospy.Time.now()
            deadline = t0 + rospy.Duration(2.0)
            while rospy.Time.now() < deadline and not rospy.is_shutdown():
                stamp, dets = self._latest_detections
                if stamp > t0:
                    return dets
                rospy.sleep(0.05)
            return []
        finally:
            self.active_pub.publish(Bool(data=False))

    def latest_frame(self) -> Optional[Frame]:
        return self._frame_at(self._depth[-1][0]) if self._depth else None

    def register(self, observations: List[Observation]) -> None:
        self._publish_observations(observations)
        now = rospy.Time.now().to_sec()
        self._unconfirmed += [[o, now, 1] for o in observations]

    def _publish_observations(self, observations: List[Observation]) -> None:
        msg = PlacardArray(placards=[observation_to_msg(o, self.p["global_frame"]) for o in observations])
        msg.header.stamp = rospy.Time.now()
        msg.header.frame_id = self.p["global_frame"]
        self.obs_pub.publish(msg)

    def confirm_registrations(self) -> None:
        """Publish again each observation that /placards has not shown within
        ``confirm_timeout`` [s] of its publication (the semantic map was down: killed,
        respawning, not yet connected), up to ``confirm_tries`` times; a registered placard
        is never lost to a semantic map that missed it. Call from the node's tick. A
        duplicate the map did get is merged into the same placard."""
        now = rospy.Time.now().to_sec()
        for u in list(self._unconfirmed):
            observation, published, tries = u
            if now - published < self.p["confirm_timeout"]:
                continue
            if tries >= self.p["confirm_tries"]:
                rospy.logerr("discovery: the semantic map never showed '%s' at (%.2f, %.2f) after %d "
                             "publications; given up", observation.text, observation.position[0],
                             observation.position[1], tries)
                self._unconfirmed.remove(u)
                continue
            rospy.logwarn("discovery: '%s' is not on /placards %.0f s after it was published: publishing "
                          "it again", observation.text, now - published)
            self._publish_observations([observation])
            u[1], u[2] = now, tries + 1

    def registered_positions(self) -> List[np.ndarray]:
        """/placards' positions and those of observations it does not show yet."""
        return list(self._registered) + [np.asarray(u[0].position, float) for u in self._unconfirmed]

    def log(self, message: str) -> None:
        rospy.loginfo("discovery: %s", message)
