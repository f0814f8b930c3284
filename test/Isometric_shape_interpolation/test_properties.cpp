// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// Property tests over random small meshes and random rigid motions (fixed seeds, so a failure
// reproduces): invariance of the coordinates, round trip, reproduction of key-frames, and
// finite outputs for arbitrary (also extrapolating) weights.

#include "test_support.h"

using namespace ISI_test;

namespace {

/// A random small mesh: one of the procedural shapes at a random size, its vertices jittered.
Triangle_soup random_soup(std::mt19937& rng, double jitter)
{
  std::uniform_int_distribution<int> kind(0, 3), size(2, 7);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  Triangle_soup s;
  switch(kind(rng)) {
    case 0: s = ISI_support::rolled_strip(std::size_t(size(rng)), std::size_t(size(rng)), 2., 1., 0.); break;
    case 1: s = ISI_support::bent_tube(std::size_t(size(rng) + 1), std::size_t(size(rng)), 0.5, 3., 0., 0., true); break;
    case 2: s = ISI_support::twisted_bar(std::size_t(size(rng)), 1., 3., 0.); break;
    default: s = ISI_support::rolled_strip(1, 1, 1., 1., 0.); break; // two triangles
  }
  for(auto& p : s.points)
    for(double& c : p) c += jitter * uniform(rng);
  return s;
}

} // namespace

TEST(Properties, Random_meshes_and_rigid_motions)
{
  std::mt19937 rng(20261214);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  int cases = 0;
  for(int trial = 0; trial < 60; ++trial) {
    const Triangle_soup soup = random_soup(rng, 0.05);
    const Mesh mesh = ISI_support::to_mesh<Mesh>(soup);
    const Positions P = positions(mesh);
    const double diagonal = bbox_diagonal(P);
    SCOPED_TRACE("trial " + std::to_string(trial) + ", " + std::to_string(num_faces(mesh)) + " faces");

    // Invariance under a random rigid motion.
    const Eigen::Matrix3d R = random_rotation(rng);
    const Eigen::Vector3d t(10. * uniform(rng), 10. * uniform(rng), 10. * uniform(rng));
    const Mesh moved_mesh = with_positions(mesh, moved(P, R, t));
    const auto x = coordinates_of(mesh);
    const auto y = coordinates_of(moved_mesh);
    EXPECT_LE(max_relative_length_difference(x, y), 1e-12);
    for(std::size_t k = 0; k < x.number_of_edges(); ++k) {
      EXPECT_LE(angle_distance(x.dihedral_angles[k], y.dihedral_angles[k]), 1e-9) << "edge " << k;
      EXPECT_LE(angle_distance(x.in_plane_angles[k], y.in_plane_angles[k]), 1e-9) << "edge " << k;
    }

    // Round trip, and reproduction of key-frames: the second key-frame is another random
    // jitter of the same connectivity, moved rigidly.
    Triangle_soup other = soup;
    for(auto& p : other.points)
      for(double& c : p) c += 0.05 * uniform(rng);
    const Mesh key_1 = with_positions(mesh, moved(positions(other), random_rotation(rng), t));
    Interpolation interpolation(mesh);
    interpolation.add_key_frame(mesh);
    interpolation.add_key_frame(key_1);
    Mesh out(mesh);
    reconstruct(interpolation, mesh, x, out.points());
    EXPECT_LE(rigid_distance(positions(out), P), 1e-9 * diagonal);
    interpolation.interpolate(0., out);
    EXPECT_LE(max_distance(positions(out), P), 1e-9 * diagonal);
    interpolation.interpolate(1., out);
    EXPECT_LE(max_distance(positions(out), positions(key_1)), 1e-9 * bbox_diagonal(positions(key_1)));

    // Arbitrary weights, extrapolating ones included: always finite.
    const double w = 6. * uniform(rng);
    interpolation.blend({1. - w, w}, out);
    EXPECT_TRUE(all_finite(positions(out))) << "weights " << 1. - w << ", " << w;
    ++cases;
  }
  report_figure("property_test_cases", cases);
}

TEST(Robustness, Sliver_faces_work_and_give_finite_output)
{
  // Two triangles, one of them a sliver whose area is 1e-8 of its longest edge squared: far above
  // the degeneracy threshold (1e-14), so it must be accepted and reconstructed.
  Triangle_soup s;
  s.points = {{0., 0., 0.}, {1., 0., 0.}, {0.5, 1e-8, 0.}, {0.5, -1., 0.}};
  s.triangles = {{0, 1, 2}, {1, 0, 3}};
  const Mesh a = ISI_support::to_mesh<Mesh>(s);
  const Mesh b = ISI_support::to_mesh<Mesh>(ISI_support::rotated(s, 0., 0., 1., 2.));
  Interpolation interpolation(a);
  interpolation.add_key_frame(a);
  interpolation.add_key_frame(b);
  Mesh out(a);
  for(double t : {0., 0.5, 1., -10., 10.}) {
    interpolation.interpolate(t, out);
    EXPECT_TRUE(all_finite(positions(out))) << "t = " << t;
  }
  interpolation.interpolate(1., out);
  EXPECT_LE(max_distance(positions(out), positions(b)), 1e-9);
}

TEST(Robustness, Extreme_extrapolation_is_finite_and_counts_clamped_faces)
{
  const Mesh a = ISI_support::to_mesh<Mesh>(ISI_support::bent_tube(12, 24, 0.5, 6., 0.));
  const Mesh b = ISI_support::to_mesh<Mesh>(ISI_support::bent_tube(12, 24, 0.5, 6., PI, 0.5));
  Interpolation interpolation(a);
  interpolation.add_key_frame(a);
  interpolation.add_key_frame(b);
  Mesh out(a);
  for(double t : {-10., 10.}) {
    const auto report = interpolation.interpolate(t, out);
    EXPECT_TRUE(all_finite(positions(out))) << "t = " << t;
    EXPECT_LE(report.number_of_clamped_faces, num_faces(a));
    std::cout << "t = " << t << ": " << report.number_of_clamped_faces << " clamped faces, "
              << report.frame_solver_iterations << " CG iterations" << std::endl;
  }
  const auto report = interpolation.blend({5., -4.}, out);
  EXPECT_TRUE(all_finite(positions(out)));
  std::cout << "weights (5, -4): " << report.number_of_clamped_faces << " clamped faces" << std::endl;
}

TEST(Robustness, Single_triangle_two_triangles_open_boundaries_and_several_components_work)
{
  Triangle_soup triangle;
  triangle.points = {{0., 0., 0.}, {1., 0., 0.}, {0.2, 0.9, 0.}};
  triangle.triangles = {{0, 1, 2}};
  Triangle_soup hinge; // two triangles on the edge 0-1, folded by one radian
  hinge.points = {{0., 0., 0.}, {1., 0., 0.}, {0.3, std::cos(1.), std::sin(1.)}, {0.7, -1.2, 0.}};
  hinge.triangles = {{0, 1, 2}, {1, 0, 3}};
  const Triangle_soup strip = ISI_support::rolled_strip(5, 2, 2., 1., 0.8); // one boundary loop
  const Triangle_soup tube = ISI_support::bent_tube(8, 6, 0.4, 2., 1., 0.5, false); // two boundary loops
  Triangle_soup several = concatenated(concatenated(triangle, translated(hinge, 3., 0., 0.)), translated(strip, 0., 4., 0.));
  several.points.push_back({9., 9., 9.}); // and a vertex in no face
  struct Case
  {
    const char* name;
    Triangle_soup soup;
    std::size_t components;
  };
  for(const Case& c : {Case{"single triangle", triangle, 1}, Case{"two triangles", hinge, 1}, Case{"open strip", strip, 1},
                       Case{"open tube", tube, 1}, Case{"several components", several, 3}}) {
    SCOPED_TRACE(c.name);
    // Key-frame 1 is key-frame 0 moved rigidly: every in-between must keep every edge length.
    const Mesh k0 = ISI_support::to_mesh<Mesh>(c.soup);
    const Mesh k1 = ISI_support::to_mesh<Mesh>(translated(ISI_support::rotated(c.soup, 0.6, 0., 0.8, 2.), 1., -2., 0.5));
    Interpolation interpolation(k0);
    EXPECT_EQ(interpolation.number_of_connected_components(), c.components);
    interpolation.add_key_frame(k0);
    interpolation.add_key_frame(k1);
    const double diagonal = bbox_diagonal(positions(k0));
    const Coordinates x0 = coordinates_of(k0);
    Mesh out(k0);
    reconstruct(interpolation, k0, x0, out.points());
    EXPECT_LE(max_distance(positions(out), positions(k0)), 1e-9 * diagonal) << "round trip";
    interpolation.interpolate(0., out);
    EXPECT_LE(max_distance(positions(out), positions(k0)), 1e-9 * diagonal) << "key-frame 0";
    interpolation.interpolate(1., out);
    EXPECT_LE(max_distance(positions(out), positions(k1)), 1e-9 * diagonal) << "key-frame 1";
    for(double t : {0.25, 0.5, -1., 2.}) {
      interpolation.interpolate(t, out);
      ASSERT_TRUE(all_finite(positions(out))) << "t = " << t;
      EXPECT_LE(max_relative_length_difference(coordinates_of(out), x0), 1e-9) << "t = " << t;
    }
  }
}
