// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_OPTIONS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_OPTIONS_H

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {

/// \ingroup PkgIsometricShapeInterpolationRef
/// How the in-plane angle \f$\varphi\f$ of a blend is obtained.
enum class In_plane_angle_mode {
  /// Recompute \f$\varphi\f$ from the blended edge lengths (the default). \f$\varphi\f$ is a
  /// function of the two triangles' shapes, so this keeps it consistent with the lengths.
  CONSISTENT,
  /// Blend \f$\varphi\f$ like the dihedral angle, unwrapped against the reference key-frame
  /// (the paper's formulation).
  BLENDED
};

/// \ingroup PkgIsometricShapeInterpolationRef
/// How the rigid motion of an in-between (its placement in space) is chosen.
enum class Placement_mode {
  /// Align the reconstructed shape to every key-frame (Kabsch, no scale) and blend the
  /// alignments with the blend weights (the default). Key-frames are reproduced exactly and the
  /// result does not depend on the choice of anchors.
  KEY_FRAME_ALIGNMENT,
  /// Fix the anchor face frame to the rotation blend of the key-frames' anchor frames and the
  /// anchor vertex to the blend of its key positions (the paper's formulation).
  ANCHOR
};

/// \ingroup PkgIsometricShapeInterpolationRef
/// The curve through the key-frames' coordinates that `interpolate()` follows.
enum class Time_curve {
  /// Piecewise linear: at \f$t\f$ only key-frames \f$\lfloor t \rfloor\f$ and
  /// \f$\lfloor t \rfloor + 1\f$ have a weight (the default).
  PIECEWISE_LINEAR,
  /// Uniform Catmull-Rom cubic: \f$C^1\f$ through the key-frames, the end tangents taken from
  /// the end segments. Outside \f$[0, K-1]\f$ it extrapolates linearly like `PIECEWISE_LINEAR`.
  CATMULL_ROM
};

/// \ingroup PkgIsometricShapeInterpolationRef
/// How the frame system (the first of the two least-squares solves) is solved.
enum class Frame_solver {
  /// Conjugate gradients preconditioned by the dual-graph Laplacian in the gauge of frames
  /// propagated along a spanning tree (the default): the only factorization is done once per
  /// connectivity. Falls back to `DIRECT` if it does not converge.
  CONJUGATE_GRADIENT,
  /// A sparse factorization of the frame system for every in-between (the paper's way); the
  /// symbolic analysis is reused where the solver traits allow it.
  DIRECT
};

/// \ingroup PkgIsometricShapeInterpolationRef
/// The options of `Isometric_shape_interpolation` and `interpolate_isometrically()`.
///
/// A plain aggregate, so that options can be set by name:
/// \code
/// CGAL::Isometric_shape_interpolation_options options;
/// options.placement = CGAL::Placement_mode::ANCHOR;
/// options.refinement_iterations = 4;
/// \endcode
struct Isometric_shape_interpolation_options
{
  /// How \f$\varphi\f$ is blended. Default: `In_plane_angle_mode::CONSISTENT`.
  In_plane_angle_mode in_plane_angle = In_plane_angle_mode::CONSISTENT;
  /// How in-betweens are placed in space. Default: `Placement_mode::KEY_FRAME_ALIGNMENT`.
  Placement_mode placement = Placement_mode::KEY_FRAME_ALIGNMENT;
  /// The curve `interpolate()` follows through the key-frames. Default: `Time_curve::PIECEWISE_LINEAR`.
  Time_curve time_curve = Time_curve::PIECEWISE_LINEAR;
  /// Number of linear refinement iterations after the first reconstruction: each re-solves the
  /// frames softly tied to the frames of the current shape, then the vertices. Default: 0.
  unsigned int refinement_iterations = 0;
  /// Weight of the soft tie of the refinement iterations; must be positive. Default: 1.
  double refinement_weight = 1.;
  /// Whether to polish the linear in-between by nonlinear least squares (Levenberg-Marquardt on
  /// the energy of Froehlich and Botsch 2011: squared relative edge-length errors plus
  /// `bending_weight` times area-weighted squared dihedral errors, against the blended
  /// coordinates). It brings the lengths close to their targets where the blended coordinates
  /// have no exact realisation, at the cost of a few sparse factorizations. Default: `false`.
  bool polish = false;
  /// Maximum number of polish iterations. Default: 10.
  unsigned int polish_iterations = 10;
  /// The polish stops when an iteration lowers the energy by less than this fraction. Default:
  /// 0.01 (from the linear in-between, two or three iterations reach it).
  double polish_tolerance = 1e-2;
  /// Weight of the bending term of the polish energy relative to the length term; smaller
  /// values favour lengths over bending. Default: 1e-3.
  double bending_weight = 1e-3;
  /// How the frame system is solved. Default: `Frame_solver::CONJUGATE_GRADIENT`.
  Frame_solver frame_solver = Frame_solver::CONJUGATE_GRADIENT;
  /// Stopping rule of `Frame_solver::CONJUGATE_GRADIENT`: the residual relative to the
  /// initial one. With the default, 1e-7, the positions measured within 1e-7 of the
  /// bounding-box diagonal of the direct solve (finger and 270-degree tube bend, the hardest
  /// cases tried); smaller values cost a few more iterations.
  double frame_solver_tolerance = 1e-7;
  /// Anchor faces, given by their position in `faces(tm)`: exactly one per connected component.
  /// Empty (the default) chooses, in each component, its first face in `faces(tm)`.
  /// The anchor vertex of a component is the source of `halfedge(f, tm)` of its anchor face `f`.
  std::vector<std::size_t> anchor_faces;
};

/// \ingroup PkgIsometricShapeInterpolationRef
/// The exception thrown on bad input: a mesh that is not a manifold triangle mesh, key-frames
/// that do not match, non-finite or degenerate geometry, bad weights or options.
/// `what()` names the problem and where it is (which face, vertex, key-frame or weight).
class Isometric_shape_interpolation_error : public std::invalid_argument
{
public:
  /// Creates the exception; `what()` returns `message`.
  explicit Isometric_shape_interpolation_error(const std::string& message)
    : std::invalid_argument(message)
  {}
};

} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_OPTIONS_H
