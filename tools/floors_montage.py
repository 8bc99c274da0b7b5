#!/usr/bin/env python3
"""The overview of the generated floors: docs/images/floors.png (2 x 3 tiles).

Run from the repository root with the workspace sourced:
``.venv/bin/python3 tools/floors_montage.py [--out docs/images/floors.png]``.
"""

import argparse

import cv2
import numpy as np

from placard_discovery.world import load_world
from placard_discovery.world.draw import draw_world
from placard_discovery.world.floorplan import floor_stats

FLOORS = ("floor_t1", "floor_t2", "floor_t3", "floor_t4", "floor_d1", "floor_d2", "floor_d3")
TILE = (560, 460)   # width, height [px]


def tile(name: str) -> np.ndarray:
    w = load_world(name)
    st = floor_stats(w)
    # drawn at a cell a pixel, then shrunk to the tile; the legend box is painted over
    img = draw_world(w, scale=1.0, labels=False)
    img[:92, :114] = 60                      # the drawing's legend and caption: solid here
    img[-32:, :420] = 60
    h0, w0 = img.shape[:2]
    f = min((TILE[0] - 10) / w0, (TILE[1] - 50) / h0)
    img = cv2.resize(img, (int(w0 * f), int(h0 * f)), interpolation=cv2.INTER_AREA)
    out = np.full((TILE[1], TILE[0], 3), 255, np.uint8)
    y, x = 44, (TILE[0] - img.shape[1]) // 2
    out[y:y + img.shape[0], x:x + img.shape[1]] = img
    font = cv2.FONT_HERSHEY_SIMPLEX
    cv2.putText(out, f"{name} ({w.role}, {w.meta['layout']}, seed {w.meta['seed']})", (8, 18),
                font, 0.52, (0, 0, 0), 1, cv2.LINE_AA)
    cv2.putText(out, f"{st['reachable_m2']:.0f} m2 reachable, {st['placards']} placards, "
                     f"{st['distractors']} distractors", (8, 38), font, 0.48, (60, 60, 60), 1, cv2.LINE_AA)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/images/floors.png")
    args = ap.parse_args()
    tiles = [tile(n) for n in FLOORS]
    cols = 4                                   # the test floors above, the development ones below
    tiles += [np.full_like(tiles[0], 255)] * (-len(tiles) % cols)
    img = np.vstack([np.hstack(tiles[k:k + cols]) for k in range(0, len(tiles), cols)])
    cv2.imwrite(args.out, img, [cv2.IMWRITE_PNG_COMPRESSION, 9])
    print(args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
