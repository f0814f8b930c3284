// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_MEASURE_DISTORTION_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_MEASURE_DISTORTION_H

/// \file measure_distortion.h
/// How far a shape is from target coordinates.

#include <CGAL/Isometric_shape_interpolation/Edge_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/compute_isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Quality_certificate.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationFunctions
/// How far a shape is from target coordinates, as `measure_distortion()` computes it: the
/// relative edge-length errors \f$|l_k - l^*_k| / l^*_k\f$ over all edges and the dihedral
/// errors \f$|\mathrm{wrap}(\theta_k - \theta^*_k)|\f$ (in radians) over interior edges, and
/// the faces on a fold (a dihedral error above 90 degrees).
struct Distortion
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
  /// Number of faces on a fold: faces with an interior edge whose dihedral error exceeds 90
  /// degrees, where the shape bends the other way or much further than the target says. It is
  /// `Report::number_of_flipped_faces` for any shape, e.g. the vertex interpolation of the
  /// key-frames against the blended coordinates (manual section \ref isi_usage_certificate).
  std::size_t number_of_flipped_faces = 0;
};

/// \ingroup PkgIsometricShapeInterpolationFunctions
///
/// Measures the edge-length and dihedral errors of the shape `tm` against the coordinates
/// read through `target` (typically the blended coordinates of an in-between, or a
/// key-frame's coordinates for an isometric morph; manual section \ref isi_limits).
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph`, `EdgeListGraph` and `VertexListGraph`
/// \tparam EdgeCoordinateMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `Edge_coordinates` as value type
/// \tparam NamedParameters a sequence of \ref isi_named_parameters "Named Parameters"
/// \param tm the shape to measure
/// \param target the target coordinates of the edges of `tm` (positive lengths)
/// \param np an optional sequence of \ref isi_named_parameters "Named Parameters": `vertex_point_map`,
///        `vertex_index_map` and `face_index_map`, as in `compute_isometry_invariant_coordinates()`
///
/// \throws Invalid_input if `tm` is not a manifold triangle mesh or is degenerate (see
///         `compute_isometry_invariant_coordinates()`), or a target length is not positive and finite
template <typename TriangleMesh, typename EdgeCoordinateMap,
          typename NamedParameters = parameters::Default_named_parameters>
Distortion measure_distortion(const TriangleMesh& tm, EdgeCoordinateMap target,
                              const NamedParameters& np = parameters::default_values())
{
  const internal::Mesh_with_coordinates<TriangleMesh> m = internal::compute_coordinate_arrays<EdgeCoordinateMap>(tm, np);
  const internal::Mesh_topology& topo = m.topology;
  const internal::Coordinate_arrays& x = m.coordinates;
  Distortion distortion;
  std::vector<double> target_dihedral_angles(x.dihedral_angles.size(), 0.);
  double sum2 = 0.;
  std::size_t k = 0, interior = 0;
  for(auto e : m.descriptors.edges) {
    const Edge_coordinates& t = get(target, e);
    if(!(t.length > 0.) || !std::isfinite(t.length) || !std::isfinite(t.dihedral_angle)) {
      std::ostringstream out;
      out << "invalid coordinates: edge " << k << " has a target length that is not positive and finite, or a non-finite angle";
      throw Invalid_input(out.str());
    }
    const double error = std::abs(x.lengths[k] - t.length) / t.length;
    distortion.edge_length_mean += error;
    sum2 += error * error;
    distortion.edge_length_max = (std::max)(distortion.edge_length_max, error);
    if(!topo.is_border_edge(k)) {
      target_dihedral_angles[k] = t.dihedral_angle;
      const double d = std::abs(internal::wrap_angle(x.dihedral_angles[k] - t.dihedral_angle));
      distortion.dihedral_mean += d;
      distortion.dihedral_max = (std::max)(distortion.dihedral_max, d);
      ++interior;
    }
    ++k;
  }
  if(k > 0) {
    distortion.edge_length_mean /= double(k);
    distortion.edge_length_rms = std::sqrt(sum2 / double(k));
  }
  if(interior > 0) distortion.dihedral_mean /= double(interior);
  distortion.number_of_flipped_faces = internal::count_flipped_faces(topo, x.dihedral_angles, target_dihedral_angles);
  return distortion;
}

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_MEASURE_DISTORTION_H
