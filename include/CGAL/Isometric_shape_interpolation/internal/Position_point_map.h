// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_POSITION_POINT_MAP_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_POSITION_POINT_MAP_H

// A vertex point map of the reference mesh that reads the package's own positions (one column
// per vertex), so that CGAL functions run on an in-between without copying it into a mesh.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <boost/functional/hash.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// The column of every vertex descriptor (its position in the descriptors' order).
template <typename VertexDescriptor>
using Vertex_columns = std::unordered_map<VertexDescriptor, std::size_t, boost::hash<VertexDescriptor>>;

template <typename VertexDescriptor>
Vertex_columns<VertexDescriptor> vertex_columns(const std::vector<VertexDescriptor>& vertices)
{
  Vertex_columns<VertexDescriptor> columns(vertices.size());
  for(std::size_t i = 0; i < vertices.size(); ++i) columns.emplace(vertices[i], i);
  return columns;
}

/// A `ReadablePropertyMap` from the vertex descriptors to points of
/// `CGAL::Exact_predicates_inexact_constructions_kernel` read from the columns of `positions`.
/// Both arrays must outlive the map.
template <typename VertexDescriptor>
class Position_point_map
{
public:
  typedef VertexDescriptor key_type;
  typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;

  Position_point_map(const Positions& positions, const Vertex_columns<VertexDescriptor>& columns)
    : m_positions(&positions), m_columns(&columns)
  {}

  friend value_type get(const Position_point_map& map, key_type v)
  {
    const Eigen::Index i = Eigen::Index(map.m_columns->at(v));
    return value_type((*map.m_positions)(0, i), (*map.m_positions)(1, i), (*map.m_positions)(2, i));
  }

private:
  const Positions* m_positions;
  const Vertex_columns<VertexDescriptor>* m_columns;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_POSITION_POINT_MAP_H
