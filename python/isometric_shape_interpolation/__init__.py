# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Isometric shape interpolation of triangle meshes (Baek, Lim and Lee 2015).

The bindings live in the extension module ``_isometric_shape_interpolation``; this package
re-exports them so that the stub (``__init__.pyi``) and ``py.typed`` sit beside them.
See ``help(isometric_shape_interpolation.Interpolation)``.
"""

from ._isometric_shape_interpolation import (  # noqa: F401
    OPTION_NAMES,
    SOLVERS,
    Error,
    Interpolation,
    InvalidInput,
    NumericalFailure,
    __version__,
    count_self_intersecting_face_pairs,
    interpolate_isometrically,
    isometry_invariant_coordinates,
    measure_distortion,
    read_mesh,
    write_mesh,
)
from ._isometric_shape_interpolation import _time_cpp_interpolate  # noqa: F401  (the benchmark's reference)
from . import _isometric_shape_interpolation as _core

__doc__ = _core.__doc__
del _core

# help(isi) lists the functions under the package's name, not the extension's.
for _f in (count_self_intersecting_face_pairs, interpolate_isometrically, isometry_invariant_coordinates,
           measure_distortion, read_mesh, write_mesh):
    try:
        _f.__module__ = __name__
    except (AttributeError, TypeError):
        pass
del _f

__all__ = [
    "Error",
    "InvalidInput",
    "NumericalFailure",
    "Interpolation",
    "interpolate_isometrically",
    "read_mesh",
    "write_mesh",
    "measure_distortion",
    "isometry_invariant_coordinates",
    "count_self_intersecting_face_pairs",
    "SOLVERS",
    "OPTION_NAMES",
    "__version__",
]
