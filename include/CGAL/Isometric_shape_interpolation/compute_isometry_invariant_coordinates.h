// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COMPUTE_ISOMETRY_INVARIANT_COORDINATES_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COMPUTE_ISOMETRY_INVARIANT_COORDINATES_H

#include <CGAL/Isometric_shape_interpolation/Isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_io_bridge.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Validation.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {

/// \ingroup PkgIsometricShapeInterpolationRef
///
/// Computes the isometry-invariant intrinsic coordinates of `tm`.
///
/// \tparam TriangleMesh a model of `FaceListGraph` and `HalfedgeListGraph`
/// \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
///
/// \param tm a triangle mesh, manifold, possibly with boundaries and several components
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
/// \returns the coordinates, indexed like `edges(tm)`
///
/// \throws Isometric_shape_interpolation_error if `tm` is not a manifold triangle mesh, has a
///         non-finite coordinate or a face of zero area
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Isometry_invariant_coordinates
compute_isometry_invariant_coordinates(const TriangleMesh& tm,
                                       const NamedParameters& np = parameters::default_values())
{
  namespace internal = Isometric_interpolation::internal;
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                    get_const_property_map(vertex_point, tm));
  internal::Mesh_topology topo;
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex_order;
  internal::build_topology(tm, topo, vertex_order);
  internal::Positions P;
  internal::read_positions(vertex_order, vpm, P);
  internal::check_geometry(topo, P, "mesh");
  Isometry_invariant_coordinates x;
  internal::compute_coordinates(topo, P, x);
  return x;
}

} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COMPUTE_ISOMETRY_INVARIANT_COORDINATES_H
