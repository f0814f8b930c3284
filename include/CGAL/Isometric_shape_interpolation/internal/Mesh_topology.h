// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_MESH_TOPOLOGY_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_MESH_TOPOLOGY_H

// The connectivity of the key-frames as flat index arrays, read once from the BGL interface.
// Every later stage works on these arrays only, so the algorithms are independent of the mesh
// data structure and cost no descriptor look-ups per in-between.

#include <CGAL/Isometric_shape_interpolation/Options.h>

#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

constexpr std::size_t NONE = (std::numeric_limits<std::size_t>::max)();

struct Mesh_topology
{
  std::size_t number_of_vertices = 0;

  // Per face f: its corners p0 = source(halfedge(f)), p1, p2, and the edge of each local
  // halfedge c (from corner c to corner c + 1).
  std::vector<std::array<std::size_t, 3>> face_vertices;
  std::vector<std::array<std::size_t, 3>> face_edges;
  std::vector<unsigned char> face_degree; // number of interior edges of the face

  // Per edge k: the halfedge h = i -> j lies in face `left` at local index `left_corner`;
  // its opposite lies in `right` at `right_corner`. Boundary edges have right == NONE and
  // h chosen as the non-border halfedge, so `left` always exists.
  std::vector<std::array<std::size_t, 2>> edge_vertices;
  std::vector<std::size_t> edge_left, edge_right;
  std::vector<unsigned char> edge_left_corner, edge_right_corner;

  // Connected components (of faces joined by interior edges).
  std::size_t number_of_components = 0;
  std::vector<std::size_t> face_component;   // per face
  std::vector<std::size_t> vertex_component; // per vertex, NONE for isolated vertices
  std::vector<std::vector<std::size_t>> component_vertices;
  std::vector<std::size_t> component_anchor_face, component_anchor_vertex;
  std::vector<std::size_t> isolated_vertices;

  std::size_t number_of_faces() const { return face_vertices.size(); }
  std::size_t number_of_edges() const { return edge_vertices.size(); }
  bool is_border_edge(std::size_t k) const { return edge_right[k] == NONE; }
};

inline Invalid_input topology_error(const std::string& what)
{
  return Invalid_input("invalid mesh: " + what);
}

/// Position of every descriptor of `range` in the iteration order of `range`, looked up
/// through an index map (so it works for meshes with and without internal indices).
template <typename Range, typename IndexMap>
std::vector<std::size_t> iteration_positions(const Range& range, IndexMap index_map, std::size_t n)
{
  std::vector<std::size_t> position(n, NONE);
  std::size_t i = 0;
  for(auto d : range) position[get(index_map, d)] = i++;
  return position;
}

/// The descriptors of a mesh in iteration order: index i of every array of Mesh_topology means
/// the i-th vertex, edge or face of `vertices(tm)`, `edges(tm)`, `faces(tm)`.
template <typename TriangleMesh>
struct Mesh_descriptors
{
  typedef boost::graph_traits<TriangleMesh> GT;
  std::vector<typename GT::vertex_descriptor> vertices;
  std::vector<typename GT::edge_descriptor> edges;
  std::vector<typename GT::face_descriptor> faces;
};

/// The index maps of a mesh and the positions of its vertices and faces in iteration order,
/// through which the connectivity is read.
template <typename TriangleMesh, typename NamedParameters>
struct Mesh_indices
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  Mesh_indices(const TriangleMesh& tm, const NamedParameters& np)
    : tm(tm),
      vimap(CGAL::get_initialized_vertex_index_map(tm, np)),
      fimap(CGAL::get_initialized_face_index_map(tm, np)),
      // Not get_initialized_edge_index_map(): on a Polyhedron_3 without ids it needs halfedge ids.
      eimap(get(CGAL::dynamic_edge_property_t<std::size_t>(), tm))
  {
    std::size_t i = 0;
    for(auto e : edges(tm)) put(eimap, e, i++);
    vpos = iteration_positions(vertices(tm), vimap, static_cast<std::size_t>(num_vertices(tm)));
    fpos = iteration_positions(faces(tm), fimap, static_cast<std::size_t>(num_faces(tm)));
  }

  std::size_t target_vertex(halfedge_descriptor h) const { return vpos[get(vimap, target(h, tm))]; }
  std::size_t vertex(typename GT::vertex_descriptor v) const { return vpos[get(vimap, v)]; }
  std::size_t face(typename GT::face_descriptor f) const { return fpos[get(fimap, f)]; }
  std::size_t edge(typename GT::edge_descriptor e) const { return get(eimap, e); }

  const TriangleMesh& tm;
  decltype(CGAL::get_initialized_vertex_index_map(std::declval<const TriangleMesh&>(),
                                                  std::declval<const NamedParameters&>())) vimap;
  decltype(CGAL::get_initialized_face_index_map(std::declval<const TriangleMesh&>(),
                                                std::declval<const NamedParameters&>())) fimap;
  decltype(get(CGAL::dynamic_edge_property_t<std::size_t>(), std::declval<const TriangleMesh&>())) eimap;
  std::vector<std::size_t> vpos, fpos;
};

/// The corners and edges of every face, after checking that it is a triangle.
template <typename TriangleMesh, typename Indices>
void read_faces(const TriangleMesh& tm, const Indices& index, Mesh_topology& topo)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const std::size_t nf = static_cast<std::size_t>(num_faces(tm));
  topo.face_vertices.resize(nf);
  topo.face_edges.resize(nf);
  std::size_t f_index = 0;
  for(auto f : faces(tm)) {
    const halfedge_descriptor h0 = halfedge(f, tm);
    std::size_t degree = 0;
    for(halfedge_descriptor h : halfedges_around_face(h0, tm)) { (void)h; ++degree; }
    if(degree != 3) {
      std::ostringstream out;
      out << "face " << f_index << " has " << degree
          << " vertices; only triangle meshes are supported (triangulate first, e.g. with "
             "CGAL::Polygon_mesh_processing::triangulate_faces())";
      throw topology_error(out.str());
    }
    halfedge_descriptor h = h0;
    for(int c = 0; c < 3; ++c, h = next(h, tm)) {
      topo.face_vertices[f_index][c] = index.target_vertex(prev(h, tm)); // source(h)
      topo.face_edges[f_index][c] = index.edge(edge(h, tm));
    }
    ++f_index;
  }
}

/// The endpoints, faces and corners of every edge, and the number of interior edges of every
/// face, after checking that every edge has a face.
template <typename TriangleMesh, typename Indices>
void read_edges(const TriangleMesh& tm, const Indices& index, Mesh_topology& topo)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const std::size_t ne = static_cast<std::size_t>(num_edges(tm));
  topo.face_degree.assign(topo.number_of_faces(), 0);
  topo.edge_vertices.resize(ne);
  topo.edge_left.assign(ne, NONE);
  topo.edge_right.assign(ne, NONE);
  topo.edge_left_corner.assign(ne, 0);
  topo.edge_right_corner.assign(ne, 0);
  auto corner_of = [&](halfedge_descriptor h) {
    const halfedge_descriptor h0 = halfedge(face(h, tm), tm);
    return h == h0 ? 0 : (h == next(h0, tm) ? 1 : 2);
  };
  std::size_t k = 0;
  for(auto e : edges(tm)) {
    halfedge_descriptor h = halfedge(e, tm);
    if(is_border(h, tm)) h = opposite(h, tm);
    if(is_border(h, tm))
      throw topology_error("an edge has no incident face (an isolated edge)");
    const halfedge_descriptor ho = opposite(h, tm);
    topo.edge_vertices[k] = {index.target_vertex(ho), index.target_vertex(h)};
    topo.edge_left[k] = index.face(face(h, tm));
    topo.edge_left_corner[k] = static_cast<unsigned char>(corner_of(h));
    if(!is_border(ho, tm)) {
      topo.edge_right[k] = index.face(face(ho, tm));
      topo.edge_right_corner[k] = static_cast<unsigned char>(corner_of(ho));
      ++topo.face_degree[topo.edge_left[k]];
      ++topo.face_degree[topo.edge_right[k]];
    }
    ++k;
  }
}

/// Throws on the first non-manifold vertex. The halfedges around a vertex must form a single
/// cycle; in a halfedge data structure a non-manifold vertex shows up as more incoming
/// halfedges than one cycle has.
template <typename TriangleMesh, typename Indices>
void check_manifold_vertices(const TriangleMesh& tm, const Indices& index)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  std::vector<std::size_t> incoming(static_cast<std::size_t>(num_vertices(tm)), 0);
  for(halfedge_descriptor h : halfedges(tm)) ++incoming[index.target_vertex(h)];
  std::size_t v_index = 0;
  for(auto v : vertices(tm)) {
    const halfedge_descriptor hv = halfedge(v, tm);
    if(hv != GT::null_halfedge()) {
      std::size_t cycle = 0;
      for(halfedge_descriptor h : halfedges_around_target(hv, tm)) { (void)h; ++cycle; }
      if(cycle != incoming[index.vertex(v)]) {
        std::ostringstream out;
        out << "vertex " << v_index << " is non-manifold (its faces form more than one fan)";
        throw topology_error(out.str());
      }
    }
    ++v_index;
  }
}

/// Reads the connectivity of `tm`, validates it (triangles only, manifold vertices, at least
/// one face) and fills the index arrays and the descriptors in iteration order. The vertex and
/// face index maps come from `np` (`vertex_index_map`, `face_index_map`) or the mesh.
template <typename TriangleMesh, typename NamedParameters>
void build_topology(const TriangleMesh& tm, const NamedParameters& np, Mesh_topology& topo,
                    Mesh_descriptors<TriangleMesh>& descriptors)
{
  if(num_faces(tm) == 0) throw topology_error("it has no faces");
  const Mesh_indices<TriangleMesh, NamedParameters> index(tm, np);
  descriptors.vertices.assign(vertices(tm).begin(), vertices(tm).end());
  descriptors.edges.assign(edges(tm).begin(), edges(tm).end());
  descriptors.faces.assign(faces(tm).begin(), faces(tm).end());
  topo = Mesh_topology();
  topo.number_of_vertices = static_cast<std::size_t>(num_vertices(tm));
  read_faces(tm, index, topo);
  read_edges(tm, index, topo);
  check_manifold_vertices(tm, index);
}

/// Finds the connected components and their anchors. `anchor_faces` is empty (first face of
/// each component) or holds exactly one face per component.
inline void find_components(Mesh_topology& topo, const std::vector<std::size_t>& anchor_faces)
{
  const std::size_t nf = topo.number_of_faces();
  std::vector<std::size_t> parent(nf);
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t f) {
    while(parent[f] != f) f = parent[f] = parent[parent[f]];
    return f;
  };
  for(std::size_t k = 0; k < topo.number_of_edges(); ++k)
    if(!topo.is_border_edge(k)) {
      const std::size_t a = find(topo.edge_left[k]), b = find(topo.edge_right[k]);
      if(a != b) parent[(std::max)(a, b)] = (std::min)(a, b);
    }

  // Components numbered in the order of their first face.
  std::vector<std::size_t> root_component(nf, NONE);
  topo.face_component.assign(nf, NONE);
  topo.component_anchor_face.clear();
  for(std::size_t f = 0; f < nf; ++f) {
    const std::size_t r = find(f);
    if(root_component[r] == NONE) {
      root_component[r] = topo.component_anchor_face.size();
      topo.component_anchor_face.push_back(f);
    }
    topo.face_component[f] = root_component[r];
  }
  topo.number_of_components = topo.component_anchor_face.size();

  if(!anchor_faces.empty()) {
    if(anchor_faces.size() != topo.number_of_components) {
      std::ostringstream out;
      out << "invalid anchor faces: " << anchor_faces.size() << " anchor faces given for a mesh with "
          << topo.number_of_components << " connected components (one per component is needed)";
      throw Invalid_input(out.str());
    }
    std::vector<bool> has_anchor(topo.number_of_components, false);
    // Anchors are named by their position in faces(tm), the only name every mesh type shares.
    for(std::size_t f : anchor_faces) {
      if(f >= nf) {
        std::ostringstream out;
        out << "invalid anchor faces: face " << f << " does not exist (the mesh has " << nf << " faces)";
        throw Invalid_input(out.str());
      }
      const std::size_t c = topo.face_component[f];
      if(has_anchor[c]) {
        std::ostringstream out;
        out << "invalid anchor faces: face " << f << " is in a connected component that already has an anchor face";
        throw Invalid_input(out.str());
      }
      has_anchor[c] = true;
      topo.component_anchor_face[c] = f;
    }
  }

  topo.vertex_component.assign(topo.number_of_vertices, NONE);
  for(std::size_t f = 0; f < nf; ++f)
    for(std::size_t v : topo.face_vertices[f]) topo.vertex_component[v] = topo.face_component[f];
  topo.component_vertices.assign(topo.number_of_components, {});
  topo.isolated_vertices.clear();
  for(std::size_t v = 0; v < topo.number_of_vertices; ++v) {
    if(topo.vertex_component[v] == NONE) topo.isolated_vertices.push_back(v);
    else topo.component_vertices[topo.vertex_component[v]].push_back(v);
  }
  topo.component_anchor_vertex.resize(topo.number_of_components);
  for(std::size_t c = 0; c < topo.number_of_components; ++c)
    topo.component_anchor_vertex[c] = topo.face_vertices[topo.component_anchor_face[c]][0];
}

/// Numbers the vertices whose positions are solved for (neither a component's anchor vertex,
/// which fixes the translation, nor isolated): `unknown[v]` is the row of v, NONE otherwise.
/// Returns their number. Shared by the vertex solve and the polish, which must agree.
inline std::size_t number_free_vertices(const Mesh_topology& topo, std::vector<std::size_t>& unknown)
{
  const std::size_t nv = topo.number_of_vertices;
  unknown.assign(nv, NONE);
  std::vector<bool> is_fixed(nv, false);
  for(std::size_t v : topo.component_anchor_vertex) is_fixed[v] = true;
  for(std::size_t v : topo.isolated_vertices) is_fixed[v] = true;
  std::size_t n = 0;
  for(std::size_t v = 0; v < nv; ++v)
    if(!is_fixed[v]) unknown[v] = n++;
  return n;
}

/// Checks that `tm` has the connectivity of `topo` (same vertex count, same faces in the same
/// order, each with the same cyclic vertex sequence) and names the first difference.
/// `what` names the mesh in the message, e.g. "key-frame 2".
template <typename TriangleMesh, typename NamedParameters>
void check_same_connectivity(const TriangleMesh& tm, const NamedParameters& np, const Mesh_topology& topo,
                             const std::string& what)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const std::size_t nv = static_cast<std::size_t>(num_vertices(tm));
  const std::size_t nf = static_cast<std::size_t>(num_faces(tm));
  std::ostringstream prefix;
  prefix << what << " does not have the connectivity of the reference mesh: ";
  if(nv != topo.number_of_vertices || nf != topo.number_of_faces())
    prefix << "it has " << nv << " vertices and " << nf << " faces, the reference has " << topo.number_of_vertices
           << " and " << topo.number_of_faces();
  if(nv != topo.number_of_vertices) throw Invalid_input(prefix.str());
  if(nf != topo.number_of_faces()) prefix << "; ";
  // With the same vertices, the faces are compared up to the shorter list: the first face that
  // differs (or the first one only one of the meshes has) is named.
  const std::size_t common = (std::min)(nf, topo.number_of_faces());
  const auto vimap = CGAL::get_initialized_vertex_index_map(tm, np);
  const std::vector<std::size_t> vpos = iteration_positions(vertices(tm), vimap, nv);
  std::size_t f_index = 0;
  for(auto f : faces(tm)) {
    if(f_index == common) break;
    // Every call of blend() into a mesh checks it: no allocation per face.
    std::size_t corners[3] = {0, 0, 0};
    std::size_t degree = 0;
    for(halfedge_descriptor h : halfedges_around_face(halfedge(f, tm), tm)) {
      if(degree < 3) corners[degree] = vpos[get(vimap, source(h, tm))];
      ++degree;
    }
    const auto& ref = topo.face_vertices[f_index];
    bool is_same = degree == 3;
    if(is_same) {
      int shift = 0;
      while(shift < 3 && corners[shift] != ref[0]) ++shift;
      is_same = shift < 3 && corners[(shift + 1) % 3] == ref[1] && corners[(shift + 2) % 3] == ref[2];
    }
    if(!is_same) {
      std::ostringstream out;
      out << prefix.str() << "face " << f_index << " differs";
      throw Invalid_input(out.str());
    }
    ++f_index;
  }
  if(nf != topo.number_of_faces()) {
    std::ostringstream out;
    out << prefix.str() << "face " << common << " is the first that differs (only "
        << (nf > common ? what : std::string("the reference")) << " has it)";
    throw Invalid_input(out.str());
  }
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_MESH_TOPOLOGY_H
