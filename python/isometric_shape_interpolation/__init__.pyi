# Type stub of isometric_shape_interpolation (the extension _isometric_shape_interpolation).
from os import PathLike
from typing import Any, Literal, Optional, Sequence, Tuple, TypedDict, Union

import numpy as np
import numpy.typing as npt

__version__: str
SOLVERS: Tuple[str, ...]
OPTION_NAMES: Tuple[str, ...]

_Vertices = npt.ArrayLike  # (n, 3) float64 or float32
_Faces = npt.ArrayLike  # (m, 3) integers
_Float3 = npt.NDArray[np.float64]

class Error(Exception): ...
class InvalidInput(Error, ValueError): ...
class NumericalFailure(Error, RuntimeError): ...

class Report(TypedDict):
    number_of_clamped_faces: int
    frame_solver_iterations: int
    frame_solver_used: Literal["cg", "direct"]
    frame_solver_choice: str
    used_direct_frame_solver_fallback: bool
    polish_iterations: int
    polish_factorizations: int
    polish_solver_choice: str
    polish_initial_energy: float
    polish_final_energy: float
    polish_energies: list[float]
    number_of_flipped_faces: int
    number_of_self_intersecting_face_pairs: Optional[int]
    placement_weights: list[list[float]]
    used_reduced_model: bool
    reduced_model_choice: str
    reduced_model_is_certified: bool
    reduced_model_estimated_deviation: float

class ReducedModelReport(TypedDict):
    number_of_samples: int
    sample_budget: int
    number_of_modes: int
    degrees: list[int]
    estimated_max_deviation: float
    reached_tolerance: bool
    memory_bytes: int
    seconds: float

class Distortion(TypedDict):
    edge_length_mean: float
    edge_length_rms: float
    edge_length_max: float
    dihedral_mean: float
    dihedral_max: float
    number_of_flipped_faces: int

class Interpolation:
    def __init__(
        self,
        F: _Faces,
        key_frames: Union[Sequence[_Vertices], npt.NDArray[Any]] = ...,
        number_of_vertices: Optional[int] = ...,
        *,
        time_curve: Literal["linear", "cubic"] = ...,
        in_plane_angle: Literal["consistent", "blended"] = ...,
        placement: Literal["align", "anchor"] = ...,
        refinement_iterations: int = ...,
        refinement_weight: float = ...,
        frame_solver: Literal["auto", "cg", "direct"] = ...,
        frame_solver_tolerance: float = ...,
        polish: bool = ...,
        polish_start: Literal["linear_in_between", "key_frame_0"] = ...,
        polish_iterations: int = ...,
        polish_tolerance: float = ...,
        bending_weight: float = ...,
        solver: Literal["ldlt", "sparselu", "cholmod"] = ...,
        count_self_intersections: bool = ...,
    ) -> None: ...
    def add_key_frame(self, V: _Vertices) -> None: ...
    def interpolate(self, t: float, *, out: Optional[_Float3] = ...) -> _Float3: ...
    def blend(self, weights: npt.ArrayLike, *, out: Optional[_Float3] = ...) -> _Float3: ...
    def blend_painted(self, W: npt.ArrayLike, *, out: Optional[_Float3] = ...) -> _Float3: ...
    def time_weights(self, t: float) -> npt.NDArray[np.float64]: ...
    def blended_coordinates(self, weights: npt.ArrayLike) -> npt.NDArray[np.float64]: ...
    def precompute_reduced_model(
        self,
        *,
        domain: Literal["time_curve", "convex_hull"] = ...,
        tolerance: float = ...,
        max_samples: int = ...,
        accept_uncertified: bool = ...,
    ) -> ReducedModelReport: ...
    def clear_reduced_model(self) -> None: ...
    @property
    def has_reduced_model(self) -> bool: ...
    @property
    def number_of_key_frames(self) -> int: ...
    @property
    def number_of_vertices(self) -> int: ...
    @property
    def number_of_faces(self) -> int: ...
    @property
    def number_of_edges(self) -> int: ...
    @property
    def number_of_connected_components(self) -> int: ...
    @property
    def edges(self) -> npt.NDArray[np.int64]: ...
    @property
    def report(self) -> Optional[Report]: ...
    @property
    def options(self) -> dict[str, Any]: ...

def interpolate_isometrically(
    V_source: _Vertices, V_target: _Vertices, F: _Faces, t: float, **options: Any
) -> _Float3: ...
def read_mesh(path: Union[str, PathLike[str]]) -> Tuple[_Float3, npt.NDArray[np.int64]]: ...
def write_mesh(path: Union[str, PathLike[str]], V: _Vertices, F: _Faces) -> None: ...
def measure_distortion(
    V: _Vertices,
    F: _Faces,
    *,
    target_coordinates: Optional[npt.ArrayLike] = ...,
    target_vertices: Optional[_Vertices] = ...,
) -> Distortion: ...
def isometry_invariant_coordinates(V: _Vertices, F: _Faces) -> npt.NDArray[np.float64]: ...
def count_self_intersecting_face_pairs(V: _Vertices, F: _Faces) -> int: ...
