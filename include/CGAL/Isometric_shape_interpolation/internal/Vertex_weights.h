// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VERTEX_WEIGHTS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VERTEX_WEIGHTS_H

// Painted weights (manual section isi_painted) on index arrays: one row of K key-frame weights
// per vertex, and the two reductions the method needs of them, the weights of an edge and the
// weights of a connected component's placement.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>

#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// K weights per row, rows one after the other (row-major: a row is contiguous, as the blend
/// reads it).
struct Weight_rows
{
  std::size_t number_of_key_frames = 0;
  std::vector<double> values;

  std::size_t size() const { return number_of_key_frames == 0 ? 0 : values.size() / number_of_key_frames; }
  const double* row(std::size_t r) const { return values.data() + r * number_of_key_frames; }
  double* row(std::size_t r) { return values.data() + r * number_of_key_frames; }
  std::vector<double> row_vector(std::size_t r) const { return std::vector<double>(row(r), row(r) + number_of_key_frames); }
};

/// One row per vertex, in the engine's vertex order.
typedef Weight_rows Vertex_weights;

/// The weights of every edge: the mean of its two endpoints' rows. For equal rows the mean is
/// that row to the last bit (w + w and the halving are exact), which keeps a uniformly painted
/// blend identical to the global blend.
inline void edge_weights(const Mesh_topology& topo, const Vertex_weights& w, Weight_rows& edge_w)
{
  const std::size_t K = w.number_of_key_frames, ne = topo.number_of_edges();
  edge_w.number_of_key_frames = K;
  edge_w.values.resize(ne * K);
  for(std::size_t k = 0; k < ne; ++k) {
    const double* a = w.row(topo.edge_vertices[k][0]);
    const double* b = w.row(topo.edge_vertices[k][1]);
    double* e = edge_w.row(k);
    for(std::size_t i = 0; i < K; ++i) e[i] = 0.5 * (a[i] + b[i]);
  }
}

/// The area of every vertex of P: a third of the areas of its faces (0 for isolated vertices).
inline std::vector<double> vertex_areas(const Mesh_topology& topo, const Positions& P)
{
  std::vector<double> area(topo.number_of_vertices, 0.);
  for(const auto& fv : topo.face_vertices) {
    const double a = (P.col(fv[1]) - P.col(fv[0])).cross(P.col(fv[2]) - P.col(fv[0])).norm() / 6.;
    for(std::size_t v : fv) area[v] += a;
  }
  return area;
}

/// The weights of the rigid placement (manual section isi_painted): one row per connected
/// component, and one per isolated vertex (in the order of `Mesh_topology::isolated_vertices`).
struct Placement_weights
{
  Weight_rows components;
  Weight_rows isolated_vertices;
};

/// The placement of the global blend: `weights` everywhere.
inline void uniform_placement_weights(const Mesh_topology& topo, const std::vector<double>& weights,
                                      Placement_weights& pw)
{
  for(Weight_rows* rows : {&pw.components, &pw.isolated_vertices}) {
    rows->number_of_key_frames = weights.size();
    rows->values.clear();
  }
  for(std::size_t c = 0; c < topo.number_of_components; ++c)
    pw.components.values.insert(pw.components.values.end(), weights.begin(), weights.end());
  for(std::size_t j = 0; j < topo.isolated_vertices.size(); ++j)
    pw.isolated_vertices.values.insert(pw.isolated_vertices.values.end(), weights.begin(), weights.end());
}

/// The placement of a painted blend. A component is placed by the mean of its vertices' rows
/// weighted by `areas` (key-frame 0's vertex areas), so that a region counts by the surface it
/// covers, not by how finely it is meshed; a component whose rows are all equal gets that row
/// exactly (a weighted mean would round it), as in the global blend. An isolated vertex is its
/// own component: its row.
inline void painted_placement_weights(const Mesh_topology& topo, const Vertex_weights& w,
                                      const std::vector<double>& areas, Placement_weights& pw)
{
  const std::size_t K = w.number_of_key_frames;
  pw.components.number_of_key_frames = pw.isolated_vertices.number_of_key_frames = K;
  pw.components.values.assign(topo.number_of_components * K, 0.);
  for(std::size_t c = 0; c < topo.number_of_components; ++c) {
    const std::vector<std::size_t>& idx = topo.component_vertices[c];
    CGAL_assertion(!idx.empty());
    double* m = pw.components.row(c);
    const double* first = w.row(idx.front());
    bool is_uniform = true;
    for(std::size_t v : idx) is_uniform = is_uniform && std::equal(first, first + K, w.row(v));
    if(is_uniform) {
      std::copy(first, first + K, m);
      continue;
    }
    double total = 0.;
    for(std::size_t v : idx) {
      total += areas[v];
      for(std::size_t i = 0; i < K; ++i) m[i] += areas[v] * w.row(v)[i];
    }
    for(std::size_t i = 0; i < K; ++i) m[i] /= total;
  }
  pw.isolated_vertices.values.clear();
  for(std::size_t v : topo.isolated_vertices)
    pw.isolated_vertices.values.insert(pw.isolated_vertices.values.end(), w.row(v), w.row(v) + K);
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VERTEX_WEIGHTS_H
