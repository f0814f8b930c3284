# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The isometric mix of an object's shape keys, and the correction key that shows it.

Blender 3.4 has no Python modifiers, so the add-on cannot replace the shape-key step of the
evaluation. It adds one shape key of its own instead (CORRECTION_KEY, relative to the Basis,
value 1) whose offset is the isometric mix minus Blender's linear mix: Blender's evaluation
then yields the isometric mix everywhere it evaluates the mesh (viewport, render,
evaluated_get), modifiers after the shape keys included, and removing that one key gives
Blender's own mix back to the bit. The user's keys are only read.
"""

import hashlib
import re
import threading
import time

import bpy
import numpy as np

try:
    from . import isometric_shape_interpolation as isi
    IMPORT_ERROR = ""
except ImportError as error_in_zip:  # running from a source tree: the module on sys.path
    try:
        import isometric_shape_interpolation as isi
        IMPORT_ERROR = ""
    except ImportError:
        isi = None
        IMPORT_ERROR = "the module isometric_shape_interpolation did not load (%s)" % error_in_zip

CORRECTION_KEY = "Isometric mix (add-on)"
# Above this a full solve per slider move stops feeling interactive (about a tenth of a second
# on one core at 10k faces); the panel says so and suggests the interactive mode.
FULL_SOLVE_FACE_LIMIT = 10000
# The modes in which Blender edits the key coordinates themselves: the model is stale after them.
EDITING_MODES = {"EDIT", "SCULPT"}


class Problem(Exception):
    """What the add-on refuses, with a message for the user (never a traceback)."""


# ----------------------------------------------------------------------------------------------
# Settings (saved with the object) and the volatile models (rebuilt after loading).


def _settings_changed(self, context):
    # The property update runs with the owner as id_data.
    obj = self.id_data
    from . import handlers
    handlers.settings_changed(obj, context)


class IsometricShapeKeysSettings(bpy.types.PropertyGroup):
    enabled: bpy.props.BoolProperty(
        name="Isometric Mix",
        description="Evaluate the mesh as the isometric blend of its shape keys (edge lengths and "
        "bending blended, the shape rebuilt) instead of Blender's linear mix. The keys themselves "
        "are not changed; off gives back Blender's mix",
        default=False, options=set(), update=_settings_changed)
    interactive: bpy.props.BoolProperty(
        name="Interactive",
        description="Precompute a reduced model of the blends of the keys (a few full solves, "
        "once) so that each slider move costs a matrix-vector product instead of a full solve. "
        "Weights outside it (extrapolation, vertex groups) still get a full solve",
        default=False, options=set(), update=_settings_changed)
    tolerance: bpy.props.FloatProperty(
        name="Tolerance",
        description="Largest vertex deviation of the interactive model from the full solve, as a "
        "fraction of the Basis' bounding-box diagonal; where its estimate is above, a full solve runs",
        default=1e-3, min=1e-6, max=0.1, precision=6, step=0.01, options=set(),
        update=_settings_changed)
    max_samples: bpy.props.IntProperty(
        name="Samples",
        description="Most full solves the interactive model may spend. Over the blends of K keys "
        "it needs about 10 for two, 45 for three; from five keys on it is a reduced solve of "
        "K(K-1)/2 + 16 + (K+1)/2 (52 for eight, 144 for sixteen). Where it stops short of the "
        "tolerance, full solves run instead (the panel says so)",
        default=160, min=3, max=1000, options=set(), update=_settings_changed)
    message: bpy.props.StringProperty(
        name="Problem", description="Why the isometric mix is not shown (empty when it is)",
        default="", options=set())


class Model:
    """What one object's keys give, computed once per topology and key set."""

    def __init__(self):
        self.signature = None      # topology and key names: a change means a rebuild
        self.fingerprint = None    # hash of the key coordinates, checked after edits and undo
        self.names = []            # frame j is the shape key names[j]; names[0] is the Basis
        self.V = None              # (K, n, 3) float64 key coordinates
        self.F = None              # (m, 3) triangles of the Basis' polygons
        self.tri_poly = None       # polygon of each triangle, for the messages
        self.interp = None
        self.reduced = None        # precompute_reduced_model()'s report, or None
        self.reduced_tolerance = None
        self.key_coordinates = None  # per key (E, 3), for the target of painted blends
        self.group_weights = {}    # vertex group name -> (n,) weights
        self.last_state = None     # weights of the correction on the object
        self.last_correction = None  # (n*3,) float32, rewritten after a save without a solve
        self.last_iso = None
        self.last_lin = None
        self.last_weights = None   # (K,) or (n, K)
        self.last_mode = "OBJECT"
        self.status = {}           # what the panel shows about the last update
        self.quality = None        # {"iso": Distortion, "lin": Distortion} or None
        self.quality_pending = False
        self.full_solve_seconds = None
        self.error = None          # the Problem's message for this signature


_models = {}


def model_of(obj, create=False):
    key = obj.name_full
    m = _models.get(key)
    if m is None and create:
        m = _models[key] = Model()
    return m


def forget(obj_or_name):
    name = obj_or_name if isinstance(obj_or_name, str) else obj_or_name.name_full
    _models.pop(name, None)


def forget_all():
    _models.clear()


# ----------------------------------------------------------------------------------------------
# Reading the object.


def user_frames(key):
    """The Basis (reference key) first, then the user's keys in Blender's order (not ours)."""
    ref = key.reference_key
    return [ref] + [kb for kb in key.key_blocks if kb.name != CORRECTION_KEY and kb.name != ref.name]


def check_object(obj):
    """The Problem of an object the add-on cannot blend, or None."""
    if isi is None:
        return IMPORT_ERROR
    if obj is None or obj.type != "MESH":
        return "not a mesh"
    key = obj.data.shape_keys
    if key is None or len(user_frames(key)) < 2:
        return "needs a Basis and at least one shape key"
    if not key.use_relative:
        return "absolute shape keys (Relative unchecked) are not supported: only relative keys blend"
    n = len(obj.data.vertices)
    for kb in user_frames(key):
        if len(kb.data) != n:
            return "shape key '%s' has %d points but the mesh has %d vertices" % (kb.name, len(kb.data), n)
    if len(obj.data.polygons) == 0:
        return "the mesh has no faces"
    return None


def signature_of(obj):
    me = obj.data
    key = me.shape_keys
    names = tuple(kb.name for kb in user_frames(key)) if key is not None else ()
    return (len(me.vertices), len(me.edges), len(me.polygons), len(me.loops), names)


def read_key(kb, n):
    a = np.empty(3 * n, dtype=np.float32)
    kb.data.foreach_get("co", a)
    return a.reshape(n, 3)


def fingerprint_of(obj, keys=None):
    """A hash of the key coordinates (keys: those already read) and the polygons' vertices."""
    h = hashlib.blake2b(digest_size=16)
    me = obj.data
    n = len(me.vertices)
    for V in keys if keys is not None else (read_key(kb, n) for kb in user_frames(me.shape_keys)):
        h.update(V.tobytes())
    loops = np.empty(len(me.loops), dtype=np.int32)
    me.loops.foreach_get("vertex_index", loops)
    h.update(loops.tobytes())
    return h.digest()


def triangulate(me):
    """One triangulation of the polygons (Blender's own, from the mesh's coordinates), shared
    by every key, so that every key is a key-frame of the same triangle mesh. Loose edges are
    in no triangle: their vertices are isolated vertices, which the module places rigidly."""
    me.calc_loop_triangles()
    m = len(me.loop_triangles)
    F = np.empty(3 * m, dtype=np.int32)
    me.loop_triangles.foreach_get("vertices", F)
    poly = np.empty(m, dtype=np.int32)
    me.loop_triangles.foreach_get("polygon_index", poly)
    return F.reshape(m, 3), poly


_face_pattern = re.compile(r"\bfaces? (\d+)(?: and (\d+))?")
_frame_pattern = re.compile(r"key-frame (\d+)")


def explain(message, model):
    """The module's message in Blender's terms: key names for key-frames, polygons for faces."""
    names = model.names

    def frame(mo):
        j = int(mo.group(1))
        return "shape key '%s'" % names[j] if j < len(names) else mo.group(0)

    def face(mo):
        def poly(i):
            i = int(i)
            return model.tri_poly[i] if model.tri_poly is not None and i < len(model.tri_poly) else i
        if mo.group(2):
            return "polygons %d and %d" % (poly(mo.group(1)), poly(mo.group(2)))
        return "polygon %d" % poly(mo.group(1))

    message = _frame_pattern.sub(frame, message)
    return _face_pattern.sub(face, message)


def build(obj, model, progress=None):
    """(Re)builds the model of obj's keys. Raises Problem."""
    problem = check_object(obj)
    if problem:
        raise Problem(problem)
    me = obj.data
    key = me.shape_keys
    n = len(me.vertices)
    frames = user_frames(key)
    model.names = [kb.name for kb in frames]
    keys = [read_key(kb, n) for kb in frames]
    model.V = np.stack(keys).astype(np.float64)
    model.F, model.tri_poly = triangulate(me)
    if len(model.F) == 0:
        raise Problem("the mesh has no faces")
    model.interp = None
    model.reduced = None
    model.key_coordinates = None
    model.group_weights = {}
    model.last_state = None
    model.quality = None
    try:
        interp = isi.Interpolation(model.F, number_of_vertices=n, frame_solver="auto")
        for j in range(len(frames)):
            if progress:
                progress(j, len(frames))
            interp.add_key_frame(model.V[j])
    except isi.Error as e:
        raise Problem(explain(str(e), model)) from None
    model.interp = interp
    model.signature = signature_of(obj)
    model.fingerprint = fingerprint_of(obj, keys)
    model.error = None


def ensure_model(obj, check_data=False, progress=None):
    """The object's model, rebuilt if its topology, keys or (check_data) coordinates changed,
    and with the interactive model its settings ask for. Raises Problem."""
    model = model_of(obj, create=True)
    sig = signature_of(obj)
    stale = model.interp is None or model.signature != sig
    if not stale and check_data:
        stale = model.fingerprint != fingerprint_of(obj)
    if stale:
        if model.error is not None and model.signature == sig and not check_data:
            raise Problem(model.error)
        try:
            build(obj, model, progress)
        except Problem as p:
            model.signature = sig
            model.error = str(p)
            model.interp = None
            raise
    settings = obj.isometric_shape_keys
    if settings.interactive:
        if model.reduced is None or model.reduced_tolerance != (settings.tolerance, settings.max_samples):
            precompute(obj, model)
    elif model.reduced is not None:
        model.interp.clear_reduced_model()
        model.reduced = None
    return model


def precompute(obj, model):
    """The reduced model over the convex hull of the keys (every blend with non-negative
    weights, the sliders' usual range). The module releases the GIL, so the precomputation
    runs on a thread while this one moves the progress indicator."""
    tolerance = obj.isometric_shape_keys.tolerance
    max_samples = obj.isometric_shape_keys.max_samples
    wm = bpy.context.window_manager
    result = {}

    def work():
        try:
            result["report"] = model.interp.precompute_reduced_model(domain="convex_hull", tolerance=tolerance,
                                                                         max_samples=max_samples)
        except Exception as e:  # handed to the main thread
            result["error"] = e

    if model.full_solve_seconds is None:
        t0 = time.perf_counter()
        model.interp.blend(np.full(len(model.names), 1.0 / len(model.names)))
        model.full_solve_seconds = time.perf_counter() - t0
    # The module reports no progress: the indicator counts the budget by the time one solve takes.
    expected = max(0.05, max_samples * model.full_solve_seconds)
    wm.progress_begin(0, 100)
    try:
        worker = threading.Thread(target=work, name="isometric_shape_keys precompute")
        t0 = time.perf_counter()
        worker.start()
        while worker.is_alive():
            worker.join(0.05)
            wm.progress_update(min(99.0, 100.0 * (time.perf_counter() - t0) / expected))
    finally:
        wm.progress_end()
    if "error" in result:
        e = result["error"]
        raise Problem(explain(str(e), model) if isinstance(e, isi.Error) else "precomputation failed: %s" % e)
    model.reduced = result["report"]
    model.reduced_tolerance = (tolerance, max_samples)
    model.last_state = None


# ----------------------------------------------------------------------------------------------
# The weights Blender mixes with.


def evaluated_key(obj, depsgraph):
    key = obj.data.shape_keys
    if depsgraph is not None:
        try:
            return key.evaluated_get(depsgraph)
        except (RuntimeError, ReferenceError):
            pass
    return key


def vertex_group_weights(obj, model, name):
    w = model.group_weights.get(name)
    if w is not None:
        return w
    vg = obj.vertex_groups.get(name)
    if vg is None:
        return None
    gi = vg.index
    n = len(obj.data.vertices)
    w = np.zeros(n)
    for v in obj.data.vertices:
        for g in v.groups:
            if g.group == gi:
                w[v.index] = g.weight
                break
    model.group_weights[name] = w
    return w


def mix_weights(obj, model, depsgraph):
    """The weights of the key-frames as Blender's relative mix uses them: key j at its value
    (times its vertex group's weight, per vertex), minus as much of its relative key, the Basis
    taking what is left; muted keys 0. Returns (K,) weights, or (n, K) when a vertex group
    makes them vary. Their sum is one, as the module wants."""
    K = len(model.names)
    index = {name: j for j, name in enumerate(model.names)}
    blocks = evaluated_key(obj, depsgraph).key_blocks
    terms = []
    painted = False
    for j in range(1, K):
        kb = blocks.get(model.names[j])
        if kb is None or kb.mute or kb.value == 0.0:
            continue
        r = index.get(kb.relative_key.name, 0) if kb.relative_key is not None else 0
        if r == j:
            continue
        g = vertex_group_weights(obj, model, kb.vertex_group) if kb.vertex_group else None
        painted = painted or g is not None
        terms.append((j, r, kb.value, g))
    if painted:
        W = np.zeros((len(obj.data.vertices), K))
        W[:, 0] = 1.0
        for j, r, v, g in terms:
            c = v * g if g is not None else v
            W[:, j] += c
            W[:, r] -= c
        return W
    w = np.zeros(K)
    w[0] = 1.0
    for j, r, v, _ in terms:
        w[j] += v
        w[r] -= v
    return w


def linear_mix(model, w):
    if w.ndim == 1:
        return np.tensordot(w, model.V, axes=1)
    return np.einsum("nk,kni->ni", w, model.V)


def isometric_mix(model, w):
    """The module's blend for the weights, and what the panel reports about it."""
    t0 = time.perf_counter()
    status = {}
    if w.ndim == 2 and np.all(w == w[0]):
        w = w[0]
    if w.ndim == 1:
        hot = np.flatnonzero(w)
        if len(hot) == 1 and w[hot[0]] == 1.0:
            # A key itself is its own in-between; the copy avoids a solve at rest.
            iso = model.V[hot[0]].copy()
            status["solve"] = "key"
        else:
            iso = model.interp.blend(w)
    else:
        iso = model.interp.blend_painted(w)
    report = model.interp.report if status.get("solve") != "key" else None
    if report is not None:
        status["solve"] = "reduced" if report["used_reduced_model"] else "full"
        status["choice"] = report["reduced_model_choice"]
        status["flipped"] = report["number_of_flipped_faces"]
        if status["solve"] == "full" and w.ndim == 1:
            model.full_solve_seconds = time.perf_counter() - t0
    status["painted"] = w.ndim == 2
    status["seconds"] = time.perf_counter() - t0
    return iso, status


def target_coordinates(model, w):
    if w.ndim == 1:
        return model.interp.blended_coordinates(w)
    if model.key_coordinates is None:
        model.key_coordinates = [isi.isometry_invariant_coordinates(V, model.F) for V in model.V]
    e = model.interp.edges
    we = 0.5 * (w[e[:, 0]] + w[e[:, 1]])
    return np.einsum("ek,kec->ec", we, np.stack(model.key_coordinates))


def measure_quality(model):
    """Edge-length and dihedral errors of the isometric and the linear mix against the blended
    edge coordinates, as the module measures them."""
    if model.last_iso is None:
        return None
    target = target_coordinates(model, model.last_weights)
    q = {}
    for name, V in (("iso", model.last_iso), ("lin", model.last_lin)):
        try:
            q[name] = isi.measure_distortion(V, model.F, target_coordinates=target)
        except isi.Error as e:
            q[name] = {"error": explain(str(e), model)}
    model.quality = q
    model.quality_pending = False
    return q


# ----------------------------------------------------------------------------------------------
# The correction key.


def correction_key(obj):
    key = obj.data.shape_keys
    return key.key_blocks.get(CORRECTION_KEY) if key is not None else None


def remove_correction(obj):
    kb = correction_key(obj)
    if kb is None:
        return False
    active = obj.active_shape_key_index
    names = [b.name for b in obj.data.shape_keys.key_blocks]
    active_name = names[active] if 0 <= active < len(names) else None
    obj.shape_key_remove(kb)
    blocks = obj.data.shape_keys.key_blocks
    if active_name is not None and active_name in blocks:
        obj.active_shape_key_index = blocks.find(active_name)
    return True


def write_correction(obj, model, data):
    """Writes the correction (float32, n*3: Basis plus isometric minus linear mix)."""
    kb = correction_key(obj)
    if kb is None:
        active = obj.active_shape_key_index
        kb = obj.shape_key_add(name=CORRECTION_KEY, from_mix=False)
        kb.relative_key = obj.data.shape_keys.reference_key
        kb.slider_min = 0.0
        kb.slider_max = 1.0
        obj.active_shape_key_index = active
    if kb.value != 1.0:
        kb.value = 1.0
    if kb.mute:
        kb.mute = False
    if kb.vertex_group:
        kb.vertex_group = ""
    kb.data.foreach_set("co", data)
    # foreach_set bypasses RNA's update: tag the keys, which the mesh's evaluation reads.
    obj.data.shape_keys.update_tag()
    obj.data.update_tag()


def set_message(obj, text):
    s = obj.isometric_shape_keys
    if s.message != text:  # every write of a property re-tags the object
        s.message = text


def compute(obj, depsgraph, check_data=False):
    """The isometric mix of obj's keys at their current (evaluated) values.
    Returns (model, iso, lin, w). Raises Problem."""
    model = ensure_model(obj, check_data=check_data)
    w = mix_weights(obj, model, depsgraph)
    try:
        iso, status = isometric_mix(model, w)
    except isi.Error as e:
        raise Problem(explain(str(e), model)) from None
    lin = linear_mix(model, w)
    model.status = status
    model.last_iso, model.last_lin, model.last_weights = iso, lin, w
    return model, iso, lin, w


def update(obj, depsgraph, force=False, check_data=False):
    """Brings obj's correction key up to date with its settings and slider values.
    Returns whether it wrote anything. Never raises for the user's data."""
    settings = obj.isometric_shape_keys
    if not settings.enabled:
        removed = remove_correction(obj)
        if model_of(obj) is not None:
            model_of(obj).last_state = None
        set_message(obj, "")
        return removed
    if obj.show_only_shape_key:
        # Pinned: Blender shows the active key alone, the correction does not apply.
        return False
    if obj.mode in EDITING_MODES:
        # The key coordinates are Blender's to edit now; checked again after.
        model_of(obj, create=True).last_mode = obj.mode
        return False
    model = model_of(obj, create=True)
    if model.last_mode in EDITING_MODES:
        check_data = True
        model.group_weights = {}
    if obj.mode == "WEIGHT_PAINT":
        model.group_weights = {}
        force = True
    model.last_mode = obj.mode
    try:
        if model.interp is not None and not check_data and model.signature == signature_of(obj):
            w = mix_weights(obj, model, depsgraph)
            if (not force and model.last_state is not None and correction_key(obj) is not None
                    and w.shape == model.last_state.shape and np.array_equal(w, model.last_state)):
                return False
        model, iso, lin, w = compute(obj, depsgraph, check_data=check_data)
    except Problem as p:
        remove_correction(obj)
        set_message(obj, str(p))
        return True
    data = (model.V[0] + (iso - lin)).astype(np.float32).ravel()
    write_correction(obj, model, data)
    model.last_state = w.copy()
    model.last_correction = data
    set_message(obj, "")
    if settings.interactive and model.status.get("solve") == "reduced":
        model.quality_pending = True  # measured when the sliders rest (handlers' timer)
    else:
        measure_quality(model)
    return True


def restore(obj):
    """Rewrites the correction saved before a file save, without solving again."""
    model = model_of(obj)
    if model is None or model.last_correction is None or model.signature != signature_of(obj):
        return False
    write_correction(obj, model, model.last_correction)
    return True


def register():
    bpy.utils.register_class(IsometricShapeKeysSettings)
    bpy.types.Object.isometric_shape_keys = bpy.props.PointerProperty(type=IsometricShapeKeysSettings)


def unregister():
    del bpy.types.Object.isometric_shape_keys
    bpy.utils.unregister_class(IsometricShapeKeysSettings)
    forget_all()
