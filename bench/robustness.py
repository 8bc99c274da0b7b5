"""Perception against a real camera's imperfections, one at a time and all together.

Frames of the detector's held-out worlds (default gdc_3ne + gdc_4), rendered twice at each
pose: as the ideal camera gives them today (the baseline row, ``ideal``) and noise-free,
the source every degradation is applied to with :class:`placard_discovery.sim.camera_model.
RealisticCamera` (the ideal model with one imperfection turned on, at three or more
strengths), then rectified (``perception.rectify``) as the perception path does:

* ``motion_blur``: the exposure fixed at 33 ms, the robot turning at 0.4 / 0.8 / 1.0 rad/s
  or driving at 0.5 m/s (sub-frames warped through the true depth);
* ``exposure``: the auto-exposure's mean linear luminance target 0.09 / 0.18 / 0.36
  (under-exposed, mid-grey as cameras meter, bright), no noise;
* ``noise``: shot + read noise at gain 2 / 4 / 8 (the exposure keeping the brightness);
* ``lens``: plumb_bob k1 = -0.05 / 0.10 / 0.20 (k2 = -k1), distorted then rectified;
* ``jpeg``: quality 90 / 70 / 40;
* ``depth`` (the scan only): Kinect quantization, projector shadow and dark dropouts;
* ``realistic``: the default realistic camera, drawn per frame as for a seed
  (:func:`camera_model_for_seed`), the auto-exposure settled; for the detector the robot's
  motion is drawn per frame (still, driving up to 0.5 m/s, turning up to 0.8 rad/s), for
  the scan it stands still (as the strategies stop to scan).

Detector (the shipped net + verifier at its operating threshold): ap50, recall_within_3m,
fp_per_100_frames (placard_discovery.evaluation.detector_metrics). Active scan (views at
0.6-2.5 m, up to 50 deg off the normal, unoccluded): the Scanner's corner error against
the true corners [px, median], position error [m, median] and OCR exact share of the
views where it registered the placard, and the share registered at all. OCR compared
(``--readers``): Tesseract (the Scanner's reader) and the CRNN-class recogniser
(:mod:`placard_discovery.perception.crnn_reader`) on the same rectified crop of each view
and degradation, cut with the true corners so that only the recogniser differs: exact
share and median ms per read of each.
"""

from __future__ import annotations

import time
from dataclasses import replace

import numpy as np

DESCRIPTION = "perception vs camera imperfections: detector AP50/recall/FP and scan corners/position/OCR per strength"

EXPOSURE_S = 0.033
MAX_KEPT_CAMERAS = 24   # > the fixed degradations' levels (16)


def degradations():
    """{name: [(strength label, CameraModel, motion (v, omega), fixed exposure or None)]}."""
    from placard_discovery.sim.camera_model import CameraModel
    ideal = CameraModel.ideal()
    fixed = replace(ideal, exposure_min_s=EXPOSURE_S, exposure_max_s=EXPOSURE_S, unit_exposure_s=EXPOSURE_S)
    blur = replace(fixed, blur_subframes=7)
    noisy = replace(ideal, full_well_e=CameraModel.full_well_e, read_noise_e=CameraModel.read_noise_e)
    ae = replace(ideal, exposure_min_s=0.0005, exposure_max_s=0.2, gain_max=1.0, unit_exposure_s=0.04,
                 ae_time_constant_s=0.0)
    return {
        "motion_blur": [("turn 0.4 rad/s", blur, (0.0, 0.4), (EXPOSURE_S, 1.0)),
                        ("turn 0.8 rad/s", blur, (0.0, 0.8), (EXPOSURE_S, 1.0)),
                        ("turn 1.0 rad/s", blur, (0.0, 1.0), (EXPOSURE_S, 1.0)),
                        ("drive 0.5 m/s", blur, (0.5, 0.0), (EXPOSURE_S, 1.0))],
        "exposure": [(f"target {t}", replace(ae, ae_target=t), (0.0, 0.0), None) for t in (0.09, 0.18, 0.36)],
        "noise": [(f"gain {g}", replace(noisy, unit_exposure_s=0.04), (0.0, 0.0), (0.04 / g, float(g)))
                  for g in (2, 4, 8)],
        "lens": [(f"k1 {k}", replace(ideal, distortion=(k, -k, 0.0, 0.0, 0.0)), (0.0, 0.0), None)
                 for k in (-0.05, 0.10, 0.20)],
        "jpeg": [(f"quality {q}", replace(ideal, jpeg_quality=q), (0.0, 0.0), None) for q in (90, 70, 40)],
        "depth": [("kinect", replace(ideal, disparity_subpixel=8, projector_shadow=True, dark_dropout=0.5),
                   (0.0, 0.0), None)],
    }


def add_arguments(parser) -> None:
    parser.add_argument("--worlds", default="gdc_3ne,gdc_4", help="held-out worlds (default: %(default)s)")
    parser.add_argument("--frames", type=int, default=300, help="detector frames in all (default: 300)")
    parser.add_argument("--views", type=int, default=120, help="active-scan views in all (default: 120)")
    parser.add_argument("--threads", type=int, default=1, help="torch threads (default: 1)")
    parser.add_argument("--figure", default=None, metavar="PNG", help="also plot each metric per strength")
    parser.add_argument("--detector-weights", default=None, metavar="F",
                        help="the detector (default: models/detector.pt, with models/verifier.pt)")
    parser.add_argument("--verifier", default="default", metavar="F",
                        help="the detector's verifier (default: models/verifier.pt; 'none': the net alone)")
    parser.add_argument("--segmenter-weights", default=None, metavar="F",
                        help="the scan's segmenter (default: models/segmenter.pt)")
    parser.add_argument("--readers", default="tesseract,crnn",
                        help="OCR readers compared on the true-corner crops (default: %(default)s; '' for none)")


def models(args) -> dict:
    from placard_discovery.evaluation.provenance import model_paths
    return model_paths(args.detector_weights, args.verifier, args.segmenter_weights)


class _Apply:
    """One degraded camera for one frame: the model's image, rectified, and its depth."""

    def __init__(self, K, T_base_cam):
        from placard_discovery.perception.rectify import Rectifier
        self.K, self.T = K, T_base_cam
        self.rectifier = Rectifier()
        # the fixed degradations' cameras, built once (lens maps, noise bank); the realistic
        # row's differ per frame and are not kept
        self._cameras = {}

    def __call__(self, model, motion, exposure, clean_rgb, depth_true, depth, seed):
        from placard_discovery.sim.camera_model import RealisticCamera
        h, w = depth_true.shape
        key = repr(model)
        cam = self._cameras.get(key)
        if cam is None:
            cam = RealisticCamera(model, w, h, self.K, seed=seed)
            if len(self._cameras) < MAX_KEPT_CAMERAS:
                self._cameras[key] = cam
        cam.reset()
        if exposure is None:     # settle the auto-exposure on this view first
            cam.rgb(clean_rgb, depth_true, self.T, 0.0, 0.0, 0.0)
        rgb = cam.rgb(clean_rgb, depth_true, self.T, motion[0], motion[1], 10.0, exposure=exposure)
        if model.distorted:
            rgb = self.rectifier.rectify(rgb, self.K, cam.D)
        return rgb, cam.depth(depth.copy(), depth_true, clean_rgb)


def _variants():
    """[(degradation, strength, model, motion, exposure)]; the realistic row's model is drawn
    per frame (:func:`_realistic`)."""
    rows = [("ideal", "today's camera", None, None, None)]
    for name, levels in degradations().items():
        rows += [(name, label, m, mo, ex) for label, m, mo, ex in levels]
    rows.append(("realistic", "per seed", "realistic", None, None))
    return rows


def _realistic(k: int):
    from placard_discovery.sim.camera_model import camera_model_for_seed
    from placard_discovery.training.frames import realistic_motion
    return camera_model_for_seed(1000 + k), realistic_motion(np.random.default_rng([k, 0x2B]))


def run(args) -> dict:
    from tqdm import tqdm
    from placard_discovery.evaluation.detector_metrics import detections_at_floor, evaluate
    from placard_discovery.evaluation.scan_views import active_views
    from placard_discovery.perception.detector import Detector
    from placard_discovery.perception.ocr import rectify
    from placard_discovery.perception.scanner import Scanner
    from placard_discovery.perception.segmenter import Segmenter
    from placard_discovery.sim import Simulator
    from placard_discovery.training.frames import RenderSpec, free_poses_sampler, sample_pose
    from placard_discovery.world import load_world

    worlds = [w.strip() for w in args.worlds.split(",") if w.strip()]
    rng = np.random.default_rng(args.seed)
    detector = Detector.load(args.detector_weights, threads=args.threads, verifier=args.verifier)
    scanner = Scanner(segmenter=Segmenter(args.segmenter_weights, threads=args.threads))
    variants = _variants()
    det_images = {i: [] for i in range(len(variants))}
    det_rows = []
    scan = {i: {"found": [], "corner": [], "pos": [], "ocr": []} for i in range(len(variants))}
    readers = _readers(args.readers, args.threads)
    ocr = {i: {name: {"exact": [], "ms": []} for name in readers} for i in range(len(variants))}
    spec = RenderSpec(input_size=(640, 480))
    n_det = [args.frames // len(worlds)] * len(worlds)
    n_det[0] += args.frames - sum(n_det)
    n_scan = [args.views // len(worlds)] * len(worlds)
    n_scan[0] += args.views - sum(n_scan)
    k = 0
    for wi, wname in enumerate(worlds):
        world = load_world(wname)
        with Simulator(world, seed=args.seed + 1) as sim:
            apply = _Apply(sim.camera.K(), sim.T_base_camera_link() @ sim.T_camera_link_optical())
            uniform = free_poses_sampler(world, spec.clearance_m)
            for _ in tqdm(range(n_det[wi]), desc=f"detector frames {wname}", unit="frame"):
                pose = sample_pose(sim, rng, spec, uniform)
                f = sim.render(mask=True, pose=pose)
                clean = sim.render(pose=pose, noise=False)
                det_rows.append(_rows(sim, f))
                for i, (name, _, model, motion, exposure) in enumerate(variants):
                    if name == "ideal":
                        det_images[i].append(f.rgb)
                        continue
                    if model == "realistic":
                        model, motion = _realistic(k)
                    det_images[i].append(apply(model, motion, exposure, clean.rgb, clean.depth_true,
                                               f.depth, k)[0])
                k += 1
            views = active_views(sim, world, rng, n_scan[wi], 0.6, 2.5, 50.0)
            for f, p, gt, d, a in tqdm(views, desc=f"scan views {wname}", unit="view"):
                clean = sim.render(pose=f.pose, noise=False)
                for i, (name, _, model, motion, exposure) in enumerate(variants):
                    if name == "ideal":
                        rgb, depth = f.rgb, f.depth
                    else:
                        if model == "realistic":   # the robot stands still to scan
                            model, motion = _realistic(k)[0], (0.0, 0.0)
                        rgb, depth = apply(model, motion, exposure, clean.rgb, clean.depth_true, f.depth, k)
                    obs = scanner.scan(rgb, depth, f.K, f.T_map_camera)
                    crop = rectify(rgb, np.asarray(gt, float), scanner.reader.params) if readers else None
                    for rname, reader in readers.items():
                        t0 = time.perf_counter()
                        text = reader.read_crop(crop).text
                        ocr[i][rname]["ms"].append(1000.0 * (time.perf_counter() - t0))
                        ocr[i][rname]["exact"].append(text == p.text)
                    near = [o for o in obs if np.linalg.norm(o.position - p.centre) < 0.15]
                    rec = scan[i]
                    rec["found"].append(bool(near))
                    if near:
                        o = near[0]
                        rec["pos"].append(float(np.linalg.norm(o.position - p.centre)))
                        rec["ocr"].append(o.text == p.text)
                        if o.corners_px is not None:
                            rec["corner"].append(_corner_err(np.asarray(o.corners_px, float), gt))
                k += 1
    table = []
    for i, (name, label, *_r) in enumerate(tqdm(variants, desc="detect", unit="variant")):
        dets = detections_at_floor(detector, det_images[i], (640, 480), floor=0.05)
        m = evaluate(dets, det_rows, detector.score_threshold)
        s = scan[i]
        table.append({"degradation": name, "strength": label,
                      "ap50": _r4(m["ap50"]), "recall_within_3m": _r4(m["recall_within_3m"]),
                      "fp_per_100_frames": _r4(m["fp_per_100_frames"]),
                      "scan_found": _r4(np.mean(s["found"])) if s["found"] else None,
                      "corner_err_px_median": _r4(np.median(s["corner"])) if s["corner"] else None,
                      "pos_err_m_median": _r4(np.median(s["pos"])) if s["pos"] else None,
                      "ocr_exact": _r4(np.mean(s["ocr"])) if s["ocr"] else None,
                      **{f"ocr_true_corners_{rname}": _r4(np.mean(r["exact"])) if r["exact"] else None
                         for rname, r in ocr[i].items()},
                      **{f"ocr_ms_{rname}": _r4(np.median(r["ms"])) if r["ms"] else None
                         for rname, r in ocr[i].items()}})
    if args.figure:
        _figure(args.figure, table)
    return {"worlds": worlds, "frames": len(det_rows), "views": len(scan[0]["found"]),
            "threshold": detector.score_threshold, "table": table}


def _readers(names: str, threads: int) -> dict:
    """{name: reader} of the comma-separated names (tesseract, crnn)."""
    from placard_discovery.perception.crnn_reader import CrnnReader
    from placard_discovery.perception.ocr import PlacardReader
    known = {"tesseract": lambda: PlacardReader(), "crnn": lambda: CrnnReader(threads=threads)}
    out = {}
    for name in (n.strip() for n in names.split(",") if n.strip()):
        if name not in known:
            raise SystemExit(f"bench robustness: --readers: unknown reader {name!r} (tesseract, crnn)")
        out[name] = known[name]()
    return out


def _rows(sim, frame) -> np.ndarray:
    """The frame's label rows in bench detector's layout (frame column 0)."""
    from placard_discovery.training.frames import COLUMNS, label_frame
    rows = label_frame(sim, frame)
    return np.array([[0.0] + [float(v) for v in r] for r in rows], np.float32).reshape(-1, len(COLUMNS))


def _corner_err(c: np.ndarray, gt: np.ndarray) -> float:
    """Mean distance [px] of the corners (TL, TR, BR, BL both) to the true ones."""
    return float(np.mean(np.linalg.norm(c - gt, axis=1)))


def _r4(v):
    return None if v is None or not np.isfinite(v) else round(float(v), 4)


def _figure(path, table) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    metrics = [("recall_within_3m", "detector recall within 3 m"), ("fp_per_100_frames", "detector FP / 100 frames"),
               ("corner_err_px_median", "scan corner error [px]"), ("ocr_exact", "scan OCR exact"),
               ("scan_found", "scan registered share")]
    metrics += [(k, "OCR exact, true corners: " + k.rsplit("_", 1)[1]) for k in table[0]
                if k.startswith("ocr_true_corners_")]
    names = []
    for r in table:
        if r["degradation"] not in names:
            names.append(r["degradation"])
    fig, axes = plt.subplots(1, len(metrics), figsize=(4 * len(metrics), 3.6))
    base = table[0]
    for ax, (key, title) in zip(axes, metrics):
        for name in names[1:]:
            rows = [r for r in table if r["degradation"] == name]
            ys = [r[key] if r.get(key) is not None else np.nan for r in rows]
            ax.plot(range(1, len(rows) + 1), ys, "o-", label=name)
        if base.get(key) is not None:
            ax.axhline(base[key], color="k", ls="--", lw=1, label="ideal")
        ax.set_title(title, fontsize=9)
        ax.set_xlabel("strength (1 = mildest)")
        ax.set_xticks([1, 2, 3, 4])
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
