# Shared set-up of the Python tests: where the module and the command-line tool are, and small
# key-frames made here (a bent tube), so that most tests need neither files nor the tool.
#
# Run from the repository root:  PYTHONPATH=build/python /usr/bin/python3 -m pytest -q python/tests
# ISI_PYTHON_BUILD_DIR=<dir holding isometric_shape_interpolation/> may replace PYTHONPATH;
# ISI_TOOL=<path of isometric_interpolation> chooses the tool (default: <build>/bin/ of the module,
# else the newest build*/bin/); the tests that need it are skipped, with a message, without it.
import glob
import os
import subprocess
import sys

import numpy as np
import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def _add_module_path():
    build = os.environ.get("ISI_PYTHON_BUILD_DIR")
    if build:
        sys.path.insert(0, build)
        return
    try:
        import isometric_shape_interpolation  # noqa: F401  (found on PYTHONPATH)
        return
    except ImportError:
        pass
    # The newest build tree's module, so that a plain `pytest python/tests` works too.
    candidates = glob.glob(os.path.join(ROOT, "build*", "python", "isometric_shape_interpolation", "_isometric*"))
    if candidates:
        newest = max(candidates, key=os.path.getmtime)
        sys.path.insert(0, os.path.dirname(os.path.dirname(newest)))


_add_module_path()


def tool_path():
    """The command-line tool, or None: $ISI_TOOL, else the one of the build tree the module comes
    from (<build>/python -> <build>/bin), else the newest build*/bin/isometric_interpolation."""
    tool = os.environ.get("ISI_TOOL")
    if tool:
        return tool if os.access(tool, os.X_OK) else None
    import isometric_shape_interpolation as isi

    build = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(isi.__file__))))
    same_build = os.path.join(build, "bin", "isometric_interpolation")
    if os.access(same_build, os.X_OK):
        return same_build
    candidates = [p for p in glob.glob(os.path.join(ROOT, "build*", "bin", "isometric_interpolation"))
                  if os.access(p, os.X_OK)]
    return max(candidates, key=os.path.getmtime) if candidates else None


def run_tool(*args):
    tool = tool_path()
    return subprocess.run([tool, *args], capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="session")
def tool():
    path = tool_path()
    if path is None:
        pytest.skip("the command-line tool isometric_interpolation is not built (build it, or set ISI_TOOL)")
    return path


@pytest.fixture(scope="session")
def demo_dir(tool, tmp_path_factory):
    """The tool's demo run: its key-frames key_frame_0.off, key_frame_1.off and its seven
    in-betweens frame_0000.off ... frame_0006.off at t = 0, 1/6, ..., 1."""
    directory = str(tmp_path_factory.mktemp("demo") / "demo")
    result = run_tool("-q", "-o", directory)
    assert result.returncode == 0, result.stderr
    return directory


def bent_tube(n_around=12, n_along=24, radius=0.3, length=4.0, bend=0.0, twist=0.0):
    """An open tube around z, its axis bent into an arc of angle `bend` in the x-z plane (the
    surface stretches outside the bend): key-frames of one connectivity for any bend."""
    V = []
    for j in range(n_along + 1):
        s = length * j / n_along
        for i in range(n_around):
            a = 2.0 * np.pi * i / n_around + twist * s / length
            x, y = radius * np.cos(a), radius * np.sin(a)
            if bend == 0.0:
                V.append((x, y, s))
            else:
                R = length / bend
                th = s / R
                V.append((R - (R - x) * np.cos(th), y, (R - x) * np.sin(th)))
    F = []
    for j in range(n_along):
        for i in range(n_around):
            a = j * n_around + i
            b = j * n_around + (i + 1) % n_around
            F.append((a, b, b + n_around))
            F.append((a, b + n_around, a + n_around))
    return np.array(V, dtype=np.float64), np.array(F, dtype=np.int64)


@pytest.fixture(scope="session")
def tube():
    V0, F = bent_tube()
    V1, _ = bent_tube(bend=0.75 * np.pi, twist=0.5)
    V2, _ = bent_tube(bend=1.5 * np.pi)
    return F, [V0, V1, V2]


def diagonal(V):
    return float(np.linalg.norm(V.max(axis=0) - V.min(axis=0)))


def edge_lengths(V, F):
    E = np.sort(np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]]), axis=1)
    E = np.unique(E, axis=0)
    return np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)


def random_rotation(rng):
    q, r = np.linalg.qr(rng.normal(size=(3, 3)))
    q = q * np.sign(np.diag(r))
    if np.linalg.det(q) < 0:
        q[:, 0] = -q[:, 0]
    return q
