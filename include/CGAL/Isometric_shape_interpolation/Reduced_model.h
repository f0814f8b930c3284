// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_REDUCED_MODEL_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_REDUCED_MODEL_H

/// \file Reduced_model.h
/// The settings and the report of the reduced model, the interactive mode of
/// `CGAL::Isometric_shape_interpolation` (manual section \ref isi_reduced).

#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// The blend weights a reduced model covers (manual section \ref isi_reduced).
enum class Reduced_domain {
  /// The weights of the time curve of the options, `time_weights(t)` for `t` in `[0, K-1]`:
  /// one interpolation per key-frame segment, for `interpolate()`, and for `blend()` with the
  /// weights of a point of a piecewise-linear time curve (two consecutive key-frames). Its
  /// sample count grows linearly with the number of key-frames (the default).
  TIME_CURVE,
  /// Every blend of the key-frames with non-negative weights (their convex hull), for `blend()`
  /// and `interpolate()`. For three and four key-frames: an interpolation over the weights of
  /// full in-betweens at the points of a lattice of the simplex (of order 4 within the default
  /// budget), then at points inside it, in batches that each measure the model before they join
  /// it. For five or more, where such an interpolation needs a number of samples that grows
  /// much faster than K: a reduced solve, the method's two linear systems solved in subspaces of
  /// the key-frames and `K(K-1)/2 + 16` full in-betweens (the midpoint of every pair and 16
  /// random weights; the frames' energy evaluated on about 150 edges, the vertex solve's targets
  /// on 45 faces), its deviation measured at `(K+1)/2` full in-betweens of other weights; an
  /// in-between then costs about a millisecond at 20k faces, 3 ms at 100k (manual section \ref
  /// isi_reduced). When `max_samples` is below `K(K-1)/2 + 16 + (K+1)/2` (the default budget
  /// holds it up to 23 key-frames), or the placement is `Placement::ANCHOR`, five or more
  /// key-frames get the interpolation instead. For two
  /// key-frames it is the time curve's model. Just outside the hull (a weight down to -0.01)
  /// the in-between is blended from the model's and the full solve's, so that it does not jump
  /// where the model ends.
  CONVEX_HULL
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// The settings of `CGAL::Isometric_shape_interpolation::precompute_reduced_model()`.
struct Reduced_model_options
{
  /// The weights the model covers; outside them the in-betweens are full solves.
  Reduced_domain domain = Reduced_domain::TIME_CURVE;
  /// The precomputation refines the interpolation until its estimated largest vertex deviation
  /// from the full in-between, as a fraction of the bounding-box diagonal of key-frame 0, is
  /// at most this, or the sample budget is spent. Positive. It also bounds the compression:
  /// at its samples the model deviates by at most a hundredth of it in rms vertex distance
  /// (manual section \ref isi_reduced, "Where it is exact").
  double tolerance = 1e-3;
  /// The most full in-betweens the precomputation computes (its cost; for the reduced solve of
  /// the convex hull, the full in-betweens it is built from and measured at, not counting the
  /// key-frames, which need no solve, nor the build, which cost about 23 and 36 more full
  /// in-betweens' time for eight and sixteen key-frames of 19 200 faces), or 0 (the default) for a
  /// budget that grows with the number of key-frames K: `max(27, 13 (K-1) + 1)`, about 13 per
  /// key-frame segment (92 for eight key-frames, 196 for sixteen), which keeps the
  /// precomputation, compression included, within the time of about 30 in-betweens for two or
  /// three key-frames and 13 per segment beyond. Otherwise at least the coarsest interpolation
  /// of the domain: `3K-2` samples for `Reduced_domain::TIME_CURVE` (degree 3 on every segment)
  /// and `K` for `Reduced_domain::CONVEX_HULL` of three or more key-frames. With 27, a segment of
  /// the time curve reaches degree 24 at most (25 samples).
  std::size_t max_samples = 0;
  /// Whether `blend()` and `interpolate()` use a part of the model (a segment of the time curve,
  /// or the convex hull) whose estimated deviation is above `tolerance`, or unknown, because the
  /// sample budget ran out first. By default they do not: there the in-between is a full solve
  /// and `Report::reduced_model_choice` says why, so that the interactive mode is never worse
  /// than the full solve without saying so. With this set, such in-betweens come from the model,
  /// and `Report::reduced_model_is_certified` is false for them.
  bool accept_uncertified = false;
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// What `CGAL::Isometric_shape_interpolation::precompute_reduced_model()` reports.
struct Reduced_model_report
{
  /// Full in-betweens computed (the samples of the interpolation, key-frames included).
  std::size_t number_of_samples = 0;
  /// The most samples the precomputation was allowed: `Reduced_model_options::max_samples`, or
  /// the budget it stands for when it is 0.
  std::size_t sample_budget = 0;
  /// Columns of the basis that expands the positions (at most the number of samples).
  std::size_t number_of_modes = 0;
  /// The polynomial degree of the interpolation of each piece: one per key-frame segment for
  /// `Reduced_domain::TIME_CURVE`, one for `Reduced_domain::CONVEX_HULL`.
  std::vector<unsigned int> degrees;
  /// The estimated largest vertex deviation from the full in-between, as a fraction of the
  /// bounding-box diagonal of key-frame 0. On a segment of the time curve: the deviation, at the
  /// samples of the finest level, of the interpolation of the level before it (which the finest
  /// level refines, so this overestimates its error where the interpolation converges); for a
  /// segment left at its first level, the size of its last two Chebyshev coefficients (an
  /// overestimate too). Over the convex hull: the largest deviation of the model at the last
  /// samples it took, measured before they joined it (the last batch inside the simplex, or the
  /// nodes of the finest lattice); a measurement at a few weights, not a bound. NaN for a convex
  /// hull left with the key-frames only (a budget of K samples). For the reduced solve: its
  /// largest deviation at `(K+1)/2` full in-betweens at random weights it was not built from
  /// (a measurement too).
  double estimated_max_deviation = 0.;
  /// Whether `estimated_max_deviation` is at most `Reduced_model_options::tolerance`; if not,
  /// the sample budget was spent first.
  bool reached_tolerance = false;
  /// Bytes of the model kept for the in-betweens (basis, mean shape, coefficients, key-frame
  /// residuals and the interpolation's operators).
  std::size_t memory_bytes = 0;
  /// Wall-clock seconds of the precomputation.
  double seconds = 0.;
  /// Whether the model is a reduced solve (the convex hull of five or more key-frames within
  /// the budget, manual section \ref isi_reduced) rather than an interpolation of full
  /// in-betweens; `degrees` is then empty.
  bool uses_reduced_solve = false;
};

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_REDUCED_MODEL_H
