"""The MuJoCo simulator: a kinematic differential-drive robot with a Kinect-like RGB-D
camera in a world built by :mod:`placard_discovery.sim.mjcf`.

* Robot: radius 0.25 m, |v| <= 0.5 m/s, |omega| <= 1.0 rad/s, acceleration limits;
  a commanded motion that would bring the robot closer than its radius to a wall cell
  of the ground-truth grid stops it and counts a collision. Its wheel odometry
  (:mod:`placard_discovery.sim.wheel_odometry`: scale errors, heading random walk, slips,
  wheels that go on turning against a wall) is :attr:`Simulator.odom_pose`; the true pose
  :attr:`Simulator.pose` is for the simulator and the evaluation only.
  A contact in the front half presses one of three bumpers (Kobuki's left, centre and
  right, centred at +60, 0 and -60 deg): :meth:`Simulator.bumper_points` says where.
* Camera: 640 x 480, vertical field of view 45 deg (58 deg horizontal), 1.25 m above
  the floor on the robot, facing forward. One render pass gives RGB (rgb8) and depth
  (float32 metres along the optical axis, REP 118: NaN outside 0.5-4.5 m) with the
  Kinect noise sigma(z) = 0.0012 + 0.0019 (z - 0.4)^2 m (Khoshelham & Elberink 2012);
  a second pass gives the ground-truth instance mask only when asked. With
  ``camera_model`` (:mod:`placard_discovery.sim.camera_model`) the frame is a real
  camera's: motion blur, auto-exposure, shot and read noise, lens distortion (the frame's
  ``D``), JPEG, Kinect depth quantization and dropouts; without it, the ideal pinhole
  frame with 1-3 grey levels of noise.
* Frames: T_map_camera is the pose of ``camera_rgb_optical_frame`` (REP 103 optical:
  z forward, x right, y down) in ``map``; K the 3x3 pinhole intrinsics.
* Deterministic for a seed: the appearance (materials, lights, placard style) and the
  noise streams follow from it, and llvmpipe renders bit-identically.

Headless with MUJOCO_GL=egl (set here when unset).
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Dict, List, Optional, Tuple

import cv2
import numpy as np

from placard_discovery.geometry import arc_step, planar_matrix
from placard_discovery.mapping.contacts import BUMPER_EDGE_OFFSET_M
from placard_discovery.records import Frame, true_camera
from placard_discovery.robot import (MAX_ANGULAR_ACCEL, MAX_ANGULAR_VEL, MAX_LINEAR_ACCEL, MAX_LINEAR_VEL,
                                     RADIUS_M)
from placard_discovery.world.model import Sign, World

os.environ.setdefault("MUJOCO_GL", "egl")


@dataclass
class CameraConfig:
    """Kinect-like RGB-D camera mounted on the robot."""
    width: int = 640                # [px]
    height: int = 480               # [px]
    fovy_deg: float = 45.0          # vertical field of view [deg] (58 deg horizontal at 4:3)
    z_m: float = 1.25               # height of the optical centre above the floor [m]
    x_m: float = 0.0                # forward offset from base_link [m]
    tilt_rad: float = 0.0           # pitch down (REP 103 positive pitch) [rad]
    min_range_m: float = 0.5        # depth valid from ... [m]
    max_range_m: float = 4.5        # ... to [m]
    depth_noise: bool = True
    rgb_noise: bool = True

    def K(self, width: Optional[int] = None, height: Optional[int] = None) -> np.ndarray:
        """3x3 intrinsics for an image of width x height (pixel centres at integers)."""
        w, h = width or self.width, height or self.height
        fy = (h / 2.0) / math.tan(math.radians(self.fovy_deg) / 2.0)
        return np.array([[fy, 0.0, (w - 1) / 2.0], [0.0, fy, (h - 1) / 2.0], [0.0, 0.0, 1.0]])


@dataclass
class RobotConfig:
    radius_m: float = RADIUS_M      # [m] (placard_discovery.robot)
    max_v: float = MAX_LINEAR_VEL         # [m/s] (placard_discovery.robot)
    max_omega: float = MAX_ANGULAR_VEL    # [rad/s]
    max_acc: float = MAX_LINEAR_ACCEL     # [m/s^2]
    max_alpha: float = MAX_ANGULAR_ACCEL  # [rad/s^2]
    max_substep_m: float = 0.02     # collision checks at least every ... of travel [m]


# Kobuki-style bumpers: zone -> bearing of its centre in base_link [rad]; each covers the
# front half's third around it (a rear contact presses none).
BUMPER_ZONES = {"left": math.radians(60.0), "centre": 0.0, "right": math.radians(-60.0)}


# camera_link (x forward, y left, z up) -> camera_rgb_optical_frame (z forward, x right, y down)
R_LINK_OPTICAL = np.array([[0.0, 0.0, 1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]])
# optical -> MuJoCo camera (x right, y up, looking along -z)
R_OPTICAL_MJCAM = np.diag([1.0, -1.0, -1.0])

# instance ids of the mask for the classes that are not signs
INSTANCE_WALL, INSTANCE_FLOOR, INSTANCE_CEILING, INSTANCE_DOOR = 1, 2, 3, 4
FIRST_SIGN_INSTANCE = 10
HIDDEN_GROUP = 5           # geom group not drawn: wall tiles outside the view
CULL_HALF_ANGLE_RAD = math.radians(40.0)  # > half the 58 deg horizontal field of view


class Simulator:
    """Kinematic diff-drive robot + RGB-D camera in a world (see module doc)."""

    def __init__(self, world: World, seed: int = 0, camera: Optional[CameraConfig] = None,
                 robot: Optional[RobotConfig] = None, start: Optional[Tuple[float, float, float]] = None,
                 randomize: bool = True, camera_model=None, odometry_noise=None):
        import mujoco
        from placard_discovery.sim.appearance import Appearance, random_appearance
        from placard_discovery.sim.mjcf import ZFAR_M, ZNEAR_M, build_mjcf
        from placard_discovery.world.placement import clearance_m

        self.world = world
        self.seed = int(seed)
        self.camera = camera or CameraConfig()
        self.robot = robot or RobotConfig()
        self.appearance = random_appearance(self.seed) if randomize else Appearance()
        built = build_mjcf(world, self.appearance, self.camera.width, self.camera.height,
                           self.camera.fovy_deg, seed=self.seed)
        self._mj = mujoco
        self.model = mujoco.MjModel.from_xml_string(built.xml, built.assets)
        self.data = mujoco.MjData(self.model)
        mujoco.mj_forward(self.model, self.data)
        self._znear = ZNEAR_M * self.model.stat.extent
        self._zfar = ZFAR_M * self.model.stat.extent

        self._gl = mujoco.GLContext(self.camera.width, self.camera.height)
        self._gl.make_current()
        self._ctx = mujoco.MjrContext(self.model, mujoco.mjtFontScale.mjFONTSCALE_100)
        mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, self._ctx)
        self._scene = mujoco.MjvScene(self.model, maxgeom=max(1000, self.model.ngeom + 100))
        self._opt = mujoco.MjvOption()
        self._cam = mujoco.MjvCamera()
        self._cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
        self._cam.fixedcamid = 0

        # instance ids: geom id -> instance, instance -> label
        self.labels: Dict[int, dict] = {
            INSTANCE_WALL: {"class": "wall", "id": "walls", "text": ""},
            INSTANCE_FLOOR: {"class": "floor", "id": "floor", "text": ""},
            INSTANCE_CEILING: {"class": "ceiling", "id": "ceiling", "text": ""},
            INSTANCE_DOOR: {"class": "door", "id": "doors", "text": ""}}
        sign_instance = {}
        for k, s in enumerate(world.signs()):
            inst = FIRST_SIGN_INSTANCE + k
            cls = "placard" if k < len(world.placards) else "distractor"
            self.labels[inst] = {"class": cls, "id": s.id, "text": s.text}
            if cls == "distractor":
                self.labels[inst]["kind"] = s.kind
            sign_instance[s.id] = inst
        self._geom_instance = np.zeros(self.model.ngeom + 1, np.int32)
        for g in range(self.model.ngeom):
            name = mujoco.mj_id2name(self.model, mujoco.mjtObj.mjOBJ_GEOM, g) or ""
            cls = name.split(":")[0]
            inst = {"walls": INSTANCE_WALL, "floor": INSTANCE_FLOOR, "ceiling": INSTANCE_CEILING,
                    "door": INSTANCE_DOOR}.get(cls, 0)
            if cls in ("placard", "distractor"):
                inst = sign_instance[name.split(":", 1)[1]]
            self._geom_instance[g] = inst
        self._sign_by_instance = {sign_instance[s.id]: s for s in world.signs()}
        # wall tiles for view culling: geom ids and 2-D boxes
        self._wall_geoms = np.array([mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_GEOM, f"walls:{k}")
                                     for k in range(len(built.wall_boxes))], int)
        self._wall_boxes = np.array(built.wall_boxes, float).reshape(-1, 4)
        self._opt.geomgroup[HIDDEN_GROUP] = 0
        self.cull = True

        self._clearance = clearance_m(world.grid, world.resolution)
        seq = np.random.SeedSequence([self.seed, 0x51A])
        self._rng_depth, self._rng_rgb = [np.random.default_rng(s) for s in seq.spawn(2)]
        # Noise: i.i.d. banks of 3 frames drawn once from the seed; each frame takes a
        # window at a random offset (cheap, and still deterministic for the seed).
        npx = self.camera.width * self.camera.height
        self._depth_bank = self._rng_depth.standard_normal(3 * npx, dtype=np.float32)
        a = max(1, int(round(self.appearance.rgb_noise_std * math.sqrt(3.0))))
        self._rgb_bank = None
        if self.appearance.rgb_noise_std > 0:
            nz = self._rng_rgb.integers(-a, a + 1, size=3 * 3 * npx, dtype=np.int16)
            self._rgb_bank = np.stack([np.maximum(nz, 0), np.maximum(-nz, 0)]).astype(np.uint8)
        self.time = 0.0
        self.collisions = 0
        self._blocked = False
        self._blocked_at = (0.0, 0.0)
        self.bumper: Optional[str] = None   # the zone pressed by the last contact, until read
        self.v, self.omega = 0.0, 0.0
        self._pose = np.array(start if start is not None else world.start, float)
        from placard_discovery.sim.wheel_odometry import OdometryNoise, WheelOdometry
        self.odometry = WheelOdometry(odometry_noise or OdometryNoise(), self.pose, seed=self.seed)
        # a realistic camera (sim.camera_model.CameraModel) replaces the constant RGB noise
        self.real_camera = None
        if camera_model is not None:
            from placard_discovery.sim.camera_model import RealisticCamera
            self.real_camera = RealisticCamera(camera_model, self.camera.width, self.camera.height,
                                                self.camera.K(), seed=self.seed)

    # ------------------------------------------------------------------ state
    @property
    def camera_model(self):
        """The realistic camera's CameraModel, or None for the ideal camera."""
        return None if self.real_camera is None else self.real_camera.model

    @property
    def pose(self) -> Tuple[float, float, float]:
        """The true robot (x [m], y [m], yaw [rad]) in map: the simulator's and the
        evaluation's; the robot knows only :attr:`odom_pose` (and what it makes of it)."""
        return (float(self._pose[0]), float(self._pose[1]), float(self._pose[2]))

    @property
    def odom_pose(self) -> Tuple[float, float, float]:
        """The wheel odometry's (x, y, yaw) in odom (odom's origin is map's at the start)."""
        return self.odometry.pose

    @property
    def velocity(self) -> Tuple[float, float]:
        """The base's actual (v [m/s], omega [rad/s]) after the acceleration limits."""
        return (float(self.v), float(self.omega))

    @property
    def blocked(self) -> bool:
        """True from a collision until the robot has moved 5 cm away from where it hit."""
        return self._blocked

    @property
    def placards(self):
        return self.world.placards

    @property
    def distractors(self):
        return self.world.distractors

    def wall_cells(self) -> np.ndarray:
        """(N, 2) (row, col) of the ground-truth wall cells that border free space."""
        return self.world.wall_cells()

    def wall_distance(self, x: float, y: float) -> float:
        """Distance [m] from (x, y) to the nearest wall cell (a square of the grid:
        occupied, unknown or the grid's border), exact up to the robot's radius and two
        cells; farther, a lower bound above that. 0 inside a wall cell or outside the
        grid. (The distance between cell centres at the cell holding (x, y) is off by up
        to 3.5 cm: it counted contacts where the disc was 1.6 cm clear of the wall, and
        missed overlaps of about a centimetre.)"""
        world = self.world
        res = world.resolution
        r, c = world.world_to_cell(x, y)
        h, w = self._clearance.shape
        if not (0 <= r < h and 0 <= c < w):
            return 0.0
        near = self.robot.radius_m + 2.0 * res
        if self._clearance[r, c] - math.sqrt(2.0) * res >= near:
            return float(self._clearance[r, c]) - math.sqrt(2.0) * res   # far: a lower bound
        n = int(math.ceil(near / res)) + 1
        r0, c0 = max(r - n, 0), max(c - n, 0)
        win = world.grid[r0:r + n + 1, c0:c + n + 1] != 0
        # the grid's outermost cells count as walls (as in the clearance map)
        if r0 == 0:
            win[0, :] = True
        if c0 == 0:
            win[:, 0] = True
        if r + n + 1 >= h:
            win[-1, :] = True
        if c + n + 1 >= w:
            win[:, -1] = True
        rows, cols = np.nonzero(win)
        if rows.size == 0:
            return near
        ox, oy = world.origin[0], world.origin[1]
        dx = np.maximum(np.abs(ox + (cols + c0 + 0.5) * res - x) - 0.5 * res, 0.0)
        dy = np.maximum(np.abs(oy + (rows + r0 + 0.5) * res - y) - 0.5 * res, 0.0)
        return float(np.sqrt((dx * dx + dy * dy).min()))

    def in_collision(self, x: float, y: float) -> bool:
        """True when a robot centred at (x, y) would overlap a wall cell."""
        return self.wall_distance(x, y) < self.robot.radius_m

    def set_pose(self, x: float, y: float, yaw: float, check: bool = True) -> None:
        """Teleport the robot (stops it). Raises ValueError on a colliding pose when ``check``."""
        if check and self.in_collision(x, y):
            raise ValueError(f"pose ({x:.2f}, {y:.2f}) collides with a wall")
        self._pose[:] = (x, y, math.atan2(math.sin(yaw), math.cos(yaw)))
        self.odometry.reset(self.pose)
        self.v = self.omega = 0.0
        self._blocked = False

    def T_map_base(self, pose=None) -> np.ndarray:
        """The true pose of base_link in map (or of ``pose``)."""
        return planar_matrix(self._pose if pose is None else pose)

    def T_odom_base(self) -> np.ndarray:
        """base_link in odom as the wheel odometry has it."""
        return planar_matrix(self.odometry.pose)

    def T_base_optical(self) -> np.ndarray:
        """The colour camera's optical frame in base_link."""
        return self.T_base_camera_link() @ self.T_camera_link_optical()

    def T_base_camera_link(self) -> np.ndarray:
        c = self.camera
        T = np.eye(4)
        ct, st = math.cos(c.tilt_rad), math.sin(c.tilt_rad)
        T[:3, :3] = np.array([[ct, 0.0, st], [0.0, 1.0, 0.0], [-st, 0.0, ct]])
        T[:3, 3] = (c.x_m, 0.0, c.z_m)
        return T

    @staticmethod
    def T_camera_link_optical() -> np.ndarray:
        T = np.eye(4)
        T[:3, :3] = R_LINK_OPTICAL
        return T

    def T_map_camera(self, pose=None) -> np.ndarray:
        """Pose of camera_rgb_optical_frame in map."""
        return self.T_map_base(pose) @ self.T_base_optical()

    # ------------------------------------------------------------------ motion
    def step(self, dt: float, v: float = 0.0, omega: float = 0.0) -> bool:
        """Advance the clock by ``dt`` [s] driving with commanded (v [m/s], omega [rad/s])
        (or ``step(dt, (v, omega))``),
        limited in speed and acceleration. Returns False when a wall stopped the motion:
        the robot stays at its last free position, its forward speed drops to zero (it
        still turns: a round base turns in place against a wall), and a collision is
        counted once per contact."""
        if isinstance(v, (tuple, list, np.ndarray)):  # step(dt, (v, omega)): a cmd_vel pair
            v, omega = float(v[0]), float(v[1])
        if dt <= 0:
            raise ValueError("dt must be > 0")
        rb = self.robot
        v_cmd = float(np.clip(v, -rb.max_v, rb.max_v)) if math.isfinite(v) else 0.0
        w_cmd = float(np.clip(omega, -rb.max_omega, rb.max_omega)) if math.isfinite(omega) else 0.0
        self.v += float(np.clip(v_cmd - self.v, -rb.max_acc * dt, rb.max_acc * dt))
        self.omega += float(np.clip(w_cmd - self.omega, -rb.max_alpha * dt, rb.max_alpha * dt))
        self.time += dt
        # the wheels turn through the whole step, whether or not a wall stops the base
        self.odometry.integrate(self.v * dt, self.omega * dt)
        n = max(1, int(math.ceil(abs(self.v) * dt / rb.max_substep_m)))
        h = dt / n
        x, y, th = self._pose
        for k in range(n):
            x2, y2, th2 = arc_step(x, y, th, self.v, self.omega, h)
            if abs(self.v) > 0 and self.in_collision(x2, y2) and \
                    not self._escaping(x, y, x2, y2):
                # The wall stops the translation; a round base still turns in place (its
                # footprint does not change), so the rest of the step's rotation is kept.
                th += self.omega * h * (n - k)
                self._pose[:] = (x, y, math.atan2(math.sin(th), math.cos(th)))
                self.v = 0.0
                if not self._blocked:
                    self.collisions += 1
                self.bumper = self._bumper_zone(x2, y2, th)
                self._blocked = True
                self._blocked_at = (x, y)
                return False
            x, y, th = x2, y2, th2
        self._pose[:] = (x, y, math.atan2(math.sin(th), math.cos(th)))
        # one contact is one collision: creeping on against the same wall does not count again
        if self._blocked and math.hypot(x - self._blocked_at[0], y - self._blocked_at[1]) > 0.05:
            self._blocked = False
        return True

    def _bumper_zone(self, x: float, y: float, yaw: float) -> Optional[str]:
        """The bumper a robot at (x, y, yaw) presses: the zone around the bearing of the
        nearest wall cell it overlaps (None behind the robot)."""
        world = self.world
        res = world.resolution
        r, c = world.world_to_cell(x, y)
        n = int(math.ceil(self.robot.radius_m / res)) + 1
        r0, c0 = max(r - n, 0), max(c - n, 0)
        rows, cols = np.nonzero(world.grid[r0:r + n + 1, c0:c + n + 1] != 0)
        if rows.size == 0:
            return None
        wx = world.origin[0] + (cols + c0 + 0.5) * res
        wy = world.origin[1] + (rows + r0 + 0.5) * res
        i = int(np.argmin((wx - x) ** 2 + (wy - y) ** 2))
        b = math.atan2(wy[i] - y, wx[i] - x) - yaw
        bearing = math.atan2(math.sin(b), math.cos(b))
        if abs(bearing) > math.pi / 2:
            return None
        return "left" if bearing > math.pi / 6 else "right" if bearing < -math.pi / 6 else "centre"

    def bumper_points(self, height_m: float = 0.2) -> np.ndarray:
        """Where the last contact pressed a bumper, as kobuki_bumper2pc reports it: (N, 3)
        points in base_link at the bumper's edge (radius + BUMPER_EDGE_OFFSET_M, ``height_m``
        up), one per pressed zone; empty when none. Reading clears it."""
        zone, self.bumper = self.bumper, None
        if zone is None:
            return np.zeros((0, 3))
        a, r = BUMPER_ZONES[zone], self.robot.radius_m + BUMPER_EDGE_OFFSET_M
        return np.array([[r * math.cos(a), r * math.sin(a), height_m]])

    def _escaping(self, x, y, x2, y2) -> bool:
        """Moving from a colliding pose to one with more clearance is allowed (so that a
        robot teleported against a wall can back away)."""
        here = self.wall_distance(x, y)
        return here < self.robot.radius_m and self.wall_distance(x2, y2) >= here

    # ------------------------------------------------------------------ rendering
    def _cull_walls(self, T_map_cam: np.ndarray) -> None:
        """Hide the wall tiles wholly behind the camera or outside its horizontal view
        wedge (conservative: a tile is hidden only when all its corners are outside the
        same bounding plane)."""
        if len(self._wall_geoms) == 0:
            return
        fwd = T_map_cam[:2, 2]
        nf = float(np.hypot(*fwd))
        visible = np.ones(len(self._wall_geoms), bool)
        if self.cull and nf > 0.5:  # (a steeply tilted camera sees everything nearby)
            f = fwd / nf
            c = T_map_cam[:2, 3]
            b = self._wall_boxes
            corners = np.stack([b[:, [0, 1]], b[:, [2, 1]], b[:, [2, 3]], b[:, [0, 3]]], axis=1) - c
            ca, sa = math.cos(CULL_HALF_ANGLE_RAD), math.sin(CULL_HALF_ANGLE_RAD)
            # outward normals of the wedge's planes: behind, left edge, right edge
            n_left = np.array([-f[0] * sa - f[1] * ca, -f[1] * sa + f[0] * ca])
            n_right = np.array([-f[0] * sa + f[1] * ca, -f[1] * sa - f[0] * ca])
            for n in (-f, n_left, n_right):
                visible &= ~np.all(corners @ n > 0.0, axis=1)
            inside = ((c[0] >= b[:, 0]) & (c[0] <= b[:, 2]) & (c[1] >= b[:, 1]) & (c[1] <= b[:, 3]))
            visible |= inside
        self.model.geom_group[self._wall_geoms] = np.where(visible, 0, HIDDEN_GROUP)

    def _render_pass(self, T_map_cam: np.ndarray, w: int, h: int, segment: bool):
        mj = self._mj
        self._cull_walls(T_map_cam)
        R = T_map_cam[:3, :3] @ R_OPTICAL_MJCAM
        self.data.cam_xpos[0] = T_map_cam[:3, 3]
        self.data.cam_xmat[0] = R.reshape(-1)
        self._scene.flags[mj.mjtRndFlag.mjRND_SEGMENT] = segment
        self._scene.flags[mj.mjtRndFlag.mjRND_IDCOLOR] = segment
        mj.mjv_updateScene(self.model, self.data, self._opt, None, self._cam,
                           mj.mjtCatBit.mjCAT_ALL, self._scene)
        rect = mj.MjrRect(0, 0, w, h)
        mj.mjr_render(rect, self._scene, self._ctx)
        rgb = np.empty((h, w, 3), np.uint8)
        if segment:
            mj.mjr_readPixels(rgb, None, rect, self._ctx)
            return cv2.flip(rgb, 0), None
        depth = np.empty((h, w), np.float32)
        mj.mjr_readPixels(rgb, depth, rect, self._ctx)
        return cv2.flip(rgb, 0), cv2.flip(depth, 0)  # OpenGL rows run bottom-up

    def render(self, mask: bool = False, width: Optional[int] = None, height: Optional[int] = None,
               pose: Optional[Tuple[float, float, float]] = None, noise: bool = True) -> Frame:
        """An RGB-D frame from the robot's camera (or from robot ``pose``); the instance
        mask too when ``mask``. ``width``/``height`` at most the configured size (same
        field of view)."""
        cam = self.camera
        w, h = int(width or cam.width), int(height or cam.height)
        if w > cam.width or h > cam.height or w < 1 or h < 1:
            raise ValueError(f"render size {w}x{h} outside 1..{cam.width}x{cam.height}")
        self._gl.make_current()
        still = pose is not None    # a view from elsewhere: a camera standing still there
        pose = self.pose if pose is None else tuple(float(v) for v in pose)
        T = self.T_map_camera(pose)
        rgb, zbuf = self._render_pass(T, w, h, segment=False)
        # z-buffer (zero at the near plane) -> metres along the optical axis:
        # z = n f / ((1 - d) (f - n) + n)
        n, f = self._znear, self._zfar
        depth_true = np.empty((h, w), np.float32)
        np.multiply(zbuf, -(f - n), out=depth_true)
        depth_true += f
        np.divide(n * f, depth_true, out=depth_true)
        depth = depth_true.copy()
        if noise and cam.depth_noise:
            sigma = depth - 0.4
            np.square(sigma, out=sigma)
            sigma *= 0.0019 * self.appearance.depth_noise_scale
            sigma += 0.0012 * self.appearance.depth_noise_scale
            sigma *= self._noise_slice(self._depth_bank, self._rng_depth, h * w).reshape(h, w)
            depth += sigma
        # REP 118: NaN where there is no reading; a reading never leaves the valid range
        lo, hi = cam.min_range_m, cam.max_range_m
        depth[(depth_true < lo) | (depth_true > hi) | (depth < lo) | (depth > hi)] = np.nan
        D = None
        real = self.real_camera if (noise and (w, h) == (cam.width, cam.height)) else None
        if real is not None:
            depth = real.depth(depth, depth_true, rgb)
            rgb = real.rgb(rgb, depth_true, self.T_base_optical(),
                           0.0 if still else self.v, 0.0 if still else self.omega, self.time)
            D = real.D if real.model.distorted else None
        elif noise and cam.rgb_noise and self._rgb_bank is not None:
            # signed noise as two saturating uint8 passes (OpenCV SIMD, ~10x numpy int16)
            off = int(self._rng_rgb.integers(0, self._rgb_bank.shape[1] - h * w * 3 + 1))
            pos = self._rgb_bank[0, off:off + h * w * 3].reshape(h, w * 3)
            neg = self._rgb_bank[1, off:off + h * w * 3].reshape(h, w * 3)
            flat = cv2.subtract(cv2.add(rgb.reshape(h, w * 3), pos), neg)
            rgb = flat.reshape(h, w, 3)
        frame = Frame(rgb=rgb, depth=depth, K=cam.K(w, h), T_map_camera=T, stamp=self.time,
                      pose=pose, depth_true=depth_true, D=D)
        if mask:
            frame.mask = self.render_mask(T, w, h)
            frame.labels = {k: dict(v) for k, v in self.labels.items()}
        return frame

    @staticmethod
    def _noise_slice(bank: np.ndarray, rng: np.random.Generator, n: int) -> np.ndarray:
        off = int(rng.integers(0, len(bank) - n + 1))
        return bank[off:off + n]

    def render_mask(self, T_map_cam: np.ndarray, w: int, h: int) -> np.ndarray:
        """(H, W) int32 instance ids of the ground-truth segmentation pass."""
        seg, _ = self._render_pass(T_map_cam, w, h, segment=True)
        seg = seg.astype(np.int32)
        sid = seg[..., 0] + (seg[..., 1] << 8) + (seg[..., 2] << 16) - 1  # scene geom index
        ng = self._scene.ngeom
        objid = np.full(ng + 1, self.model.ngeom, np.int32)
        for i in range(ng):
            g = self._scene.geoms[i]
            if g.objtype == self._mj.mjtObj.mjOBJ_GEOM:
                objid[i] = g.objid
        sid = np.where((sid >= 0) & (sid < ng), sid, ng)
        return self._geom_instance[objid[sid]]

    # ------------------------------------------------------------------ ground truth
    def visible_signs(self, frame: Frame, min_pixels: int = 20, classes=("placard", "distractor")
                      ) -> List[dict]:
        """Signs seen in ``frame``: id, class, text, image corners (4, 2) [px] (top-left,
        top-right, bottom-right, bottom-left), distance [m], angle off the normal [deg],
        visible pixels (from the mask when the frame has one, else from the depth test of
        a 5x5 grid of points on the sign)."""
        T_true = true_camera(frame)
        T_cam_map = np.linalg.inv(T_true)
        cam_pos = T_true[:3, 3]
        out = []
        counts = None
        if frame.mask is not None:
            counts = np.bincount(frame.mask.ravel(), minlength=FIRST_SIGN_INSTANCE + len(self.world.signs()))
        for inst, s in self._sign_by_instance.items():
            cls = self.labels[inst]["class"]
            if cls not in classes:
                continue
            to_cam = cam_pos - s.centre
            dist = float(np.linalg.norm(to_cam))
            if np.dot(to_cam, s.normal) <= 0 or dist > 30.0:
                continue
            corners = s.corners()
            pc = (T_cam_map[:3, :3] @ corners.T).T + T_cam_map[:3, 3]
            if np.any(pc[:, 2] < 0.05):
                continue
            uv = (frame.K @ pc.T).T
            uv = uv[:, :2] / uv[:, 2:3]
            if counts is not None:
                pix = int(counts[inst])
            else:
                pix = self._depth_test(s, frame, T_cam_map)
            if pix < min_pixels:
                continue
            angle = math.degrees(math.acos(min(1.0, float(np.dot(to_cam / dist, s.normal)))))
            out.append({"id": s.id, "class": cls, "text": s.text, "corners_px": uv.tolist(),
                        "distance_m": dist, "angle_deg": angle, "pixels": pix,
                        **({"kind": s.kind} if cls == "distractor" else {})})
        return out

    def seen_wall_cells(self, frame: Frame, stride: int = 4) -> np.ndarray:
        """(N, 2) unique (row, col) of the ground-truth wall cells the camera sees in
        ``frame`` within its depth range (0.5-4.5 m): every ``stride``-th pixel's
        noise-free depth back-projected to map, pushed 2 cm on along its ray into the
        wall. The ground truth of the paper's wall coverage."""
        cam = self.camera
        d = frame.depth_true[::stride, ::stride]
        h, w = frame.depth_true.shape
        v, u = np.mgrid[0:h:stride, 0:w:stride]
        ok = (d >= cam.min_range_m) & (d <= cam.max_range_m)
        if not ok.any():
            return np.zeros((0, 2), int)
        K = frame.K
        z = d[ok].astype(np.float64)
        rays = np.stack([(u[ok] - K[0, 2]) / K[0, 0], (v[ok] - K[1, 2]) / K[1, 1], np.ones_like(z)])
        p_cam = rays * z
        p_cam += rays / np.linalg.norm(rays, axis=0) * 0.02
        T_true = true_camera(frame)
        R, t = T_true[:3, :3], T_true[:3, 3:4]
        p_map = R @ p_cam + t
        keep = (p_map[2] > 0.02) & (p_map[2] < self.world.wall_height - 0.02)  # not floor/ceiling
        res, (ox, oy) = self.world.resolution, self.world.origin
        rows = np.floor((p_map[1, keep] - oy) / res).astype(int)
        cols = np.floor((p_map[0, keep] - ox) / res).astype(int)
        H, W = self.world.grid.shape
        inb = (rows >= 0) & (rows < H) & (cols >= 0) & (cols < W)
        rows, cols = rows[inb], cols[inb]
        wall = self.world.grid[rows, cols] == 100
        cells = np.stack([rows[wall], cols[wall]], axis=1)
        return np.unique(cells, axis=0) if len(cells) else cells.reshape(0, 2)

    def _depth_test(self, s: Sign, frame: Frame, T_cam_map) -> int:
        """Estimated visible pixels: the share of 25 points on the sign that are in the
        image and not hidden (noise-free depth) times the sign's projected area."""
        from placard_discovery.world.model import sign_axes
        r, u, _ = sign_axes(s.normal)
        g = np.linspace(-0.4, 0.4, 5)
        pts = np.array([s.centre + r * a * s.width + u * b * s.height for a in g for b in g])
        pc = (T_cam_map[:3, :3] @ pts.T).T + T_cam_map[:3, 3]
        uv = (frame.K @ pc.T).T
        uv = uv[:, :2] / uv[:, 2:3]
        h, w = frame.depth_true.shape
        ok = 0
        for (x, y), z in zip(uv, pc[:, 2]):
            xi, yi = int(round(x)), int(round(y))
            if 0 <= xi < w and 0 <= yi < h and abs(frame.depth_true[yi, xi] - z) < 0.02 + 0.01 * z:
                ok += 1
        corners = s.corners()
        cc = (T_cam_map[:3, :3] @ corners.T).T + T_cam_map[:3, 3]
        q = (frame.K @ cc.T).T
        q = q[:, :2] / q[:, 2:3]
        area = 0.5 * abs(np.dot(q[:, 0], np.roll(q[:, 1], 1)) - np.dot(q[:, 1], np.roll(q[:, 0], 1)))
        return int(area * ok / len(pts))

    def close(self) -> None:
        """Free the GL resources."""
        if getattr(self, "_ctx", None) is not None:
            self._gl.make_current()
            self._ctx.free()
            self._ctx = None
        if getattr(self, "_gl", None) is not None:
            self._gl.free()
            self._gl = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
