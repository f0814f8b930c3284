#!/usr/bin/env python3
# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""What the Python module costs on top of the C++ call: a full in-between and an in-between of
the reduced model, at 10k and 100k faces, on the speed ladder's bent tube (n x 2n quads of
radius 1 and length 4 pi, straight -> bent by 270 degrees, as key_frame_families.h makes it).

The C++ figure is the module's own `_time_cpp_interpolate(obj, t, repeats)`: the same object's
C++ interpolate() called `repeats` times in a row into one buffer, with the GIL released and no
Python in between. The Python figure is `obj.interpolate(t)` (a new array per call) and
`obj.interpolate(t, out=buffer)`. Both are timed by the CPU clock of the calling thread (which
runs the whole computation with the default solver; other processes' load disturbs it far less
than the wall clock; --clock wall for the other). Rounds alternate C++ and Python so that a
change of load hits both; every figure is the minimum over the rounds (the least disturbed).

    PYTHONPATH=build/python /usr/bin/python3 benchmark/Isometric_shape_interpolation/python_overhead.py
"""
import argparse
import time

import numpy as np

import isometric_shape_interpolation as isi

SIZES = {"1k": 16, "10k": 50, "100k": 158, "400k": 316}


def bent_tube(n_around, n_along, r, L, bend):
    """isi_support::bent_tube() (open ends) in NumPy: the same points and triangles."""
    t = np.arange(n_along + 1) / n_along
    if bend == 0.0:
        c = np.stack([np.zeros_like(t), np.zeros_like(t), t * L], axis=1)
        n1 = np.tile([1.0, 0.0, 0.0], (len(t), 1))
    else:
        R = L / bend
        a = t * L / R
        c = np.stack([R * (1.0 - np.cos(a)), np.zeros_like(a), R * np.sin(a)], axis=1)
        n1 = np.stack([np.cos(a), np.zeros_like(a), -np.sin(a)], axis=1)
    phi = 2.0 * np.pi * np.arange(n_around) / n_around
    cx, cy = r * np.cos(phi), r * np.sin(phi)
    V = np.empty((n_along + 1, n_around, 3))
    V[:, :, 0] = c[:, None, 0] + cx[None, :] * n1[:, None, 0]
    V[:, :, 1] = c[:, None, 1] + cy[None, :]
    V[:, :, 2] = c[:, None, 2] + cx[None, :] * n1[:, None, 2]
    j, i = np.meshgrid(np.arange(n_along), np.arange(n_around), indexing="ij")
    a = j * n_around + i
    b = j * n_around + (i + 1) % n_around
    F = np.stack([np.stack([a, b, b + n_around], -1), np.stack([a, b + n_around, a + n_around], -1)], axis=2)
    return V.reshape(-1, 3), F.reshape(-1, 3)


CLOCKS = {"thread": time.thread_time, "wall": time.perf_counter}


def python_seconds(f, repeats, clock):
    now = CLOCKS[clock]
    start = now()
    for _ in range(repeats):
        f()
    return (now() - start) / repeats


def measure(obj, t, repeats, rounds, clock):
    out = np.empty((obj.number_of_vertices, 3))
    cpp, new, into = [], [], []
    for _ in range(rounds):
        cpp.append(isi._time_cpp_interpolate(obj, t, repeats, clock))
        new.append(python_seconds(lambda: obj.interpolate(t), repeats, clock))
        into.append(python_seconds(lambda: obj.interpolate(t, out=out), repeats, clock))
    return min(cpp), min(new), min(into)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", default="10k,100k", help="comma-separated: " + ", ".join(SIZES))
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--full-repeats", type=int, default=3, help="full in-betweens per timing")
    parser.add_argument("--reduced-repeats", type=int, default=200, help="reduced in-betweens per timing")
    parser.add_argument("--clock", default="thread", choices=sorted(CLOCKS), help="CPU time of the thread, or wall time")
    args = parser.parse_args()

    rows = []
    for label in args.sizes.split(","):
        n = SIZES[label]
        V0, F = bent_tube(n, 2 * n, 1.0, 4.0 * np.pi, 0.0)
        V1, _ = bent_tube(n, 2 * n, 1.0, 4.0 * np.pi, 1.5 * np.pi)
        start = time.perf_counter()
        obj = isi.Interpolation(F, [V0, V1])
        set_up = time.perf_counter() - start
        t = 0.5
        obj.interpolate(t)  # the first in-between may do one-time work
        full = measure(obj, t, args.full_repeats, args.rounds, args.clock)
        reduced_report = obj.precompute_reduced_model()
        obj.interpolate(t)
        assert obj.report["used_reduced_model"]
        reduced = measure(obj, t, args.reduced_repeats, args.rounds, args.clock)
        rows.append((label, len(F), len(V0), set_up, full, reduced, reduced_report["number_of_modes"]))
        print("%s: set-up %.2f s, full C++ %.3f ms / Python %.3f ms, reduced C++ %.4f ms / Python %.4f ms"
              % (label, set_up, 1e3 * full[0], 1e3 * full[1], 1e3 * reduced[0], 1e3 * reduced[1]), flush=True)

    print()
    print("(%s clock, minimum over %d rounds)" % (args.clock, args.rounds))
    print("| size | faces | vertices | full: C++ | full: Python | ratio | reduced (modes): C++ | reduced: Python"
          " | reduced: Python, out= | reduced: Python - C++ |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for label, faces, vertices, _, full, reduced, modes in rows:
        print("| %s | %d | %d | %.2f ms | %.2f ms | %.3f | %.3f ms (%d) | %.3f ms | %.3f ms | %+.3f ms (out=: %+.3f ms) |"
              % (label, faces, vertices, 1e3 * full[0], 1e3 * full[1], full[1] / full[0], 1e3 * reduced[0], modes,
                 1e3 * reduced[1], 1e3 * reduced[2], 1e3 * (reduced[1] - reduced[0]), 1e3 * (reduced[2] - reduced[0])))


if __name__ == "__main__":
    main()
