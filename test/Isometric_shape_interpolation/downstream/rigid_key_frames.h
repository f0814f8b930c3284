// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_DOWNSTREAM_RIGID_KEY_FRAMES_H
#define ISI_DOWNSTREAM_RIGID_KEY_FRAMES_H

// Shared by the two programs of the outside project: two key-frames of a small mesh made in
// code (a folded strip of triangles and a rigidly moved copy) and the check of their
// in-between, which must be finite and keep every edge length of the strip.
// Only the package's constructor, add_key_frame() and interpolate() on a mesh are used.

#include <CGAL/boost/graph/Euler_operations.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <vector>

namespace downstream {

constexpr std::size_t strip_quads = 8;

// Vertex i of the strip is (i / 2, i % 2, z) with z alternating 0 and 0.3 along the strip;
// `moved` turns it by 1 radian about the axis (1, 2, 2) / 3 and translates it.
inline std::array<double, 3> strip_point(std::size_t i, bool moved)
{
  const double p[3] = {double(i / 2), double(i % 2), (i / 2) % 2 == 0 ? 0. : 0.3};
  if(!moved)
    return {p[0], p[1], p[2]};
  const double a[3] = {1. / 3., 2. / 3., 2. / 3.}, c = std::cos(1.), s = std::sin(1.);
  const double dot = a[0] * p[0] + a[1] * p[1] + a[2] * p[2];
  const double cross[3] = {a[1] * p[2] - a[2] * p[1], a[2] * p[0] - a[0] * p[2], a[0] * p[1] - a[1] * p[0]};
  const double shift[3] = {0.5, -1., 2.};
  std::array<double, 3> q;
  for(int k = 0; k < 3; ++k) // Rodrigues' rotation formula
    q[k] = p[k] * c + cross[k] * s + a[k] * dot * (1. - c) + shift[k];
  return q;
}

// The triangles of the strip: two per quad, as vertex indices.
inline std::vector<std::array<std::size_t, 3>> strip_triangles()
{
  std::vector<std::array<std::size_t, 3>> triangles;
  for(std::size_t q = 0; q < strip_quads; ++q) {
    const std::size_t a = 2 * q, b = a + 2, c = a + 3, d = a + 1;
    triangles.push_back({a, b, c});
    triangles.push_back({a, c, d});
  }
  return triangles;
}

// The strip as a `Mesh` (any mutable face graph), its vertices in index order.
template <typename Mesh>
Mesh strip(bool moved)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_traits<
    typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  Mesh mesh;
  std::vector<vertex_descriptor> vertices;
  for(std::size_t i = 0; i < 2 * (strip_quads + 1); ++i) {
    const std::array<double, 3> p = strip_point(i, moved);
    vertices.push_back(add_vertex(mesh));
    put(CGAL::vertex_point, mesh, vertices.back(), Point(p[0], p[1], p[2]));
  }
  for(const std::array<std::size_t, 3>& t : strip_triangles())
    CGAL::Euler::add_face(std::array<vertex_descriptor, 3>{vertices[t[0]], vertices[t[1]], vertices[t[2]]}, mesh);
  return mesh;
}

// The points of `mesh` in the order of vertices(mesh), as doubles.
template <typename Mesh>
std::vector<std::array<double, 3>> points(const Mesh& mesh)
{
  std::vector<std::array<double, 3>> result;
  for(auto v : vertices(mesh)) {
    const auto& p = get(CGAL::vertex_point, mesh, v);
    result.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  return result;
}

// The in-between halfway between the strip and its moved copy, through `Interpolation` (an
// instance of CGAL::Isometric_shape_interpolation on `Mesh`); prints one line, ending in
// ": ok" when it is finite and keeps the strip's edge lengths to 1e-9 (relative).
template <typename Interpolation, typename Mesh>
bool in_between_is_rigid(const char* what)
{
  const Mesh k0 = strip<Mesh>(false), k1 = strip<Mesh>(true);

  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  Mesh out = k0;
  interpolation.interpolate(0.5, out);

  const std::vector<std::array<double, 3>> P = points(k0), Q = points(out);
  bool finite = Q.size() == P.size();
  for(const std::array<double, 3>& q : Q)
    finite = finite && std::isfinite(q[0]) && std::isfinite(q[1]) && std::isfinite(q[2]);
  double worst = 0.;
  auto length = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  };
  if(finite)
    for(const std::array<std::size_t, 3>& t : strip_triangles())
      for(int k = 0; k < 3; ++k) {
        const std::size_t i = t[k], j = t[(k + 1) % 3];
        worst = std::max(worst, std::abs(length(Q[i], Q[j]) - length(P[i], P[j])) / length(P[i], P[j]));
      }
  const bool ok = finite && worst <= 1e-9;
  std::cout << what << ": " << (finite ? "finite" : "NOT FINITE") << ", largest relative edge-length change "
            << worst << ": " << (ok ? "ok" : "FAILED") << std::endl;
  return ok;
}

// main()'s exit status: EXIT_SUCCESS when `checks()` returns true, EXIT_FAILURE when it returns
// false or throws (the message goes to std::cerr).
template <typename Checks>
int exit_status(Checks checks)
{
  try {
    return checks() ? EXIT_SUCCESS : EXIT_FAILURE;
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
}

} // namespace downstream

#endif // ISI_DOWNSTREAM_RIGID_KEY_FRAMES_H
