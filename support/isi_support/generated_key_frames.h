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

/// The rotation by `angle` about the unit axis (ux, uy, uz), row by row.
inline std::array<std::array<double, 3>, 3> axis_rotation(double ux, double uy, double uz, double angle)
{
  const double c = std::cos(angle), si = std::sin(angle), t = 1. - c;
  return {{{t * ux * ux + c, t * ux * uy - si * uz, t * ux * uz + si * uy},
           {t * ux * uy + si * uz, t * uy * uy + c, t * uy * uz - si * ux},
           {t * ux * uz - si * uy, t * uy * uz + si * ux, t * uz * uz + c}}};
}

/// The triangles of a tube of n_around x n_along quads whose points are rings of n_around, ring
/// by ring (open ends).
inline void add_tube_triangles(std::size_t n_around, std::size_t n_along, Triangle_soup& s)
{
  for(std::size_t j = 0; j < n_along; ++j)
    for(std::size_t i = 0; i < n_around; ++i) {
      const std::size_t a = j * n_around + i, b = j * n_around + (i + 1) % n_around;
      const std::size_t c = b + n_around, d = a + n_around;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
}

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
  add_tube_triangles(n_around, n_along, s);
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

/// The pose of one joint of `articulated_tube()`: the angle its segment swings by (radians), the
/// direction of the swing about the tube's axis (radians: 0 bends towards the local x axis), and
/// the twist about the axis across the joint (radians).
struct Joint_pose
{
  double swing = 0., direction = 0., twist = 0.;
};

/// A limb: a tube of radius r and length L around the z axis (n_around x n_along quads, open
/// ends) made of `joints.size() + 1` equal parts, each joint swinging and twisting the rest
/// of the tube as `joints` says. A joint bends the axis into a circular arc over half a part's
/// length (centred on the joint) and twists uniformly over the same stretch, so that the axis
/// keeps its length and the rest of each part stays rigid; the skin stretches on the outside of
/// a joint and shrinks on the inside, as a limb's does. With L = 8, r = 0.5 and three joints,
/// swings up to 60 degrees keep the inside of a joint from folding (bend radius 0.95 > r).
inline Triangle_soup articulated_tube(std::size_t n_around, std::size_t n_along, double r, double L,
                                      const std::vector<Joint_pose>& joints)
{
  const double segment = L / double(joints.size() + 1), zone = 0.5 * segment;
  // The joint whose zone holds the stretch of axis [s, s + ds), if any.
  auto joint_at = [&](double s) -> const Joint_pose* {
    for(std::size_t j = 0; j < joints.size(); ++j) {
      const double centre = double(j + 1) * segment;
      if(s >= centre - 0.5 * zone && s < centre + 0.5 * zone) return &joints[j];
    }
    return nullptr;
  };
  typedef std::array<double, 3> V;
  typedef std::array<V, 3> M; // columns: the frame's x, y and z (the axis' tangent)
  auto rotate_columns = [](M& Q, const V& axis_local, double angle) {
    // Q <- Q * rotation(axis_local, angle): a rotation about an axis given in Q's own frame.
    const std::array<std::array<double, 3>, 3> R = axis_rotation(axis_local[0], axis_local[1], axis_local[2], angle);
    M out;
    for(int col = 0; col < 3; ++col)
      for(int row = 0; row < 3; ++row)
        out[col][row] = Q[0][row] * R[0][col] + Q[1][row] * R[1][col] + Q[2][row] * R[2][col];
    Q = out;
  };
  // The frame turned by the joint's bend, then its twist, over `fraction` of a step of length ds.
  auto turn = [&](M& Q, const Joint_pose& joint, double fraction, double ds) {
    const V bend_axis = {-std::sin(joint.direction), std::cos(joint.direction), 0.};
    rotate_columns(Q, bend_axis, fraction * joint.swing * ds / zone);
    rotate_columns(Q, V{0., 0., 1.}, fraction * joint.twist * ds / zone);
  };
  // The axis and its frame at every ring, integrated in small steps (exact rotations per step).
  const std::size_t steps_per_ring = 16;
  const double ds = L / double(n_along * steps_per_ring);
  M Q = {V{1., 0., 0.}, V{0., 1., 0.}, V{0., 0., 1.}};
  V c = {0., 0., 0.};
  Triangle_soup s;
  for(std::size_t j = 0; j <= n_along; ++j) {
    for(std::size_t i = 0; i < n_around; ++i) {
      const double phi = 2. * PI * double(i) / double(n_around);
      const double x = r * std::cos(phi), y = r * std::sin(phi);
      s.points.push_back({c[0] + x * Q[0][0] + y * Q[1][0], c[1] + x * Q[0][1] + y * Q[1][1],
                          c[2] + x * Q[0][2] + y * Q[1][2]});
    }
    if(j == n_along) break;
    for(std::size_t k = 0; k < steps_per_ring; ++k) {
      const double at = double(j * steps_per_ring + k) * ds;
      const Joint_pose* joint = joint_at(at + 0.5 * ds);
      // Half a step's rotation, the step along the mid-step tangent, the other half.
      M half = Q;
      if(joint != nullptr) turn(half, *joint, 0.5, ds);
      for(int d = 0; d < 3; ++d) c[d] += ds * half[2][d];
      if(joint != nullptr) turn(Q, *joint, 1., ds);
    }
  }
  add_tube_triangles(n_around, n_along, s);
  return s;
}

/// Pose `k` of a sequence of articulated motion for `articulated_tube()` with `joints` joints:
/// every joint swings by 30 to 120 degrees from one pose to the next (alternating in sign, in
/// directions and by amounts that vary from joint to joint and from pose to pose), and twists
/// by up to 50 degrees. Deterministic: the same (k, joints) gives the same pose on every
/// platform.
inline std::vector<Joint_pose> articulated_motion(std::size_t k, std::size_t joints)
{
  std::vector<Joint_pose> pose(joints);
  for(std::size_t j = 0; j < joints; ++j) {
    // Swings of 30 to 120 degrees between consecutive poses: the angle alternates in sign about
    // a magnitude of 15 to 60 degrees.
    const double u = 0.5 + 0.5 * std::sin(1.9 * double(k) + 2.7 * double(j) + 0.4);
    const double magnitude = (15. + 45. * u) * PI / 180.;
    pose[j].swing = ((k + j) % 2 == 0 ? 1. : -1.) * magnitude;
    pose[j].direction = 0.6 * std::sin(1.3 * double(k) + 0.9 * double(j));
    pose[j].twist = (25. * PI / 180.) * std::sin(2.3 * double(k) + 1.1 * double(j) + 1.);
  }
  return pose;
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
  const std::array<std::array<double, 3>, 3> R = axis_rotation(ux, uy, uz, angle);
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
