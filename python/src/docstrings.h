// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The docstrings of the Python module, apart from the code so that `help()` can be a full
// reference without burying the bindings. The .pyi stub repeats the signatures, not these texts.

#ifndef ISI_PYTHON_DOCSTRINGS_H
#define ISI_PYTHON_DOCSTRINGS_H

namespace doc {

constexpr const char* module = R"(Isometric shape interpolation of triangle meshes (Baek, Lim and Lee 2015).

Python bindings of the header-only CGAL package Isometric_shape_interpolation. Key-frames
that share one connectivity (the faces F) are interpolated through isometry-invariant
edge coordinates (lengths, dihedral angles, in-plane angles) and rebuilt by two sparse
least-squares solves, so that in-betweens keep the key-frames' metric where a vertex blend
shrinks and squashes them.

Arrays: vertices V are (n, 3) float64 or float32 arrays, faces F (m, 3) arrays of any integer
dtype, in C or Fortran order; they are read in place. Results are new (n, 3) float64 arrays,
vertices in the order of V, so that they equal the C++ tool's (isometric_interpolation) on the
same files.

Contents:
  Interpolation                the class: key-frames, in-betweens, blends, the reduced model
  interpolate_isometrically    one in-between of two key-frames in one call
  read_mesh, write_mesh        the tool's strict readers and atomic writers (.off .obj .ply .stl)
  measure_distortion           edge-length and dihedral errors of a shape against targets
  isometry_invariant_coordinates   the (E, 3) edge coordinates of a shape
  count_self_intersecting_face_pairs
  Error, InvalidInput, NumericalFailure   the exceptions
  SOLVERS, OPTION_NAMES, __version__

Options (keywords of Interpolation and interpolate_isometrically; the tool's value names):
  time_curve="linear"|"cubic"            the curve interpolate() follows (cubic: Catmull-Rom)
  in_plane_angle="consistent"|"blended"  recomputed from the blended lengths, or blended
  placement="align"|"anchor"             rigid placement: blend of the key-frame alignments, or
                                         the blended anchor frame (the paper's)
  refinement_iterations=0                linear refinement iterations
  refinement_weight=1.0                  weight of their soft tie (positive)
  frame_solver="auto"|"cg"|"direct"      how the frame system is solved
  frame_solver_tolerance=1e-10           conjugate-gradient stopping rule, in (0, 1)
  polish=False                           nonlinear polish of every in-between (lengths, bending)
  polish_start="linear_in_between"|"key_frame_0"
  polish_iterations=10                   maximum polish iterations (>= 1; implies polish=True
                                         unless polish is given)
  polish_tolerance=0.01                  stop below this relative energy decrease
  bending_weight=1e-3                    bending against lengths in the polish (implies polish)
  solver="ldlt"|"sparselu"|"cholmod"     the sparse solver (SOLVERS: those of this build)
  count_self_intersections=False         count the self-intersecting face pairs of every
                                         in-between (report["number_of_self_intersecting_face_pairs"])
An unknown keyword raises TypeError, an unknown value InvalidInput (a ValueError) naming the choices.
)";

constexpr const char* error = R"(The base of the package's exceptions: catch it to catch them all.)";

constexpr const char* invalid_input =
  R"(What the caller passed is not valid (also a ValueError): wrong array shapes or dtypes, face
indices out of range or negative, a non-manifold or badly oriented mesh, NaN or infinite
coordinates, faces of zero area, key-frames with different vertex counts, bad weights, options
or files. The message names the problem and where it is (which face, vertex, key-frame, weight
or file and line). The object that raised is unchanged.)";

constexpr const char* numerical_failure =
  R"(A computation failed on valid input (also a RuntimeError): a sparse factorization or solve
failed or gave non-finite values. The object stays usable.)";

constexpr const char* interpolation = R"(Isometric shape interpolation of key-frames sharing the faces F.

Interpolation(F, key_frames=(), number_of_vertices=None, **options)

The constructor reads the connectivity F, checks it (triangles, indices in range, manifold,
consistently oriented), finds the connected components and their anchors and factors the
constant matrices; key-frames (n, 3) are then added in sequence (key-frame 0 is the reference
for the angles), and every in-between costs a few conjugate-gradient iterations and
back-substitutions. The number of vertices n is that of the first key-frame given, else
number_of_vertices, else the largest index of F + 1 (vertices in no face are carried along).

Methods:
  add_key_frame(V)                         add an (n, 3) key-frame
  interpolate(t, *, out=None) -> V         the in-between at time t (key-frame i at t = i)
  blend(weights, *, out=None) -> V         the blend with one weight per key-frame (sum 1)
  blend_painted(W, *, out=None) -> V       per-vertex weights W, (n, K), rows summing to 1
  time_weights(t) -> (K,) array            the weights interpolate(t) blends with
  blended_coordinates(weights) -> (E, 3)   the target (length, dihedral, in-plane) per edge
  precompute_reduced_model(*, domain="time_curve", tolerance=1e-3, max_samples=0,
                           accept_uncertified=False) -> dict
  clear_reduced_model()
Properties: number_of_key_frames, has_reduced_model, report (the last in-between's, a dict),
  options (a dict), edges (E, 2), number_of_vertices, number_of_faces, number_of_edges,
  number_of_connected_components.

Options: see help(isometric_shape_interpolation) or OPTION_NAMES.

Threads: the GIL is released during the set-up, the solves, the polish, the reduced model's
precomputation and its in-betweens, so different Interpolation objects run concurrently on
different Python threads with the results of sequential runs. One object is meant for one
thread at a time: calls on the same object from several threads are serialized (never
corrupted), so they gain nothing. The arrays passed in are copied before the GIL is released.

Example:
  >>> import isometric_shape_interpolation as isi
  >>> V0, F = isi.read_mesh("key_frame_0.off"); V1, _ = isi.read_mesh("key_frame_1.off")
  >>> interp = isi.Interpolation(F, [V0, V1], frame_solver="auto")
  >>> V = interp.interpolate(0.5)
  >>> interp.report["frame_solver_used"]
  'cg'
)";

constexpr const char* init = R"(Interpolation(F, key_frames=(), number_of_vertices=None, **options)

F: (m, 3) integer array of triangles (any integer dtype, C or Fortran order).
key_frames: a sequence of (n, 3) float64/float32 arrays, or a (K, n, 3) array, added in order
  (add_key_frame()).
number_of_vertices: n when no key-frame is given and vertices beyond F's largest index exist.
**options: see help(isometric_shape_interpolation); e.g. time_curve="cubic", solver="sparselu".
Raises InvalidInput on a bad F, key-frame or option value, TypeError on an unknown option.)";

constexpr const char* add_key_frame = R"(add_key_frame(V)

Adds the key-frame V, an (n, 3) float64 or float32 array of the n vertices in the order of the
mesh. Drops the reduced model. Raises InvalidInput if V has another number of vertices, a
non-finite coordinate or a face of zero area (the message names the key-frame and the vertex
or face).)";

constexpr const char* interpolate = R"(interpolate(t, *, out=None) -> (n, 3) float64 array

The in-between at time t along the key-frame sequence, on the time curve of the options:
key-frame i is reproduced at t = i; outside [0, K-1] the end segment extrapolates. With a
reduced model covering t, the in-between comes from it (report["used_reduced_model"]).
out: an optional writeable C-contiguous float64 (n, 3) array to write into (returned).
Raises InvalidInput if t is not finite or there is no key-frame.)";

constexpr const char* blend = R"(blend(weights, *, out=None) -> (n, 3) float64 array

The blend of the key-frames with weights, one per key-frame, summing to one (negative
weights extrapolate). Raises InvalidInput on empty, non-finite or wrongly sized weights or
weights that do not sum to one.)";

constexpr const char* blend_painted = R"(blend_painted(W, *, out=None) -> (n, 3) float64 array

A blend whose weights vary over the shape: W is an (n, K) array, row v the weights of the K
key-frames at vertex v, each row summing to one within 1e-9. Every edge is blended with the
mean of its endpoints' weights, every connected component placed as a global blend with the
area-weighted mean of its vertices' weights (report["placement_weights"]). Uniform rows give
exactly blend() of that row. Always a full solve (no reduced model). Raises InvalidInput on a
wrong shape or a row that is not finite or does not sum to one (naming the vertex).)";

constexpr const char* time_weights = R"(time_weights(t) -> (K,) float64 array

The blend weights of the key-frames at time t on the time curve of the options.)";

constexpr const char* blended_coordinates = R"(blended_coordinates(weights) -> (E, 3) float64 array

The blended edge coordinates that blend(weights) reconstructs: per edge (in the order of the
property edges) its length, dihedral angle and in-plane angle. The target of
measure_distortion(V, F, target_coordinates=...).)";

constexpr const char* precompute_reduced_model =
  R"(precompute_reduced_model(*, domain="time_curve", tolerance=1e-3, max_samples=0, accept_uncertified=False) -> dict

The interactive mode: full in-betweens at the nodes of a polynomial interpolation over the
weights of domain ("time_curve": interpolate(t) for t in [0, K-1]; "convex_hull": every blend
with non-negative weights), refined until the estimated deviation is at most tolerance (a
fraction of key-frame 0's bounding-box diagonal) or max_samples in-betweens were computed (0:
the library's budget, max(27, 13 (K-1) + 1)), then compressed. From then on every in-between it
covers costs a matrix-vector product. The convex hull of five or more key-frames is instead a
reduced solve (both linear systems solved in subspaces of K (K-1) / 2 + 16 full in-betweens, its
deviation measured at (K + 1) / 2 more; report["uses_reduced_solve"] is True, "degrees" empty) where the budget
allows them; an in-between then costs about a millisecond at 20k faces. Where the model's estimated deviation is above the
tolerance (the budget ran out), the in-betweens are full solves unless accept_uncertified, and
report["reduced_model_choice"] says why. The polish is not part of the model. Returns the C++
Reduced_model_report as a dict: number_of_samples, sample_budget, number_of_modes, degrees
(list), estimated_max_deviation, reached_tolerance, memory_bytes, seconds, uses_reduced_solve. Raises InvalidInput
with fewer than two key-frames, a bad tolerance or too few samples allowed.)";

constexpr const char* clear_reduced_model = R"(Drops the reduced model: every in-between is a full solve again.)";
constexpr const char* has_reduced_model = R"(Whether a reduced model is in use.)";
constexpr const char* number_of_key_frames = R"(The number of key-frames added so far.)";
constexpr const char* number_of_vertices = R"(n: the rows of every key-frame and result.)";
constexpr const char* number_of_faces = R"(m: the rows of F.)";
constexpr const char* number_of_edges = R"(E: the rows of blended_coordinates() and edges.)";
constexpr const char* number_of_connected_components =
  R"(The connected components of the mesh (each has its own anchor and placement).)";
constexpr const char* edges = R"((E, 2) int64 array: the two vertices of every edge, in the order of the edge coordinates.)";

constexpr const char* report = R"(The report of the last in-between (interpolate, blend, blend_painted), or None.

A dict with the C++ Report's field names: number_of_clamped_faces, frame_solver_iterations,
frame_solver_used ("cg" or "direct"), frame_solver_choice, used_direct_frame_solver_fallback,
polish_iterations, polish_factorizations, polish_solver_choice, polish_initial_energy,
polish_final_energy, polish_energies, number_of_flipped_faces,
number_of_self_intersecting_face_pairs (None unless count_self_intersections=True),
placement_weights (one row per connected component), used_reduced_model, reduced_model_choice,
reduced_model_is_certified, reduced_model_estimated_deviation (NaN when the model was not used).)";

constexpr const char* options = R"(The options of the object as a dict, every option with its value (the keyword names and values).)";

constexpr const char* read_mesh = R"(read_mesh(path) -> (V, F)

Reads a triangle mesh (.off .obj .ply .stl, by the extension) with the command-line tool's
strict readers: V an (n, 3) float64 array of the vertices in file order (also those in no
face), F an (m, 3) int64 array of the faces in file order. Raises InvalidInput with the tool's
message, which starts with the path and names the problem and the line (a file that does not
parse, has no face, a non-finite coordinate, a face that is not a triangle, an index out of
range, an inconsistently oriented or non-manifold mesh, a missing file).)";

constexpr const char* write_mesh = R"(write_mesh(path, V, F)

Writes the mesh (V, F) to path (.off .obj .ply .stl, by the extension) as the tool does: 17
significant digits (reading it back gives the same doubles), under a temporary name renamed
at the end. Raises InvalidInput on a bad extension, V or F, OSError if the file cannot be written.)";

constexpr const char* interpolate_isometrically = R"(interpolate_isometrically(V_source, V_target, F, t, **options) -> (n, 3) float64 array

The in-between of two key-frames in one call: V_source at t = 0, V_target at t = 1 (t outside
[0, 1] extrapolates). The options are those of Interpolation.)";

constexpr const char* measure_distortion =
  R"(measure_distortion(V, F, *, target_coordinates=None, target_vertices=None) -> dict

The distortion of the shape (V, F) against targets: either target_coordinates, an (E, 3) array
of (length, dihedral angle, in-plane angle) per edge in the order of Interpolation.edges (e.g.
Interpolation.blended_coordinates(w)), or target_vertices, a shape with the same faces whose
coordinates are the targets. Returns edge_length_mean, edge_length_rms, edge_length_max
(relative errors |l - l*| / l*), dihedral_mean, dihedral_max (radians, interior edges) and
number_of_flipped_faces (faces on a fold, a dihedral error above 90 degrees). Raises
InvalidInput on a degenerate shape or a target length that is not positive and finite.)";

constexpr const char* isometry_invariant_coordinates = R"(isometry_invariant_coordinates(V, F) -> (E, 3) float64 array

The edge coordinates of the shape: length, dihedral angle and in-plane angle per edge, edges
in the order of Interpolation(F).edges.)";

constexpr const char* count_self_intersecting_face_pairs = R"(count_self_intersecting_face_pairs(V, F) -> int

The number of pairs of faces that intersect other than along their common edge or vertex (a
face of zero area counts as a pair with itself), as CGAL's self_intersections() finds them.)";

} // namespace doc

#endif // ISI_PYTHON_DOCSTRINGS_H
