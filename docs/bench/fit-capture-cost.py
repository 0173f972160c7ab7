#!/usr/bin/env python3
"""Fits the adaptive schedule's cost model (bubbles/src/reflections/capture_cost.rs) to
the CSVs `bubbles render --capture-log` writes, and prints the constants and how well
they predict each file's captures and main view.

    python3 docs/bench/fit-capture-cost.py seeded-640.csv busy-640.csv ...

Needs numpy and scipy (`pip install numpy scipy`). The first two frames of each file
(start-up, and the first fill of every map) are left out.
"""
import csv
import sys

import numpy as np
from scipy.optimize import nnls


def read(path):
    frames = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            frame = frames.setdefault(int(row["frame"]), {"captures": []})
            if row["row"] == "frame":
                frame.update(
                    wall=float(row["wall_ms"]),
                    pixels=float(row["pixels"]),
                    views=float(row["main_view_draws"]),
                    coverage=float(row["bubble_coverage"]),
                    lights=float(row["lights"]),
                )
            else:
                # ms = CAPTURE + faces (BUBBLE_VIEW views_per_face
                #                      + (TEXEL + LIGHT_TEXEL lights) size²)
                texels = float(row["faces"]) * float(row["face_size"]) ** 2
                x = [1.0, float(row["bubble_views"]), texels, texels * float(row["lights"])]
                frame["captures"].append((x, float(row["ms"])))
    return [frames[k] for k in sorted(frames) if k >= 2]


def main(paths):
    cap_x, cap_y, main_x, main_y, files = [], [], [], [], []
    for path in paths:
        frames = read(path)
        c0, m0 = len(cap_y), len(main_y)
        for f in frames:
            spent = 0.0
            for x, ms in f["captures"]:
                cap_x.append(x)
                cap_y.append(ms)
                spent += ms
            main_x.append(
                [f["views"], f["pixels"], f["pixels"] * f["coverage"], f["pixels"] * f["lights"]]
            )
            main_y.append(f["wall"] - spent)
        files.append((path, c0, len(cap_y), m0, len(main_y)))
    cap_x, cap_y = np.array(cap_x), np.array(cap_y)
    main_x, main_y = np.array(main_x), np.array(main_y)
    c, _ = nnls(cap_x, cap_y)
    m, _ = nnls(main_x, main_y)
    print(
        f"CAPTURE_MS = {c[0]:.3g}; BUBBLE_VIEW_MS = {c[1]:.3g}; TEXEL_MS = {c[2]:.3g}; "
        f"LIGHT_TEXEL_MS = {c[3]:.3g}"
    )
    print(
        f"MAIN_VIEW_DRAW_MS = {m[0]:.3g}; PIXEL_MS = {m[1]:.3g}; BUBBLE_PIXEL_MS = {m[2]:.3g}; "
        f"LIGHT_PIXEL_MS = {m[3]:.3g}"
    )
    print(f"{len(cap_y)} captures, {len(main_y)} frames")
    for path, c0, c1, m0, m1 in files:
        n = max(m1 - m0, 1)
        cap_real, cap_fit = cap_y[c0:c1].sum() / n, (cap_x[c0:c1] @ c).sum() / n
        main_real, main_fit = main_y[m0:m1].mean(), (main_x[m0:m1] @ m).mean()
        print(
            f"{path}: captures {cap_real:.1f} ms a frame, fit {cap_fit:.1f} ({cap_fit / cap_real:.2f}x); "
            f"main view {main_real:.1f}, fit {main_fit:.1f} ({main_fit / main_real:.2f}x)"
        )


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
