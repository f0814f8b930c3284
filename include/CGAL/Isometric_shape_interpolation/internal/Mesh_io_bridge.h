// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_MESH_IO_BRIDGE_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_MESH_IO_BRIDGE_H

// The only place where points and coordinates cross between CGAL property maps and the
// internal arrays.

#include <CGAL/Isometric_shape_interpolation/Edge_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Validation.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_weights.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>
#include <boost/property_map/property_map.hpp>

#include <iterator>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// Whether T is a sequence of named parameters, so that a public function can refuse one given
/// where a property map belongs with a message of its own instead of an error deep inside.
template <typename T>
struct Is_named_parameters : std::false_type {};
template <typename T, typename Tag, typename Base>
struct Is_named_parameters<CGAL::Named_function_parameters<T, Tag, Base>> : std::true_type {};

/// Reads the points of `vertex_order` through `vpm` into the columns of P.
template <typename VertexRange, typename VertexPointMap>
void read_positions(const VertexRange& vertex_order, VertexPointMap vpm, Positions& P)
{
  P.resize(3, static_cast<Eigen::Index>(vertex_order.size()));
  Eigen::Index i = 0;
  for(auto v : vertex_order) {
    const auto& p = get(vpm, v);
    P.col(i++) = Vector3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
}

/// Writes the columns of P through `vpm` for `vertex_order`.
template <typename VertexRange, typename VertexPointMap>
void write_positions(const Positions& P, const VertexRange& vertex_order, VertexPointMap vpm)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;
  Eigen::Index i = 0;
  for(auto v : vertex_order) {
    put(vpm, v, Point_3(P(0, i), P(1, i), P(2, i)));
    ++i;
  }
}

/// Writes the coordinates x (in the order of `edge_order`) through `ecm`.
template <typename EdgeRange, typename EdgeCoordinateMap>
void write_coordinates(const Coordinate_arrays& x, const EdgeRange& edge_order, EdgeCoordinateMap ecm)
{
  std::size_t k = 0;
  for(auto e : edge_order) {
    Edge_coordinates c;
    c.length = x.lengths[k];
    c.dihedral_angle = x.dihedral_angles[k];
    c.in_plane_angle = x.in_plane_angles[k];
    put(ecm, e, c);
    ++k;
  }
}

/// Reads the coordinates of the edges of `edge_order` through `ecm` into x.
template <typename EdgeRange, typename EdgeCoordinateMap>
void read_coordinates(const EdgeRange& edge_order, EdgeCoordinateMap ecm, Coordinate_arrays& x)
{
  x.resize(std::size_t(std::distance(edge_order.begin(), edge_order.end())));
  std::size_t k = 0;
  for(auto e : edge_order) {
    const Edge_coordinates& c = get(ecm, e);
    x.lengths[k] = c.length;
    x.dihedral_angles[k] = c.dihedral_angle;
    x.in_plane_angles[k] = c.in_plane_angle;
    ++k;
  }
}

/// Reads the painted weights of `vertex_order` through `vwm` (a range of weights per vertex)
/// into rows of K, refusing the first vertex whose weights are not K finite weights summing to one.
template <typename VertexRange, typename VertexWeightMap>
void read_vertex_weights(const VertexRange& vertex_order, VertexWeightMap vwm, std::size_t K, Vertex_weights& w)
{
  w.number_of_key_frames = K;
  w.values.clear();
  std::vector<double> row;
  std::size_t v = 0;
  for(auto vd : vertex_order) {
    row.clear();
    for(const auto& weight : get(vwm, vd)) row.push_back(static_cast<double>(weight));
    check_weight_row(row.data(), row.size(), K, painted_weights_of_vertex(v));
    w.values.insert(w.values.end(), row.begin(), row.end());
    ++v;
  }
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_MESH_IO_BRIDGE_H
