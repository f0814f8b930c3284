# What the method guarantees, seen through the module: key-frames reproduced, rigid motions
# kept rigid, painted uniform weights equal to the global blend, the reduced model close to the
# full solve; and arrays read in any dtype and memory order with the same results.
import numpy as np
import pytest

import isometric_shape_interpolation as isi
from conftest import bent_tube, diagonal, edge_lengths, random_rotation


def test_key_frames_are_reproduced(tube):
    F, frames = tube
    interpolation = isi.Interpolation(F, frames)
    assert interpolation.number_of_key_frames == 3
    for i, V in enumerate(frames):
        scale = diagonal(V)
        assert np.max(np.abs(interpolation.interpolate(float(i)) - V)) < 1e-9 * scale
        w = np.zeros(3)
        w[i] = 1.0
        assert np.max(np.abs(interpolation.blend(w) - V)) < 1e-9 * scale


def test_rigid_motion_of_the_key_frames_moves_the_in_between_rigidly(tube):
    F, frames = tube
    rng = np.random.default_rng(1)
    R, shift = random_rotation(rng), rng.normal(size=3)
    V = isi.Interpolation(F, frames[:2]).interpolate(0.4)
    moved = isi.Interpolation(F, [W @ R.T + shift for W in frames[:2]]).interpolate(0.4)
    assert np.max(np.abs(moved - (V @ R.T + shift))) < 1e-9 * diagonal(V)


def test_rigid_key_frames_give_rigid_in_betweens(tube):
    F, frames = tube
    rng = np.random.default_rng(2)
    V0 = frames[2]
    V1 = V0 @ random_rotation(rng).T + rng.normal(size=3)
    interpolation = isi.Interpolation(F, [V0, V1])
    lengths = edge_lengths(V0, F)
    for t in (0.25, 0.5, 0.75, 1.5):
        assert np.max(np.abs(edge_lengths(interpolation.interpolate(t), F) - lengths)) < 1e-9 * lengths.max()


def test_uniform_painted_weights_are_the_global_blend(tube):
    F, frames = tube
    interpolation = isi.Interpolation(F, frames)
    w = np.array([0.2, 0.5, 0.3])
    W = np.tile(w, (interpolation.number_of_vertices, 1))
    V_painted = interpolation.blend_painted(W)
    painted_report = interpolation.report
    V_global = interpolation.blend(w)
    assert np.max(np.abs(V_painted - V_global)) <= 1e-12 * diagonal(V_global)
    assert np.allclose(painted_report["placement_weights"][0], w, atol=1e-12)
    # Fortran order and float32 weights are read as they are.
    assert np.array_equal(interpolation.blend_painted(np.asfortranarray(W)), V_painted)


# The convex hull of three key-frames this far apart needs a coarse tolerance to be reached
# within the default sample budget.
@pytest.mark.parametrize("domain, tolerance", [("time_curve", 1e-4), ("convex_hull", 0.2)])
def test_reduced_model_is_close_to_the_full_solve(tube, domain, tolerance):
    F, frames = tube
    full = isi.Interpolation(F, frames)
    reduced = isi.Interpolation(F, frames)
    report = reduced.precompute_reduced_model(domain=domain, tolerance=tolerance)
    assert report["reached_tolerance"]
    assert set(report) == {"number_of_samples", "sample_budget", "number_of_modes", "degrees",
                           "estimated_max_deviation", "reached_tolerance", "memory_bytes", "seconds",
                           "uses_reduced_solve"}
    assert not report["uses_reduced_solve"]
    assert reduced.has_reduced_model
    scale = diagonal(frames[0])
    for t in (0.1, 0.5, 1.3, 1.9):
        V = reduced.interpolate(t)
        assert reduced.report["used_reduced_model"]
        assert reduced.report["reduced_model_choice"] == "the reduced model"
        assert reduced.report["reduced_model_is_certified"]
        assert reduced.report["reduced_model_estimated_deviation"] <= tolerance
        assert np.max(np.linalg.norm(V - full.interpolate(t), axis=1)) < max(1e-3, tolerance) * scale
    reduced.interpolate(2.5)  # outside [0, K-1]: a full solve, and the report says why
    assert not reduced.report["used_reduced_model"]
    assert np.isnan(reduced.report["reduced_model_estimated_deviation"])
    reduced.clear_reduced_model()
    assert not reduced.has_reduced_model
    assert np.array_equal(reduced.interpolate(0.5), full.interpolate(0.5))



# The convex hull of six key-frames is a reduced solve: within the default tolerance at weights it
# was not built from, and exact at the key-frames.
def test_convex_hull_of_six_key_frames_is_a_reduced_solve():
    frames = []
    for bend, twist in ((0.0, 0.0), (1.6, 0.4), (-0.9, 0.0), (2.4, -0.6), (0.8, 1.0), (-1.8, 0.5)):
        V, F = bent_tube(12, 24, bend=bend, twist=twist)
        frames.append(V)
    full = isi.Interpolation(F, frames)
    reduced = isi.Interpolation(F, frames)
    report = reduced.precompute_reduced_model(domain="convex_hull")
    assert report["uses_reduced_solve"] and report["degrees"] == []
    assert report["number_of_samples"] == 15 + 16 + 3
    assert report["reached_tolerance"]
    scale = diagonal(frames[0])
    rng = np.random.default_rng(5)
    for _ in range(4):
        w = rng.dirichlet(np.ones(6))
        V = reduced.blend(w)
        assert reduced.report["used_reduced_model"] and reduced.report["reduced_model_is_certified"]
        assert np.max(np.linalg.norm(V - full.blend(w), axis=1)) <= 5e-3 * scale
    for i, V in enumerate(frames):
        w = np.zeros(6)
        w[i] = 1.0
        assert np.max(np.abs(reduced.blend(w) - V)) <= 1e-12 * scale

def test_uncertified_reduced_model_is_used_only_when_accepted(tube):
    F, frames = tube
    interpolation = isi.Interpolation(F, frames)
    report = interpolation.precompute_reduced_model(domain="convex_hull", tolerance=1e-9, max_samples=3)
    assert not report["reached_tolerance"] and report["sample_budget"] == 3
    interpolation.interpolate(0.5)
    assert not interpolation.report["used_reduced_model"]
    assert "tolerance" in interpolation.report["reduced_model_choice"]
    interpolation.precompute_reduced_model(domain="convex_hull", tolerance=1e-9, max_samples=3,
                                           accept_uncertified=True)
    interpolation.interpolate(0.5)
    assert interpolation.report["used_reduced_model"] and not interpolation.report["reduced_model_is_certified"]


def test_out_receives_the_result(tube):
    F, frames = tube
    interpolation = isi.Interpolation(F, frames)
    out = np.empty((interpolation.number_of_vertices, 3))
    result = interpolation.interpolate(0.7, out=out)
    assert result is out
    assert np.array_equal(out, interpolation.interpolate(0.7))
    with pytest.raises(isi.InvalidInput, match="out"):
        interpolation.interpolate(0.7, out=np.empty((3, interpolation.number_of_vertices)).T)


def test_dtypes_and_memory_orders_give_the_same_results(tube):
    F, frames = tube
    V0, V1 = frames[0], frames[1]
    reference = isi.Interpolation(F, [V0, V1]).interpolate(0.5)
    for faces in (F.astype(np.int32), F.astype(np.uint16), F.astype(np.uint64), np.asfortranarray(F),
                  np.hstack([F, F])[:, :3], F[::-1].copy()[::-1]):
        for a, b in ((V0, V1), (np.asfortranarray(V0), np.asfortranarray(V1)),
                     (np.repeat(V0, 2, axis=0)[::2], np.hstack([V1, V1])[:, :3])):
            assert np.array_equal(isi.Interpolation(faces, [a, b]).interpolate(0.5), reference)
    # float32 key-frames are read as float32: the same as their float64 values.
    a32, b32 = V0.astype(np.float32), V1.astype(np.float32)
    assert np.array_equal(isi.Interpolation(F, [a32, b32]).interpolate(0.5),
                          isi.Interpolation(F, [a32.astype(np.float64), b32.astype(np.float64)]).interpolate(0.5))
    # Non-native byte order and lists are converted.
    big = V0.astype(">f8")
    assert np.array_equal(isi.Interpolation(F.tolist(), [big, V1.tolist()]).interpolate(0.5), reference)


def test_report_and_options(tube):
    F, frames = tube
    interpolation = isi.Interpolation(F, frames, count_self_intersections=True, frame_solver="direct")
    assert interpolation.report is None
    interpolation.interpolate(0.5)
    report = interpolation.report
    assert report["frame_solver_used"] == "direct"
    assert report["number_of_self_intersecting_face_pairs"] == 0
    assert report["frame_solver_iterations"] == 0
    assert interpolation.options["frame_solver"] == "direct"
    assert interpolation.options["count_self_intersections"] is True
    assert isi.Interpolation(F, frames).options["solver"] == "ldlt"
    assert interpolation.number_of_connected_components == 1
    assert interpolation.edges.shape == (interpolation.number_of_edges, 2)


def test_polish_lowers_the_edge_error(tube):
    F, frames = tube
    w = [0.5, 0.5]
    plain = isi.Interpolation(F, frames[:2])
    polished = isi.Interpolation(F, frames[:2], polish_iterations=5)
    target = plain.blended_coordinates(w)
    before = isi.measure_distortion(plain.blend(w), F, target_coordinates=target)
    after = isi.measure_distortion(polished.blend(w), F, target_coordinates=target)
    assert polished.options["polish"] is True
    assert polished.report["polish_iterations"] >= 1
    assert after["edge_length_rms"] < before["edge_length_rms"]


def test_measure_distortion_and_self_intersections(tube):
    F, frames = tube
    V0, V2 = frames[0], frames[2]
    zero = isi.measure_distortion(V0, F, target_vertices=V0)
    assert zero["edge_length_max"] == 0.0 and zero["dihedral_max"] == 0.0
    coordinates = isi.isometry_invariant_coordinates(V0, F)
    assert coordinates.shape == (isi.Interpolation(F, number_of_vertices=len(V0)).number_of_edges, 3)
    assert isi.measure_distortion(V0, F, target_coordinates=coordinates) == zero
    lerp = 0.5 * (V0 + V2)
    assert isi.measure_distortion(lerp, F, target_vertices=V0)["edge_length_rms"] > 0.01
    assert isi.count_self_intersecting_face_pairs(V0, F) == 0
    # A tube squashed flat onto a plane intersects itself.
    flat = V0.copy()
    flat[:, 1] = 0.0
    flat[:, 0] *= 1.0 + 1e-3 * np.sin(7 * V0[:, 2])
    assert isi.count_self_intersecting_face_pairs(flat, F) > 0
    with pytest.raises(TypeError):
        isi.measure_distortion(V0, F)


def test_cubic_time_curve_and_time_weights(tube):
    F, frames = tube
    linear = isi.Interpolation(F, frames)
    cubic = isi.Interpolation(F, frames, time_curve="cubic")
    assert np.allclose(linear.time_weights(0.5), [0.5, 0.5, 0.0])
    assert not np.allclose(cubic.time_weights(0.5), [0.5, 0.5, 0.0])
    assert np.isclose(cubic.time_weights(0.5).sum(), 1.0)
    assert np.array_equal(cubic.interpolate(0.5), cubic.blend(cubic.time_weights(0.5)))


@pytest.mark.parametrize("solver", isi.SOLVERS)
def test_every_solver_of_the_build(tube, solver):
    F, frames = tube
    reference = isi.Interpolation(F, frames).interpolate(0.6)
    V = isi.Interpolation(F, frames, solver=solver).interpolate(0.6)
    assert np.max(np.abs(V - reference)) < 1e-8 * diagonal(reference)


def test_isolated_vertices_are_carried_along():
    V0, F = bent_tube(8, 6)
    V1, _ = bent_tube(8, 6, bend=1.0)
    extra = np.array([[5.0, 5.0, 5.0]])
    interpolation = isi.Interpolation(F, [np.vstack([V0, extra]), np.vstack([V1, extra + 1.0])])
    assert interpolation.number_of_vertices == len(V0) + 1
    assert interpolation.interpolate(0.5).shape == (len(V0) + 1, 3)
    empty = isi.Interpolation(F, number_of_vertices=len(V0) + 1)
    assert empty.number_of_key_frames == 0
    with pytest.raises(isi.InvalidInput, match="vertices"):
        empty.add_key_frame(V0)
