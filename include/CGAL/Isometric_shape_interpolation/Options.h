// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_OPTIONS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_OPTIONS_H

/// \file Options.h
/// The package's own settings and their enumerations.

#include <CGAL/Isometric_shape_interpolation/Errors.h> // Invalid_input, which the settings' checks throw

#include <cstddef>
#include <string>

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// How the in-plane angle \f$\varphi\f$ of a blend is obtained (manual section \ref isi_blending).
enum class In_plane_angle {
  /// Recompute \f$\varphi\f$ from the blended edge lengths (the default). \f$\varphi\f$ is a
  /// function of the two triangles' shapes, so this keeps it consistent with the lengths.
  CONSISTENT,
  /// Blend \f$\varphi\f$ like the dihedral angle, unwrapped against the reference key-frame
  /// (the paper's formulation).
  BLENDED
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// How the rigid motion of an in-between (its placement in space) is chosen (manual section
/// \ref isi_placement).
enum class Placement {
  /// Align the reconstructed shape to every key-frame (Kabsch, no scale) and blend the
  /// alignments with the blend weights (the default). Key-frames are reproduced exactly and the
  /// result does not depend on the choice of anchors.
  KEY_FRAME_ALIGNMENT,
  /// Fix the anchor face frame to the rotation blend of the key-frames' anchor frames and the
  /// anchor vertex to the blend of its key positions (the paper's formulation).
  ANCHOR
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// The curve through the key-frames' coordinates that `Isometric_shape_interpolation::interpolate()`
/// follows (manual section \ref isi_multi_time).
enum class Time_curve {
  /// Piecewise linear: at \f$t\f$ only key-frames \f$\lfloor t \rfloor\f$ and
  /// \f$\lfloor t \rfloor + 1\f$ have a weight (the default).
  PIECEWISE_LINEAR,
  /// Uniform Catmull-Rom cubic: \f$C^1\f$ through the key-frames, the end tangents taken from
  /// the end segments. Outside \f$[0, K-1]\f$ it extrapolates linearly like `PIECEWISE_LINEAR`.
  CATMULL_ROM
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// How the frame system (the first of the two least-squares solves) is solved (manual section
/// \ref isi_frame_solve).
enum class Frame_solver {
  /// The cheaper of the two below for each in-between (the default): conjugate gradients while
  /// their observed rate of convergence predicts that they finish before a direct solve would,
  /// the direct solve otherwise, and outright on meshes so small that a direct solve costs less
  /// than a few iterations. The choice is a function of the input only (counts of operations,
  /// never timings), so results are reproducible; `Report` says which ran and why.
  AUTOMATIC,
  /// Conjugate gradients preconditioned by the dual-graph Laplacian in the gauge of frames
  /// propagated along a spanning tree: the only factorization is done once per connectivity.
  /// Fast when the key-frames are nearly isometric; slow when they are far from it. Falls back
  /// to `DIRECT` if it does not converge.
  CONJUGATE_GRADIENT,
  /// A sparse factorization of the frame system for every in-between (the paper's way); the
  /// symbolic analysis is reused where the solver traits allow it.
  DIRECT
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// Where the nonlinear polish starts (manual section \ref isi_polish).
enum class Polish_start {
  /// From the linear in-between (the default): the polish only corrects what the linear
  /// reconstruction could not realise.
  LINEAR_IN_BETWEEN,
  /// From the positions of key-frame 0, as nonlinear shape-space methods are usually run; the
  /// linear reconstruction is skipped. Slower and more prone to local minima; there for comparisons.
  KEY_FRAME_0
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// The settings of the package that %CGAL's named parameters do not cover (%CGAL 5.5's list of
/// named parameters cannot be extended outside %CGAL), given to
/// `CGAL::Isometric_shape_interpolation` and `interpolate_isometrically()`.
///
/// A plain aggregate, so that settings are set by name:
/// \code
/// CGAL::Isometric_interpolation::Options options;
/// options.placement = CGAL::Isometric_interpolation::Placement::ANCHOR;
/// options.refinement_iterations = 4;
/// \endcode
struct Options
{
  /// How \f$\varphi\f$ is blended. Default: `In_plane_angle::CONSISTENT`.
  In_plane_angle in_plane_angle = In_plane_angle::CONSISTENT;
  /// How in-betweens are placed in space. Default: `Placement::KEY_FRAME_ALIGNMENT`.
  Placement placement = Placement::KEY_FRAME_ALIGNMENT;
  /// The curve `interpolate()` follows through the key-frames. Default: `Time_curve::PIECEWISE_LINEAR`.
  Time_curve time_curve = Time_curve::PIECEWISE_LINEAR;
  /// Number of linear refinement iterations after the first reconstruction: each re-solves the
  /// frames softly tied to the best-fit rotations of the current faces, then the vertices
  /// (manual section \ref isi_refinement). Default: 0.
  unsigned int refinement_iterations = 0;
  /// Weight of the soft tie of the refinement iterations; must be positive. Default: 1.
  double refinement_weight = 1.;
  /// Whether to polish the linear in-between by nonlinear least squares (Levenberg-Marquardt on
  /// the energy of Froehlich and Botsch 2011: squared relative edge-length errors plus
  /// `bending_weight` times area-weighted squared dihedral errors, against the blended
  /// coordinates; manual section \ref isi_polish). It brings the lengths close to their targets
  /// where the blended coordinates have no exact realisation, at the cost of a few sparse
  /// factorizations. These factorizations use the solver traits of the class, except with the
  /// default traits in a build that links
  /// `Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD`: there CHOLMOD's
  /// supernodal Cholesky factors every polish system for which CHOLMOD's symbolic analysis
  /// predicts at least 2e7 multiply-adds (from about a thousand faces on), and
  /// `Report::polish_solver_choice` says so. CHOLMOD then runs on the OpenMP and BLAS threads
  /// of the process, which the package does not change (manual section \ref isi_polish,
  /// "Threads"). Default: `false`.
  bool polish = false;
  /// Where the polish starts. Default: `Polish_start::LINEAR_IN_BETWEEN`.
  Polish_start polish_start = Polish_start::LINEAR_IN_BETWEEN;
  /// Maximum number of polish iterations. Default: 10.
  unsigned int polish_iterations = 10;
  /// The polish stops when an iteration lowers the energy by less than this fraction. Default: 0.01.
  double polish_tolerance = 1e-2;
  /// Weight of the bending term of the polish energy relative to the length term; smaller
  /// values favour lengths over bending. Default: 1e-3.
  double bending_weight = 1e-3;
  /// How the frame system is solved. Default: `Frame_solver::AUTOMATIC`.
  Frame_solver frame_solver = Frame_solver::AUTOMATIC;
  /// Stopping rule of the conjugate gradients: the residual relative to the initial one; must
  /// be in (0, 1). Smaller values cost a few more iterations. What the default gives in
  /// positions is measured in the manual's section \ref isi_frame_solve. Default: 1e-10.
  double frame_solver_tolerance = 1e-10;
  /// Whether every reconstruction counts the pairs of faces of the in-between that intersect
  /// (`Report::number_of_self_intersecting_face_pairs`, by
  /// `CGAL::Polygon_mesh_processing::self_intersections()` on the in-between's positions on the
  /// reference mesh). It costs a box intersection of the faces and exact triangle tests, about
  /// half of an in-between on large meshes (manual section \ref isi_usage_certificate).
  /// Default: `false`.
  bool count_self_intersections = false;
};

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_OPTIONS_H
