"""Training and test frames for the passive placard detector, auto-labelled from the
simulator's ground-truth instance mask (the paper auto-labelled YOLOv2's training set by
recolouring the placards in Gazebo; here the mask pass plays that part).

A frame is rendered at the camera's 640 x 480 from a random free robot pose and stored
downscaled to the detector's input (320 x 240, ``cv2.INTER_AREA``, as
:class:`~placard_discovery.perception.detector.Detector` does at run time). Its boxes
are in 640 x 480 pixels (x right, y down, edges: ``x_max`` is one past the last column):

* every sign seen by at least ``MIN_PIXELS`` mask pixels gets a row: class (placard or
  distractor), box = bounding box of its mask pixels, distance [m], visible share;
* ``occluded``: less than ``OCCLUDED_BELOW`` of the sign's projected quad (clipped to the
  image) is visible, or the quad runs out of the image;
* a placard box is a training *target* when it is at least ``MIN_BOX_HEIGHT_PX`` (8 px)
  high; smaller or mostly hidden placards are *ignored* (no loss either way).

Poses: a share ``aim_share`` looks at a random sign (placard or distractor) from
0.6-4.5 m and up to 70 deg off its normal with the sign anywhere in the view; the rest
are uniform over free space with a uniform heading (empty walls, doors, distractors).

Training worlds are procedural offices over many seeds and gdc_2; ``TEST_WORLDS``
(gdc_3ne, gdc_4: the detector's held-out frames) and every world whose role is test
(worlds/README.md) are refused by the training generator, and the offices never take a
seed reserved for the test or development floors (5001-5999, 9001-9999:
:func:`~placard_discovery.world.floorplan.reserved_role`).
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Callable, Iterable, List, Optional, Sequence, Tuple

import numpy as np

TEST_WORLDS = ("gdc_3ne", "gdc_4")
TRAIN_GDC_WORLDS = ("gdc_2",)
MIN_PIXELS = 6                  # a sign needs this many mask pixels (640 x 480) to get a row
MIN_BOX_HEIGHT_PX = 8.0         # placard targets: box height >= ... [px at 640 x 480]
OCCLUDED_BELOW = 0.75           # visible share of the projected quad under which it is occluded
CLASS_PLACARD, CLASS_DISTRACTOR = 1, 2
# box table columns
COLUMNS = ("frame", "cls", "x_min", "y_min", "x_max", "y_max", "occluded", "distance_m",
           "visible")


@dataclass
class FrameSet:
    """Rendered frames and their boxes."""
    images: np.ndarray          # (N, h, w, 3) uint8 rgb at the detector input size
    boxes: np.ndarray           # (M, len(COLUMNS)) float32, boxes in source pixels
    source_size: Tuple[int, int]  # (width, height) of the rendered frames [px]
    meta: dict

    def __len__(self) -> int:
        return len(self.images)

    def frame_boxes(self, i: int) -> np.ndarray:
        return self.boxes[self.boxes[:, 0] == i]

    def targets(self, i: int) -> Tuple[np.ndarray, np.ndarray]:
        """(targets (K, 4), ignored (L, 4)) placard boxes of frame ``i`` in source px."""
        b = self.frame_boxes(i)
        b = b[b[:, 1] == CLASS_PLACARD]
        h = b[:, 5] - b[:, 3]
        keep = (h >= MIN_BOX_HEIGHT_PX) & (b[:, 8] >= 0.5)
        return b[keep, 2:6], b[~keep, 2:6]

    def subset(self, idx: Sequence[int]) -> "FrameSet":
        idx = np.asarray(idx, int)
        remap = -np.ones(len(self), int)
        remap[idx] = np.arange(len(idx))
        rows = self.boxes[np.isin(self.boxes[:, 0].astype(int), idx)].copy()
        rows[:, 0] = remap[rows[:, 0].astype(int)]
        meta = dict(self.meta)
        for key in ("frame_world", "frame_look"):   # per-frame lists follow the frames
            if len(meta.get(key, ())) == len(self):
                meta[key] = [meta[key][i] for i in idx]
        return FrameSet(self.images[idx], rows, self.source_size, meta)

    def save(self, path) -> Path:
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp.npz")
        np.savez(tmp, images=self.images, boxes=self.boxes,
                 source_size=np.array(self.source_size, np.int32),
                 meta=np.array(json.dumps(self.meta)))
        tmp.replace(path)
        return path

    @staticmethod
    def load(path) -> "FrameSet":
        with np.load(path, allow_pickle=False) as z:
            return FrameSet(z["images"], z["boxes"], tuple(int(v) for v in z["source_size"]),
                            json.loads(str(z["meta"])))


@dataclass
class RenderSpec:
    """What to render: frames per world, and the pose mixture."""
    aim_share: float = 0.6          # share of frames aimed at a sign
    placard_aim_share: float = 0.65  # of those, the share aimed at a placard (else a distractor)
    min_dist_m: float = 0.6
    max_dist_m: float = 4.5
    max_angle_deg: float = 70.0
    yaw_jitter_deg: float = 26.0    # the sign lands anywhere across the 58 deg view
    clearance_m: float = 0.3        # the robot radius (placard_discovery.robot) + margin
    input_size: Tuple[int, int] = (320, 240)


def free_poses_sampler(world, clearance_m: float):
    """Function rng -> (x, y) of a random free cell centre with the given clearance."""
    from placard_discovery.world.placement import clearance_m as clearance_map
    clear = clearance_map(world.grid, world.resolution)
    cells = np.argwhere(clear >= clearance_m)
    if len(cells) == 0:
        raise ValueError(f"world {world.name}: no free cell with {clearance_m} m clearance")

    def sample(rng):
        r, c = cells[int(rng.integers(len(cells)))]
        x, y = world.cell_to_world(int(r), int(c))
        h = world.resolution / 2
        return x + rng.uniform(-h, h), y + rng.uniform(-h, h)
    return sample


def sample_pose(sim, rng: np.random.Generator, spec: RenderSpec, uniform) -> Tuple[float, float, float]:
    """A random free robot pose (see module doc)."""
    world = sim.world
    if rng.random() < spec.aim_share:
        pool = world.placards if (rng.random() < spec.placard_aim_share or not world.distractors) \
            else world.distractors
        if pool:
            for _ in range(30):
                s = pool[int(rng.integers(len(pool)))]
                d = rng.uniform(spec.min_dist_m, spec.max_dist_m)
                a = math.radians(rng.uniform(-spec.max_angle_deg, spec.max_angle_deg))
                n = s.normal[:2] / np.linalg.norm(s.normal[:2])
                dirv = np.array([n[0] * math.cos(a) - n[1] * math.sin(a),
                                 n[0] * math.sin(a) + n[1] * math.cos(a)])
                x, y = s.centre[:2] + d * dirv
                if sim.in_collision(x, y) or not world.is_free(x, y):
                    continue
                yaw = math.atan2(s.centre[1] - y, s.centre[0] - x)
                yaw += math.radians(rng.uniform(-spec.yaw_jitter_deg, spec.yaw_jitter_deg))
                return float(x), float(y), float(yaw)
    x, y = uniform(rng)
    return float(x), float(y), float(rng.uniform(-math.pi, math.pi))


def label_frame(sim, frame) -> List[list]:
    """Box rows (without the frame column) of the signs seen in ``frame`` (needs its mask)."""
    import cv2
    h, w = frame.mask.shape
    rows = []
    for s in sim.visible_signs(frame, min_pixels=MIN_PIXELS):
        inst = next(k for k, v in frame.labels.items() if v.get("id") == s["id"])
        ys, xs = np.nonzero(frame.mask == inst)
        if len(xs) < MIN_PIXELS:
            continue
        q = np.asarray(s["corners_px"], float)
        truncated = bool((q[:, 0] < -0.5).any() or (q[:, 0] > w - 0.5).any()
                         or (q[:, 1] < -0.5).any() or (q[:, 1] > h - 0.5).any())
        canvas = np.zeros((h, w), np.uint8)
        cv2.fillConvexPoly(canvas, np.round(q * 16).astype(np.int32), 1, lineType=cv2.LINE_8, shift=4)
        area = int(canvas.sum())
        visible = min(1.0, len(xs) / area) if area > 0 else 0.0
        occluded = truncated or visible < OCCLUDED_BELOW
        cls = CLASS_PLACARD if s["class"] == "placard" else CLASS_DISTRACTOR
        rows.append([cls, xs.min(), ys.min(), xs.max() + 1, ys.max() + 1, float(occluded),
                     s["distance_m"], visible])
    return rows


def iter_frames(sim, n: int, rng: np.random.Generator, spec: RenderSpec,
                camera_rng: Optional[np.random.Generator] = None, motion: str = "bench"):
    """Render ``n`` labelled frames in ``sim``: yields (rgb at the camera's size, rows,
    pose) per frame. With ``camera_rng`` each frame is seen through a realistic camera
    and motion drawn from it (:func:`realistic_view`: blur from the motion, settled
    auto-exposure, gain noise, distortion rectified, JPEG; the motion from the mix
    ``motion`` of :func:`realistic_motion`), at the poses ``rng`` gives without it; the
    labels are the pinhole frame's, which the rectified image (P = K) shares."""
    uniform = free_poses_sampler(sim.world, spec.clearance_m)
    realistic = camera_rng is not None
    if realistic:
        from placard_discovery.perception.rectify import Rectifier
        rectifier, T_base_cam = Rectifier(), sim.T_base_optical()
    for _ in range(n):
        pose = sample_pose(sim, rng, spec, uniform)
        sim.set_pose(*pose, check=False)
        frame = sim.render(mask=True, pose=pose, noise=not realistic)
        rgb = frame.rgb
        if realistic:
            rgb = drawn_realistic_view(camera_rng, frame.rgb, frame.depth_true, frame.K, T_base_cam,
                                       rectifier, motion)
        yield rgb, label_frame(sim, frame), pose


def training_worlds(n_procedural: int, seed: int, ragged: bool = False) -> List[Tuple[str, Callable]]:
    """(name, factory) of the training worlds: procedural offices of varied sizes over
    ``n_procedural`` seeds, then gdc_2. Never the test worlds. ``ragged``: the offices'
    SLAM-map-like copies (:func:`~placard_discovery.world.ragged.ragged_copy`, same
    names) and no gdc_2. The office seeds are drawn from [0, 2^30) and skip the seeds
    reserved for the test and development floors (none of the committed models' seeds
    drew one, so skipping changes none of their worlds)."""
    from placard_discovery.world import load_world
    from placard_discovery.world.floorplan import reserved_role
    from placard_discovery.world.procedural import generate_office
    from placard_discovery.world.ragged import ragged_copy
    rng = np.random.default_rng([seed, 0xDE7])
    out = []
    for k in range(n_procedural):
        s = int(rng.integers(1 << 30))
        while reserved_role(s) is not None:   # a floor's seed (and its ragged noise): never
            s = int(rng.integers(1 << 30))
        wm, hm = float(rng.uniform(16, 36)), float(rng.uniform(12, 18))
        cm, dr = float(rng.uniform(1.6, 2.6)), float(rng.uniform(0.6, 1.5))

        def office(s=s, wm=wm, hm=hm, cm=cm, dr=dr):
            w = generate_office(f"office_{s}", seed=s, width_m=wm, height_m=hm, corridor_m=cm,
                                distractor_ratio=dr)
            return ragged_copy(w, seed=s, distractor_ratio=dr) if ragged else w
        out.append((f"office_{s}", office))
    if not ragged:
        for name in TRAIN_GDC_WORLDS:
            out.append((name, lambda name=name: load_world(name)))
    return out


def refuse_test_role(world, name: str) -> None:
    """Raise ValueError when ``world`` (built for training as ``name``) has the role test."""
    if getattr(world, "role", None) == "test":
        raise ValueError(f"world {name}: its role is test; no training data ever comes "
                         f"from a test world (worlds/README.md)")


def iter_dataset(worlds: Iterable[Tuple[str, Callable]], frames_per_world: Sequence[int],
                 seed: int, spec: Optional[RenderSpec] = None, test: bool = False,
                 appearance: int = 0, realistic: bool = False, motion: str = "bench"):
    """Labelled frames over ``worlds`` (one simulator appearance seed per world, drawn from
    ``seed`` and ``appearance``; ``frames_per_world[k]`` frames from world k; through a
    realistic camera per frame when ``realistic``, its motion from the mix ``motion``, see
    :func:`iter_frames`): yields
    (world name, rgb at the camera's size, rows). Test worlds only when ``test`` (and
    then only them)."""
    from placard_discovery.sim import Simulator
    spec = spec or RenderSpec()
    # appearance 0 keeps the seeds of the first release (its cached frames stay valid)
    key = (lambda *k: [seed, *k]) if appearance == 0 else (lambda *k: [seed, *k, appearance])
    for k, ((name, factory), n) in enumerate(zip(worlds, frames_per_world)):
        if (name in TEST_WORLDS) != test:
            raise ValueError(f"world {name}: test worlds {TEST_WORLDS} are "
                             f"{'the only' if test else 'never'} {'test' if test else 'training'} worlds")
        world = factory()
        if not test:
            refuse_test_role(world, name)
        sim = Simulator(world, seed=int(np.random.default_rng(key(k)).integers(1 << 30)))
        try:
            camera_rng = np.random.default_rng(key(k, 11)) if realistic else None
            for rgb, rows, _ in iter_frames(sim, int(n), np.random.default_rng(key(k, 7)), spec,
                                            camera_rng, motion):
                yield name, rgb, rows
        finally:
            sim.close()


def render_dataset(worlds: Iterable[Tuple[str, Callable]], frames_per_world: Sequence[int],
                   seed: int, spec: Optional[RenderSpec] = None, test: bool = False,
                   desc: str = "render", appearance: int = 0, position: int = 0,
                   realistic: bool = False, motion: str = "bench") -> FrameSet:
    """Render a labelled :class:`FrameSet` (see :func:`iter_dataset`), frames stored at
    ``spec.input_size``."""
    import cv2
    from tqdm import tqdm
    spec = spec or RenderSpec()
    worlds = list(worlds)
    W, H = spec.input_size
    total = int(sum(frames_per_world))
    images = np.empty((total, H, W, 3), np.uint8)
    all_rows, names = [], []
    with tqdm(total=total, desc=desc, unit="frame", dynamic_ncols=True, position=position) as bar:
        for i, (name, rgb, rows) in enumerate(iter_dataset(worlds, frames_per_world, seed, spec,
                                                           test, appearance, realistic, motion)):
            images[i] = rgb if rgb.shape[:2] == (H, W) else cv2.resize(rgb, (W, H), interpolation=cv2.INTER_AREA)
            all_rows += [[i] + r for r in rows]
            names.append(name)
            bar.update(1)
    boxes = np.array(all_rows, np.float32).reshape(-1, len(COLUMNS))
    meta = {"worlds": [w[0] for w in worlds], "frames_per_world": [int(v) for v in frames_per_world],
            "frame_world": names, "seed": seed, "appearance": appearance, "realistic": realistic,
            "motion": motion if realistic else None, "spec": asdict(spec), "columns": list(COLUMNS)}
    return FrameSet(images, boxes, (640, 480), meta)


def frames_per_world(n_frames: int, n_procedural: int, gdc_share: float) -> List[int]:
    """Frames per training world: the procedural ones share what gdc_share leaves
    (with no procedural world, gdc_2 takes all)."""
    n_gdc = n_frames if n_procedural == 0 else int(round(n_frames * gdc_share))
    per = [(n_frames - n_gdc) // n_procedural] * n_procedural if n_procedural else []
    if per:
        per[-1] += n_frames - n_gdc - sum(per)
    per += [n_gdc // len(TRAIN_GDC_WORLDS)] * len(TRAIN_GDC_WORLDS)
    per[-1] += n_frames - sum(per)
    return per


def _render_part(n_procedural: int, per: List[int], seed: int, look: int,
                 path: Optional[str], ragged: bool = False, realistic: bool = False,
                 motion: str = "bench") -> FrameSet:
    """One part of the training set (see :func:`training_set`), saved to ``path``:
    every training world (``n_procedural`` > 0), the SLAM-map buildings alone (0), or
    (``ragged``) the offices' SLAM-map-like copies; seen through realistic cameras when
    ``realistic``, moving as the mix ``motion`` draws."""
    what = "SLAM buildings, " if n_procedural == 0 else ("ragged offices, " if ragged else "")
    what += (f"realistic camera ({motion}), " if realistic else "")
    fs = render_dataset(training_worlds(n_procedural, seed, ragged), per, seed, appearance=look,
                        desc=f"render train ({what}look {look})", position=look % 8,
                        realistic=realistic, motion=motion)
    if path is not None:
        fs.save(path)
    return fs


def _call_and_drop(job) -> None:   # a spawned worker's entry point: results stay in its files
    fn, args = job
    fn(*args)


def run_parts(fn: Callable, todo: Sequence[tuple], jobs: int) -> dict:
    """``fn(*t)`` for each ``t`` of ``todo``: in ``jobs`` spawned processes when ``jobs`` > 1
    and there are several (each part then saves its own cache file; returns {}), else
    here in turn (returns {index in todo: result})."""
    if jobs > 1 and len(todo) > 1:
        import multiprocessing as mp
        from concurrent.futures import ProcessPoolExecutor
        with ProcessPoolExecutor(min(jobs, len(todo)), mp_context=mp.get_context("spawn")) as pool:
            list(pool.map(_call_and_drop, [(fn, t) for t in todo]))
        return {}
    return {k: fn(*t) for k, t in enumerate(todo)}


def held_out_worlds(names: Sequence[str]) -> set:
    """The validation worlds among training world ``names``: every 10th procedural office
    (never fewer than one; gdc_2 never)."""
    proc = [n for n in names if n.startswith("office_")]
    return set(proc[::10][:max(1, len(proc) // 10)])


def concat_framesets(parts: Sequence[FrameSet]) -> FrameSet:
    """One :class:`FrameSet` of ``parts`` in order (frame indices renumbered); the meta
    keeps each frame's world (``frame_world``) and look (``frame_look``)."""
    rows, offset = [], 0
    for fs in parts:
        b = fs.boxes.copy()
        b[:, 0] += offset
        rows.append(b)
        offset += len(fs)
    meta = dict(parts[0].meta)
    meta["frame_world"] = [n for fs in parts for n in fs.meta["frame_world"]]
    meta["appearance"] = [fs.meta.get("appearance", 0) for fs in parts]
    meta["frame_look"] = [int(fs.meta.get("appearance", 0)) for fs in parts for _ in range(len(fs))]
    return FrameSet(np.concatenate([fs.images for fs in parts]), np.concatenate(rows),
                    parts[0].source_size, meta)


def held_out_split(fs: FrameSet, looks: int, slam_looks: int):
    """The validation frames of a :func:`training_set` (``looks``, ``slam_looks`` as it
    was built): (per frame, held out?; the held-out worlds; the held-out SLAM look or
    None). Whole worlds are held out, the :func:`held_out_worlds` in every look, and with
    two or more SLAM-building parts the last one: gdc_2 in a look training never saw."""
    val_worlds = held_out_worlds(fs.meta["worlds"])
    val_look = slam_look_ids(looks, slam_looks)[-1] if slam_looks >= 2 else None
    held = [n in val_worlds or a == val_look for n, a in zip(fs.meta["frame_world"], fs.meta["frame_look"])]
    return held, val_worlds, val_look


def slam_look_ids(looks: int, slam_looks: int) -> List[int]:
    """Appearance ids of the SLAM-building-only parts of :func:`training_set`."""
    return list(range(looks, looks + slam_looks))


def ragged_look_ids(looks: int, slam_looks: int, ragged_looks: int) -> List[int]:
    """Appearance ids of the ragged-office parts of :func:`training_set`."""
    start = looks + slam_looks
    return list(range(start, start + ragged_looks))


def realistic_look_ids(looks: int, slam_looks: int, ragged_looks: int, realistic_looks: int) -> List[int]:
    """Appearance ids of the realistic-camera parts of :func:`training_set`."""
    start = looks + slam_looks + ragged_looks
    return list(range(start, start + realistic_looks))


def training_set(n_frames: int, n_procedural: int, seed: int, gdc_share: float = 0.15,
                 cache_dir: Optional[Path] = None, looks: int = 1, extra_gdc_share: float = 0.3,
                 jobs: int = 1, slam_looks: int = 0, slam_frames: int = 0,
                 ragged_looks: int = 0, realistic_looks: int = 0,
                 realistic_motion_mix: str = "bench") -> FrameSet:
    """The training frames: ``n_frames`` over the training worlds with one simulator
    appearance ("look": materials, lights, placard style) each, then ``looks - 1`` more
    parts of ``n_frames // 2`` frames over the same worlds with other looks
    (``extra_gdc_share`` of them in gdc_2, the building most like the test worlds), then
    ``slam_looks`` parts of ``slam_frames`` frames in the SLAM-map training buildings
    alone (gdc_2), each in a look of its own (ids :func:`slam_look_ids`): their faceted
    walls, door frames and narrow corridors are what the procedural offices lack; then
    ``ragged_looks`` parts of ``n_frames // 2`` frames over SLAM-map-like copies of the
    procedural offices (:mod:`~placard_discovery.world.ragged`: rotated against the grid,
    ragged faces), a look each (ids :func:`ragged_look_ids`); then ``realistic_looks`` parts
    of ``n_frames // 2`` frames over the training worlds as the first part spreads them,
    each frame through a realistic camera drawn per frame moving as the mix
    ``realistic_motion_mix`` of :func:`realistic_motion` draws (:func:`iter_frames`), a look
    each (ids :func:`realistic_look_ids`). Each part is cached as
    ``cache_dir/detector_train_<n>_<worlds>_<seed>[_look<a>].npz`` (SLAM parts:
    ``detector_train_slam_<n>_<seed>_look<a>.npz``, ragged ones
    ``detector_train_ragged_<n>_<worlds>_<seed>_look<a>.npz``, realistic ones
    ``detector_train_realistic[_<mix>]_<n>_<worlds>_<seed>_look<a>.npz``, the mix named
    unless "bench"); missing parts are
    rendered in ``jobs`` processes."""
    parts = [(0, n_frames, gdc_share)] + [(a, n_frames // 2, extra_gdc_share) for a in range(1, looks)]
    def cached(name: str) -> Optional[str]:
        return None if cache_dir is None else str(Path(cache_dir) / name)

    todo_all = []   # (n_procedural, frames per world, seed, look, cache path[, ragged]) of every part
    for a, n, g in parts:
        name = f"detector_train_{n_frames}_{n_procedural}_{seed}" + (f"_look{a}" if a else "") + ".npz"
        todo_all.append((n_procedural, frames_per_world(n, n_procedural, g), seed, a, cached(name)))
    for a in slam_look_ids(looks, slam_looks):
        todo_all.append((0, frames_per_world(slam_frames, 0, 1.0), seed, a,
                         cached(f"detector_train_slam_{slam_frames}_{seed}_look{a}.npz")))
    if ragged_looks and n_procedural < 1:
        raise ValueError("ragged parts need procedural worlds (n_procedural >= 1)")
    for a in ragged_look_ids(looks, slam_looks, ragged_looks):
        n = n_frames // 2
        per = [n // n_procedural] * n_procedural
        per[-1] += n - sum(per)
        todo_all.append((n_procedural, per, seed, a,
                         cached(f"detector_train_ragged_{n_frames}_{n_procedural}_{seed}_look{a}.npz"), True))
    if realistic_motion_mix not in MOTION_MIXES:
        raise ValueError(f"realistic_motion_mix {realistic_motion_mix!r}: one of {sorted(MOTION_MIXES)}")
    mix = "" if realistic_motion_mix == "bench" else f"_{realistic_motion_mix}"
    for a in realistic_look_ids(looks, slam_looks, ragged_looks, realistic_looks):
        todo_all.append((n_procedural, frames_per_world(n_frames // 2, n_procedural, gdc_share), seed, a,
                         cached(f"detector_train_realistic{mix}_{n_frames}_{n_procedural}_{seed}_look{a}.npz"),
                         False, True, realistic_motion_mix))
    todo = [t for t in todo_all if t[4] is None or not Path(t[4]).is_file()]
    done = {todo[k][3]: fs for k, fs in run_parts(_render_part, todo, jobs if cache_dir is not None else 1).items()}
    return concat_framesets([done[t[3]] if t[3] in done else FrameSet.load(t[4]) for t in todo_all])


def test_set(n_frames: int, seed: int, cache_dir: Optional[Path] = None,
             full_res: bool = False) -> FrameSet:
    """Frames of the test worlds gdc_3ne + gdc_4 (half each), for the benchmark; stored at
    the detector's input size, or at the camera's 640 x 480 when ``full_res``."""
    from placard_discovery.world import load_world
    worlds = [(n, lambda n=n: load_world(n)) for n in TEST_WORLDS]
    per = [n_frames // 2, n_frames - n_frames // 2]
    spec = RenderSpec(input_size=(640, 480)) if full_res else RenderSpec()
    path = None
    if cache_dir is not None:
        size = f"{spec.input_size[0]}x{spec.input_size[1]}_" if full_res else ""
        path = Path(cache_dir) / f"detector_test_{size}{n_frames}_{seed}.npz"
        if path.is_file():
            return FrameSet.load(path)
    fs = render_dataset(worlds, per, seed, spec=spec, test=True, desc="render test")
    if path is not None:
        fs.save(path)
    return fs


# (frames drawn in, of them still, of them driving, turn speeds |omega| [rad/s]) of each
# motion mix; the rest turn, either way
MOTION_MIXES = {"bench": (3, 1, 1, (0.0, 0.8)), "turns": (6, 1, 1, (0.3, 1.2))}


def realistic_motion(rng: np.random.Generator, mix: str = "bench") -> Tuple[float, float]:
    """A robot's (v [m/s], omega [rad/s]) during an exposure, drawn from the mix ``mix``:
    "bench" as the robustness bench's realistic row draws it (a third each still, driving
    at 0.1-0.5 m/s, turning at up to 0.8 rad/s either way); "turns" mostly the fast turns
    of its motion-blur rows (a sixth still, a sixth driving, two thirds turning at
    0.3-1.2 rad/s either way)."""
    n, still, drive, (w_lo, w_hi) = MOTION_MIXES[mix]
    kind = int(rng.integers(n))
    if kind < still:
        return 0.0, 0.0
    if kind < still + drive:
        return float(rng.uniform(0.1, 0.5)), 0.0
    omega = float(rng.uniform(-w_hi, w_hi))
    if w_lo > 0:       # |omega| spread over [w_lo, w_hi]
        omega = math.copysign(w_lo + (w_hi - w_lo) * abs(omega) / w_hi, omega)
    return 0.0, omega


def drawn_realistic_view(rng: np.random.Generator, clean_rgb: np.ndarray, depth_true: np.ndarray,
                         K: np.ndarray, T_base_cam: np.ndarray, rectifier=None,
                         motion: str = "bench") -> np.ndarray:
    """:func:`realistic_view` through a camera and a motion drawn from ``rng`` (the camera's
    seed first, then :func:`realistic_motion` of the mix ``motion``)."""
    from placard_discovery.sim.camera_model import camera_model_for_seed
    k = int(rng.integers(1 << 30))
    return realistic_view(camera_model_for_seed(k), clean_rgb, depth_true, K, T_base_cam,
                          realistic_motion(rng, motion), seed=k, rectifier=rectifier)


def realistic_view(model, clean_rgb: np.ndarray, depth_true: np.ndarray, K: np.ndarray,
                   T_base_cam: np.ndarray, motion: Tuple[float, float] = (0.0, 0.0), seed: int = 0,
                   rectifier=None) -> np.ndarray:
    """The colour image a freshly switched-on realistic camera (``model``, a
    :class:`~placard_discovery.sim.camera_model.CameraModel`) gives of a noise-free render:
    its auto-exposure settled on the view, the frame taken at ``motion``, rectified
    (P = K) as the perception path sees it."""
    from placard_discovery.perception.rectify import Rectifier
    from placard_discovery.sim.camera_model import RealisticCamera
    h, w = depth_true.shape
    cam = RealisticCamera(model, w, h, K, seed=seed)
    cam.rgb(clean_rgb, depth_true, T_base_cam, 0.0, 0.0, 0.0)
    rgb = cam.rgb(clean_rgb, depth_true, T_base_cam, motion[0], motion[1], 10.0)
    if model.distorted:
        rgb = (rectifier or Rectifier()).rectify(rgb, K, cam.D)
    return rgb
