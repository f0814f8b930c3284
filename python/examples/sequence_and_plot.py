#!/usr/bin/env python3
# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Reads two key-frame meshes, writes the isometric in-betweens as a sequence of files, and
plots their edge-length error against that of a vertex blend (LERP) over t.

    PYTHONPATH=build/python /usr/bin/python3 python/examples/sequence_and_plot.py \\
        A.off B.off --frames 25 --out sequence/

writes sequence/frame_0000.off ... frame_0024.off (t = 0 ... 1) and sequence/edge_error.png.
Both methods are measured against the same target, the blended edge coordinates of each t
(what the method reconstructs), as the command-line tool's report does.
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import isometric_shape_interpolation as isi  # noqa: E402


def edge_error(V, F, target):
    """The rms and max relative edge-length errors, NaN where the shape cannot be measured (a
    vertex blend easily collapses faces)."""
    try:
        d = isi.measure_distortion(V, F, target_coordinates=target)
        return d["edge_length_rms"], d["edge_length_max"]
    except isi.InvalidInput:
        return float("nan"), float("nan")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("source", help="key-frame at t = 0 (.off .obj .ply .stl)")
    parser.add_argument("target", help="key-frame at t = 1, same connectivity")
    parser.add_argument("--frames", type=int, default=25, help="shapes written, t evenly spaced in [0, 1]")
    parser.add_argument("--out", default="sequence", help="directory of the frames and the plot")
    parser.add_argument("--format", default="off", choices=["off", "obj", "ply", "stl"])
    args = parser.parse_args()

    V0, F = isi.read_mesh(args.source)
    V1, F1 = isi.read_mesh(args.target)
    if not np.array_equal(F, F1):
        parser.error("the key-frames do not share their faces")
    os.makedirs(args.out, exist_ok=True)

    interpolation = isi.Interpolation(F, [V0, V1])
    times = np.linspace(0.0, 1.0, args.frames)
    isometric, lerp = [], []
    for k, t in enumerate(times):
        V = interpolation.interpolate(t)
        isi.write_mesh(os.path.join(args.out, "frame_%04d.%s" % (k, args.format)), V, F)
        target = interpolation.blended_coordinates(interpolation.time_weights(t))
        isometric.append(edge_error(V, F, target))
        lerp.append(edge_error((1.0 - t) * V0 + t * V1, F, target))
    isometric, lerp = 100.0 * np.array(isometric), 100.0 * np.array(lerp)

    fig, ax = plt.subplots(figsize=(7, 4.2), dpi=110)
    ax.plot(times, lerp[:, 0], "-o", color="tab:orange", ms=3, label="vertex LERP, rms")
    ax.plot(times, lerp[:, 1], "--", color="tab:orange", label="vertex LERP, max")
    ax.plot(times, isometric[:, 0], "-o", color="tab:blue", ms=3, label="isometric, rms")
    ax.plot(times, isometric[:, 1], "--", color="tab:blue", label="isometric, max")
    ax.set_yscale("symlog", linthresh=1e-3)
    ax.set_xlabel("t")
    ax.set_ylabel("relative edge-length error (%)")
    ax.set_title("%s -> %s: %d faces" % (os.path.basename(args.source), os.path.basename(args.target), len(F)))
    ax.grid(True, which="both", alpha=0.3)
    # In the gap between the two families of curves (between 0.3 % and 5 % at mid-t).
    ax.legend(loc="center", bbox_to_anchor=(0.5, 0.72), ncol=2, fontsize=8)
    fig.tight_layout()
    plot = os.path.join(args.out, "edge_error.png")
    fig.savefig(plot)
    middle = len(times) // 2
    print("wrote %d frames and %s; at t = %.3g rms edge error: isometric %.3g %%, vertex LERP %.3g %%"
          % (len(times), plot, times[middle], isometric[middle, 0], lerp[middle, 0]))


if __name__ == "__main__":
    main()
