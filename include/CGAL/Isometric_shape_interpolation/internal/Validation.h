// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VALIDATION_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VALIDATION_H

// Checks of user input at the boundary of the library. Everything past these checks may
// assume finite coordinates, non-degenerate key-frame faces and well-formed weights.

#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// A face whose area is below this fraction of the square of its longest edge is degenerate:
/// rounding alone gives ~1e-16 on collinear points, while a usable sliver is far above it.
constexpr double DEGENERATE_FACE_TOLERANCE = 1e-14;

/// Throws unless every coordinate is finite and every face has a non-zero area.
/// `what` names the shape in the message, e.g. "key-frame 2".
inline void check_geometry(const Mesh_topology& topo, const Positions& P, const std::string& what)
{
  for(Eigen::Index v = 0; v < P.cols(); ++v)
    if(!P.col(v).allFinite()) {
      std::ostringstream out;
      out << what << ": vertex " << v << " has a non-finite coordinate (" << P(0, v) << ", "
          << P(1, v) << ", " << P(2, v) << ")";
      throw Invalid_input(out.str());
    }
  for(std::size_t f = 0; f < topo.number_of_faces(); ++f) {
    const auto& fv = topo.face_vertices[f];
    const Vector3 e0 = P.col(fv[1]) - P.col(fv[0]);
    const Vector3 e1 = P.col(fv[2]) - P.col(fv[1]);
    const Vector3 e2 = P.col(fv[0]) - P.col(fv[2]);
    const double longest2 = (std::max)({e0.squaredNorm(), e1.squaredNorm(), e2.squaredNorm()});
    const double twice_area = e0.cross(-e2).norm();
    if(!(twice_area > DEGENERATE_FACE_TOLERANCE * longest2)) {
      std::ostringstream out;
      out << what << ": face " << f << " (vertices " << fv[0] << ", " << fv[1] << ", " << fv[2]
          << ") has zero area (degenerate or collinear)";
      throw Invalid_input(out.str());
    }
  }
}

/// The shortest decimal that reads back as x: 0.9 rather than 0.90000000000000002, and
/// 0.99999999 rather than a rounded 1 that would contradict the message it is in.
inline std::string shortest_decimal(double x)
{
  std::string text;
  for(int digits = 1; digits <= 17; ++digits) {
    std::ostringstream out;
    out.precision(digits);
    out << x;
    text = out.str();
    if(std::strtod(text.c_str(), nullptr) == x) break;
  }
  return text;
}

/// Throws unless the `n` weights at `weights` are one finite weight per key-frame summing to
/// one; `what` starts the message ("invalid weights: ", or one that names a vertex).
inline void check_weight_row(const double* weights, std::size_t n, std::size_t number_of_key_frames,
                             const std::string& what)
{
  if(number_of_key_frames == 0)
    throw Invalid_input("no key-frame has been added");
  if(n == 0)
    throw Invalid_input(what + "none given");
  if(n != number_of_key_frames) {
    std::ostringstream out;
    out << what << n << " weights for " << number_of_key_frames << " key-frames";
    throw Invalid_input(out.str());
  }
  double sum = 0.;
  double magnitude = 0.;
  for(std::size_t i = 0; i < n; ++i) {
    if(!std::isfinite(weights[i])) {
      std::ostringstream out;
      out << what << "weight " << i << " is not finite (" << weights[i] << ")";
      throw Invalid_input(out.str());
    }
    sum += weights[i];
    magnitude += std::abs(weights[i]);
  }
  // An affine combination: the blend of angles and the placement are only defined for weights
  // summing to one (negative weights extrapolate).
  if(std::abs(sum - 1.) > 1e-9 * (std::max)(1., magnitude)) {
    std::ostringstream out;
    out << what << "they sum to " << shortest_decimal(sum) << ", not to 1";
    throw Invalid_input(out.str());
  }
}

/// Throws unless `weights` has one finite weight per key-frame and sums to one.
inline void check_weights(const std::vector<double>& weights, std::size_t number_of_key_frames)
{
  check_weight_row(weights.data(), weights.size(), number_of_key_frames, "invalid weights: ");
}

/// The message prefix of painted weights that names vertex v (its position in the vertex order).
inline std::string painted_weights_of_vertex(std::size_t v)
{
  return "invalid painted weights: vertex " + std::to_string(v) + ": ";
}

/// Throws unless the time parameter is finite.
inline void check_time(double t)
{
  if(!std::isfinite(t)) {
    std::ostringstream out;
    out << "invalid time parameter: " << t << " is not finite";
    throw Invalid_input(out.str());
  }
}

/// Throws on options that have no meaning.
inline void check_options(const Options& options)
{
  if(!(options.refinement_weight > 0.) || !std::isfinite(options.refinement_weight)) {
    std::ostringstream out;
    out << "invalid options: refinement_weight must be positive and finite, not " << options.refinement_weight;
    throw Invalid_input(out.str());
  }
  if(!(options.bending_weight >= 0.) || !std::isfinite(options.bending_weight)) {
    std::ostringstream out;
    out << "invalid options: bending_weight must be non-negative and finite, not " << options.bending_weight;
    throw Invalid_input(out.str());
  }
  if(!(options.polish_tolerance >= 0.) || !std::isfinite(options.polish_tolerance)) {
    std::ostringstream out;
    out << "invalid options: polish_tolerance must be non-negative and finite, not " << options.polish_tolerance;
    throw Invalid_input(out.str());
  }
  if(!(options.frame_solver_tolerance > 0.) || !(options.frame_solver_tolerance < 1.)) {
    std::ostringstream out;
    out << "invalid options: frame_solver_tolerance must be in (0, 1), not " << options.frame_solver_tolerance;
    throw Invalid_input(out.str());
  }
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VALIDATION_H
