// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COMPUTE_ISOMETRY_INVARIANT_COORDINATES_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COMPUTE_ISOMETRY_INVARIANT_COORDINATES_H

/// \file compute_isometry_invariant_coordinates.h
/// The coordinates of a mesh, written through an edge property map.

#include <CGAL/Isometric_shape_interpolation/Edge_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_io_bridge.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Validation.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// A mesh read into the package's arrays: its topology, its descriptors in iteration order and
/// its coordinates in the order of `edges(tm)`.
template <typename TriangleMesh>
struct Mesh_with_coordinates
{
  Mesh_topology topology;
  Mesh_descriptors<TriangleMesh> descriptors;
  Coordinate_arrays coordinates;
};

/// The connectivity and coordinates of `tm`, for a public function `f(tm, edge_map, np)`:
/// `EdgeCoordinateMap` is the type of its second argument, which a caller who forgot it would
/// fill with the named parameters (the error would then come from deep inside).
template <typename EdgeCoordinateMap, typename TriangleMesh, typename NamedParameters>
Mesh_with_coordinates<TriangleMesh> compute_coordinate_arrays(const TriangleMesh& tm, const NamedParameters& np)
{
  static_assert(!Is_named_parameters<EdgeCoordinateMap>::value,
                "the second argument is the edge property map of Edge_coordinates; the named parameters come third");
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  Mesh_with_coordinates<TriangleMesh> m;
  build_topology(tm, np, m.topology, m.descriptors);
  Positions P;
  read_positions(m.descriptors.vertices, vpm, P);
  check_geometry(m.topology, P, "mesh");
  compute_coordinates(m.topology, P, m.coordinates);
  return m;
}

} // namespace internal

/// \ingroup PkgIsometricShapeInterpolationFunctions
///
/// Computes the isometry-invariant intrinsic coordinates of every edge of `tm` (manual
/// section \ref isi_coordinates) and writes them through `ecm`.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph`, `EdgeListGraph` and `VertexListGraph`
/// \tparam EdgeCoordinateMap a model of `WritablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%edge_descriptor` as key type and `Edge_coordinates` as value type
/// \tparam NamedParameters a sequence of \ref isi_named_parameters "Named Parameters"
///
/// \param tm a triangle mesh, manifold, possibly with boundaries and several components
/// \param ecm the edge property map that receives the coordinates
/// \param np an optional sequence of \ref isi_named_parameters "Named Parameters" among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and a point as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_index_map}
///     \cgalParamDescription{a property map associating to each face of `tm` a unique index between `0` and `num_faces(tm) - 1`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%face_descriptor`
///                    as key type and `std::size_t` as value type}
///     \cgalParamDefault{an automatically indexed internal map}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input if `tm` is not a manifold triangle mesh, has a non-finite coordinate
///         or a face of zero area
template <typename TriangleMesh, typename EdgeCoordinateMap,
          typename NamedParameters = parameters::Default_named_parameters>
void compute_isometry_invariant_coordinates(const TriangleMesh& tm, EdgeCoordinateMap ecm,
                                            const NamedParameters& np = parameters::default_values())
{
  const internal::Mesh_with_coordinates<TriangleMesh> m = internal::compute_coordinate_arrays<EdgeCoordinateMap>(tm, np);
  internal::write_coordinates(m.coordinates, m.descriptors.edges, ecm);
}

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COMPUTE_ISOMETRY_INVARIANT_COORDINATES_H
