// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_IO_READ_KEY_FRAME_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_IO_READ_KEY_FRAME_H

// Reading a key-frame file with every check a key-frame needs, so that a bad file is refused
// with a message naming the file and the problem instead of being half-read or "repaired".

#include <CGAL/Isometric_shape_interpolation/Options.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace IO {

namespace Isometric_interpolation_internal {

inline Isometric_shape_interpolation_error file_error(const std::string& fname, const std::string& what)
{
  return Isometric_shape_interpolation_error(fname + ": " + what);
}

/// Checks a triangle soup for what a key-frame mesh needs: indices in range, no repeated
/// corner, every undirected edge in at most two faces, consistent orientation (an edge
/// shared by two faces is used in opposite directions), manifold vertices.
inline void check_triangle_soup(const std::string& fname, std::size_t number_of_points,
                                const std::vector<std::vector<std::size_t>>& polygons)
{
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& p = polygons[f];
    if(p.size() != 3) {
      std::ostringstream out;
      out << "face " << f << " has " << p.size()
          << " vertices; only triangle meshes are supported (triangulate it first, e.g. with "
             "CGAL::Polygon_mesh_processing::triangulate_faces())";
      throw file_error(fname, out.str());
    }
    for(std::size_t v : p)
      if(v >= number_of_points) {
        std::ostringstream out;
        out << "face " << f << " refers to vertex " << v << " but the file has " << number_of_points << " vertices";
        throw file_error(fname, out.str());
      }
    if(p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) {
      std::ostringstream out;
      out << "face " << f << " uses vertex " << (p[0] == p[1] || p[0] == p[2] ? p[0] : p[1]) << " twice";
      throw file_error(fname, out.str());
    }
  }
  // Directed edges, sorted: a repeated directed edge means two faces disagree on orientation
  // (or more than two faces share an edge).
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::size_t>> halfedges;
  halfedges.reserve(3 * polygons.size());
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(int c = 0; c < 3; ++c)
      halfedges.push_back({{polygons[f][c], polygons[f][(c + 1) % 3]}, f});
  std::sort(halfedges.begin(), halfedges.end());
  for(std::size_t i = 1; i < halfedges.size(); ++i)
    if(halfedges[i].first == halfedges[i - 1].first) {
      std::ostringstream out;
      out << "faces " << halfedges[i - 1].second << " and " << halfedges[i].second << " use the edge "
          << halfedges[i].first.first << "-" << halfedges[i].first.second
          << " in the same direction: the mesh is inconsistently oriented or the edge is non-manifold";
      throw file_error(fname, out.str());
    }
  std::map<std::pair<std::size_t, std::size_t>, int> undirected;
  for(const auto& h : halfedges) {
    const auto key = std::minmax(h.first.first, h.first.second);
    if(++undirected[key] > 2) {
      std::ostringstream out;
      out << "the edge " << key.first << "-" << key.second << " is shared by more than two faces (non-manifold edge)";
      throw file_error(fname, out.str());
    }
  }
  // Manifold vertices: the faces around a vertex must form one fan, i.e. the edges opposite
  // to the vertex in its faces (its link) must be connected.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> link(number_of_points);
  for(const auto& p : polygons)
    for(int c = 0; c < 3; ++c) link[p[c]].push_back({p[(c + 1) % 3], p[(c + 2) % 3]});
  std::map<std::size_t, std::size_t> parent;
  for(std::size_t v = 0; v < number_of_points; ++v) {
    if(link[v].size() < 2) continue;
    parent.clear();
    auto find = [&](std::size_t a) {
      if(!parent.count(a)) parent[a] = a;
      while(parent[a] != a) a = parent[a] = parent[parent[a]];
      return a;
    };
    for(const auto& e : link[v]) parent[find(e.first)] = find(e.second);
    const std::size_t root = find(link[v][0].first);
    for(const auto& e : link[v])
      if(find(e.first) != root) {
        std::ostringstream out;
        out << "vertex " << v << " is non-manifold (its faces form more than one fan)";
        throw file_error(fname, out.str());
      }
  }
}

} // namespace Isometric_interpolation_internal

/// \ingroup PkgIsometricShapeInterpolationRef
///
/// Reads a key-frame mesh from `fname` (`.off`, `.obj`, `.ply`, `.stl`: the format from the
/// extension) into `tm`, which is cleared first. Unlike `CGAL::IO::read_polygon_mesh()` it
/// never repairs: a file that does not parse, has no face, a non-finite coordinate, a face
/// that is not a triangle, an out-of-range index, an inconsistently oriented face pair, a
/// non-manifold edge or vertex is refused. On an exception `tm` is left unchanged.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \throws Isometric_shape_interpolation_error whose message starts with `fname` and names the problem
template <typename TriangleMesh>
void read_key_frame(const std::string& fname, TriangleMesh& tm)
{
  namespace internal = Isometric_interpolation_internal;
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point_3;
  {
    std::ifstream probe(fname);
    if(!probe) throw internal::file_error(fname, "cannot open the file");
    if(probe.peek() == std::ifstream::traits_type::eof()) throw internal::file_error(fname, "the file is empty");
  }
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(fname, points, polygons, parameters::verbose(false)))
    throw internal::file_error(fname, "not a readable mesh file (.off, .obj, .ply or .stl)");
  if(polygons.empty()) throw internal::file_error(fname, "the file has no faces");
  for(std::size_t v = 0; v < points.size(); ++v) {
    const auto& p = points[v];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z()))) {
      std::ostringstream out;
      out << "vertex " << v << " has a non-finite coordinate";
      throw internal::file_error(fname, out.str());
    }
  }
  internal::check_triangle_soup(fname, points.size(), polygons);
  TriangleMesh result;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, result);
  tm = std::move(result);
}

} // namespace IO
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_IO_READ_KEY_FRAME_H
