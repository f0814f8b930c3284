# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""What a background run cannot check: the panel drawn by Blender's UI, the interactive bake on
its timer with Esc cancelling it, and the progress of the interactive model. Needs a display
(xvfb-run gives one):

    xvfb-run -a -s "-screen 0 1600x1000x24" blender --factory-startup --enable-event-simulate \
        --python blender/tests/ui_smoke.py -- --zip <build>/blender/isometric_shape_keys.zip [--screenshot FILE]

Like run_tests.py it starts a second Blender with a temporary user directory. Prints
"N passed, M failed" and exits with the failures' status.
"""

import math
import os
import sys
import traceback

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))  # fresh_blender
import fresh_blender  # noqa: E402


def parse_args():
    p = fresh_blender.argument_parser("ui_smoke.py")
    p.add_argument("--screenshot", default="")
    return p.parse_args(fresh_blender.script_arguments())


ARGS = parse_args()
TMP = fresh_blender.run_in_fresh_blender(__file__, ["--factory-startup", "--enable-event-simulate"])

import numpy as np  # noqa: E402

fresh_blender.install_add_on(ARGS.zip)
from isometric_shape_keys import core, handlers, ui  # noqa: E402

passed, failed = [], []


def check(cond, what):
    (passed if cond else failed).append(what)
    print(("PASS " if cond else "FAIL ") + what)
    sys.stdout.flush()


def finish():
    print("%d passed, %d failed" % (len(passed), len(failed)))
    sys.stdout.flush()
    os._exit(1 if failed or not passed else 0)


def make_tube():
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o)
    around, along, length = 16, 24, 3.0
    V = np.array([(0.25 * math.cos(2 * math.pi * j / around), 0.25 * math.sin(2 * math.pi * j / around),
                   length * i / along) for i in range(along + 1) for j in range(around)])
    faces = [(i * around + j, i * around + (j + 1) % around, (i + 1) * around + (j + 1) % around,
              (i + 1) * around + j) for i in range(along) for j in range(around)]
    me = bpy.data.meshes.new("Tube")
    me.from_pydata([tuple(v) for v in V], [], faces)
    obj = bpy.data.objects.new("Tube", me)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.view_layer.objects.active = obj
    obj.select_set(True)
    obj.shape_key_add(name="Basis", from_mix=False)
    R = length / math.pi
    th = V[:, 2] / length * math.pi
    bent = np.stack([R - (R - V[:, 0]) * np.cos(th), V[:, 1], (R - V[:, 0]) * np.sin(th)], -1)
    kb = obj.shape_key_add(name="Bend", from_mix=False)
    kb.data.foreach_set("co", bent.astype(np.float32).ravel())
    scene = bpy.context.scene
    scene.frame_start, scene.frame_end = 1, 40
    kb.value = 0.0
    kb.keyframe_insert("value", frame=1)
    kb.value = 1.0
    kb.keyframe_insert("value", frame=40)
    scene.frame_set(1)
    return obj


def properties_area():
    win = bpy.context.window_manager.windows[0]
    areas = [a for a in win.screen.areas if a.type == "PROPERTIES"]
    area = max(areas, key=lambda a: a.width * a.height)
    return win, area


# The steps run on timers: the UI must draw, and the modal bake must get its timer events.
state = {}


def step_layout():
    # A fresh user directory opens the first-run splash: Esc closes it.
    win = bpy.context.window_manager.windows[0]
    win.event_simulate(type="ESC", value="PRESS")
    win.event_simulate(type="ESC", value="RELEASE")
    if ARGS.screenshot:
        # The whole panel in one picture: the large 3D viewport becomes a Properties editor
        # (its tabs exist from its first redraw on).
        win = bpy.context.window_manager.windows[0]
        view = max((a for a in win.screen.areas if a.type == "VIEW_3D"), key=lambda a: a.height)
        view.type = "PROPERTIES"
    bpy.app.timers.register(step_panel, first_interval=0.5)
    return None


def step_panel():
    try:
        obj = make_tube()
        win, area = properties_area()
        area.spaces[0].context = "DATA"
        obj.isometric_shape_keys.interactive = True
        obj.isometric_shape_keys.enabled = True
        obj.data.shape_keys.key_blocks["Bend"].value = 0.5
        state["obj"] = obj
        # Drawing the panel is the UI's: count the calls through a wrapper.
        state["draws"] = 0
        original = ui.DATA_PT_isometric_shape_keys.draw

        def counting_draw(self, context):
            state["draws"] += 1
            original(self, context)
        ui.DATA_PT_isometric_shape_keys.draw = counting_draw
        state["original_draw"] = original
        for a in win.screen.areas:
            a.tag_redraw()
    except Exception:  # noqa: BLE001
        traceback.print_exc()
        check(False, "set-up")
        finish()
    bpy.app.timers.register(step_panel_drawn, first_interval=1.0)
    return None


def step_panel_drawn():
    ui.DATA_PT_isometric_shape_keys.draw = state["original_draw"]
    check(state["draws"] > 0, "the panel is drawn under Shape Keys (%d draws)" % state["draws"])
    obj = state["obj"]
    check(core.correction_key(obj) is not None and not obj.isometric_shape_keys.message,
          "the isometric mix is on: %r" % obj.isometric_shape_keys.message)
    if ARGS.screenshot:
        win, area = properties_area()
        with bpy.context.temp_override(window=win, area=area):
            bpy.ops.screen.screenshot_area(filepath=os.path.abspath(ARGS.screenshot))
        check(os.path.exists(ARGS.screenshot), "screenshot " + ARGS.screenshot)
    # The interactive bake, as the panel's button runs it after its file browser.
    win, area = properties_area()
    path = os.path.join(TMP, "ui_bake.pc2")
    state["path"] = path
    with bpy.context.temp_override(window=win, area=area, object=obj, active_object=obj):
        r = bpy.ops.object.isometric_bake("EXEC_DEFAULT", filepath=path, run_modal=True)
    check(r == {"RUNNING_MODAL"}, "the bake runs modal: %s" % r)
    state["polls"] = 0
    bpy.app.timers.register(step_bake_done, first_interval=0.2)
    return None


def step_bake_done():
    obj = state["obj"]
    state["polls"] += 1
    done = any(m.type == "MESH_CACHE" for m in obj.modifiers)
    if not done and state["polls"] < 200:
        return 0.1
    check(done and os.path.exists(state["path"]), "the modal bake finished (%d polls)" % state["polls"])
    n = len(obj.data.vertices)
    check(os.path.getsize(state["path"]) == 32 + 40 * n * 12, "the cache has 40 frames")
    check(handlers._suspended == 0, "live updates resumed after the bake")
    # Again, and Esc after a few frames.
    for m in list(obj.modifiers):
        obj.modifiers.remove(m)
    win, area = properties_area()
    path = os.path.join(TMP, "ui_bake_cancelled.pc2")
    state["path"] = path
    with bpy.context.temp_override(window=win, area=area, object=obj, active_object=obj):
        bpy.ops.object.isometric_bake("EXEC_DEFAULT", filepath=path, run_modal=True)
    bpy.app.timers.register(step_cancel, first_interval=0.05)
    return None


def step_cancel():
    win, _ = properties_area()
    win.event_simulate(type="ESC", value="PRESS")
    win.event_simulate(type="ESC", value="RELEASE")
    bpy.app.timers.register(step_cancelled, first_interval=0.5)
    return None


def step_cancelled():
    obj = state["obj"]
    check(not any(m.type == "MESH_CACHE" for m in obj.modifiers), "Esc: no modifier added")
    check(not os.path.exists(state["path"]) and not os.path.exists(state["path"] + ".part"), "Esc: no file left")
    check(handlers._suspended == 0, "Esc: live updates resumed")
    check(bpy.context.scene.frame_current == 1, "Esc: frame restored")
    # The interactive model with its progress indicator, from the checkbox.
    obj.isometric_shape_keys.interactive = False
    model = core.model_of(obj)
    check(model.reduced is None, "interactive model dropped by the checkbox")
    obj.isometric_shape_keys.interactive = True
    check(model.reduced is not None, "interactive model from the checkbox")
    finish()
    return None


bpy.app.timers.register(step_layout, first_interval=0.5)
