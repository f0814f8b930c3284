// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_MEASURE_INTERPOLATION_ERRORS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_MEASURE_INTERPOLATION_ERRORS_H

#include <CGAL/Isometric_shape_interpolation/Isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/compute_isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace CGAL {

/// \ingroup PkgIsometricShapeInterpolationRef
/// How far a shape is from target coordinates: the relative edge-length errors
/// \f$|l_k - l^*_k| / l^*_k\f$ over all edges and the dihedral errors
/// \f$|\mathrm{wrap}(\theta_k - \theta^*_k)|\f$ (in radians) over interior edges, as
/// `measure_interpolation_errors()` computes them.
struct Isometric_interpolation_errors
{
  /// Mean of the relative edge-length errors.
  double edge_length_mean = 0.;
  /// Root mean square of the relative edge-length errors.
  double edge_length_rms = 0.;
  /// Maximum of the relative edge-length errors.
  double edge_length_max = 0.;
  /// Mean of the dihedral errors, in radians.
  double dihedral_mean = 0.;
  /// Maximum of the dihedral errors, in radians.
  double dihedral_max = 0.;
};

/// \ingroup PkgIsometricShapeInterpolationRef
/// Measures the errors of coordinates `x` against `target` (both indexed alike).
inline Isometric_interpolation_errors
measure_interpolation_errors(const Isometry_invariant_coordinates& x, const Isometry_invariant_coordinates& target)
{
  namespace internal = Isometric_interpolation::internal;
  const std::size_t ne = x.number_of_edges();
  if(target.number_of_edges() != ne) {
    std::ostringstream out;
    out << "invalid coordinates: " << target.number_of_edges() << " target entries for " << ne << " edges";
    throw Isometric_shape_interpolation_error(out.str());
  }
  Isometric_interpolation_errors errors;
  double sum2 = 0.;
  std::size_t interior = 0;
  for(std::size_t k = 0; k < ne; ++k) {
    const double e = std::abs(x.lengths[k] - target.lengths[k]) / target.lengths[k];
    errors.edge_length_mean += e;
    sum2 += e * e;
    errors.edge_length_max = (std::max)(errors.edge_length_max, e);
    if(x.is_border[k]) continue;
    const double d = std::abs(internal::wrap_angle(x.dihedral_angles[k] - target.dihedral_angles[k]));
    errors.dihedral_mean += d;
    errors.dihedral_max = (std::max)(errors.dihedral_max, d);
    ++interior;
  }
  if(ne > 0) {
    errors.edge_length_mean /= double(ne);
    errors.edge_length_rms = std::sqrt(sum2 / double(ne));
  }
  if(interior > 0) errors.dihedral_mean /= double(interior);
  return errors;
}

/// \ingroup PkgIsometricShapeInterpolationRef
///
/// Measures the edge-length and dihedral errors of the shape `tm` against the coordinates
/// `target` (typically the blended coordinates of an in-between, or a key-frame's coordinates
/// for an isometric morph).
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
/// \param tm the shape to measure, a triangle mesh with the connectivity of the mesh `target` was computed on
/// \param target the target coordinates, indexed like `edges(tm)`
/// \param np an optional sequence of \ref bgl_namedparameters "Named Parameters" among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Isometric_shape_interpolation_error if `target` does not have one entry per edge or
///         `tm` is degenerate (see `compute_isometry_invariant_coordinates()`)
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Isometric_interpolation_errors
measure_interpolation_errors(const TriangleMesh& tm, const Isometry_invariant_coordinates& target,
                             const NamedParameters& np = parameters::default_values())
{
  return measure_interpolation_errors(compute_isometry_invariant_coordinates(tm, np), target);
}

} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_MEASURE_INTERPOLATION_ERRORS_H
