# The module as a package: version, docstrings on everything public, the stub beside it and in
# step with it, and the example script run on the tool's demo key-frames.
import ast
import os
import pydoc
import re
import subprocess
import sys

import isometric_shape_interpolation as isi
from conftest import ROOT


def test_version_is_the_projects():
    cmake = open(os.path.join(ROOT, "CMakeLists.txt")).read()
    version = re.search(r"project\(Isometric_shape_interpolation VERSION ([0-9.]+)", cmake).group(1)
    assert isi.__version__ == version


def test_everything_public_has_a_docstring():
    assert isi.__doc__ and "time_curve" in isi.__doc__
    for name in isi.__all__:
        obj = getattr(isi, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 40, name
    for name, member in vars(isi.Interpolation).items():
        if not name.startswith("_"):
            assert member.__doc__, name
    text = pydoc.render_doc(isi.Interpolation, renderer=pydoc.plaintext)
    for needed in ("Threads", "interpolate(t, *, out=None)", "blend_painted", "precompute_reduced_model",
                   "number_of_key_frames", "report"):
        assert needed in text, needed


def test_stub_and_py_typed_are_beside_the_module():
    directory = os.path.dirname(isi.__file__)
    assert os.path.exists(os.path.join(directory, "py.typed"))
    stub = open(os.path.join(directory, "__init__.pyi")).read()
    tree = ast.parse(stub)
    names = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    names |= {t.id for n in tree.body if isinstance(n, ast.AnnAssign) for t in [n.target]}
    for name in isi.__all__:
        assert name in names, name
    stub_class = next(n for n in tree.body if isinstance(n, ast.ClassDef) and n.name == "Interpolation")
    stub_methods = {n.name for n in stub_class.body if isinstance(n, ast.FunctionDef)}
    for name in vars(isi.Interpolation):
        if not name.startswith("_"):
            assert name in stub_methods, name
    init = next(n for n in stub_class.body if isinstance(n, ast.FunctionDef) and n.name == "__init__")
    assert [a.arg for a in init.args.kwonlyargs] == list(isi.OPTION_NAMES)


def test_example_writes_the_sequence_and_the_plot(demo_dir, tmp_path):
    out = str(tmp_path / "sequence")
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(isi.__file__)))
    result = subprocess.run(
        [sys.executable, os.path.join(ROOT, "python", "examples", "sequence_and_plot.py"),
         os.path.join(demo_dir, "key_frame_0.off"), os.path.join(demo_dir, "key_frame_1.off"),
         "--frames", "5", "--out", out], capture_output=True, text=True, env=env, timeout=120)
    assert result.returncode == 0, result.stderr
    assert sorted(os.listdir(out)) == ["edge_error.png"] + ["frame_%04d.off" % k for k in range(5)]
    assert open(os.path.join(out, "edge_error.png"), "rb").read(8) == b"\x89PNG\r\n\x1a\n"


def cpp_fields(header, struct):
    """The data members of `struct` in the C++ header, in order."""
    text = open(os.path.join(ROOT, "include", "CGAL", "Isometric_shape_interpolation", header)).read()
    body = re.search(r"struct %s\s*\{(.*?)\n\};" % struct, text, re.S).group(1)
    return re.findall(r"^\s+[\w:<>, ]+?\s+(\w+)\s*(?:=[^;]*)?;", body, re.M)


def test_dicts_have_the_cpp_field_names(tube):
    F, frames = tube
    interpolation = isi.Interpolation(F, frames[:2])
    interpolation.interpolate(0.5)
    assert list(interpolation.report) == cpp_fields("Report.h", "Report")
    reduced = interpolation.precompute_reduced_model()
    assert sorted(reduced) == sorted(cpp_fields("Reduced_model.h", "Reduced_model_report"))
    distortion = isi.measure_distortion(frames[0], F, target_vertices=frames[0])
    assert list(distortion) == cpp_fields("measure_distortion.h", "Distortion")
    options = cpp_fields("Options.h", "Options")
    assert sorted(options) == sorted(n for n in isi.OPTION_NAMES if n != "solver")
