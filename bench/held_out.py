"""Detectors on the training recipe's held-out frames, the pinhole and the realistic apart.

``train detector`` holds out whole worlds: every 10th procedural world (in every look and
in its ragged copies) and gdc_2 in its last SLAM look. This bench rebuilds the recipe's
training set from the frame cache (``train detector``'s; the parts missing are rendered),
takes those held-out frames and scores each detector named by ``--weights`` on them (with
the shipped verifier, or the one named after its weights), split into frames of a pinhole
camera and frames through a realistic camera (the recipe's ``--realistic-looks`` parts):
ap50, precision, recall, recall within 3 m and FP per 100 frames at each model's operating
threshold (placard_discovery.evaluation.detector_metrics). It is how a trained candidate is
compared with the shipped detector on frames neither trained on (docs/detector.md, trials
T1-T3).
"""

from __future__ import annotations

DESCRIPTION = "detectors on the training recipe's held-out frames, pinhole and realistic apart"
METRICS = ("ap50", "precision", "recall", "recall_within_3m", "fp_per_100_frames")


def add_arguments(parser) -> None:
    parser.add_argument("--weights", action="append", default=None, metavar="NAME=F[,V]",
                        help="a detector to score, named, with its verifier V (default: "
                             "models/verifier.pt; 'none': the net alone); repeat (default: "
                             "shipped=models/detector.pt)")
    parser.add_argument("--realistic-looks", type=int, default=2,
                        help="the recipe's realistic parts, whose held-out frames are the "
                             "realistic split (default: 2)")
    from placard_discovery.training.frames import MOTION_MIXES
    parser.add_argument("--realistic-motion", choices=tuple(MOTION_MIXES), default="bench",
                        help="their motion mix (default: bench)")
    parser.add_argument("--threads", type=int, default=2, help="torch threads (default: 2)")
    parser.add_argument("--cache", default=None,
                        help="rendered-frame cache folder (default: results/detector/cache)")


def _named(args) -> dict:
    """{name: (detector file, verifier file or "default" or "none")}."""
    from placard_discovery.cli import UsageError
    from placard_discovery.paths import data_path
    out = {}
    for item in args.weights or [f"shipped={data_path('models', 'detector.pt')}"]:
        name, sep, files = item.partition("=")
        path, _, verifier = files.partition(",")
        if not sep or not name or not path:
            raise UsageError(f"bench held_out: --weights wants NAME=FILE[,VERIFIER], got {item!r}")
        out[name] = (path, verifier or "default")
    return out


def models(args) -> dict:
    from pathlib import Path
    from placard_discovery.evaluation.provenance import default_model
    out = {}
    for name, (path, verifier) in _named(args).items():
        out[f"detector.pt ({name})"] = Path(path)
        if verifier != "none":
            out[f"verifier.pt ({name})"] = default_model("verifier.pt") if verifier == "default" else Path(verifier)
    return out


def run(args) -> dict:
    import argparse
    from placard_discovery.evaluation.detector_metrics import detections_at_floor, evaluate
    from placard_discovery.paths import SOURCE_ROOT
    from placard_discovery.perception.detector import Detector
    from placard_discovery.training import detector as train_detector
    from placard_discovery.training import frames as dd
    # the recipe: train detector's defaults, with the realistic parts asked for
    recipe = argparse.ArgumentParser()
    train_detector.add_arguments(recipe)
    r = recipe.parse_args([])
    cache = args.cache or str(SOURCE_ROOT / "results" / "detector" / "cache")
    fs = dd.training_set(r.frames, r.worlds, r.seed, cache_dir=cache, looks=r.looks, jobs=1,
                         slam_looks=r.slam_looks, slam_frames=r.slam_frames, ragged_looks=r.ragged_looks,
                         realistic_looks=args.realistic_looks, realistic_motion_mix=args.realistic_motion)
    held, val_worlds, _ = dd.held_out_split(fs, r.looks, r.slam_looks)
    real = set(dd.realistic_look_ids(r.looks, r.slam_looks, r.ragged_looks, args.realistic_looks))
    frame_looks = fs.meta["frame_look"]
    held = [i for i, h in enumerate(held) if h]
    splits = {"pinhole": fs.subset([i for i in held if frame_looks[i] not in real]),
              "realistic": fs.subset([i for i in held if frame_looks[i] in real])}
    del fs
    out = {"val_worlds": sorted(val_worlds), "realistic_motion": args.realistic_motion,
           "frames": {k: len(v) for k, v in splits.items()}, "models": {}}
    for name, (path, verifier) in _named(args).items():
        det = Detector.load(path, threads=args.threads, verifier=verifier)
        row = {"threshold": det.score_threshold, "verifier": verifier}
        for split, s in splits.items():
            if len(s) == 0:
                continue
            found = detections_at_floor(det, s.images, s.source_size, floor=0.05)
            m = evaluate(found, [s.frame_boxes(i) for i in range(len(s))], det.score_threshold)
            row[split] = {k: round(float(m[k]), 4) for k in METRICS}
            print(f"{name} {split}: " + ", ".join(f"{k} {v}" for k, v in row[split].items()), flush=True)
        out["models"][name] = row
    return out
