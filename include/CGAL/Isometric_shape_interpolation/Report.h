// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_REPORT_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_REPORT_H

/// \file Report.h
/// What a reconstruction reports besides the shape.

#include <CGAL/Isometric_shape_interpolation/Options.h>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// What every reconstruction of `CGAL::Isometric_shape_interpolation` reports besides the shape.
struct Report
{
  /// Number of faces whose blended edge lengths violated the triangle inequality or were not
  /// positive (it happens under extrapolation); they were clamped, never turned into NaN.
  std::size_t number_of_clamped_faces = 0;
  /// Conjugate-gradient iterations of the frame solves, those of a solve given up for the
  /// direct one included (0 when only the direct solve ran).
  std::size_t frame_solver_iterations = 0;
  /// The frame solver that gave the frames: `Frame_solver::CONJUGATE_GRADIENT` or
  /// `Frame_solver::DIRECT` (with refinement iterations, that of the last frame solve).
  Frame_solver frame_solver_used = Frame_solver::CONJUGATE_GRADIENT;
  /// Why that solver ran, in words (for example the predicted iterations that made
  /// `Frame_solver::AUTOMATIC` switch to the direct solve).
  std::string frame_solver_choice;
  /// Whether the conjugate gradients did not converge and the direct frame solve was used.
  bool used_direct_frame_solver_fallback = false;
  /// Iterations of the nonlinear polish (0 when it is off).
  std::size_t polish_iterations = 0;
  /// Sparse factorizations the polish needed (one per iteration, more when a step was rejected).
  std::size_t polish_factorizations = 0;
  /// Which factorization the polish used and why, in words: "CHOLMOD's supernodal Cholesky"
  /// with the work CHOLMOD's symbolic analysis predicts, or "the solver traits" and why (the
  /// predicted work is below the threshold, the traits are not the default, or the build has no
  /// CHOLMOD). The rule is that of `Options::polish`. Empty when the polish is off.
  std::string polish_solver_choice;
  /// Polish energy of the shape the polish started from (0 when it is off).
  double polish_initial_energy = 0.;
  /// Polish energy after the polish (0 when it is off).
  double polish_final_energy = 0.;
  /// Polish energy after each accepted iteration (empty when the polish is off).
  std::vector<double> polish_energies;
  /// Number of faces on a fold of the in-between: faces with an interior edge where the
  /// in-between bends by more than 90 degrees away from the dihedral angle it was rebuilt from
  /// (the blended one), that is, turned against their neighbour relative to what the blend
  /// says. Parts that turn rigidly, however far, count nothing; a key-frame reproduced has
  /// none. Faces of zero area have no orientation and are not counted. Two passes over the
  /// faces and one over the edges; `measure_distortion()` counts it for any shape, e.g. vertex
  /// interpolation (manual section \ref isi_usage_certificate).
  std::size_t number_of_flipped_faces = 0;
  /// Number of pairs of faces of the in-between that intersect other than along their common
  /// edge or vertex, as `CGAL::Polygon_mesh_processing::self_intersections()` finds them (a
  /// face of zero area counts as a pair of the face with itself); see
  /// `count_self_intersecting_face_pairs()`. Counted only with
  /// `Options::count_self_intersections`, 0 otherwise.
  std::size_t number_of_self_intersecting_face_pairs = 0;
  /// The key-frame weights that placed each connected component (components in the order of
  /// their first face): the blend's weights in every row for a global blend, the area-weighted
  /// mean of the component's vertex weights for a painted one (manual section \ref isi_painted).
  std::vector<std::vector<double>> placement_weights;
  /// Whether the in-between came from the reduced model
  /// (`Isometric_shape_interpolation::precompute_reduced_model()`, manual section \ref isi_reduced).
  /// Its cost is that of expanding the positions: nothing is blended, solved or measured on the
  /// mesh, so the other counts of this report are 0 and the frame solver fields keep their defaults.
  bool used_reduced_model = false;
  /// With a reduced model: "the reduced model", or why the full solve ran instead (weights or a
  /// time outside what the model covers, a part of the model whose estimated deviation is above
  /// its tolerance, painted weights), or that an uncertified part was used because
  /// `Reduced_model_options::accept_uncertified` allows it. Empty without a reduced model.
  std::string reduced_model_choice;
  /// Whether the in-between came from a part of the reduced model whose estimated deviation is
  /// within the model's tolerance (`Reduced_model_options::tolerance`). Always true when
  /// `used_reduced_model` is, unless `Reduced_model_options::accept_uncertified` is set; false
  /// when the reduced model was not used.
  bool reduced_model_is_certified = false;
  /// The estimated deviation (a fraction of the bounding-box diagonal of key-frame 0) of the
  /// part of the reduced model that gave the in-between: that of its segment on the time curve,
  /// the model's over the convex hull; NaN if it has none or the model was not used.
  double reduced_model_estimated_deviation = std::numeric_limits<double>::quiet_NaN();
};

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_REPORT_H
