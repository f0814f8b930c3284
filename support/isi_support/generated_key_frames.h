// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_SUPPORT_GENERATED_KEY_FRAMES_H
#define ISI_SUPPORT_GENERATED_KEY_FRAMES_H

// Procedural key-frames with known answers, shared by the examples, the demo, the tests and the
// benchmarks (not part of the library): every generator returns the same connectivity for any pose
// parameter, so its outputs are key-frames of one another.

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace isi_support {

constexpr double PI = 3.14159265358979323846;

struct Triangle_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::size_t, 3>> triangles;
};

/// A (nx x ny)-quad grid of width W and height H, split into triangles, lying in z = 0, then
/// rolled about the axis y by `roll` radians (0: flat; 2 pi: a full cylinder of circumference W).
/// Rolling is an exact isometry of the flat strip.
inline Triangle_soup rolled_strip(std::size_t nx, std::size_t ny, double W, double H, double roll)
{
  Triangle_soup s;
  for(std::size_t j = 0; j <= ny; ++j)
    for(std::size_t i = 0; i <= nx; ++i) {
      const double u = W * double(i) / double(nx), v = H * double(j) / double(ny);
      if(roll == 0.) { s.points.push_back({u, v, 0.}); continue; }
      const double R = W / roll, a = u / R;
      s.points.push_back({R * std::sin(a), v, R * (1. - std::cos(a))});
    }
  for(std::size_t j = 0; j < ny; ++j)
    for(std::size_t i = 0; i < nx; ++i) {
      const std::size_t a = j * (nx + 1) + i, b = a + 1, c = a + nx + 2, d = a + nx + 1;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  return s;
}

/// A tube of radius r and length L around the z axis (n_around x n_along quads, open ends,
/// or closed by fans when `capped`), its axis bent into a circular arc of total angle `bend`
/// in the x-z plane (0: straight). The axis keeps its length; the surface stretches on the
/// outside of the bend and shrinks on the inside, as a limb's skin does.
/// `twist` rotates the cross-sections progressively about the axis (radians over the length).
inline Triangle_soup bent_tube(std::size_t n_around, std::size_t n_along, double r, double L, double bend,
                               double twist = 0., bool capped = false)
{
  Triangle_soup s;
  auto axis_point = [&](double t, std::array<double, 3>& c, std::array<double, 3>& n1) {
    const double sl = t * L;
    if(bend == 0.) { c = {0., 0., sl}; n1 = {1., 0., 0.}; return; }
    const double R = L / bend, a = sl / R;
    c = {R * (1. - std::cos(a)), 0., R * std::sin(a)};
    n1 = {std::cos(a), 0., -std::sin(a)};
  };
  for(std::size_t j = 0; j <= n_along; ++j) {
    const double t = double(j) / double(n_along);
    std::array<double, 3> c, n1;
    axis_point(t, c, n1);
    for(std::size_t i = 0; i < n_around; ++i) {
      const double phi = 2. * PI * double(i) / double(n_around) + twist * t;
      const double cx = r * std::cos(phi), cy = r * std::sin(phi);
      s.points.push_back({c[0] + cx * n1[0], c[1] + cy, c[2] + cx * n1[2]});
    }
  }
  for(std::size_t j = 0; j < n_along; ++j)
    for(std::size_t i = 0; i < n_around; ++i) {
      const std::size_t a = j * n_around + i, b = j * n_around + (i + 1) % n_around;
      const std::size_t c = b + n_around, d = a + n_around;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  if(capped) {
    std::array<double, 3> c0, c1, n;
    axis_point(0., c0, n);
    axis_point(1., c1, n);
    const std::size_t bottom = s.points.size(), top = bottom + 1;
    s.points.push_back(c0);
    s.points.push_back(c1);
    const std::size_t last = n_along * n_around;
    for(std::size_t i = 0; i < n_around; ++i) {
      const std::size_t i1 = (i + 1) % n_around;
      s.triangles.push_back({bottom, i1, i});
      s.triangles.push_back({top, last + i, last + i1});
    }
  }
  return s;
}

/// Two poses of one tube that differ in proportions, not only in bending: far from isometric,
/// as two different animals sharing one connectivity are. `morph` = 0 is the straight tube of
/// radius r and length L (open ends) of `bent_tube()`; with `morph` = m the first half's
/// cross-section is stretched by 1 + 0.5 m along x and shrunk by 1 - 0.3 m along y, the second
/// half is stretched along its length by 1 + 0.5 m, the skin carries waves of relative height
/// `bumps` m (a pattern of 5 x 7 across the surface), and the axis bends by m `bend` radians
/// in the x-z plane. With bend = 3 and bumps = 0.5 the linear in-between at m = 1 and t = 0.5
/// distorts the blended edge lengths by about 3 % rms.
inline Triangle_soup proportioned_tube(std::size_t n_around, std::size_t n_along, double r, double L, double bend,
                                       double morph, double bumps = 0.5)
{
  Triangle_soup s = bent_tube(n_around, n_along, r, L, 0.);
  const double m = morph;
  for(auto& p : s.points) {
    const double t = p[2] / L;
    const double first_half = 0.5 - 0.5 * std::tanh(12. * (t - 0.5)); // 1, then a smooth step to 0
    const double around = std::atan2(p[1], p[0]);
    const double wave = 1. + bumps * m * std::sin(5. * around + 14. * PI * t) * std::sin(6. * PI * t + 2. * around);
    p[0] *= (1. + 0.5 * m * first_half) * wave;
    p[1] *= (1. - 0.3 * m * first_half) * wave;
    p[2] += 0.5 * m * L * (std::max)(t - 0.5, 0.);
  }
  const double length = L * (1. + 0.25 * m), angle = bend * m;
  if(angle != 0.) {
    const double R = length / angle;
    for(auto& p : s.points) {
      const double a = p[2] / R, x = p[0];
      p[0] = R * (1. - std::cos(a)) + x * std::cos(a);
      p[2] = R * std::sin(a) - x * std::sin(a);
    }
  }
  return s;
}

/// A closed bar of square cross-section (side a, length L) twisted by `twist` radians.
inline Triangle_soup twisted_bar(std::size_t n_along, double a, double L, double twist)
{
  // A square cross-section is a 4-sided tube with the corners at radius a / sqrt(2).
  return bent_tube(4, n_along, a / std::sqrt(2.), L, 0., twist, true);
}

/// Rotates the points of a soup by `angle` about the unit axis (ux, uy, uz).
inline Triangle_soup rotated(Triangle_soup s, double ux, double uy, double uz, double angle)
{
  const double c = std::cos(angle), si = std::sin(angle), t = 1. - c;
  const double R[3][3] = {{t * ux * ux + c, t * ux * uy - si * uz, t * ux * uz + si * uy},
                          {t * ux * uy + si * uz, t * uy * uy + c, t * uy * uz - si * ux},
                          {t * ux * uz - si * uy, t * uy * uz + si * ux, t * uz * uz + c}};
  for(auto& p : s.points) {
    const std::array<double, 3> q = p;
    for(int r = 0; r < 3; ++r) p[r] = R[r][0] * q[0] + R[r][1] * q[1] + R[r][2] * q[2];
  }
  return s;
}

/// Builds a mesh of any `MutableFaceGraph` from a soup; vertex i of the mesh is point i.
template <typename TriangleMesh>
TriangleMesh to_mesh(const Triangle_soup& s)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_traits<
    typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type Point_3;
  TriangleMesh tm;
  auto vpm = get(CGAL::vertex_point, tm);
  std::vector<vertex_descriptor> vs;
  for(const auto& p : s.points) {
    vs.push_back(add_vertex(tm));
    put(vpm, vs.back(), Point_3(p[0], p[1], p[2]));
  }
  for(const auto& t : s.triangles)
    CGAL::Euler::add_face(std::array<vertex_descriptor, 3>{vs[t[0]], vs[t[1]], vs[t[2]]}, tm);
  return tm;
}

} // namespace isi_support

#endif // ISI_SUPPORT_GENERATED_KEY_FRAMES_H
