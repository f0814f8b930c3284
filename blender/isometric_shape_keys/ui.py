# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The panel under Properties > Object Data > Shape Keys."""

import math

import bpy

from . import core


def _percent(x):
    return "n/a" if x is None or not math.isfinite(x) else "%.3g %%" % (100.0 * x)


class DATA_PT_isometric_shape_keys(bpy.types.Panel):
    bl_label = "Isometric Shape Keys"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "data"
    # A subpanel of Shape Keys: directly below the key list whose sliders it blends, where a
    # top-level add-on panel would come after every built-in one of the tab.
    bl_parent_id = "DATA_PT_shape_keys"

    @classmethod
    def poll(cls, context):
        obj = context.object
        return (obj is not None and obj.type == "MESH" and obj.data.shape_keys is not None
                and len(core.user_frames(obj.data.shape_keys)) >= 2)

    def draw_header(self, context):
        self.layout.prop(context.object.isometric_shape_keys, "enabled", text="")

    def draw(self, context):
        layout = self.layout
        obj = context.object
        settings = obj.isometric_shape_keys
        model = core.model_of(obj)
        triangles = len(model.F) if model is not None and model.F is not None else None

        col = layout.column()
        col.prop(settings, "enabled")
        col.prop(settings, "interactive")
        sub = col.column(align=True)
        sub.active = settings.interactive
        sub.prop(settings, "tolerance")
        sub.prop(settings, "max_samples")

        if settings.message:
            box = layout.box()
            box.label(text="Blender's linear mix is shown:", icon="ERROR")
            for line in _wrap(settings.message, 38):
                box.label(text=line)

        if settings.enabled and not settings.interactive:
            faces = triangles if triangles is not None else sum(len(p.vertices) - 2 for p in obj.data.polygons)
            col = layout.column(align=True)
            if faces > core.FULL_SOLVE_FACE_LIMIT:
                col.label(text="A full solve per update: %dk" % (faces // 1000), icon="ERROR")
                col.label(text="triangles, slow beyond ~10k:")
                col.label(text="switch Interactive on.")
            else:
                col.label(text="A full solve per update", icon="INFO")
                col.label(text="(fine up to ~10k faces).")

        if settings.enabled and model is not None and not settings.message:
            status = model.status
            box = layout.box()
            col = box.column(align=True)
            if model.reduced is not None:
                r = model.reduced
                col.label(text="Interactive model: %d samples," % r["number_of_samples"])
                col.label(text="%d modes, %.1f MB, %.1f s" % (r["number_of_modes"], r["memory_bytes"] / 1e6, r["seconds"]))
                if not r["reached_tolerance"]:
                    col.label(text="Estimate %s > tolerance:" % _percent(r["estimated_max_deviation"]), icon="ERROR")
                    if r.get("uses_reduced_solve"):
                        # Its accuracy is set by its fixed sizes: more samples do not buy it more.
                        col.label(text="full solves run; raise Tolerance.")
                    else:
                        col.label(text="full solves run; raise Samples")
                        col.label(text="or Tolerance.")
            solve = status.get("solve")
            if solve == "reduced":
                col.label(text="Last update: interactive, %.1f ms" % (1e3 * status["seconds"]), icon="CHECKMARK")
            elif solve == "full":
                col.label(text="Last update: full solve, %.0f ms" % (1e3 * status["seconds"]))
                if settings.interactive and status.get("choice"):
                    col.label(text="Interactive mode fell back:", icon="ERROR")
                    for line in _wrap(status["choice"], 38):
                        col.label(text=line)
            elif solve == "key":
                col.label(text="Last update: a key itself, no solve")
            if status.get("painted"):
                col.label(text="Vertex groups: always a full solve", icon="INFO")

            q = model.quality
            col = box.column(align=True)
            if q is not None:
                iso, lin = q["iso"], q["lin"]
                col.label(text="Edge-length error, rms / max:")
                for name, d in (("Isometric", iso), ("Linear", lin)):
                    if "error" in d:
                        col.label(text="%s: %s" % (name, d["error"]), icon="ERROR")
                    else:
                        col.label(text="  %s: %s / %s" % (name, _percent(d["edge_length_rms"]),
                                                           _percent(d["edge_length_max"])))
                col.label(text="Folded faces: %s isometric, %s linear"
                          % (iso.get("number_of_flipped_faces", "n/a"), lin.get("number_of_flipped_faces", "n/a")))
                if iso.get("number_of_flipped_faces", 0) > 0:
                    col.label(text="%d faces fold in the isometric mix" % iso["number_of_flipped_faces"],
                              icon="ERROR")
            elif model.quality_pending:
                col.label(text="Quality: measured when sliders rest")

        col = layout.column(align=True)
        col.operator("object.isometric_shape_key_from_mix", icon="SHAPEKEY_DATA")
        col.operator("object.isometric_bake", text="Bake to Point Cache...", icon="FILE_CACHE")
        row = layout.row(align=True)
        row.operator("object.isometric_shape_keys_measure", icon="DRIVER_DISTANCE")
        row.operator("object.isometric_shape_keys_rebuild", icon="FILE_REFRESH")


def _wrap(text, width):
    words, lines, line = text.split(), [], ""
    for w in words:
        if line and len(line) + 1 + len(w) > width:
            lines.append(line)
            line = w
        else:
            line = (line + " " + w) if line else w
    if line:
        lines.append(line)
    return lines


def register():
    bpy.utils.register_class(DATA_PT_isometric_shape_keys)


def unregister():
    bpy.utils.unregister_class(DATA_PT_isometric_shape_keys)
