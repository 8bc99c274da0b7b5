"""Active scan on the test worlds: FCN mask, corners (both methods), C++ planar pose
against cv2.solvePnP(SOLVEPNP_IPPE) on the same corners, OCR."""

from __future__ import annotations

import math
import time

import numpy as np

DESCRIPTION = ("active scan on gdc_3ne + gdc_4 views: mask IoU, corner, pose and OCR errors, pose solver vs IPPE, "
               "the scanner's depth pose vs its homography pose, partly hidden placards")


def add_arguments(parser) -> None:
    parser.add_argument("--worlds", default="gdc_3ne,gdc_4", help="test worlds (default: %(default)s)")
    parser.add_argument("--views", type=int, default=320, help="views in all (default: 320)")
    parser.add_argument("--min-distance", type=float, default=0.6, help="[m] (default: 0.6)")
    parser.add_argument("--max-distance", type=float, default=2.5, help="[m] (default: 2.5)")
    parser.add_argument("--max-angle", type=float, default=50.0, help="off the normal [deg] (default: 50)")
    parser.add_argument("--timing-reps", type=int, default=50, help="solver calls timed per view")
    parser.add_argument("--weights", default=None, help="segmenter weights (default: models/segmenter.pt)")
    parser.add_argument("--threads", type=int, default=1, help="torch threads (default: 1)")
    parser.add_argument("--min-visible", type=float, default=0.97,
                        help="visible share of the placard's image area for an unoccluded view (default: 0.97)")
    parser.add_argument("--cut-views", type=int, default=80,
                        help="views of placards cut by the image's edge (visible share 0.3-0.9, 0.6-1.6 m) in all (default: 80)")


def rot_err_deg(A, B):
    s = min(1.0, np.linalg.norm(A - B) / (2.0 * math.sqrt(2.0)))
    return math.degrees(2.0 * math.asin(s))


def _match(cands, gt):
    if not cands:
        return None
    errs = [float(np.mean(np.linalg.norm(c - gt, axis=1))) for c in cands]
    i = int(np.argmin(errs))
    return cands[i], errs[i]


def models(args) -> dict:
    """The model files this benchmark loads (their hashes go into the JSON's provenance)."""
    from placard_discovery.evaluation.provenance import model_paths
    return model_paths(segmenter=args.weights, use_detector=False)


def run(args) -> dict:
    import cv2
    from tqdm import tqdm
    from placard_discovery import _core
    from placard_discovery.perception.corners import DEFAULT_METHOD, METHODS, extract_corners, vertical_vanishing_point
    from placard_discovery.perception.ocr import PlacardReader
    from placard_discovery.perception.scanner import Scanner, ScannerParams
    from placard_discovery.perception.segmenter import Segmenter
    from placard_discovery.evaluation.scan_views import active_views
    from placard_discovery.sim import Simulator
    from placard_discovery.world import load_world

    rng = np.random.default_rng(args.seed)
    seg = Segmenter(args.weights, threads=args.threads)
    reader = PlacardReader()
    scanner = Scanner(segmenter=seg, reader=reader, params=ScannerParams())
    # the same scanner keeping the homography's pose: the baseline of the depth pose
    homography = Scanner(segmenter=seg, reader=reader, params=ScannerParams(depth_pose=False))
    scanners = {"depth": scanner, "homography": homography}
    worlds = [w.strip() for w in args.worlds.split(",") if w.strip()]
    per_world = int(math.ceil(args.views / len(worlds)))
    model = _core.placard_model_corners()
    obj = np.c_[model, np.zeros(4)]
    opts = scanner.pose_options
    rec = {k: [] for k in ("iou", "corner", "corner_paper", "pos", "rot", "pos_ippe", "rot_ippe",
                           "ocr", "us", "us_ippe", "valid",
                           "corner_free", "ocr_ms", "scan_ms")}
    # per scanner pose: position and normal errors of its observation of the placard; on
    # partly hidden placards what became of each (read right, misread, nothing kept)
    pose_rec = {k: {"pos": [], "normal": [], "found": [], "read": []} for k in scanners}
    # misread: a wrong text of the room-number pattern (the strategies register it);
    # off_pattern: a text they drop
    cut_rec = {k: {"read": 0, "misread": 0, "off_pattern": 0, "none": 0} for k in scanners}
    cut_misreads = {k: [] for k in scanners}
    per_world_cut = int(math.ceil(args.cut_views / len(worlds))) if args.cut_views > 0 else 0
    misses = []
    n_views = 0
    for wname in worlds:
        world = load_world(wname)
        with Simulator(world, seed=args.seed + 1) as sim:
            views = active_views(sim, world, rng, per_world, args.min_distance, args.max_distance, args.max_angle,
                                 min_visible=args.min_visible)
            for f, p, gt, d, a in tqdm(views, desc=f"scan {wname}", unit="view"):
                n_views += 1
                placard_ids = [k for k, v in f.labels.items() if v.get("class") == "placard"]
                gt_mask = np.isin(f.mask, placard_ids)
                mask = seg(f.rgb)
                inter = np.logical_and(mask > 0, gt_mask).sum()
                union = np.logical_or(mask > 0, gt_mask).sum()
                rec["iou"].append(inter / union if union else 1.0)
                res = {}
                vertical = vertical_vanishing_point(f.K, f.T_map_camera)
                for m in METHODS:
                    res[m] = _match(extract_corners(mask, m, rgb=f.rgb, vertical=vertical), gt)
                    rec["corner" if m == DEFAULT_METHOD else "corner_paper"].append(
                        res[m][1] if res[m] else float("inf"))
                # the refined method without the vertical-sides constraint
                r0 = _match(extract_corners(mask, DEFAULT_METHOD, rgb=f.rgb), gt)
                rec["corner_free"].append(r0[1] if r0 else float("inf"))
                T_map_sign = p.T_map_sign()
                T_cam_map = np.linalg.inv(f.T_map_camera)
                T_cam_sign = T_cam_map @ T_map_sign
                best = res[DEFAULT_METHOD]
                if best is None:
                    for k in ("pos", "rot", "pos_ippe", "rot_ippe"):
                        rec[k].append(float("inf"))
                    rec["ocr"].append(False)
                    rec["valid"].append(False)
                    misses.append((wname, p.text, "no corners", round(d, 2), round(a)))
                else:
                    c = np.ascontiguousarray(best[0], float)
                    K = np.ascontiguousarray(f.K, float)
                    pose = _core.solve_planar_pose(c, K, opts)
                    rec["valid"].append(bool(pose.valid))
                    rec["pos"].append(float(np.linalg.norm(pose.t_camera_placard - T_cam_sign[:3, 3])))
                    rec["rot"].append(rot_err_deg(pose.R_camera_placard, T_cam_sign[:3, :3]))
                    ok, rv, tv = cv2.solvePnP(obj, c, K, None, flags=cv2.SOLVEPNP_IPPE)
                    rec["pos_ippe"].append(float(np.linalg.norm(tv.ravel() - T_cam_sign[:3, 3])))
                    rec["rot_ippe"].append(rot_err_deg(cv2.Rodrigues(rv)[0], T_cam_sign[:3, :3]))
                    # same corners, same process, interleaved: per-call medians
                    t_ours, t_ippe = [], []
                    for _ in range(args.timing_reps):
                        t0 = time.perf_counter_ns()
                        _core.solve_planar_pose(c, K, opts)
                        t1 = time.perf_counter_ns()
                        cv2.solvePnP(obj, c, K, None, flags=cv2.SOLVEPNP_IPPE)
                        t2 = time.perf_counter_ns()
                        t_ours.append(t1 - t0)
                        t_ippe.append(t2 - t1)
                    rec["us"].append(np.median(t_ours) / 1000.0)
                    rec["us_ippe"].append(np.median(t_ippe) / 1000.0)
                    t0 = time.perf_counter()
                    reading, _ = reader.read(f.rgb, c)
                    rec["ocr_ms"].append(1000.0 * (time.perf_counter() - t0))
                    rec["ocr"].append(reading.text == p.text)
                    if reading.text != p.text:
                        misses.append((wname, p.text, reading.text, round(d, 2), round(a)))
                # the whole Scanner on the frame (segmenter, corners, pose, depth check, OCR)
                for name, sc in scanners.items():
                    t0 = time.perf_counter()
                    obs = sc.scan(f.rgb, f.depth, f.K, f.T_map_camera, mask=mask)
                    if sc is scanner:
                        rec["scan_ms"].append(1000.0 * (time.perf_counter() - t0))
                    near = [o for o in obs if np.linalg.norm(o.position - p.centre) < 0.15]
                    r = pose_rec[name]
                    r["found"].append(bool(near))
                    r["read"].append(bool(near) and near[0].text == p.text)
                    if near:
                        r["pos"].append(float(np.linalg.norm(near[0].position - p.centre)))
                        r["normal"].append(math.degrees(math.acos(min(1.0, float(near[0].normal @ p.normal)))))
            if per_world_cut:
                cut = active_views(sim, world, rng, per_world_cut, args.min_distance, 1.6, args.max_angle,
                                   min_visible=0.3, max_visible=0.9, at_image_edge=True)
                for f, p, gt, d, a in tqdm(cut, desc=f"cut {wname}", unit="view"):
                    mask = seg(f.rgb)
                    for name, sc in scanners.items():
                        near = [o for o in sc.scan(f.rgb, f.depth, f.K, f.T_map_camera, mask=mask)
                                if np.linalg.norm(o.position - p.centre) < 0.15]
                        o = near[0] if near else None
                        fate = ("none" if o is None else "read" if o.text == p.text
                                else "misread" if o.matches_pattern else "off_pattern")
                        cut_rec[name][fate] += 1
                        if fate == "misread":
                            cut_misreads[name].append((wname, p.text, o.text, round(d, 2)))

    def med(k):
        v = np.asarray(rec[k], float)
        return round(float(np.median(v)), 4) if v.size else None

    def q(v, pct):
        return round(float(np.percentile(v, pct)), 4) if len(v) else None

    def share(v):
        return round(float(np.mean(v)), 4) if len(v) else None

    us, us_ippe = med("us"), med("us_ippe")
    out = {
        "views": n_views,
        "mask_iou_median": med("iou"),
        "corner_err_px_median": med("corner"),
        "corner_err_px_median_paper_method": med("corner_paper"),
        "corner_err_px_p90": round(float(np.percentile(rec["corner"], 90)), 4) if rec["corner"] else None,
        "corner_err_px_p90_without_vertical": round(float(np.percentile(rec["corner_free"], 90)), 4)
        if rec["corner_free"] else None,
        "pos_err_m_median": med("pos"),
        "rot_err_deg_median": med("rot"),
        "ocr_exact": round(float(np.mean(rec["ocr"])), 4) if rec["ocr"] else None,
        "pose_us_median": us,
        "cv2_ippe_us_median": us_ippe,
        "pose_speedup": round(us_ippe / us, 2) if us and us_ippe else None,
        "pos_err_m_median_cv2_ippe": med("pos_ippe"),
        "rot_err_deg_median_cv2_ippe": med("rot_ippe"),
        "pose_valid_share": round(float(np.mean(rec["valid"])), 4) if rec["valid"] else None,
        "corner_method_default": DEFAULT_METHOD,
        "corner_failures": int(np.sum(~np.isfinite(np.asarray(rec["corner"], float)))),
        "corner_failures_paper_method": int(np.sum(~np.isfinite(np.asarray(rec["corner_paper"], float)))),
        "scanner_found_share": share(pose_rec["depth"]["found"]),
        "scanner_ocr_exact": share(pose_rec["depth"]["read"]),
        "scanner_pose": {name: {
            "found_share": share(r["found"]), "ocr_exact": share(r["read"]),
            "pos_err_m_median": q(r["pos"], 50), "pos_err_m_p90": q(r["pos"], 90),
            "normal_err_deg_median": q(r["normal"], 50), "normal_err_deg_p90": q(r["normal"], 90),
            "normal_err_deg_max": q(r["normal"], 100)} for name, r in pose_rec.items()},
        "cut_views": {"n": sum(cut_rec["depth"].values()), **cut_rec, "misreads": cut_misreads},
        "ocr_ms_median": med("ocr_ms"),
        "scan_ms_median": med("scan_ms"),
        "ocr_misses": misses[:40],
    }
    return out
