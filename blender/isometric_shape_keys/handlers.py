# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""When the correction keys are brought up to date, and kept out of saved files.

depsgraph_update_pre sees a slider move before Blender evaluates it: the key written then is
part of that one evaluation, so a move costs one evaluation, not two. Drivers and animation are
known only after the evaluation: depsgraph_update_post and frame_change_post compare the
evaluated values with those of the key and write it again where they differ. Blender evaluates
what a post handler tags in a second pass without calling the handlers again, so this does not
recurse; the guard covers the calls the add-on makes itself (adding a key, reading the
depsgraph), and an unchanged state is skipped.
"""

import traceback

import bpy
from bpy.app.handlers import persistent

from . import core

_busy = False           # the add-on is writing: its own updates are not the user's
_suspended = 0          # an operator (the bake) drives the updates itself
_saved = []             # objects whose correction a save took off, restored after it
_pending_quality = set()


def _objects(scene, without_drivers=False):
    if scene is None:
        return []
    try:
        objs = [o for o in scene.objects if o.type == "MESH" and o.isometric_shape_keys.enabled]
    except ReferenceError:
        return []
    if without_drivers:
        # Before the evaluation a driven value is last evaluation's: a solve for it is wasted.
        objs = [o for o in objs if not _has_drivers(o)]
    return objs


def _has_drivers(obj):
    key = obj.data.shape_keys
    ad = key.animation_data if key is not None else None
    return ad is not None and len(ad.drivers) > 0


def _safe_update(obj, depsgraph, **kw):
    """core.update never raises for the user's data; anything else is the add-on's fault and
    is shown on the object rather than as a traceback in the status bar."""
    try:
        wrote = core.update(obj, depsgraph, **kw)
    except Exception as e:  # noqa: BLE001
        try:
            core.remove_correction(obj)
            core.set_message(obj, "internal error: %s: %s" % (type(e).__name__, e))
        except Exception:  # noqa: BLE001
            pass
        if bpy.app.debug_python:
            traceback.print_exc()
        return False
    model = core.model_of(obj)
    if model is not None and model.quality_pending:
        _schedule_quality(obj)
    return wrote


def update_scene(scene, depsgraph, before_evaluation=False, **kw):
    global _busy
    if _busy or _suspended:
        return False
    _busy = True
    wrote = False
    try:
        for obj in _objects(scene, without_drivers=before_evaluation):
            wrote |= _safe_update(obj, depsgraph, **kw)
    finally:
        _busy = False
    if wrote:
        _redraw()
    return wrote


def update_object(obj, depsgraph=None, **kw):
    global _busy
    if _busy:
        return False
    _busy = True
    try:
        if depsgraph is None:
            depsgraph = bpy.context.evaluated_depsgraph_get()
        wrote = _safe_update(obj, depsgraph, **kw)
    finally:
        _busy = False
    _redraw()
    return wrote


def settings_changed(obj, context):
    model = core.model_of(obj)
    if model is not None:
        model.error = None  # a retry of what failed
        model.last_state = None
    update_object(obj, None)


def _redraw():
    wm = bpy.context.window_manager
    if wm is None:
        return
    for window in wm.windows:
        for area in window.screen.areas:
            if area.type == "PROPERTIES":
                area.tag_redraw()


def _schedule_quality(obj):
    # The interactive mode measures when the sliders rest rather than on every move, which
    # would cost two more passes over the mesh per move. A background run has no timers: there
    # the Measure operator (or core.measure_quality) does it.
    if bpy.app.background:
        return
    _pending_quality.add(obj.name_full)
    if not bpy.app.timers.is_registered(_quality_timer):
        bpy.app.timers.register(_quality_timer, first_interval=0.3)


def _quality_timer():
    for name in list(_pending_quality):
        _pending_quality.discard(name)
        obj = bpy.data.objects.get(name)
        model = core.model_of(obj) if obj is not None else None
        if model is not None and model.quality_pending:
            try:
                core.measure_quality(model)
            except Exception:  # noqa: BLE001
                model.quality = None
    _redraw()
    return None


@persistent
def on_depsgraph_update_pre(scene, *args):
    # The original values are the user's latest; the depsgraph is not evaluated yet.
    update_scene(scene, None, before_evaluation=True)


@persistent
def on_depsgraph_update(scene, depsgraph=None):
    update_scene(scene, depsgraph)


@persistent
def on_frame_change(scene, depsgraph=None):
    update_scene(scene, depsgraph)


@persistent
def on_save_pre(*args):
    global _busy
    _saved.clear()
    _busy = True
    try:
        for obj in bpy.data.objects:
            # In Edit Mode the keys live in the edit mesh, which Blender writes back after
            # save_pre: removing one under it is not safe, so such a file keeps the key.
            if obj.type == "MESH" and obj.mode != "EDIT" and core.correction_key(obj) is not None:
                core.remove_correction(obj)
                _saved.append(obj.name_full)
    finally:
        _busy = False


@persistent
def on_save_post(*args):
    global _busy
    _busy = True
    try:
        for name in _saved:
            obj = bpy.data.objects.get(name)
            if obj is not None and obj.isometric_shape_keys.enabled:
                try:
                    if not core.restore(obj):
                        core.model_of(obj, create=True).last_state = None
                except Exception:  # noqa: BLE001
                    core.model_of(obj, create=True).last_state = None
    finally:
        _busy = False
        _saved.clear()
    # Those restore() could not rewrite are computed again.
    for scene in bpy.data.scenes:
        update_scene(scene, None if bpy.context.scene != scene else bpy.context.evaluated_depsgraph_get())


def _refresh_all(check_data):
    for scene in bpy.data.scenes:
        depsgraph = bpy.context.evaluated_depsgraph_get() if bpy.context.scene == scene else None
        update_scene(scene, depsgraph, force=True, check_data=check_data)


@persistent
def on_load_post(*args):
    core.forget_all()
    # A file written without the add-on's save handlers (autosave, a crash) may hold a stale
    # correction key: dropped from objects that are off, recomputed on those that are on.
    for obj in bpy.data.objects:
        if obj.type == "MESH" and not obj.isometric_shape_keys.enabled and core.correction_key(obj) is not None:
            core.remove_correction(obj)
    _refresh_all(check_data=False)


@persistent
def on_undo_redo(*args):
    # Undo may have restored other key coordinates (an edit-mode step): checked, rebuilt if so.
    for model in list(core._models.values()):
        model.last_state = None
    _refresh_all(check_data=True)


def _first_refresh():
    try:
        _refresh_all(check_data=False)
    except Exception:  # noqa: BLE001
        pass
    return None


_handlers = (
    (bpy.app.handlers.depsgraph_update_pre, on_depsgraph_update_pre),
    (bpy.app.handlers.depsgraph_update_post, on_depsgraph_update),
    (bpy.app.handlers.frame_change_post, on_frame_change),
    (bpy.app.handlers.save_pre, on_save_pre),
    (bpy.app.handlers.save_post, on_save_post),
    (bpy.app.handlers.load_post, on_load_post),
    (bpy.app.handlers.undo_post, on_undo_redo),
    (bpy.app.handlers.redo_post, on_undo_redo),
)


def register():
    for lst, fn in _handlers:
        if fn not in lst:
            lst.append(fn)
    # An add-on enabled in a session with objects already switched on (a file opened without
    # it): their mix comes back at once rather than at the next change.
    if not bpy.app.background:
        bpy.app.timers.register(_first_refresh, first_interval=0.0)


def unregister():
    for lst, fn in _handlers:
        while fn in lst:
            lst.remove(fn)
    if bpy.app.timers.is_registered(_quality_timer):
        bpy.app.timers.unregister(_quality_timer)
    # Without the add-on the mesh is Blender's mix again; the settings stay on the objects.
    for obj in bpy.data.objects:
        try:
            if obj.type == "MESH" and obj.mode != "EDIT" and core.correction_key(obj) is not None:
                core.remove_correction(obj)
        except (ReferenceError, RuntimeError):
            pass
