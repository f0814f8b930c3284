# Every bad input raises the package's exception with its message, never crashes: the cases
# one by one, then a small fuzz of shapes, dtypes and values.
import math

import numpy as np
import pytest

import isometric_shape_interpolation as isi
from conftest import bent_tube


@pytest.fixture(scope="module")
def mesh():
    V0, F = bent_tube(8, 6)
    V1, _ = bent_tube(8, 6, bend=1.2)
    return F, V0, V1


def test_exception_classes():
    assert issubclass(isi.InvalidInput, isi.Error) and issubclass(isi.InvalidInput, ValueError)
    assert issubclass(isi.NumericalFailure, isi.Error) and issubclass(isi.NumericalFailure, RuntimeError)
    assert issubclass(isi.Error, Exception)
    assert isi.InvalidInput.__module__ == "isometric_shape_interpolation"


@pytest.mark.parametrize("faces, message", [
    (np.zeros((0, 3), dtype=np.int64), "no face"),
    (np.zeros((4, 2), dtype=np.int64), r"shape \(m, 3\)"),
    (np.zeros((4, 4), dtype=np.int64), "quads"),
    (np.zeros(12, dtype=np.int64), r"shape \(m, 3\)"),
    (np.zeros((2, 3), dtype=np.float64), "integer"),
    (np.array([[0, 1, -1]]), "negative"),
    (np.array([[0, 1, 1]]), "twice"),
    (np.array([[0, 1, 2], [0, 1, 3]]), "edge"),  # inconsistent orientation
    (np.array([[0, 1, 2], [0, 2, 3], [0, 3, 1], [0, 1, 4]]), "non-manifold|edge"),
    ("not an array", "dtype|array"),
])
def test_bad_faces(faces, message):
    with pytest.raises(isi.InvalidInput, match=message):
        isi.Interpolation(faces)


def test_face_index_out_of_range(mesh):
    F, V0, V1 = mesh
    G = F.copy()
    G[3, 1] = len(V0)
    with pytest.raises(isi.InvalidInput, match="face 3 refers to vertex %d" % len(V0)):
        isi.Interpolation(G, [V0, V1])
    with pytest.raises(isi.InvalidInput, match="face 3"):
        isi.count_self_intersecting_face_pairs(V0, G)


@pytest.mark.parametrize("bad, message", [
    (lambda V: V[:-1], "vertices, but the mesh has"),
    (lambda V: V[:, :2], r"shape \(n, 3\)"),
    (lambda V: V.reshape(-1), r"shape \(n, 3\)"),
    (lambda V: V.astype(np.complex128), "real"),
    (lambda V: V.astype(object), "real"),
    (lambda V: np.where(np.arange(len(V))[:, None] == 5, np.nan, V), "vertex 5"),
    (lambda V: np.where(np.arange(len(V))[:, None] == 2, np.inf, V), "vertex 2"),
    (lambda V: np.zeros_like(V), "zero area|degenerate"),
])
def test_bad_key_frames(mesh, bad, message):
    F, V0, V1 = mesh
    interpolation = isi.Interpolation(F, [V0])
    with pytest.raises(isi.InvalidInput, match=message):
        interpolation.add_key_frame(bad(V1))
    assert interpolation.number_of_key_frames == 1  # unchanged
    interpolation.add_key_frame(V1)
    assert interpolation.interpolate(0.5).shape == V0.shape


def test_key_frames_as_one_array(mesh):
    F, V0, V1 = mesh
    stacked = isi.Interpolation(F, np.stack([V0, V1]))
    assert stacked.number_of_key_frames == 2
    assert np.array_equal(stacked.interpolate(0.5), isi.Interpolation(F, [V0, V1]).interpolate(0.5))
    with pytest.raises(TypeError, match="key_frames"):
        isi.Interpolation(F, V0)


def test_bad_key_frames_in_the_functions(mesh):
    F, V0, V1 = mesh
    with pytest.raises(isi.InvalidInput, match="vertices"):
        isi.interpolate_isometrically(V0, V1[:-2], F, 0.5)
    nan = V0.copy()
    nan[1, 2] = math.nan
    for f in (isi.count_self_intersecting_face_pairs, isi.isometry_invariant_coordinates):
        with pytest.raises(isi.InvalidInput, match="vertex 1"):
            f(nan, F)
    with pytest.raises(isi.InvalidInput, match="vertex 1"):
        isi.measure_distortion(nan, F, target_vertices=V0)
    with pytest.raises(isi.InvalidInput, match="target_coordinates"):
        isi.measure_distortion(V0, F, target_coordinates=np.ones((3, 3)))


@pytest.mark.parametrize("weights, message", [
    ([0.3, 0.3], "sum"),
    ([1.0], "weight"),
    ([0.5, 0.25, 0.25], "weight"),
    ([math.nan, 1.0], "finite|weight"),
    ([], "weight|none"),
    ([[0.5, 0.5]], "1-dimensional"),
    (["a", "b"], "real"),
])
def test_bad_weights(mesh, weights, message):
    F, V0, V1 = mesh
    interpolation = isi.Interpolation(F, [V0, V1])
    with pytest.raises(isi.InvalidInput, match=message):
        interpolation.blend(weights)


def test_bad_painted_weights(mesh):
    F, V0, V1 = mesh
    interpolation = isi.Interpolation(F, [V0, V1])
    n = len(V0)
    with pytest.raises(isi.InvalidInput, match=r"shape \(%d, 2\)" % n):
        interpolation.blend_painted(np.full((n, 3), 1 / 3))
    with pytest.raises(isi.InvalidInput, match=r"shape"):
        interpolation.blend_painted(np.full((n - 1, 2), 0.5))
    W = np.full((n, 2), 0.5)
    W[7] = [0.9, 0.9]
    with pytest.raises(isi.InvalidInput, match="vertex 7"):
        interpolation.blend_painted(W)
    W[7] = [np.nan, 0.5]
    with pytest.raises(isi.InvalidInput, match="vertex 7"):
        interpolation.blend_painted(W)


def test_bad_times_and_no_key_frame(mesh):
    F, V0, V1 = mesh
    empty = isi.Interpolation(F)
    with pytest.raises(isi.InvalidInput, match="key-frame"):
        empty.interpolate(0.5)
    interpolation = isi.Interpolation(F, [V0, V1])
    for t in (math.nan, math.inf):
        with pytest.raises(isi.InvalidInput):
            interpolation.interpolate(t)
    with pytest.raises(TypeError):
        interpolation.interpolate("0.5")
    with pytest.raises(isi.InvalidInput, match="two key-frames|key-frames"):
        isi.Interpolation(F, [V0]).precompute_reduced_model()
    with pytest.raises(isi.InvalidInput, match="domain"):
        interpolation.precompute_reduced_model(domain="sphere")
    with pytest.raises(isi.InvalidInput, match="tolerance"):
        interpolation.precompute_reduced_model(tolerance=-1.0)


def test_option_names(mesh):
    F, V0, V1 = mesh
    defaults = isi.Interpolation(F).options
    assert tuple(defaults) == isi.OPTION_NAMES
    # Every option given its default value is accepted and kept.
    assert isi.Interpolation(F, **defaults).options == defaults
    with pytest.raises(TypeError) as error:
        isi.Interpolation(F, curve="cubic")
    assert "'curve'" in str(error.value)
    for name in isi.OPTION_NAMES:
        assert name in str(error.value)
    with pytest.raises(TypeError, match="'frame_solve'"):
        isi.interpolate_isometrically(V0, V1, F, 0.5, frame_solve="cg")


@pytest.mark.parametrize("name, value, choices", [
    ("time_curve", "catmull", "linear, cubic"),
    ("frame_solver", "gmres", "auto, cg, direct"),
    ("in_plane_angle", "x", "consistent, blended"),
    ("placement", "x", "align, anchor"),
    ("polish_start", "x", "linear_in_between, key_frame_0"),
    ("solver", "umfpack", ", ".join(isi.SOLVERS)),
])
def test_unknown_option_values(name, value, choices, mesh):
    F = mesh[0]
    with pytest.raises(ValueError) as error:
        isi.Interpolation(F, **{name: value})
    assert isinstance(error.value, isi.InvalidInput)
    assert "'%s'" % value in str(error.value) and choices in str(error.value)


@pytest.mark.parametrize("options, error", [
    (dict(polish="yes"), TypeError),
    (dict(time_curve=1), TypeError),
    (dict(refinement_iterations=1.5), TypeError),
    (dict(refinement_iterations=-1), isi.InvalidInput),
    (dict(polish_iterations=0), isi.InvalidInput),
    (dict(bending_weight=-1.0), isi.InvalidInput),
    (dict(bending_weight=math.nan), isi.InvalidInput),
    (dict(frame_solver_tolerance=2.0), isi.InvalidInput),
    (dict(refinement_weight=0.0), isi.InvalidInput),
    (dict(count_self_intersections=None), TypeError),
])
def test_bad_option_values(mesh, options, error):
    F = mesh[0]
    with pytest.raises(error):
        isi.Interpolation(F, **options)


def test_fuzz_never_crashes(mesh):
    """Random shapes, dtypes and values through every entry point: each call returns or raises
    InvalidInput, TypeError or NumericalFailure."""
    F, V0, V1 = mesh
    rng = np.random.default_rng(12345)
    n = len(V0)
    dtypes = [np.float64, np.float32, np.int32, np.uint8, np.int64, np.bool_, np.complex64, np.float16]
    specials = [0.0, -0.0, 1e308, -1e308, 1e-308, math.nan, math.inf, -math.inf]

    def random_array():
        shape = [(n, 3), (n, 2), (n + 1, 3), (0, 3), (n, 3, 1), (3,), (), (n, 4), (2, n)][rng.integers(9)]
        a = rng.normal(size=shape) * 10.0 ** rng.integers(-3, 4)
        if a.size and rng.random() < 0.3:
            a.flat[rng.integers(a.size)] = specials[rng.integers(len(specials))]
        if rng.random() < 0.4:
            with np.errstate(all="ignore"):  # NaN and 1e308 cast to integers: the garbage is wanted
                a = a.astype(dtypes[rng.integers(len(dtypes))])
        return np.asfortranarray(a) if rng.random() < 0.3 else a

    def random_faces():
        G = F.copy()
        k = rng.integers(5)
        if k == 0:
            G[rng.integers(len(G)), rng.integers(3)] = rng.integers(-3, n + 3)
        elif k == 1:
            G = G[rng.permutation(len(G))[: rng.integers(1, len(G))]]
        elif k == 2:
            G = rng.integers(-1, n + 1, size=(rng.integers(0, 20), 3))
        elif k == 3:
            G = G.astype([np.int8, np.uint32, np.int16, np.float32][rng.integers(4)])
        return G

    interpolation = isi.Interpolation(F, [V0, V1])
    calls = [
        lambda: isi.Interpolation(random_faces(), [random_array(), random_array()]),
        lambda: isi.Interpolation(random_faces(), [V0, V1]).interpolate(rng.normal()),
        lambda: interpolation.add_key_frame(random_array()),
        lambda: interpolation.blend(rng.normal(size=rng.integers(0, 5))),
        lambda: interpolation.blend_painted(random_array()),
        lambda: interpolation.interpolate(specials[rng.integers(len(specials))]),
        lambda: isi.count_self_intersecting_face_pairs(random_array(), random_faces()),
        lambda: isi.measure_distortion(random_array(), random_faces(), target_vertices=random_array()),
        lambda: isi.measure_distortion(V0, F, target_coordinates=random_array()),
        lambda: isi.interpolate_isometrically(random_array(), random_array(), random_faces(), rng.normal()),
        lambda: isi.isometry_invariant_coordinates(random_array(), random_faces()),
    ]
    outcomes = {"ok": 0, "refused": 0}
    for _ in range(1500):
        call = calls[rng.integers(len(calls))]
        try:
            result = call()
            outcomes["ok"] += 1
            if isinstance(result, np.ndarray) and result.dtype == np.float64:
                assert np.all(np.isfinite(result))
        except (isi.InvalidInput, isi.NumericalFailure, TypeError) as e:
            assert str(e)
            outcomes["refused"] += 1
        if interpolation.number_of_key_frames > 6:
            interpolation = isi.Interpolation(F, [V0, V1])
    print(outcomes)
    assert outcomes["ok"] > 20 and outcomes["refused"] > 100


def test_extreme_values_raise_or_give_finite_shapes(mesh):
    F, V0, V1 = mesh
    interpolation = isi.Interpolation(F, [V0, V1])
    for t in (1e308, -1e308, 1e15, -7.0):
        try:
            assert np.all(np.isfinite(interpolation.interpolate(t)))
        except isi.NumericalFailure as e:  # weights of 1e308 overflow the systems
            assert "solver" in str(e)
    with pytest.raises(isi.InvalidInput, match="zero area"):
        isi.Interpolation(F, [V0 * 1e300, V1 * 1e300])
    with pytest.raises(isi.InvalidInput, match="number_of_vertices"):
        isi.Interpolation(np.array([[0, 1, 10 ** 8]]))
    with pytest.raises(isi.InvalidInput, match="max_samples"):
        interpolation.precompute_reduced_model(max_samples=10 ** 12)
    with pytest.raises(isi.InvalidInput, match="weights"):
        interpolation.blended_coordinates([0.2])
    with pytest.raises(isi.InvalidInput, match="not finite"):
        interpolation.time_weights(math.nan)
