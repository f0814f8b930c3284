# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Renders the manual's figure: one limb, one shape key bending it by 240 degrees, at value
0.5, with Blender's linear mix (left) and the add-on's isometric mix (right).

    blender -b --factory-startup --python blender/render_figure.py -- \
        --zip <build>/blender/isometric_shape_keys.zip \
        --out doc/Isometric_shape_interpolation/fig/blender_mix.png [--samples 24]

Cycles on the CPU, denoising off. Installs the add-on into a temporary user directory, as the
tests do.
"""

import math
import os
import sys

import bpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))  # fresh_blender
import fresh_blender  # noqa: E402


def parse_args():
    p = fresh_blender.argument_parser("render_figure.py")
    p.add_argument("--out", required=True)
    p.add_argument("--samples", type=int, default=24)
    p.add_argument("--width", type=int, default=1200)
    p.add_argument("--height", type=int, default=560)
    return p.parse_args(fresh_blender.script_arguments())


ARGS = parse_args()
fresh_blender.run_in_fresh_blender(__file__, ["-b", "--factory-startup", "--python-exit-code", "1"])

import numpy as np  # noqa: E402

fresh_blender.install_add_on(ARGS.zip)
from isometric_shape_keys import core  # noqa: E402

for o in list(bpy.data.objects):
    bpy.data.objects.remove(o)

LENGTH, RADIUS, ANGLE = 4.0, 0.32, math.radians(240)


def limb(name, x_offset, isometric, color):
    around, along = 32, 96
    V = []
    for i in range(along + 1):
        z = LENGTH * i / along
        # A limb, not a pipe: thicker at the root, a bulge at the middle.
        r = RADIUS * (1.0 - 0.25 * z / LENGTH + 0.08 * math.exp(-((z - 2.0) / 0.5) ** 2))
        for j in range(around):
            a = 2 * math.pi * j / around
            V.append((r * math.cos(a), r * math.sin(a), z))
    V = np.array(V)
    faces = []
    for i in range(along):
        for j in range(around):
            a, b = i * around + j, i * around + (j + 1) % around
            faces.append((a, b, b + around, a + around))
    me = bpy.data.meshes.new(name)
    me.from_pydata([tuple(v) for v in V], [], faces)
    for p in me.polygons:
        p.use_smooth = True
    obj = bpy.data.objects.new(name, me)
    bpy.context.scene.collection.objects.link(obj)
    obj.shape_key_add(name="Basis", from_mix=False)
    R = LENGTH / ANGLE
    th = V[:, 2] / LENGTH * ANGLE
    bent = np.stack([R - (R - V[:, 0]) * np.cos(th), V[:, 1], (R - V[:, 0]) * np.sin(th)], -1)
    kb = obj.shape_key_add(name="Bend", from_mix=False)
    kb.data.foreach_set("co", bent.astype(np.float32).ravel())
    kb.value = 0.5
    obj.location = (x_offset, 0.0, 0.0)
    mat = bpy.data.materials.new(name + "Material")
    mat.use_nodes = True
    bsdf = mat.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = color
    bsdf.inputs["Roughness"].default_value = 0.45
    me.materials.append(mat)
    obj.isometric_shape_keys.enabled = isometric
    return obj




def label(text, x, z=-0.55, size=0.42):
    cu = bpy.data.curves.new(text, "FONT")
    cu.body = text
    cu.align_x = "CENTER"
    cu.size = size
    obj = bpy.data.objects.new(text, cu)
    obj.location = (x, 0.0, z)
    obj.rotation_euler = (math.radians(90), 0.0, 0.0)
    mat = bpy.data.materials.new("Label")
    mat.use_nodes = True
    mat.node_tree.nodes["Principled BSDF"].inputs["Base Color"].default_value = (0.05, 0.05, 0.05, 1.0)
    cu.materials.append(mat)
    bpy.context.scene.collection.objects.link(obj)


linear = limb("Linear", -2.6, False, (0.80, 0.32, 0.22, 1.0))
iso = limb("Isometric", 2.4, True, (0.20, 0.45, 0.80, 1.0))
if iso.isometric_shape_keys.message:
    print("error:", iso.isometric_shape_keys.message)
    os._exit(1)
model = core.model_of(iso)
q = core.measure_quality(model)
label("Blender's linear mix", -1.6)
label("Isometric mix", 3.4)
label("edge lengths off by %.0f %% rms" % (100 * q["lin"]["edge_length_rms"]), -1.6, -1.1, 0.3)
label("edge lengths off by %.2f %% rms" % (100 * q["iso"]["edge_length_rms"]), 3.4, -1.1, 0.3)
print("edge-length rms: linear %.2f %%, isometric %.3f %%" % (100 * q["lin"]["edge_length_rms"],
                                                          100 * q["iso"]["edge_length_rms"]))

# A sun and a fill light on a white background, a camera looking at the bend's plane.
sun = bpy.data.objects.new("Sun", bpy.data.lights.new("Sun", "SUN"))
sun.data.energy = 3.0
sun.rotation_euler = (math.radians(40), math.radians(-25), math.radians(20))
bpy.context.scene.collection.objects.link(sun)
fill = bpy.data.objects.new("Fill", bpy.data.lights.new("Fill", "AREA"))
fill.data.energy = 600.0
fill.data.size = 6.0
fill.location = (0.0, -8.0, 4.0)
fill.rotation_euler = (math.radians(60), 0.0, 0.0)
bpy.context.scene.collection.objects.link(fill)
cam = bpy.data.objects.new("Camera", bpy.data.cameras.new("Camera"))
cam.location = (0.4, -14.0, 0.75)
cam.rotation_euler = (math.radians(90), 0.0, 0.0)
cam.data.lens = 42
bpy.context.scene.collection.objects.link(cam)

scene = bpy.context.scene
scene.camera = cam
scene.render.engine = "CYCLES"
scene.cycles.device = "CPU"
scene.cycles.samples = ARGS.samples
scene.cycles.use_denoising = False
scene.render.resolution_x, scene.render.resolution_y = ARGS.width, ARGS.height
scene.render.resolution_percentage = 100
scene.render.image_settings.file_format = "PNG"
scene.render.filepath = os.path.abspath(ARGS.out)
scene.world = bpy.data.worlds.new("World")
scene.world.use_nodes = True
# The camera sees a white page; the objects are lit by a dimmer world, which would wash them out.
nodes, links = scene.world.node_tree.nodes, scene.world.node_tree.links
nodes["Background"].inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
nodes["Background"].inputs["Strength"].default_value = 0.45
page = nodes.new("ShaderNodeBackground")
page.inputs["Color"].default_value = (1.0, 1.0, 1.0, 1.0)
page.inputs["Strength"].default_value = 1.0
mix = nodes.new("ShaderNodeMixShader")
ray = nodes.new("ShaderNodeLightPath")
links.new(ray.outputs["Is Camera Ray"], mix.inputs["Fac"])
links.new(nodes["Background"].outputs["Background"], mix.inputs[1])
links.new(page.outputs["Background"], mix.inputs[2])
links.new(mix.outputs["Shader"], nodes["World Output"].inputs["Surface"])
scene.view_settings.view_transform = "Standard"
bpy.ops.render.render(write_still=True)
print("wrote", scene.render.filepath)
sys.stdout.flush()
os._exit(0)
