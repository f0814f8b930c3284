# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""What a slider move costs: Blender's linear shape-key mix against the add-on's isometric mix.

    blender -b --factory-startup --python blender/benchmark_update.py -- \
        --zip <build>/blender/isometric_shape_keys.zip [--faces 100000] [--moves 40]

One update = set the keys' values, evaluate the depsgraph, read the evaluated vertices
(foreach_get), timed by the wall clock, the same way for Blender's own mix (one object) and for
the isometric mix with the interactive (reduced) model (a copy beside it), move after move in
turns; then, unless --no-full, for the full solve. The mesh is
a triangulated tube of about --faces triangles bent by one key and twisted by another; the
values moved stay in the convex hull of the keys, where the interactive model serves. Like
tests/run_tests.py it installs the add-on into a temporary user directory.
"""

import math
import os
import statistics
import sys
import time

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # fresh_blender
import fresh_blender  # noqa: E402


def parse_args():
    p = fresh_blender.argument_parser("benchmark_update.py")
    p.add_argument("--faces", type=int, default=100000)
    p.add_argument("--moves", type=int, default=40, help="slider moves timed per variant")
    p.add_argument("--bend", type=float, default=90.0, help="degrees the Bend key bends the tube")
    p.add_argument("--twist", type=float, default=90.0, help="degrees the Twist key twists it (0: no Twist key)")
    p.add_argument("--no-full", action="store_true", help="skip the full-solve variant")
    return p.parse_args(fresh_blender.script_arguments())


ARGS = parse_args()
fresh_blender.run_in_fresh_blender(__file__, ["-b", "--factory-startup", "--python-exit-code", "1"])

import numpy as np  # noqa: E402

fresh_blender.install_add_on(ARGS.zip)
from isometric_shape_keys import core  # noqa: E402


def build_mesh(faces):
    # faces = 2 * around * along, with along ~ 4 * around for a limb-like tube.
    around = max(8, int(round(math.sqrt(faces / 8))))
    along = max(4, int(math.ceil(faces / (2 * around))))
    length, radius = 4.0, 0.25
    i, j = np.meshgrid(np.arange(along + 1), np.arange(around), indexing="ij")
    a = 2 * math.pi * j / around
    V = np.stack([radius * np.cos(a), radius * np.sin(a), length * i / along], -1).reshape(-1, 3)
    ii, jj = np.meshgrid(np.arange(along), np.arange(around), indexing="ij")
    p, q = ii * around + jj, ii * around + (jj + 1) % around
    F = np.concatenate([np.stack([p, q, q + around], -1), np.stack([p, q + around, p + around], -1)], 1).reshape(-1, 3)
    me = bpy.data.meshes.new("Limb")
    me.vertices.add(len(V))
    me.vertices.foreach_set("co", V.astype(np.float32).ravel())
    me.loops.add(F.size)
    me.loops.foreach_set("vertex_index", F.astype(np.int32).ravel())
    me.polygons.add(len(F))
    me.polygons.foreach_set("loop_start", np.arange(0, F.size, 3, dtype=np.int32))
    me.polygons.foreach_set("loop_total", np.full(len(F), 3, dtype=np.int32))
    me.update(calc_edges=True)
    obj = bpy.data.objects.new("Limb", me)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.shape_key_add(name="Basis", from_mix=False)
    angle = math.radians(ARGS.bend)
    R = length / angle
    th = V[:, 2] / length * angle
    bent = np.stack([R - (R - V[:, 0]) * np.cos(th), V[:, 1], (R - V[:, 0]) * np.sin(th)], -1)
    tw = V[:, 2] / length * math.radians(ARGS.twist)
    twisted = np.stack([V[:, 0] * np.cos(tw) - V[:, 1] * np.sin(tw), V[:, 0] * np.sin(tw) + V[:, 1] * np.cos(tw), V[:, 2]], -1)
    for name, K in (("Bend", bent), ("Twist", twisted))[: 2 if ARGS.twist else 1]:
        kb = obj.shape_key_add(name=name, from_mix=False)
        kb.data.foreach_set("co", K.astype(np.float32).ravel())
    return obj


def update(obj, vb, vt, out):
    keys = obj.data.shape_keys.key_blocks
    t0 = time.perf_counter()
    keys["Bend"].value = vb
    if "Twist" in keys:
        keys["Twist"].value = vt
    dg = bpy.context.evaluated_depsgraph_get()
    obj.evaluated_get(dg).data.vertices.foreach_get("co", out)
    return time.perf_counter() - t0


def time_updates(objs, values):
    """Per object the time of each move; the objects take turns, so that the machine's drift
    (others' jobs on a shared machine) falls on all of them alike."""
    out = np.empty(3 * len(objs[0].data.vertices), np.float32)
    times = [[] for _ in objs]
    for vb, vt in values:
        for k, obj in enumerate(objs):
            times[k].append(update(obj, vb, vt, out))
    return times


def values(moves, seed):
    rng = np.random.default_rng(seed)
    v = rng.uniform(0.0, 0.5, size=(moves, 2))  # sums below one: inside the convex hull
    return [tuple(map(float, r)) for r in v]


def ms(ts):
    return 1e3 * statistics.median(ts)


linear_obj = build_mesh(ARGS.faces)
linear_obj.name = "Linear"
obj = build_mesh(ARGS.faces)
obj.location.x = 3.0
settings = obj.isometric_shape_keys
print("mesh: %d vertices, %d triangles, keys %s (bend %g, twist %g degrees)"
      % (len(obj.data.vertices), len(obj.data.polygons), [k.name for k in obj.data.shape_keys.key_blocks],
         ARGS.bend, ARGS.twist))
t0 = time.perf_counter()
settings.interactive = True
settings.enabled = True
setup = time.perf_counter() - t0
model = core.model_of(obj)
if settings.message:
    print("error:", settings.message)
    os._exit(1)
print("interactive model: set-up %.1f s (%d samples, %d modes, estimated deviation %.2e, %.1f MB)"
      % (setup, model.reduced["number_of_samples"], model.reduced["number_of_modes"],
         model.reduced["estimated_max_deviation"], model.reduced["memory_bytes"] / 1e6))
time_updates([linear_obj, obj], values(3, 0))  # warm-up
linear, reduced = time_updates([linear_obj, obj], values(ARGS.moves, 1))
used = model.status.get("solve")
lin = ms(linear)
print("Blender linear mix:   %8.2f ms per update (median of %d)" % (lin, len(linear)))
print("isometric, reduced:   %8.2f ms per update (median of %d; last update: %s)  ratio %.2f"
      % (ms(reduced), len(reduced), used, ms(reduced) / lin))
if not ARGS.no_full:
    settings.interactive = False
    linear_f, full = time_updates([linear_obj, obj], values(max(3, ARGS.moves // 8), 5))
    print("isometric, full:      %8.2f ms per update (median of %d)  ratio %.1f"
          % (ms(full), len(full), ms(full) / ms(linear_f)))
ok = ms(reduced) <= 3 * lin and used == "reduced"
print("interactive update within 3x Blender's: %s" % ("yes" if ok else "NO"))
sys.stdout.flush()
os._exit(0 if ok else 1)
