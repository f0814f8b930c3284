# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""New shape key from the isometric mix, the point-cache bake, measure and rebuild."""

import os
import struct

import bpy
import numpy as np

from . import core, handlers


def _mesh_with_keys(context):
    obj = context.object
    return (obj is not None and obj.type == "MESH" and obj.data.shape_keys is not None
            and len(core.user_frames(obj.data.shape_keys)) >= 2)


class OBJECT_OT_isometric_shape_key_from_mix(bpy.types.Operator):
    """Store the isometric mix of the current slider values as a new shape key"""
    bl_idname = "object.isometric_shape_key_from_mix"
    bl_label = "New Shape from Isometric Mix"
    bl_options = {"REGISTER", "UNDO"}

    name: bpy.props.StringProperty(name="Name", default="Isometric Mix")

    @classmethod
    def poll(cls, context):
        return _mesh_with_keys(context) and context.object.mode == "OBJECT"

    def execute(self, context):
        obj = context.object
        try:
            _, iso, _, _ = core.compute(obj, context.evaluated_depsgraph_get())
        except core.Problem as p:
            self.report({"ERROR"}, "Isometric Shape Keys: %s" % p)
            return {"CANCELLED"}
        handlers._busy = True
        try:
            key = obj.data.shape_keys
            kb = obj.shape_key_add(name=self.name, from_mix=False)
            kb.relative_key = key.reference_key
            kb.value = 0.0
            kb.data.foreach_set("co", iso.astype(np.float32).ravel())
            obj.active_shape_key_index = key.key_blocks.find(kb.name)
            key.update_tag()
            obj.data.update_tag()
        finally:
            handlers._busy = False
        handlers.update_object(obj)
        self.report({"INFO"}, "New shape key '%s' from the isometric mix" % kb.name)
        return {"FINISHED"}


def _describe(e):
    if isinstance(e, core.Problem):
        return str(e)
    if isinstance(e, OSError):
        return "cannot write the point cache: %s" % e
    return "internal error: %s: %s" % (type(e).__name__, e)


def write_pc2_header(f, number_of_points, start_frame, number_of_samples):
    f.write(struct.pack("<12siiffi", b"POINTCACHE2\0", 1, number_of_points, float(start_frame), 1.0,
                        number_of_samples))


class OBJECT_OT_isometric_bake(bpy.types.Operator):
    """Bake the isometric mix over the scene's frame range, following the animated slider values,
    into a .pc2 point cache played by a Mesh Cache modifier"""
    bl_idname = "object.isometric_bake"
    bl_label = "Bake Isometric Mix to Point Cache"
    bl_options = {"REGISTER", "UNDO"}

    filepath: bpy.props.StringProperty(name="File Path", subtype="FILE_PATH", default="")
    filter_glob: bpy.props.StringProperty(default="*.pc2", options={"HIDDEN"})
    run_modal: bpy.props.BoolProperty(default=False, options={"HIDDEN", "SKIP_SAVE"})

    _timer = None

    @classmethod
    def poll(cls, context):
        return _mesh_with_keys(context) and context.object.mode == "OBJECT"

    # --- the steps, shared by execute() (blocking, e.g. from scripts) and modal() ------------

    def _start(self, context):
        self.obj = context.object
        scene = context.scene
        if not self.filepath:
            self.filepath = "//%s_isometric.pc2" % bpy.path.clean_name(self.obj.name)
        path = bpy.path.abspath(self.filepath)
        if not path.lower().endswith(".pc2"):
            path += ".pc2"
        self.path = path
        self.frames = list(range(scene.frame_start, scene.frame_end + 1, max(1, scene.frame_step)))
        self.frame_before = scene.frame_current
        self.done = 0
        try:
            core.ensure_model(self.obj)
        except core.Problem as p:
            self.report({"ERROR"}, "Isometric Shape Keys: %s" % p)
            return False
        try:
            os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
            self.file = open(path + ".part", "wb")
        except OSError as e:
            self.report({"ERROR"}, "Isometric Shape Keys: cannot write %s: %s" % (path, e))
            return False
        self.n = len(self.obj.data.vertices)
        write_pc2_header(self.file, self.n, self.frames[0], len(self.frames))
        # The bake computes each frame itself: the live update would solve it a second time.
        handlers._suspended += 1
        context.window_manager.progress_begin(0, len(self.frames))
        return True

    def _step(self, context):
        scene = context.scene
        scene.frame_set(self.frames[self.done])
        _, iso, _, _ = core.compute(self.obj, context.evaluated_depsgraph_get())
        self.file.write(iso.astype("<f4").tobytes())
        self.done += 1
        context.window_manager.progress_update(self.done)

    def _finish(self, context, cancelled=False, error=None):
        handlers._suspended -= 1
        context.window_manager.progress_end()
        self.file.close()
        context.scene.frame_set(self.frame_before)
        if cancelled or error:
            os.remove(self.path + ".part")
            if error:
                self.report({"ERROR"}, "Isometric Shape Keys: %s" % error)
            else:
                self.report({"WARNING"}, "Bake cancelled after %d of %d frames" % (self.done, len(self.frames)))
            handlers.update_object(self.obj)
            return {"CANCELLED"}
        os.replace(self.path + ".part", self.path)
        mod = next((m for m in self.obj.modifiers if m.type == "MESH_CACHE" and m.name.startswith("Isometric Bake")), None)
        if mod is None:
            mod = self.obj.modifiers.new("Isometric Bake", "MESH_CACHE")
        mod.cache_format = "PC2"
        mod.filepath = self.filepath if self.filepath.lower().endswith(".pc2") else self.filepath + ".pc2"
        mod.deform_mode = "OVERWRITE"
        mod.interpolation = "LINEAR"
        mod.time_mode = "FRAME"
        mod.play_mode = "SCENE"
        mod.frame_start = float(self.frames[0])
        mod.frame_scale = 1.0 / max(1, context.scene.frame_step)
        # First in the stack: the cache replaces the shape-key mix, the modifiers after it
        # (armature, subdivision) still apply.
        index = list(self.obj.modifiers).index(mod)
        if index != 0:
            with context.temp_override(object=self.obj, active_object=self.obj):
                bpy.ops.object.modifier_move_to_index(modifier=mod.name, index=0)
        handlers.update_object(self.obj)
        self.report({"INFO"}, "Baked %d frames to %s" % (len(self.frames), self.path))
        return {"FINISHED"}

    # --- run from a script: blocking; from the UI (invoke): modal, one frame per timer tick ------

    def execute(self, context):
        if not self._start(context):
            return {"CANCELLED"}
        if self.run_modal and not bpy.app.background:
            wm = context.window_manager
            self._timer = wm.event_timer_add(0.001, window=context.window)
            wm.modal_handler_add(self)
            return {"RUNNING_MODAL"}
        try:
            while self.done < len(self.frames):
                self._step(context)
        except Exception as e:  # noqa: BLE001  (the file and the live update are restored)
            return self._finish(context, error=_describe(e))
        return self._finish(context)

    def invoke(self, context, event):
        if not self.filepath:
            self.filepath = "//%s_isometric.pc2" % bpy.path.clean_name(context.object.name)
        self.run_modal = True
        context.window_manager.fileselect_add(self)
        return {"RUNNING_MODAL"}

    def modal(self, context, event):
        if event.type == "ESC":
            self._end_timer(context)
            return self._finish(context, cancelled=True)
        if event.type != "TIMER":
            return {"PASS_THROUGH"}
        try:
            self._step(context)
        except Exception as e:  # noqa: BLE001
            self._end_timer(context)
            return self._finish(context, error=_describe(e))
        context.workspace.status_text_set("Baking the isometric mix: frame %d of %d (Esc cancels)"
                                          % (self.done, len(self.frames)))
        if self.done >= len(self.frames):
            self._end_timer(context)
            return self._finish(context)
        return {"RUNNING_MODAL"}

    def _end_timer(self, context):
        if self._timer is not None:
            context.window_manager.event_timer_remove(self._timer)
            self._timer = None
        if context.workspace is not None:
            context.workspace.status_text_set(None)

    def cancel(self, context):
        if self._timer is not None:
            self._end_timer(context)
            self._finish(context, cancelled=True)


class OBJECT_OT_isometric_shape_keys_measure(bpy.types.Operator):
    """Measure the edge-length error of the isometric and of Blender's linear mix"""
    bl_idname = "object.isometric_shape_keys_measure"
    bl_label = "Measure"
    bl_options = {"REGISTER"}

    @classmethod
    def poll(cls, context):
        return _mesh_with_keys(context)

    def execute(self, context):
        obj = context.object
        try:
            model = core.compute(obj, context.evaluated_depsgraph_get())[0]
            q = core.measure_quality(model)
        except core.Problem as p:
            self.report({"ERROR"}, "Isometric Shape Keys: %s" % p)
            return {"CANCELLED"}
        if "error" not in q["iso"] and "error" not in q["lin"]:
            self.report({"INFO"}, "Edge-length error: isometric %.3g %%, linear %.3g %%"
                        % (100 * q["iso"]["edge_length_rms"], 100 * q["lin"]["edge_length_rms"]))
        return {"FINISHED"}


class OBJECT_OT_isometric_shape_keys_rebuild(bpy.types.Operator):
    """Read the shape keys again (after editing their coordinates from a script) and rebuild the model"""
    bl_idname = "object.isometric_shape_keys_rebuild"
    bl_label = "Rebuild"
    bl_options = {"REGISTER"}

    @classmethod
    def poll(cls, context):
        return _mesh_with_keys(context)

    def execute(self, context):
        obj = context.object
        core.forget(obj)
        if obj.isometric_shape_keys.enabled:
            handlers.update_object(obj)
            if obj.isometric_shape_keys.message:
                self.report({"ERROR"}, "Isometric Shape Keys: %s" % obj.isometric_shape_keys.message)
                return {"CANCELLED"}
        return {"FINISHED"}


classes = (
    OBJECT_OT_isometric_shape_key_from_mix,
    OBJECT_OT_isometric_bake,
    OBJECT_OT_isometric_shape_keys_measure,
    OBJECT_OT_isometric_shape_keys_rebuild,
)


def register():
    for c in classes:
        bpy.utils.register_class(c)


def unregister():
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
