// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_POSITION_POINT_MAP_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_POSITION_POINT_MAP_H

// A vertex point map of the reference mesh that reads the package's own positions (one column
// per vertex), so that CGAL functions run on an in-between without copying it into a mesh.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/assertions.h>
#include <boost/functional/hash.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// The column of every vertex descriptor (its position in the descriptors' order), looked up
/// in a hash map; for descriptors that convert to an index (those of `CGAL::Surface_mesh`) in
/// an array, which `self_intersections()`, reading a point per corner of every candidate pair,
/// finds twice as fast.
template <typename VertexDescriptor, bool = std::is_convertible<VertexDescriptor, std::size_t>::value>
class Vertex_columns
{
public:
  Vertex_columns() = default;
  explicit Vertex_columns(const std::vector<VertexDescriptor>& vertices)
    : m_columns(vertices.size())
  {
    for(std::size_t i = 0; i < vertices.size(); ++i) m_columns.emplace(vertices[i], i);
  }
  std::size_t operator()(VertexDescriptor v) const { return m_columns.at(v); }

private:
  std::unordered_map<VertexDescriptor, std::size_t, boost::hash<VertexDescriptor>> m_columns;
};

template <typename VertexDescriptor>
class Vertex_columns<VertexDescriptor, true>
{
public:
  Vertex_columns() = default;
  explicit Vertex_columns(const std::vector<VertexDescriptor>& vertices)
  {
    for(std::size_t i = 0; i < vertices.size(); ++i) {
      const std::size_t index = std::size_t(vertices[i]);
      if(index >= m_columns.size()) m_columns.resize(index + 1, 0);
      m_columns[index] = i;
    }
  }
  std::size_t operator()(VertexDescriptor v) const
  {
    CGAL_assertion(std::size_t(v) < m_columns.size());
    return m_columns[std::size_t(v)];
  }

private:
  std::vector<std::size_t> m_columns;
};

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
    const Eigen::Index i = Eigen::Index((*map.m_columns)(v));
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
