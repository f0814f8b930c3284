# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Headless tests of the add-on isometric_shape_keys, installed from its zip.

    blender -b --factory-startup --python blender/tests/run_tests.py -- --zip <build>/blender/isometric_shape_keys.zip

The script starts a second Blender with BLENDER_USER_SCRIPTS and BLENDER_USER_CONFIG in a
temporary directory (Blender reads them at start-up), so that installing the add-on leaves the
machine's configuration untouched, and exits with that Blender's status. The last line is
"N passed, M failed".
"""

import argparse
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import traceback

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
ADDON = "isometric_shape_keys"
CORRECTION_KEY = "Isometric mix (add-on)"


def parse_args():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    p = argparse.ArgumentParser(prog="run_tests.py")
    p.add_argument("--zip", required=True, help="the packaged add-on, <build>/blender/isometric_shape_keys.zip")
    p.add_argument("-k", default="", help="run only the tests whose name contains this")
    return p.parse_args(argv)


def relaunch(args):
    tmp = tempfile.mkdtemp(prefix="isometric_shape_keys_test_")
    env = dict(os.environ)
    env["BLENDER_USER_SCRIPTS"] = os.path.join(tmp, "scripts")
    env["BLENDER_USER_CONFIG"] = os.path.join(tmp, "config")
    env["ISK_TEST_DIR"] = tmp
    cmd = [bpy.app.binary_path, "-b", "--factory-startup", "--python-exit-code", "1",
           "--python", os.path.abspath(__file__), "--", "--zip", os.path.abspath(args.zip)]
    if args.k:
        cmd += ["-k", args.k]
    try:
        status = subprocess.call(cmd, env=env)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return status


ARGS = parse_args()
if "ISK_TEST_DIR" not in os.environ:
    sys.stdout.flush()
    os._exit(relaunch(ARGS))  # Blender's own exit would print "Blender quit" after the line

import numpy as np  # noqa: E402  (Blender's Python has Debian's NumPy)

TMP = os.environ["ISK_TEST_DIR"]

# --------------------------------------------------------------------------------------------
# Installing from the zip, as a user does.

bpy.ops.preferences.addon_install(filepath=ARGS.zip, overwrite=True)
bpy.ops.preferences.addon_enable(module=ADDON)
import isometric_shape_keys as addon  # noqa: E402
from isometric_shape_keys import core  # noqa: E402
from isometric_shape_keys import isometric_shape_interpolation as isi  # noqa: E402

results = []


def test(fn):
    results.append(fn)
    return fn


def check(cond, what):
    if not cond:
        raise AssertionError(what)


# --------------------------------------------------------------------------------------------
# Meshes with shape keys, built here.


def clear_scene():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    for m in list(bpy.data.meshes):
        bpy.data.meshes.remove(m)
    for a in list(bpy.data.armatures):
        bpy.data.armatures.remove(a)
    core.forget_all()
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 250
    scene.frame_set(1)


def link(name, verts, faces, edges=()):
    me = bpy.data.meshes.new(name)
    me.from_pydata([tuple(v) for v in verts], list(edges), [tuple(f) for f in faces])
    me.update()
    obj = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    return obj


def tube(around=16, along=24, radius=0.25, length=3.0, quads=True):
    """A closed-ended-free tube along z (quads, or each quad split in two triangles)."""
    V = []
    for i in range(along + 1):
        z = length * i / along
        for j in range(around):
            a = 2 * math.pi * j / around
            V.append((radius * math.cos(a), radius * math.sin(a), z))
    faces = []
    for i in range(along):
        for j in range(around):
            a, b = i * around + j, i * around + (j + 1) % around
            c, d = b + around, a + around
            faces += [(a, b, c, d)] if quads else [(a, b, c), (a, c, d)]
    return np.array(V), faces


def bend(V, angle, length=3.0):
    """Bends the tube about the y axis: the centre line on a circle of arc length `length`."""
    R = length / angle
    out = np.empty_like(V)
    th = V[:, 2] / length * angle
    out[:, 0] = R - (R - V[:, 0]) * np.cos(th)
    out[:, 1] = V[:, 1]
    out[:, 2] = (R - V[:, 0]) * np.sin(th)
    return out


def add_keys(obj, keys):
    obj.shape_key_add(name="Basis", from_mix=False)
    out = []
    for name, V in keys:
        kb = obj.shape_key_add(name=name, from_mix=False)
        kb.data.foreach_set("co", np.asarray(V, np.float32).ravel())
        out.append(kb)
    obj.data.shape_keys.update_tag()
    return out


def bent_tube(name="Tube", angle=math.pi, **kw):
    V, faces = tube(**kw)
    obj = link(name, V, faces)
    add_keys(obj, [("Bend", bend(V, angle))])
    return obj


def evaluated(obj):
    dg = bpy.context.evaluated_depsgraph_get()
    me = obj.evaluated_get(dg).data
    a = np.empty(3 * len(me.vertices), np.float32)
    me.vertices.foreach_get("co", a)
    return a.reshape(-1, 3)


def keys_of(obj):
    """The key coordinates (Basis first, the add-on's key left out) and Blender's triangles."""
    me = obj.data
    n = len(me.vertices)
    out = []
    for kb in me.shape_keys.key_blocks:
        if kb.name == CORRECTION_KEY:
            continue
        a = np.empty(3 * n, np.float32)
        kb.data.foreach_get("co", a)
        out.append(a.reshape(n, 3).astype(np.float64))
    me.calc_loop_triangles()
    F = np.empty(3 * len(me.loop_triangles), np.int32)
    me.loop_triangles.foreach_get("vertices", F)
    return out, F.reshape(-1, 3)


def diag(V):
    return float(np.linalg.norm(V.max(0) - V.min(0)))


def assert_close(A, B, what, rel=2e-6):
    err = float(np.abs(np.asarray(A, np.float64) - np.asarray(B, np.float64)).max())
    tol = rel * diag(np.asarray(B))
    check(err <= tol, "%s: max deviation %.3g > %.3g" % (what, err, tol))
    return err


def enable(obj, on=True, interactive=False):
    obj.isometric_shape_keys.interactive = interactive
    obj.isometric_shape_keys.enabled = on


def lengths_error(V, F, target):
    return isi.measure_distortion(V, F, target_coordinates=target)["edge_length_rms"]


# --------------------------------------------------------------------------------------------


@test
def installed_from_zip_into_temporary_user_dir():
    path = os.path.realpath(addon.__file__)
    check(path.startswith(os.path.realpath(TMP)), "add-on loaded from %s, not the test's user dir" % path)
    check(os.path.realpath(isi.__file__).startswith(os.path.dirname(path)), "module not the zip's: %s" % isi.__file__)
    with open(os.path.join(HERE, "..", "..", "CMakeLists.txt")) as f:
        version = re.search(r"project\([^)]*VERSION\s+([0-9.]+)", f.read()).group(1)
    check(".".join(map(str, addon.bl_info["version"])) == version, "bl_info version %s, project %s"
          % (addon.bl_info["version"], version))
    check(isi.__version__ == version, "module version %s" % isi.__version__)


@test
def bent_tube_mix_is_module_blend_and_off_restores_blender_mix():
    clear_scene()
    obj = bent_tube()
    obj.data.shape_keys.key_blocks["Bend"].value = 0.5
    blender_mix = evaluated(obj).copy()
    enable(obj)
    check(obj.isometric_shape_keys.message == "", "message: " + obj.isometric_shape_keys.message)
    check(core.correction_key(obj) is not None, "no correction key")
    V, F = keys_of(obj)
    expected = isi.Interpolation(F, V, frame_solver="auto").blend([0.5, 0.5])
    err = assert_close(evaluated(obj), expected, "isometric mix against the module's blend")
    # Edge lengths: an order of magnitude better than Blender's linear mix (in fact ~100x).
    target = isi.Interpolation(F, V).blended_coordinates([0.5, 0.5])
    e_iso, e_lin = lengths_error(evaluated(obj), F, target), lengths_error(blender_mix, F, target)
    check(e_lin >= 10 * e_iso, "edge-length error isometric %.3g, linear %.3g" % (e_iso, e_lin))
    q = core.model_of(obj).quality
    check(q is not None and abs(q["iso"]["edge_length_rms"] - e_iso) < 1e-4 * max(e_iso, 1e-3)
          and abs(q["lin"]["edge_length_rms"] - e_lin) < 1e-4 * e_lin, "panel quality %s" % q)
    check(q["lin"]["number_of_flipped_faces"] >= 0 and q["iso"]["number_of_flipped_faces"] == 0, "folds %s" % q)
    enable(obj, False)
    check(core.correction_key(obj) is None, "correction key left after turning off")
    check(np.array_equal(evaluated(obj), blender_mix), "turning off does not give Blender's mix back to the bit")
    print("    deviation %.2e, edge-length rms isometric %.4f %%, linear %.2f %%" % (err, 100 * e_iso, 100 * e_lin))


@test
def slider_moves_and_user_keys_untouched():
    clear_scene()
    obj = bent_tube()
    V_before, F = keys_of(obj)
    enable(obj)
    interp = isi.Interpolation(F, V_before)
    kb = obj.data.shape_keys.key_blocks["Bend"]
    for v in (0.25, 0.8, 1.0, 0.0):
        kb.value = v
        assert_close(evaluated(obj), interp.blend([1 - v, v]), "value %g" % v)
    # Values outside [0, 1] extrapolate, as Blender's do.
    kb.slider_max = 2.0
    kb.value = 1.3
    assert_close(evaluated(obj), interp.blend([-0.3, 1.3]), "value 1.3")
    kb.slider_max = 1.0
    V_after, _ = keys_of(obj)
    check(all(np.array_equal(a, b) for a, b in zip(V_before, V_after)), "the user's keys changed")


def grid(nx=12, ny=10):
    V = [(x / nx * 2 - 1, y / ny * 2 - 1, 0.0) for y in range(ny + 1) for x in range(nx + 1)]
    F = []
    for y in range(ny):
        for x in range(nx):
            a = y * (nx + 1) + x
            F += [(a, a + 1, a + nx + 2), (a, a + nx + 2, a + nx + 1)]
    return np.array(V), F


def roll(V, k):
    """Rolls the sheet about an axis parallel to y (a cylinder of curvature k), isometrically."""
    out = V.copy()
    th = (V[:, 0] + 1) * k
    out[:, 0] = np.sin(th) / k - 1
    out[:, 2] = (1 - np.cos(th)) / k
    return out


@test
def triangle_mesh_several_keys_mute_relative_extrapolation():
    clear_scene()
    V, F = grid()
    obj = link("Sheet", V, F)
    twist = V.copy()
    twist[:, 2] += 0.4 * V[:, 0] * V[:, 1]
    kA, kB, kC, kD = add_keys(obj, [("RollA", roll(V, 1.5)), ("RollB", roll(V, -1.2)),
                                    ("Twist", twist), ("Muted", roll(V, 2.5))])
    kC.relative_key = kA   # Twist is an offset from RollA: weight +v on Twist, -v on RollA
    kD.mute = True
    kD.value = 0.7
    kA.value, kB.value, kC.value = 0.5, 0.3, 0.4
    enable(obj)
    check(obj.isometric_shape_keys.message == "", obj.isometric_shape_keys.message)
    Vk, Ft = keys_of(obj)
    interp = isi.Interpolation(Ft, Vk)
    w = np.array([1 - 0.5 - 0.3, 0.5 - 0.4, 0.3, 0.4, 0.0])
    assert_close(evaluated(obj), interp.blend(w), "several keys")
    kB.slider_min = -1.0
    kB.value = -0.5
    w = np.array([1 - 0.5 + 0.5, 0.5 - 0.4, -0.5, 0.4, 0.0])
    assert_close(evaluated(obj), interp.blend(w), "negative value")


@test
def vertex_group_gives_painted_blend():
    clear_scene()
    obj = bent_tube(along=16, around=12)
    n = len(obj.data.vertices)
    vg = obj.vertex_groups.new(name="Tip")
    z = np.array([v.co.z for v in obj.data.vertices])
    g = np.clip((z - 1.0) / 1.5, 0.0, 1.0)
    for i in range(n):
        if g[i] > 0:
            vg.add([i], float(g[i]), "REPLACE")
    kb = obj.data.shape_keys.key_blocks["Bend"]
    kb.vertex_group = "Tip"
    kb.value = 0.8
    blender_mix = evaluated(obj).copy()
    enable(obj)
    check(obj.isometric_shape_keys.message == "", obj.isometric_shape_keys.message)
    Vk, F = keys_of(obj)
    W = np.zeros((n, 2))
    W[:, 1] = 0.8 * g
    W[:, 0] = 1 - W[:, 1]
    assert_close(evaluated(obj), isi.Interpolation(F, Vk).blend_painted(W), "painted blend")
    check(core.model_of(obj).status.get("painted"), "status does not say painted")
    enable(obj, False)
    check(np.array_equal(evaluated(obj), blender_mix), "off: not Blender's mix to the bit")


@test
def quads_ngons_loose_parts_vertices_edges_and_modifiers():
    clear_scene()
    V1, faces1 = tube(along=10, around=8)
    # A second part: a prism with octagon caps (n-gons), away from the tube.
    ring = [(2 + 0.5 * math.cos(2 * math.pi * j / 8), 0.5 * math.sin(2 * math.pi * j / 8), z)
            for z in (0.0, 0.6) for j in range(8)]
    off = len(V1)
    prism = [tuple(off + j for j in reversed(range(8))), tuple(off + 8 + j for j in range(8))]
    prism += [(off + j, off + (j + 1) % 8, off + 8 + (j + 1) % 8, off + 8 + j) for j in range(8)]
    loose = [(-2.0, 0.0, 0.0), (-2.0, 1.0, 0.0), (-2.0, 2.0, 0.5)]  # a loose vertex and a loose edge
    V = np.vstack([V1, ring, loose])
    nv = len(V)
    obj = link("Parts", V, faces1 + prism, edges=[(nv - 2, nv - 1)])
    K = V.copy()
    K[:len(V1)] = bend(V1, 0.5 * math.pi)
    K[off:off + 16, 2] *= 1.5
    K[off:off + 16, 0] += 0.3 * K[off:off + 16, 2]
    K[nv - 3:] += (0.0, 0.0, 1.0)
    add_keys(obj, [("Key", K)])
    obj.data.shape_keys.key_blocks["Key"].value = 0.5
    enable(obj)
    check(obj.isometric_shape_keys.message == "", obj.isometric_shape_keys.message)
    Vk, F = keys_of(obj)
    expected = isi.Interpolation(F, Vk, number_of_vertices=nv).blend([0.5, 0.5])
    assert_close(evaluated(obj), expected, "parts, n-gons and loose elements")
    check(isi.Interpolation(F, Vk).number_of_connected_components >= 2, "parts")
    # Modifiers after the shape keys keep working on the isometric mix.
    iso = evaluated(obj).copy()
    sub = obj.modifiers.new("Subdivision", "SUBSURF")
    sub.levels = 1
    with_sub = evaluated(obj)
    check(len(with_sub) > nv, "subdivision not applied")
    enable(obj, False)
    check(not np.allclose(evaluated(obj), with_sub), "subdivision of the isometric mix equals Blender's")
    enable(obj)
    sub.show_viewport = False
    assert_close(evaluated(obj), iso, "mix with the modifier switched off")
    sub.show_viewport = True
    arm = bpy.data.armatures.new("Arm")
    rig = bpy.data.objects.new("Rig", arm)
    bpy.context.scene.collection.objects.link(rig)
    mod = obj.modifiers.new("Armature", "ARMATURE")
    mod.object = rig
    check(len(evaluated(obj)) > nv, "armature + subdivision stack")


def bad(obj, words):
    """The add-on refuses obj with a message containing words; the mesh stays Blender's mix."""
    blender_mix = evaluated(obj).copy()
    enable(obj)
    msg = obj.isometric_shape_keys.message
    check(msg, "no message for a refused mesh")
    for w in words:
        check(w in msg, "message %r lacks %r" % (msg, w))
    check("Traceback" not in msg and "internal error" not in msg, "message %r" % msg)
    check(core.correction_key(obj) is None, "correction key on a refused mesh")
    check(np.array_equal(evaluated(obj), blender_mix), "refused mesh is not Blender's mix")
    # The operators say it in the status bar (a RuntimeError from bpy.ops in a script).
    with bpy.context.temp_override(object=obj, active_object=obj):
        for op in (bpy.ops.object.isometric_shape_key_from_mix, bpy.ops.object.isometric_bake):
            try:
                op(filepath=os.path.join(TMP, "bad.pc2")) if op == bpy.ops.object.isometric_bake else op()
                raise AssertionError("%s accepted a refused mesh" % op.idname_py())
            except RuntimeError as e:
                check("Isometric Shape Keys:" in str(e) and "Traceback" not in str(e), "report %r" % str(e))
    return msg


@test
def refused_non_manifold():
    clear_scene()
    V = [(0, 0, 0), (1, 0, 0), (0.5, 1, 0), (0.5, -1, 0), (0.5, 0, 1)]
    obj = link("NonManifold", V, [(0, 1, 2), (1, 0, 3), (0, 1, 4)])
    K = np.array(V, float)
    K[4, 2] = 2.0
    add_keys(obj, [("Up", K)])
    obj.data.shape_keys.key_blocks["Up"].value = 0.5
    print("    " + bad(obj, ["non-manifold", "polygons"]))


@test
def refused_degenerate_face():
    clear_scene()
    V, faces = tube(along=4, around=6)
    obj = link("Degenerate", V, faces)
    K = V.copy()
    K[faces[3][2]] = K[faces[3][1]]   # a quad of the key collapses to a triangle with a zero one
    K[faces[3][3]] = K[faces[3][0]]
    add_keys(obj, [("Collapse", K)])
    obj.data.shape_keys.key_blocks["Collapse"].value = 0.5
    msg = bad(obj, ["shape key 'Collapse'", "zero area", "polygon "])
    # Collapsing quad 3 flattens its neighbour 2 too: either is the one to fix.
    check(int(re.search(r"polygon (\d+)", msg).group(1)) in (2, 3), "polygon in %r" % msg)
    print("    " + msg)


@test
def refused_keys_of_another_vertex_count():
    clear_scene()
    obj = bent_tube(along=4, around=6)
    obj.data.vertices.add(1)   # Blender does not resize the keys
    if all(len(kb.data) == len(obj.data.vertices) for kb in obj.data.shape_keys.key_blocks):
        print("    (skipped: this Blender resizes the keys)")
        return
    print("    " + bad(obj, ["points", "vertices"]))


@test
def refused_absolute_keys():
    clear_scene()
    obj = bent_tube(along=4, around=6)
    obj.data.shape_keys.use_relative = False
    print("    " + bad(obj, ["absolute"]))


@test
def new_shape_key_from_isometric_mix():
    clear_scene()
    obj = bent_tube()
    obj.data.shape_keys.key_blocks["Bend"].value = 0.5
    enable(obj)
    iso = evaluated(obj).copy()
    with bpy.context.temp_override(object=obj, active_object=obj):
        check(bpy.ops.object.isometric_shape_key_from_mix(name="Half") == {"FINISHED"}, "operator")
    kb = obj.data.shape_keys.key_blocks.get("Half")
    check(kb is not None and kb.value == 0.0, "no new key at value 0")
    a = np.empty(3 * len(obj.data.vertices), np.float32)
    kb.data.foreach_get("co", a)
    assert_close(a.reshape(-1, 3), iso, "new key against the mix")
    assert_close(evaluated(obj), iso, "mix after the new key (value 0)")
    check(core.model_of(obj).names == ["Basis", "Bend", "Half"], "model keys %s" % core.model_of(obj).names)
    enable(obj, False)
    obj.data.shape_keys.key_blocks["Bend"].value = 0.0
    kb.value = 1.0
    assert_close(evaluated(obj), iso, "the new key alone in Blender's mix")


def animated_tube(frames=(1, 12)):
    obj = bent_tube(along=12, around=10)
    kb = obj.data.shape_keys.key_blocks["Bend"]
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = frames
    kb.value = 0.0
    kb.keyframe_insert("value", frame=frames[0])
    kb.value = 1.0
    kb.keyframe_insert("value", frame=frames[1])
    scene.frame_set(frames[0])
    return obj, kb


@test
def timeline_follows_animated_values():
    clear_scene()
    obj, kb = animated_tube()
    enable(obj)
    Vk, F = keys_of(obj)
    interp = isi.Interpolation(F, Vk)
    for f in (4, 7, 10):
        bpy.context.scene.frame_set(f)
        v = obj.data.shape_keys.evaluated_get(bpy.context.evaluated_depsgraph_get()).key_blocks["Bend"].value
        check(0 < v < 1, "animated value %g at frame %d" % (v, f))
        assert_close(evaluated(obj), interp.blend([1 - v, v]), "frame %d" % f)


@test
def driven_value_follows_its_driver():
    clear_scene()
    obj = bent_tube(along=12, around=10)
    obj["ctrl"] = 0.2
    fc = obj.data.shape_keys.key_blocks["Bend"].driver_add("value")
    drv = fc.driver
    drv.type = "SCRIPTED"
    drv.expression = "ctrl * 1.5"  # a simple expression: no Python auto-run needed
    var = drv.variables.new()
    var.name = "ctrl"
    var.targets[0].id = obj
    var.targets[0].data_path = '["ctrl"]'
    enable(obj)
    Vk, F = keys_of(obj)
    interp = isi.Interpolation(F, Vk)
    for c in (0.2, 0.4, 0.6):
        obj["ctrl"] = c
        obj.update_tag()
        mix = evaluated(obj)
        v = obj.data.shape_keys.evaluated_get(bpy.context.evaluated_depsgraph_get()).key_blocks["Bend"].value
        check(abs(v - 1.5 * c) < 1e-6, "driven value %g for %g" % (v, c))
        assert_close(mix, interp.blend([1 - v, v]), "driven value %g" % v)


@test
def animation_render_follows_the_frames():
    clear_scene()
    obj, kb = animated_tube(frames=(1, 4))
    enable(obj)
    scene = bpy.context.scene
    scene.render.engine = "CYCLES"
    scene.cycles.samples = 1
    scene.cycles.use_denoising = False
    scene.render.resolution_x = scene.render.resolution_y = 8
    scene.render.filepath = os.path.join(TMP, "anim", "frame_")
    cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
    scene.collection.objects.link(cam)
    scene.camera = cam
    seen = {}

    def record(scene_, *args):
        # What the render of this frame reads: the correction key's weights.
        seen[scene_.frame_current] = core.model_of(obj).last_state.copy()
    bpy.app.handlers.render_post.append(record)
    try:
        bpy.ops.render.render(animation=True)
    finally:
        bpy.app.handlers.render_post.remove(record)
    check(sorted(seen) == [1, 2, 3, 4], "frames rendered %s" % sorted(seen))
    fc = obj.data.shape_keys.animation_data.action.fcurves[0]
    for f, w in seen.items():
        v = fc.evaluate(f)
        check(abs(w[1] - v) < 1e-6, "frame %d rendered with weight %g, animated %g" % (f, w[1], v))


@test
def bake_point_cache_and_modifier():
    clear_scene()
    obj, kb = animated_tube(frames=(3, 14))
    enable(obj)
    path = os.path.join(TMP, "bake", "tube.pc2")
    with bpy.context.temp_override(object=obj, active_object=obj):
        check(bpy.ops.object.isometric_bake(filepath=path) == {"FINISHED"}, "bake")
    n = len(obj.data.vertices)
    frames = 14 - 3 + 1
    with open(path, "rb") as f:
        head = f.read(32)
        data = np.frombuffer(f.read(), "<f4")
    check(head[:12] == b"POINTCACHE2\0", "header")
    _, points, start, rate, samples = np.frombuffer(head[12:], dtype=np.dtype("<i4,<i4,<f4,<f4,<i4"))[0]
    check(points == n and samples == frames and start == 3.0, "header %s %s %s" % (points, samples, start))
    check(data.size == frames * n * 3, "%d floats for %d frames" % (data.size, frames))
    mod = obj.modifiers[0]
    check(mod.type == "MESH_CACHE" and mod.cache_format == "PC2" and bpy.path.abspath(mod.filepath) == path,
          "modifier %s %s" % (mod.type, mod.filepath))
    check(bpy.context.scene.frame_current == 3, "frame not restored")
    Vk, F = keys_of(obj)
    interp = isi.Interpolation(F, Vk)
    enable(obj, False)  # the cache alone now gives the isometric shapes
    cache = data.reshape(frames, n, 3)
    for f in (3, 8, 14):
        bpy.context.scene.frame_set(f)
        v = obj.data.shape_keys.evaluated_get(bpy.context.evaluated_depsgraph_get()).key_blocks["Bend"].value
        assert_close(cache[f - 3], interp.blend([1 - v, v]), "cache frame %d" % f)
        assert_close(evaluated(obj), cache[f - 3], "played frame %d" % f)


@test
def save_and_reload_with_and_without_the_addon():
    clear_scene()
    obj = bent_tube()
    obj.data.shape_keys.key_blocks["Bend"].value = 0.5
    blender_mix = evaluated(obj).copy()
    enable(obj)
    iso = evaluated(obj).copy()
    path = os.path.join(TMP, "saved.blend")
    bpy.ops.wm.save_as_mainfile(filepath=path)
    obj = bpy.data.objects["Tube"]
    check(core.correction_key(obj) is not None, "correction not restored after saving")
    assert_close(evaluated(obj), iso, "mix after saving")
    # Without the add-on: plain shape keys, Blender's mix.
    bpy.ops.preferences.addon_disable(module=ADDON)
    bpy.ops.wm.open_mainfile(filepath=path)
    obj = bpy.data.objects["Tube"]
    names = [kb.name for kb in obj.data.shape_keys.key_blocks]
    check(names == ["Basis", "Bend"], "keys in the file: %s" % names)
    check(np.array_equal(evaluated(obj), blender_mix), "file without the add-on is not Blender's mix")
    # With it: the isometric mix again.
    bpy.ops.preferences.addon_enable(module=ADDON)
    bpy.ops.wm.open_mainfile(filepath=path)
    obj = bpy.data.objects["Tube"]
    check(obj.isometric_shape_keys.enabled, "setting lost")
    assert_close(evaluated(obj), iso, "reopened with the add-on")
    # Disabling the add-on in a session gives Blender's mix back.
    bpy.ops.preferences.addon_disable(module=ADDON)
    check(np.array_equal(evaluated(obj), blender_mix), "disabled add-on left its mix")
    bpy.ops.preferences.addon_enable(module=ADDON)
    from isometric_shape_keys import core as reloaded
    reloaded_handlers = sys.modules["isometric_shape_keys.handlers"]
    reloaded_handlers.update_object(obj)
    check(reloaded.correction_key(obj) is not None, "no correction after re-enabling")
    assert_close(evaluated(obj), iso, "re-enabled add-on")


@test
def undo_restores_mix():
    clear_scene()
    obj = bent_tube()
    kb = obj.data.shape_keys.key_blocks["Bend"]
    kb.value = 0.3
    enable(obj)
    Vk, F = keys_of(obj)
    interp = isi.Interpolation(F, Vk)
    bpy.ops.ed.undo_push(message="value 0.3")
    kb.value = 0.7
    assert_close(evaluated(obj), interp.blend([0.3, 0.7]), "value 0.7")
    bpy.ops.ed.undo_push(message="value 0.7")
    bpy.ops.ed.undo()
    obj = bpy.data.objects["Tube"]
    v = obj.data.shape_keys.key_blocks["Bend"].value
    check(abs(v - 0.3) < 1e-6, "undo: value %g" % v)
    assert_close(evaluated(obj), interp.blend([0.7, 0.3]), "mix after undo")
    bpy.ops.ed.redo()
    obj = bpy.data.objects["Tube"]
    assert_close(evaluated(obj), interp.blend([0.3, 0.7]), "mix after redo")


@test
def edit_mode_changes_are_picked_up():
    clear_scene()
    obj = bent_tube(along=12, around=10)
    kb = obj.data.shape_keys.key_blocks["Bend"]
    kb.value = 0.5
    enable(obj)
    evaluated(obj)
    import bmesh
    obj.active_shape_key_index = obj.data.shape_keys.key_blocks.find("Bend")
    bpy.ops.object.mode_set(mode="EDIT")
    evaluated(obj)
    bm = bmesh.from_edit_mesh(obj.data)
    for v in bm.verts:  # the active key, Bend, edited: stretched along z
        v.co.z *= 1.2
    bmesh.update_edit_mesh(obj.data)
    bpy.ops.object.mode_set(mode="OBJECT")
    Vk, F = keys_of(obj)
    check(abs(Vk[1][:, 2].max() - 1.2 * bend(tube(along=12, around=10)[0], math.pi)[:, 2].max()) < 1e-4,
          "the edit did not reach the key")
    assert_close(evaluated(obj), isi.Interpolation(F, Vk).blend([0.5, 0.5]), "mix after the edit")


@test
def pinned_key_shows_the_key_alone():
    clear_scene()
    obj = bent_tube(along=8, around=8)
    kb = obj.data.shape_keys.key_blocks["Bend"]
    kb.value = 0.5
    enable(obj)
    obj.active_shape_key_index = 1
    obj.show_only_shape_key = True
    Vk, _ = keys_of(obj)
    assert_close(evaluated(obj), Vk[1], "pinned key")
    obj.show_only_shape_key = False
    kb.value = 0.7
    _, F = keys_of(obj)
    assert_close(evaluated(obj), isi.Interpolation(F, Vk).blend([0.3, 0.7]), "after unpinning")


@test
def interactive_mode_and_its_fallback():
    clear_scene()
    obj = bent_tube()
    enable(obj, interactive=True)
    model = core.model_of(obj)
    check(model.reduced is not None and model.reduced["reached_tolerance"], "reduced model %s" % model.reduced)
    Vk, F = keys_of(obj)
    interp = isi.Interpolation(F, Vk)
    kb = obj.data.shape_keys.key_blocks["Bend"]
    kb.value = 0.35
    evaluated(obj)
    check(model.status.get("solve") == "reduced", "status %s" % model.status)
    full = interp.blend([0.65, 0.35])
    assert_close(evaluated(obj), full, "reduced against full", rel=obj.isometric_shape_keys.tolerance)
    kb.slider_max = 2.0
    kb.value = 1.4   # outside the convex hull: a full solve, and the panel says why
    evaluated(obj)
    check(model.status.get("solve") == "full" and model.status.get("choice"), "fallback %s" % model.status)
    assert_close(evaluated(obj), interp.blend([-0.4, 1.4]), "fallback in-between")
    print("    fallback: " + model.status["choice"])
    obj.isometric_shape_keys.interactive = False
    check(model.reduced is None and not model.interp.has_reduced_model, "reduced model kept")


@test
def panel_draws_without_error():
    clear_scene()
    obj = bent_tube(along=6, around=6)
    enable(obj)
    from isometric_shape_keys import ui

    class Layout:  # stands in for UILayout, which a background run has none of
        def __getattr__(self, name):
            return lambda *a, **k: Layout()

        def __setattr__(self, name, value):
            pass

    class Panel:
        layout = Layout()

    with bpy.context.temp_override(object=obj, active_object=obj):
        check(ui.DATA_PT_isometric_shape_keys.poll(bpy.context), "panel poll")
        for interactive in (False, True):
            obj.isometric_shape_keys.interactive = interactive
            ui.DATA_PT_isometric_shape_keys.draw(Panel(), bpy.context)
            ui.DATA_PT_isometric_shape_keys.draw_header(Panel(), bpy.context)


# --------------------------------------------------------------------------------------------

passed = failed = 0
for fn in results:
    if ARGS.k and ARGS.k not in fn.__name__:
        continue
    try:
        fn()
        passed += 1
        print("PASS", fn.__name__)
    except Exception:  # noqa: BLE001
        failed += 1
        print("FAIL", fn.__name__)
        traceback.print_exc()
    sys.stdout.flush()
print("%d passed, %d failed" % (passed, failed))
sys.stdout.flush()
os._exit(0 if failed == 0 and passed > 0 else 1)
