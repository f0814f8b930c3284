// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_MESH_ARRAYS_H
#define ISI_BENCHMARK_MESH_ARRAYS_H

// What the baselines need of a triangle mesh, read once through CGAL's BGL interface into index
// arrays: the corners of every face, the connected components (faces joined by an edge) with one
// anchor vertex each, and the isolated vertices; the positions of the vertices, the columns of
// a 3 x #V matrix, come from the programs' support library. Vertex i is the i-th vertex of
// `vertices(tm)`, face f the f-th face of `faces(tm)`. Independent of the library, so that the
// baselines are methods of their own.

#include <isi_support/positions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>
#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ISI_bench {

typedef Eigen::Vector3d Vector3;
typedef Eigen::Matrix3d Matrix3;
using isi_support::centroid;
using isi_support::Positions;
using isi_support::read_positions;
using isi_support::write_positions;

constexpr std::size_t NO_INDEX = (std::numeric_limits<std::size_t>::max)();

struct Mesh_arrays
{
  std::size_t number_of_vertices = 0;
  /// Per face: its corners source(h), source(next(h)), source(next(next(h))) for h = halfedge(f).
  std::vector<std::array<std::size_t, 3>> face_vertices;
  /// Per component (numbered in the order of their first face): its vertices in vertex order,
  /// and its anchor vertex, the first corner of its first face.
  std::vector<std::vector<std::size_t>> component_vertices;
  std::vector<std::size_t> component_anchor_vertex;
  /// Vertices in no face.
  std::vector<std::size_t> isolated_vertices;

  std::size_t number_of_faces() const { return face_vertices.size(); }
  std::size_t number_of_components() const { return component_vertices.size(); }
};

/// Position of every vertex of `tm` in `vertices(tm)`, through its vertex index map.
template <typename TriangleMesh>
std::vector<std::size_t> vertex_positions(const TriangleMesh& tm)
{
  const auto vimap = get(boost::vertex_index, tm);
  std::vector<std::size_t> position(static_cast<std::size_t>(num_vertices(tm)), NO_INDEX);
  std::size_t i = 0;
  for(auto v : vertices(tm)) position.at(get(vimap, v)) = i++;
  return position;
}

/// Reads the index arrays of `tm`, a triangle mesh with internal vertex and face indices
/// (e.g. `CGAL::Surface_mesh`).
template <typename TriangleMesh>
Mesh_arrays read_mesh_arrays(const TriangleMesh& tm)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const auto vimap = get(boost::vertex_index, tm);
  const auto fimap = get(boost::face_index, tm);
  const std::vector<std::size_t> vpos = vertex_positions(tm);
  std::vector<std::size_t> fpos(static_cast<std::size_t>(num_faces(tm)), NO_INDEX);
  std::vector<halfedge_descriptor> face_halfedge;
  for(auto f : faces(tm)) {
    fpos.at(get(fimap, f)) = face_halfedge.size();
    face_halfedge.push_back(halfedge(f, tm));
  }

  Mesh_arrays arrays;
  arrays.number_of_vertices = vpos.size();
  const std::size_t nf = face_halfedge.size();
  arrays.face_vertices.resize(nf);
  for(std::size_t f = 0; f < nf; ++f) {
    int c = 0;
    for(halfedge_descriptor h : halfedges_around_face(face_halfedge[f], tm)) {
      if(c == 3) throw std::invalid_argument("baseline: only triangle meshes are supported");
      arrays.face_vertices[f][c++] = vpos[get(vimap, source(h, tm))];
    }
    if(c != 3) throw std::invalid_argument("baseline: only triangle meshes are supported");
  }

  // Components: a breadth-first search across the edges, seeded at each face not reached yet.
  std::vector<std::size_t> face_component(nf, NO_INDEX), vertex_component(arrays.number_of_vertices, NO_INDEX);
  std::vector<std::size_t> queue;
  for(std::size_t seed = 0; seed < nf; ++seed) {
    if(face_component[seed] != NO_INDEX) continue;
    const std::size_t component = arrays.component_anchor_vertex.size();
    arrays.component_anchor_vertex.push_back(arrays.face_vertices[seed][0]);
    face_component[seed] = component;
    queue.assign(1, seed);
    while(!queue.empty()) {
      const std::size_t f = queue.back();
      queue.pop_back();
      for(halfedge_descriptor h : halfedges_around_face(face_halfedge[f], tm)) {
        const halfedge_descriptor o = opposite(h, tm);
        if(is_border(o, tm)) continue;
        const std::size_t g = fpos[get(fimap, face(o, tm))];
        if(face_component[g] == NO_INDEX) {
          face_component[g] = component;
          queue.push_back(g);
        }
      }
    }
  }
  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t v : arrays.face_vertices[f]) vertex_component[v] = face_component[f];
  arrays.component_vertices.resize(arrays.component_anchor_vertex.size());
  for(std::size_t v = 0; v < arrays.number_of_vertices; ++v) {
    if(vertex_component[v] == NO_INDEX) arrays.isolated_vertices.push_back(v);
    else arrays.component_vertices[vertex_component[v]].push_back(v);
  }
  return arrays;
}
} // namespace ISI_bench

#endif // ISI_BENCHMARK_MESH_ARRAYS_H
