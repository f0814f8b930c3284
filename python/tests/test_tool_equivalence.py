# The module against the command-line tool on the same files: same in-betweens (to 1e-12 of
# the bounding-box diagonal), same reader messages, files written as the tool writes them.
import os

import numpy as np
import pytest

import isometric_shape_interpolation as isi
from conftest import diagonal, run_tool

TOLERANCE = 1e-12


def key_frames(demo_dir):
    V0, F = isi.read_mesh(os.path.join(demo_dir, "key_frame_0.off"))
    V1, F1 = isi.read_mesh(os.path.join(demo_dir, "key_frame_1.off"))
    assert np.array_equal(F, F1)
    return F, V0, V1


def test_demo_in_betweens_equal_the_tools(demo_dir):
    F, V0, V1 = key_frames(demo_dir)
    interpolation = isi.Interpolation(F, [V0, V1])
    scale = diagonal(V0)
    for k in range(7):
        expected, F_k = isi.read_mesh(os.path.join(demo_dir, "frame_%04d.off" % k))
        assert np.array_equal(F_k, F)
        V = interpolation.interpolate(k / 6.0)
        assert np.max(np.linalg.norm(V - expected, axis=1)) <= TOLERANCE * scale, k


@pytest.mark.parametrize("tool_options, options", [
    (["--placement", "anchor", "--phi", "blended", "--frame-solver", "direct"],
     dict(placement="anchor", in_plane_angle="blended", frame_solver="direct")),
    (["--solver", "sparselu", "--refine", "2", "--frame-solver", "cg"],
     dict(solver="sparselu", refinement_iterations=2, frame_solver="cg")),
    (["--polish-iterations", "3", "--bending-weight", "0.01"], dict(polish_iterations=3, bending_weight=0.01)),
])
def test_options_give_the_tools_in_between(demo_dir, tmp_path, tool_options, options):
    F, V0, V1 = key_frames(demo_dir)
    output = str(tmp_path / "in_between.off")
    result = run_tool("-q", "-t", "0.3", "-o", output, *tool_options,
                      os.path.join(demo_dir, "key_frame_0.off"), os.path.join(demo_dir, "key_frame_1.off"))
    assert result.returncode == 0, result.stderr
    expected, _ = isi.read_mesh(output)
    V = isi.Interpolation(F, [V0, V1], **options).interpolate(0.3)
    assert np.max(np.linalg.norm(V - expected, axis=1)) <= TOLERANCE * diagonal(V0)


def test_one_call_function_equals_the_class(demo_dir):
    F, V0, V1 = key_frames(demo_dir)
    V = isi.interpolate_isometrically(V0, V1, F, 0.5)
    expected, _ = isi.read_mesh(os.path.join(demo_dir, "frame_0003.off"))
    assert np.max(np.linalg.norm(V - expected, axis=1)) <= TOLERANCE * diagonal(V0)


def test_read_mesh_keeps_the_file_order(tmp_path):
    path = tmp_path / "two.off"
    path.write_text("OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n7 7 7\n3 2 3 0\n3 0 1 2\n")
    V, F = isi.read_mesh(path)  # an os.PathLike
    assert V.shape == (5, 3) and V.dtype == np.float64
    assert F.tolist() == [[2, 3, 0], [0, 1, 2]]
    assert V[4].tolist() == [7.0, 7.0, 7.0]  # a vertex in no face is kept


@pytest.mark.parametrize("extension", ["off", "obj", "ply", "stl"])
def test_write_then_read_gives_the_same_doubles(demo_dir, tmp_path, extension):
    F, V0, V1 = key_frames(demo_dir)
    V = isi.Interpolation(F, [V0, V1]).interpolate(1.0 / 3.0)
    path = str(tmp_path / ("shape." + extension))
    isi.write_mesh(path, V, F)
    V_read, F_read = isi.read_mesh(path)
    if extension == "stl":  # STL stores triangles, its vertices are merged on reading
        assert F_read.shape == F.shape
        return
    assert np.array_equal(F_read, F)
    assert np.array_equal(V_read, V) if extension != "ply" else np.allclose(V_read, V, rtol=0, atol=1e-6)
    assert not [n for n in os.listdir(tmp_path) if "partial" in n]


@pytest.mark.parametrize("name, content", [
    ("truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n"),
    ("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"),
    ("index.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 9\n"),
    ("nan.off", "OFF\n3 1 0\n0 0 0\nnan 0 0\n1 1 0\n3 0 1 2\n"),
    ("empty.ply", ""),
])
def test_reader_messages_are_the_tools(tool, tmp_path, name, content):
    path = tmp_path / name
    path.write_text(content)
    with pytest.raises(isi.InvalidInput) as error:
        isi.read_mesh(str(path))
    message = str(error.value)
    assert message.startswith(str(path))
    result = run_tool("-q", "-o", str(tmp_path / "out.off"), str(path), str(path))
    assert result.returncode == 2
    assert result.stderr.strip() == "error: " + message


def test_missing_file_and_bad_extension(tmp_path):
    with pytest.raises(isi.InvalidInput, match="cannot open"):
        isi.read_mesh(str(tmp_path / "missing.off"))
    V = np.eye(3)
    F = np.array([[0, 1, 2]])
    with pytest.raises(isi.InvalidInput, match="unknown output format"):
        isi.write_mesh(str(tmp_path / "shape.xyz"), V, F)
    with pytest.raises(OSError):
        isi.write_mesh(str(tmp_path / "no_such_directory" / "shape.off"), V, F)
