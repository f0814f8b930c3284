// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_SUPPORT_POSITIONS_H
#define ISI_SUPPORT_POSITIONS_H

// The vertex positions of a mesh as the programs compare them: the columns of a 3 x #V matrix,
// column i the i-th vertex of `vertices(tm)`. Built on CGAL's BGL interface and Eigen only, not
// on the package's internals: the programs judge the library, and the benchmarks' baselines must
// stay methods of their own.

#include <CGAL/Bbox_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace isi_support {

/// Positions of all vertices, one column per vertex (3 x #V).
typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Positions;

/// The points of `tm` through `vpm`, in the order of `vertices(tm)`.
template <typename TriangleMesh, typename VertexPointMap>
Positions read_positions(const TriangleMesh& tm, VertexPointMap vpm)
{
  Positions P(3, Eigen::Index(num_vertices(tm)));
  Eigen::Index i = 0;
  for(auto v : vertices(tm)) {
    const auto& p = get(vpm, v);
    P.col(i++) = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  return P;
}

template <typename TriangleMesh>
Positions read_positions(const TriangleMesh& tm)
{
  return read_positions(tm, get(CGAL::vertex_point, tm));
}

/// Puts the columns of P as the points of `tm` through `vpm`, in the order of `vertices(tm)`.
template <typename TriangleMesh, typename VertexPointMap>
void write_positions(const Eigen::Ref<const Positions>& P, const TriangleMesh& tm, VertexPointMap vpm)
{
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;
  if(P.cols() != Eigen::Index(num_vertices(tm))) throw std::invalid_argument("write_positions: one column per vertex expected");
  Eigen::Index i = 0;
  for(auto v : vertices(tm)) {
    put(vpm, v, Point_3(P(0, i), P(1, i), P(2, i)));
    ++i;
  }
}

template <typename TriangleMesh>
void write_positions(const Eigen::Ref<const Positions>& P, TriangleMesh& tm)
{
  write_positions(P, tm, get(CGAL::vertex_point, tm));
}

/// The length of the diagonal of `box`: the scale of the programs' relative distances. 1 for an
/// empty or flat-to-a-point box, so that a distance over it stays a finite number.
inline double bounding_box_diagonal(const CGAL::Bbox_3& box)
{
  if(!(box.xmin() <= box.xmax())) return 1.; // no point in it
  const double dx = box.xmax() - box.xmin(), dy = box.ymax() - box.ymin(), dz = box.zmax() - box.zmin();
  const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  return d > 0. ? d : 1.;
}

/// The same for the points of a polygon mesh.
template <typename PolygonMesh,
          typename = std::enable_if_t<!std::is_base_of<Eigen::EigenBase<PolygonMesh>, PolygonMesh>::value>>
double bounding_box_diagonal(const PolygonMesh& pm)
{
  return bounding_box_diagonal(CGAL::Polygon_mesh_processing::bbox(pm));
}

/// The same for the columns of P.
inline double bounding_box_diagonal(const Eigen::Ref<const Positions>& P)
{
  if(P.cols() == 0) return bounding_box_diagonal(CGAL::Bbox_3());
  const Eigen::Vector3d lo = P.rowwise().minCoeff(), hi = P.rowwise().maxCoeff();
  return bounding_box_diagonal(CGAL::Bbox_3(lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]));
}

/// The centroid of the columns `idx` of P (the origin for no index).
inline Eigen::Vector3d centroid(const Eigen::Ref<const Positions>& P, const std::vector<std::size_t>& idx)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(std::size_t v : idx) c += P.col(Eigen::Index(v));
  return idx.empty() ? c : Eigen::Vector3d(c / double(idx.size()));
}

/// The centroid of all columns of P (the origin for none).
inline Eigen::Vector3d centroid(const Eigen::Ref<const Positions>& P)
{
  return P.cols() == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(P.rowwise().mean());
}

/// Vertex LERP, the baseline every program compares the method with: vertex v of `out` is
/// sum_i w_i keys[i].col(v), where `weights_of_vertex(v)` (v an `Eigen::Index`) gives the weights
/// w of vertex v, one per key-frame: the same vector everywhere for a global blend, a painted one
/// per vertex otherwise.
template <typename VertexWeights>
void vertex_lerp(const std::vector<Positions>& keys, const VertexWeights& weights_of_vertex, Positions& out)
{
  if(keys.empty()) throw std::invalid_argument("vertex LERP: no key-frame");
  const Eigen::Index n = keys.front().cols();
  out.resize(3, n);
  for(Eigen::Index v = 0; v < n; ++v) {
    const std::vector<double>& w = weights_of_vertex(v);
    if(w.size() != keys.size()) throw std::invalid_argument("vertex LERP: wrong number of weights");
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < keys.size(); ++i)
      if(w[i] != 0.) p += w[i] * keys[i].col(v);
    out.col(v) = p;
  }
}

/// Vertex LERP of the global blend weights `w`.
inline void vertex_lerp(const std::vector<Positions>& keys, const std::vector<double>& w, Positions& out)
{
  vertex_lerp(keys, [&w](Eigen::Index) -> const std::vector<double>& { return w; }, out);
}

} // namespace isi_support

#endif // ISI_SUPPORT_POSITIONS_H
