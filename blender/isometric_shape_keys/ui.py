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
        row = col.row(align=True)
        row.prop(settings, "interactive")
        sub = row.row()
        sub.active = settings.interactive
        sub.prop(settings, "tolerance", text="Tolerance")
        sub.prop(settings, "max_samples", text="Samples")

        if settings.message:
            box = layout.box()
            box.label(text="Blender's linear mix is shown:", icon="ERROR")
            for line in _wrap(settings.message, 60):
                box.label(text=line)

        if settings.enabled and not settings.interactive:
            faces = triangles if triangles is not None else sum(len(p.vertices) - 2 for p in obj.data.polygons)
            if faces > core.FULL_SOLVE_FACE_LIMIT:
                layout.label(text="%d triangles: each update is a full solve (fine up to ~10k);" % faces,
                             icon="INFO")
                layout.label(text="switch Interactive on for slider moves at this size.")
            else:
                layout.label(text="Each update is a full solve (fine up to ~10k faces).", icon="INFO")

        if settings.enabled and model is not None and not settings.message:
            status = model.status
            box = layout.box()
            if model.reduced is not None:
                r = model.reduced
                box.label(text="Interactive model: %d samples, %d modes, %.1f MB, %.1f s"
                          % (r["number_of_samples"], r["number_of_modes"], r["memory_bytes"] / 1e6, r["seconds"]))
                if not r["reached_tolerance"]:
                    box.label(text="Its estimate (%s) is above the tolerance: full solves run instead;"
                              % _percent(r["estimated_max_deviation"]), icon="ERROR")
                    box.label(text="raise Samples or Tolerance.")
            solve = status.get("solve")
            if solve == "reduced":
                box.label(text="Last update: interactive model, %.1f ms" % (1e3 * status["seconds"]))
            elif solve == "full":
                box.label(text="Last update: full solve, %.0f ms" % (1e3 * status["seconds"]))
                if settings.interactive and status.get("choice"):
                    box.label(text="Interactive mode fell back:", icon="ERROR")
                    for line in _wrap(status["choice"], 60):
                        box.label(text=line)
            elif solve == "key":
                box.label(text="Last update: a key itself (no solve)")
            if status.get("painted"):
                box.label(text="Vertex groups: per-vertex weights, always a full solve", icon="INFO")

            q = model.quality
            if q is not None:
                iso, lin = q["iso"], q["lin"]
                grid = box.grid_flow(columns=3, even_columns=True, row_major=True)
                grid.label(text="Edge-length error")
                grid.label(text="Isometric")
                grid.label(text="Linear")
                grid.label(text="rms")
                grid.label(text=_percent(iso.get("edge_length_rms")))
                grid.label(text=_percent(lin.get("edge_length_rms")))
                grid.label(text="max")
                grid.label(text=_percent(iso.get("edge_length_max")))
                grid.label(text=_percent(lin.get("edge_length_max")))
                grid.label(text="Folded faces")
                grid.label(text=str(iso.get("number_of_flipped_faces", "n/a")))
                grid.label(text=str(lin.get("number_of_flipped_faces", "n/a")))
                if iso.get("number_of_flipped_faces", 0) > 0:
                    box.label(text="%d faces fold in the isometric mix" % iso["number_of_flipped_faces"],
                              icon="ERROR")
                for name in ("iso", "lin"):
                    if "error" in q[name]:
                        box.label(text="%s: %s" % ("Isometric" if name == "iso" else "Linear", q[name]["error"]),
                                  icon="ERROR")
            elif model.quality_pending:
                box.label(text="Quality: measured when the sliders rest")

        row = layout.row(align=True)
        row.operator("object.isometric_shape_key_from_mix", icon="SHAPEKEY_DATA")
        row.operator("object.isometric_bake", text="Bake...", icon="FILE_CACHE")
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
