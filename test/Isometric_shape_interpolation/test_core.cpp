// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The core behaviour of the package on procedural key-frames with known answers: coordinates and their invariance, round trips, key-frame
// reproduction, rigid and isometric morphs, angle wrapping, mesh data structures, solver
// traits, value semantics, named parameters, and every option.

#include "test_support.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <Eigen/SparseLU>

#include <cstring>
#include <type_traits>
#ifdef CGAL_ISI_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <array>
#include <numeric>
#include <set>

using namespace ISI_test;

namespace {

// ---------------------------------------------------------------------------------------------
// Procedural cases

/// A closed, non-developable surface: a capped tube, bent and twisted.
Triangle_soup closed_tube(double bend = 2., double twist = 1.)
{
  return isi_support::bent_tube(16, 24, 0.5, 4., bend, twist, true);
}

/// An open surface with two boundary loops.
Triangle_soup open_tube(double bend = 2.)
{
  return isi_support::bent_tube(12, 16, 0.4, 3., bend, 0.5, false);
}

/// An open disk-like surface (a strip rolled part of the way).
Triangle_soup open_strip(double roll = 1.2 * PI) { return isi_support::rolled_strip(30, 8, 4., 1., roll); }

/// Two connected components: a closed tube and, beside it, a rolled strip.
Triangle_soup two_components(double bend = 2., double roll = 1.2 * PI)
{
  return concatenated(closed_tube(bend), translated(open_strip(roll), 3., 0., 0.));
}

/// Two triangles on the edge 0-1 along the x axis; the wing of the first face (vertex 2) is
/// rotated by `alpha` about the x axis (alpha = 0: flat and open, alpha = pi: folded onto the
/// other wing). The dihedral angle is +-alpha modulo 2 pi.
Triangle_soup hinge(double alpha)
{
  Triangle_soup s;
  s.points = {{0., 0., 0.}, {1., 0., 0.}, {0.3, std::cos(alpha), std::sin(alpha)}, {0.7, -1.2, 0.}};
  s.triangles = {{0, 1, 2}, {1, 0, 3}};
  return s;
}

/// A 1 x n_panels strip of unit squares folded like an accordion along its vertical lines:
/// panel i goes in direction 0 (i even) or `fold` (i odd) in the x-z plane, so every fold line
/// has dihedral angle +-fold. Exactly isometric for every `fold`.
Triangle_soup accordion(std::size_t n_panels, double fold)
{
  Triangle_soup s;
  std::vector<std::array<double, 2>> polyline(1, {0., 0.});
  for(std::size_t i = 0; i < n_panels; ++i) {
    const double g = (i % 2 == 0) ? 0. : fold;
    polyline.push_back({polyline.back()[0] + std::cos(g), polyline.back()[1] + std::sin(g)});
  }
  for(std::size_t j = 0; j < 2; ++j)
    for(const auto& p : polyline) s.points.push_back({p[0], double(j), p[1]});
  const std::size_t n = n_panels + 1;
  for(std::size_t i = 0; i < n_panels; ++i) {
    const std::size_t a = i, b = i + 1, c = n + i + 1, d = n + i;
    s.triangles.push_back({a, b, c});
    s.triangles.push_back({a, c, d});
  }
  return s;
}

Mesh mesh(const Triangle_soup& s) { return isi_support::to_mesh<Mesh>(s); }

/// The in-between at t of an interpolation whose reference is `ref`, as positions.
template <typename Interp>
Positions in_between(Interp& interpolation, const Mesh& ref, double t,
                     Report* report = nullptr)
{
  Mesh out(ref);
  const auto r = interpolation.interpolate(t, out);
  if(report != nullptr) *report = r;
  return positions(out);
}

template <typename Interp>
Positions blended(Interp& interpolation, const Mesh& ref, const std::vector<double>& w,
                  Report* report = nullptr)
{
  Mesh out(ref);
  const auto r = interpolation.blend(w, out);
  if(report != nullptr) *report = r;
  return positions(out);
}

/// rms relative edge-length error of positions P (on the connectivity of `ref`) against target.
double rms_error(const Mesh& ref, const Positions& P, const Coordinates& target)
{
  return distortion(with_positions(ref, P), target).edge_length_rms;
}

} // namespace

// =============================================================================================
// Coordinates

TEST(Coordinates, Hinge_has_the_dihedral_angle_and_border_edges_carry_only_a_length)
{
  double sign = 0.;
  for(double alpha : {0.3, 1., 2., 3.}) {
    const Mesh tm = mesh(hinge(alpha));
    const Coordinates x = coordinates_of(tm);
    ASSERT_EQ(x.number_of_edges(), num_edges(tm));
    std::size_t borders = 0, interior = 0;
    for(std::size_t k = 0; k < x.number_of_edges(); ++k) {
      if(x.is_border[k]) {
        ++borders;
        EXPECT_EQ(x.dihedral_angles[k], 0.);
        EXPECT_EQ(x.in_plane_angles[k], 0.);
        continue;
      }
      interior = k;
    }
    EXPECT_EQ(borders, 4u);
    EXPECT_NEAR(x.lengths[interior], 1., 1e-15);
    // One sign convention for every fold: theta = sign * alpha.
    EXPECT_NEAR(std::abs(x.dihedral_angles[interior]), alpha, 1e-13) << "alpha " << alpha;
    const double s = x.dihedral_angles[interior] > 0. ? 1. : -1.;
    if(sign == 0.) sign = s;
    EXPECT_EQ(s, sign) << "the sign of the dihedral angle changed at alpha " << alpha;
    EXPECT_GE(x.in_plane_angles[interior], 0.);
    EXPECT_LT(x.in_plane_angles[interior], 2. * PI);
  }
}

TEST(Coordinates, Flat_strip_has_zero_dihedral_angles)
{
  const Coordinates x = coordinates_of(mesh(open_strip(0.)));
  for(std::size_t k = 0; k < x.number_of_edges(); ++k) EXPECT_NEAR(x.dihedral_angles[k], 0., 1e-15);
}

TEST(Coordinates, Invariant_under_random_rigid_motions)
{
  std::mt19937 rng(20260101);
  std::uniform_real_distribution<double> shift(-5., 5.);
  for(const Triangle_soup& s : {closed_tube(), open_strip(), two_components()}) {
    const Mesh tm = mesh(s);
    const Coordinates x = coordinates_of(tm);
    for(int trial = 0; trial < 5; ++trial) {
      const Eigen::Matrix3d R = random_rotation(rng);
      const Eigen::Vector3d T(shift(rng), shift(rng), shift(rng));
      Positions P = positions(tm);
      for(Eigen::Index i = 0; i < P.cols(); ++i) P.col(i) = R * P.col(i) + T;
      const Coordinates y = coordinates_of(with_positions(tm, P));
      ASSERT_EQ(y.number_of_edges(), x.number_of_edges());
      double dl = 0., dtheta = 0., dphi = 0.;
      for(std::size_t k = 0; k < x.number_of_edges(); ++k) {
        EXPECT_EQ(y.is_border[k], x.is_border[k]);
        dl = (std::max)(dl, std::abs(y.lengths[k] - x.lengths[k]) / x.lengths[k]);
        dtheta = (std::max)(dtheta, angle_distance(y.dihedral_angles[k], x.dihedral_angles[k]));
        dphi = (std::max)(dphi, angle_distance(y.in_plane_angles[k], x.in_plane_angles[k]));
      }
      EXPECT_LE(dl, 1e-12);
      EXPECT_LE(dtheta, 1e-12);
      EXPECT_LE(dphi, 1e-12);
    }
  }
}

TEST(Coordinates, In_plane_angle_is_a_function_of_the_lengths)
{
  // CONSISTENT mode recomputes phi from the blended lengths; at a key-frame's own weights this
  // must give back the key-frame's phi (manual section isi_coordinates).
  const Mesh tm = mesh(closed_tube());
  Interpolation interpolation(tm);
  interpolation.add_key_frame(tm);
  interpolation.add_key_frame(mesh(closed_tube(0.5, -1.)));
  for(std::size_t i = 0; i < 2; ++i) {
    std::vector<double> w(2, 0.);
    w[i] = 1.;
    const Coordinates x = blended_coordinates(interpolation, tm, w);
    const Coordinates& key = key_frame_coordinates(interpolation, tm, i);
    double dphi = 0., dtheta = 0.;
    for(std::size_t k = 0; k < x.number_of_edges(); ++k) {
      dphi = (std::max)(dphi, angle_distance(x.in_plane_angles[k], key.in_plane_angles[k]));
      dtheta = (std::max)(dtheta, angle_distance(x.dihedral_angles[k], key.dihedral_angles[k]));
    }
    EXPECT_LE(dphi, 1e-12) << "key-frame " << i;
    EXPECT_LE(dtheta, 1e-12) << "key-frame " << i;
    EXPECT_LE(max_relative_length_difference(x, key), 1e-15);
  }
}

// =============================================================================================
// Round trip: coordinates of a mesh -> reconstruction = the mesh up to a rigid motion

namespace {

struct Round_trip_case
{
  const char* name;
  Triangle_soup soup;
  std::vector<std::vector<std::size_t>> components; // vertex indices of each component
};

std::vector<std::size_t> range(std::size_t a, std::size_t b)
{
  std::vector<std::size_t> r(b - a);
  std::iota(r.begin(), r.end(), a);
  return r;
}

std::vector<Round_trip_case> round_trip_cases()
{
  std::vector<Round_trip_case> cases;
  cases.push_back({"closed tube", closed_tube(), {}});
  cases.push_back({"open tube", open_tube(), {}});
  cases.push_back({"open strip", open_strip(), {}});
  const std::size_t n_tube = closed_tube().points.size();
  const Triangle_soup two = two_components();
  cases.push_back({"two components", two, {range(0, n_tube), range(n_tube, two.points.size())}});
  for(auto& c : cases)
    if(c.components.empty()) c.components.push_back(range(0, c.soup.points.size()));
  return cases;
}

} // namespace

TEST(Round_trip, Reconstruction_equals_the_mesh_up_to_a_rigid_motion)
{
  double worst = 0.;
  for(const Round_trip_case& c : round_trip_cases()) {
    SCOPED_TRACE(c.name);
    const Mesh tm = mesh(c.soup);
    const Positions P = positions(tm);
    const double diagonal = bbox_diagonal(P);
    const Coordinates x = coordinates_of(tm);

    // Without key-frames the anchors get the identity frame and the origin: compare each
    // component up to its own rigid motion.
    Interpolation interpolation(tm);
    EXPECT_EQ(interpolation.number_of_connected_components(), c.components.size());
    Mesh out(tm);
    const auto report = reconstruct(interpolation, tm, x, get(CGAL::vertex_point, out));
    EXPECT_EQ(report.number_of_clamped_faces, 0u);
    const Positions Q = positions(out);
    ASSERT_TRUE(all_finite(Q));
    for(const auto& component : c.components) {
      const double d = rigid_distance(Q, P, component);
      EXPECT_LE(d, 1e-9 * diagonal);
      worst = (std::max)(worst, d / diagonal);
    }

    // With the mesh as key-frame 0 the reconstruction is placed like it: no motion left.
    interpolation.add_key_frame(tm);
    Mesh placed(tm);
    reconstruct(interpolation, tm, x, get(CGAL::vertex_point, placed));
    const double d = max_distance(positions(placed), P);
    EXPECT_LE(d, 1e-9 * diagonal);
    worst = (std::max)(worst, d / diagonal);
  }
  report_figure("round_trip_max_error_over_diagonal", worst);
}

TEST(Round_trip, Two_components_have_one_anchor_each)
{
  const Mesh tm = mesh(two_components());
  Interpolation interpolation(tm);
  ASSERT_EQ(interpolation.number_of_connected_components(), 2u);
  ASSERT_EQ(interpolation.anchor_faces().size(), 2u);
  EXPECT_EQ(interpolation.anchor_faces()[0], *faces(tm).begin());
  EXPECT_EQ(interpolation.anchor_faces()[1], *std::next(faces(tm).begin(), std::ptrdiff_t(closed_tube().triangles.size())));
}

// =============================================================================================
// Key-frame reproduction by the default placement

TEST(Key_frames, Two_key_frames_reproduced_at_zero_and_one)
{
  const Mesh k0 = mesh(closed_tube(0., 0.));
  const Mesh k1 = mesh(isi_support::rotated(closed_tube(2.5, 1.), 0.6, 0.0, 0.8, 1.3));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  EXPECT_EQ(interpolation.number_of_key_frames(), 2u);
  const double diagonal = bbox_diagonal(positions(k0));
  EXPECT_LE(max_distance(in_between(interpolation, k0, 0.), positions(k0)), 1e-9 * diagonal);
  EXPECT_LE(max_distance(in_between(interpolation, k0, 1.), positions(k1)), 1e-9 * diagonal);
}

TEST(Key_frames, Three_key_frames_reproduced_at_zero_one_and_two)
{
  const std::vector<Mesh> keys = {mesh(closed_tube(0., 0.)), mesh(closed_tube(1.5, 0.5)),
                                  mesh(isi_support::rotated(closed_tube(3., -0.5), 0., 1., 0., 2.))};
  Interpolation interpolation(keys[0]);
  for(const Mesh& k : keys) interpolation.add_key_frame(k);
  const double diagonal = bbox_diagonal(positions(keys[0]));
  for(std::size_t i = 0; i < 3; ++i)
    EXPECT_LE(max_distance(in_between(interpolation, keys[0], double(i)), positions(keys[i])), 1e-9 * diagonal)
      << "t = " << i;
  // A time between keys 1 and 2 blends exactly those two.
  const Positions a = in_between(interpolation, keys[0], 1.5);
  const Positions b = blended(interpolation, keys[0], {0., 0.5, 0.5});
  EXPECT_LE(max_distance(a, b), 1e-12 * diagonal);
  EXPECT_TRUE(all_finite(a));
}

// The in-betweens move continuously along the time curve: no step between neighbouring
// in-betweens (t step 1e-3) more than 3 times both its neighbours', except at the key-frames of
// the piecewise-linear curve, where the speed changes by design. The sequence (straight, bent by
// 180 degrees, bent by -90) has in-betweens whose alignment onto the far key-frame is nearly
// ambiguous: the placement faded it out instead of letting it jump.
TEST(Key_frames, In_betweens_move_continuously_along_the_time_curve)
{
  const Mesh k0 = mesh(isi_support::bent_tube(8, 16, 0.3, 4., 0.));
  const Mesh k1 = mesh(isi_support::bent_tube(8, 16, 0.3, 4., PI));
  const Mesh k2 = mesh(isi_support::bent_tube(8, 16, 0.3, 4., -0.5 * PI));
  Interpolation interpolation(k0);
  for(const Mesh* k : {&k0, &k1, &k2}) interpolation.add_key_frame(*k);
  const double diagonal = bbox_diagonal(positions(k0));
  std::vector<double> steps;
  std::vector<double> times;
  Positions previous = in_between(interpolation, k0, 0.);
  for(int i = 1; i <= 2000; ++i) {
    const double t = 1e-3 * double(i);
    const Positions P = in_between(interpolation, k0, t);
    steps.push_back(max_distance(P, previous) / diagonal);
    times.push_back(t - 0.5e-3);
    previous = P;
  }
  double worst = 0., largest = 0.;
  for(std::size_t i = 1; i + 1 < steps.size(); ++i) {
    largest = (std::max)(largest, steps[i]);
    if(std::abs(times[i] - 1.) < 2e-3) continue; // the key-frame in the middle
    worst = (std::max)(worst, steps[i] / (std::max)(steps[i - 1], steps[i + 1]));
  }
  report_figure("tube_0_180_m90_largest_step_over_diagonal", largest);
  report_figure("tube_0_180_m90_largest_step_over_its_neighbours", worst);
  EXPECT_LE(worst, 3.);
  EXPECT_LE(largest, 0.02);
}

TEST(Key_frames, Each_component_is_placed_on_its_own)
{
  const Triangle_soup s0 = two_components();
  // Key 1: the tube bends and turns one way, the strip unrolls and moves elsewhere.
  const Triangle_soup s1 = concatenated(isi_support::rotated(closed_tube(1., 0.), 1., 0., 0., 0.8),
                                        translated(open_strip(0.4 * PI), -2., 5., 1.));
  const Mesh k0 = mesh(s0), k1 = mesh(s1);
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  const double diagonal = bbox_diagonal(positions(k0));
  EXPECT_LE(max_distance(in_between(interpolation, k0, 0.), positions(k0)), 1e-9 * diagonal);
  EXPECT_LE(max_distance(in_between(interpolation, k0, 1.), positions(k1)), 1e-9 * diagonal);
}

TEST(Key_frames, Reconstruction_of_a_key_frames_coordinates_is_placed_like_key_frame_zero)
{
  const Mesh k0 = mesh(open_tube(0.)), k1 = mesh(open_tube(2.));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  Mesh out(k0);
  reconstruct(interpolation, k0, key_frame_coordinates(interpolation, k0, 0), get(CGAL::vertex_point, out));
  EXPECT_LE(max_distance(positions(out), positions(k0)), 1e-9 * bbox_diagonal(positions(k0)));
  // Key-frame 1's shape is rebuilt exactly, placed like key-frame 0.
  reconstruct(interpolation, k0, key_frame_coordinates(interpolation, k0, 1), get(CGAL::vertex_point, out));
  EXPECT_LE(rigid_distance(positions(out), positions(k1)), 1e-9 * bbox_diagonal(positions(k1)));
}

TEST(Key_frames, Error_measure_is_zero_on_a_key_frame)
{
  const Mesh k0 = mesh(closed_tube());
  const Coordinates x = coordinates_of(k0);
  const ISI::Distortion e = distortion(k0, x);
  EXPECT_EQ(e.edge_length_max, 0.);
  EXPECT_EQ(e.dihedral_max, 0.);
  // And it sees a difference where there is one.
  const ISI::Distortion f = distortion(mesh(closed_tube(0.5)), x);
  EXPECT_GT(f.edge_length_rms, 1e-3);
  EXPECT_GT(f.dihedral_max, 1e-2);
}

// =============================================================================================
// Rigid key-frames give rigid in-betweens

TEST(Rigid, Mesh_and_rotated_copy_give_rigid_in_betweens)
{
  const Triangle_soup s0 = closed_tube();
  const Eigen::Vector3d axis = Eigen::Vector3d(1., 2., 3.).normalized();
  const double angle = 2.5;
  const Eigen::Vector3d shift(3., -1., 2.);
  const Triangle_soup s1 = translated(isi_support::rotated(s0, axis.x(), axis.y(), axis.z(), angle),
                                      shift.x(), shift.y(), shift.z());
  const Mesh k0 = mesh(s0), k1 = mesh(s1);
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  const Positions P0 = positions(k0);
  const double diagonal = bbox_diagonal(P0);
  const Coordinates x0 = coordinates_of(k0);
  const Eigen::Vector3d c0 = P0.rowwise().mean(), c1 = positions(k1).rowwise().mean();
  double worst_length = 0., worst_position = 0.;
  for(double t : {0.25, 0.5, 0.75, -0.5, 1.5}) {
    SCOPED_TRACE(t);
    const Positions P = in_between(interpolation, k0, t);
    ASSERT_TRUE(all_finite(P));
    const double dl = max_relative_length_difference(coordinates_of(with_positions(k0, P)), x0);
    EXPECT_LE(dl, 1e-9);
    worst_length = (std::max)(worst_length, dl);
    // The placement is the screw blend: rotation by t * angle about the axis, centroid lerped.
    const Eigen::Matrix3d R = Eigen::AngleAxisd(t * angle, axis).toRotationMatrix();
    Positions expected(3, P0.cols());
    for(Eigen::Index i = 0; i < P0.cols(); ++i) expected.col(i) = R * (P0.col(i) - c0) + (1. - t) * c0 + t * c1;
    const double dp = max_distance(P, expected);
    EXPECT_LE(dp, 1e-9 * diagonal);
    worst_position = (std::max)(worst_position, dp / diagonal);
  }
  report_figure("rigid_tube_max_relative_edge_length_change", worst_length);
  report_figure("rigid_tube_max_distance_to_screw_motion_over_diagonal", worst_position);
}

// =============================================================================================
// Exact isometry: a flat strip and the same strip rolled into most of a cylinder

TEST(Isometry, Flat_strip_to_rolled_strip_keeps_lengths_and_beats_lerp)
{
  const Mesh k0 = mesh(isi_support::rolled_strip(60, 10, 6., 1., 0.));
  const Mesh k1 = mesh(isi_support::rolled_strip(60, 10, 6., 1., 1.8 * PI));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  const Coordinates target = blended_coordinates(interpolation, k0, {0.5, 0.5});
  const Positions P = in_between(interpolation, k0, 0.5);
  ASSERT_TRUE(all_finite(P));
  const ISI::Distortion iic = distortion(with_positions(k0, P), target);
  const double lerp_rms = rms_error(k0, lerp(positions(k0), positions(k1), 0.5), target);
  report_figure("strip_rms_edge_error_iic_percent", 100. * iic.edge_length_rms);
  report_figure("strip_rms_edge_error_lerp_percent", 100. * lerp_rms);
  report_figure("strip_max_dihedral_error_iic_rad", iic.dihedral_max);
  EXPECT_LT(iic.edge_length_rms, 1e-3);
  EXPECT_GT(lerp_rms, 0.1);
  // The shape is the half-rolled strip, not just any surface with the right lengths.
  const double d = rigid_distance(P, positions(mesh(isi_support::rolled_strip(60, 10, 6., 1., 0.9 * PI))));
  report_figure("strip_distance_to_half_rolled_strip_over_diagonal", d / bbox_diagonal(positions(k0)));
  EXPECT_LT(d, 1e-2 * bbox_diagonal(positions(k0)));
}

TEST(Isometry, Blended_in_plane_angle_mode_also_keeps_the_strip_isometric)
{
  Options options;
  options.in_plane_angle = ISI::In_plane_angle::BLENDED;
  const Mesh k0 = mesh(isi_support::rolled_strip(60, 10, 6., 1., 0.));
  const Mesh k1 = mesh(isi_support::rolled_strip(60, 10, 6., 1., 1.8 * PI));
  Interpolation interpolation(k0, options);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  const Coordinates target = blended_coordinates(interpolation, k0, {0.5, 0.5});
  const double rms = rms_error(k0, in_between(interpolation, k0, 0.5), target);
  report_figure("strip_rms_edge_error_blended_phi_percent", 100. * rms);
  EXPECT_LT(rms, 1e-3);
  const double diagonal = bbox_diagonal(positions(k0));
  EXPECT_LE(max_distance(in_between(interpolation, k0, 0.), positions(k0)), 1e-9 * diagonal);
  EXPECT_LE(max_distance(in_between(interpolation, k0, 1.), positions(k1)), 1e-9 * diagonal);
}

// =============================================================================================
// Angle wrapping: theta near +-pi, phi crossing 0 / 2 pi

TEST(Angle_wrap, Hinge_folded_past_pi_follows_the_short_way)
{
  // Key 0 folded to pi - 0.15, key 1 to pi + 0.15: theta jumps from about +pi to about -pi.
  // The in-betweens must fold through pi (a raw average of theta would open the hinge flat).
  const double a0 = PI - 0.15, a1 = PI + 0.15;
  const Mesh k0 = mesh(hinge(a0)), k1 = mesh(hinge(a1));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  std::size_t hinge_edge = 0;
  const auto& x0 = key_frame_coordinates(interpolation, k0, 0);
  const auto& x1 = key_frame_coordinates(interpolation, k0, 1);
  while(x0.is_border[hinge_edge]) ++hinge_edge;
  // The case is what it claims: the two keys are on either side of the branch cut.
  ASSERT_GT(std::abs(x0.dihedral_angles[hinge_edge]), PI - 0.2);
  ASSERT_GT(std::abs(x1.dihedral_angles[hinge_edge]), PI - 0.2);
  ASSERT_LT(x0.dihedral_angles[hinge_edge] * x1.dihedral_angles[hinge_edge], 0.);

  const double diagonal = bbox_diagonal(positions(k0));
  for(double t : {0., 0.25, 0.5, 0.75, 1.}) {
    SCOPED_TRACE(t);
    const Coordinates xt = blended_coordinates(interpolation, k0, {1. - t, t});
    EXPECT_NEAR(angle_distance(xt.dihedral_angles[hinge_edge], x0.dihedral_angles[hinge_edge]), t * 0.3, 1e-12);
    const Positions P = in_between(interpolation, k0, t);
    ASSERT_TRUE(all_finite(P));
    // Lengths are equal in both keys, so the in-between is the hinge folded to the lerped angle.
    EXPECT_LE(rigid_distance(P, positions(hinge(a0 + t * (a1 - a0)))), 1e-9 * diagonal);
    EXPECT_LE(max_relative_length_difference(coordinates_of(with_positions(k0, P)), x0),
              1e-9);
  }
}

TEST(Angle_wrap, Accordion_folded_through_pi_stays_isometric)
{
  // Every fold line of the accordion has |theta| near pi, with alternating signs, and crosses
  // the branch cut between the keys.
  const double f0 = PI - 0.15, f1 = PI + 0.15;
  const Mesh k0 = mesh(accordion(8, f0)), k1 = mesh(accordion(8, f1));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  const double diagonal = bbox_diagonal(positions(k0));
  const auto& x0 = key_frame_coordinates(interpolation, k0, 0);
  std::size_t near_pi = 0;
  for(std::size_t k = 0; k < x0.number_of_edges(); ++k)
    if(!x0.is_border[k] && std::abs(x0.dihedral_angles[k]) > PI - 0.2) ++near_pi;
  ASSERT_EQ(near_pi, 7u); // the 7 fold lines
  for(double t : {0.3, 0.5, 0.8}) {
    SCOPED_TRACE(t);
    const Positions P = in_between(interpolation, k0, t);
    ASSERT_TRUE(all_finite(P));
    EXPECT_LE(rigid_distance(P, positions(accordion(8, f0 + t * (f1 - f0)))), 1e-9 * diagonal);
    EXPECT_LE(max_relative_length_difference(coordinates_of(with_positions(k0, P)), x0),
              1e-9);
  }
}

namespace {

/// Two triangles L = {A, B, C} and R = {D, A, C} sharing the edge A-C, where D = (-1, delta):
/// the edge D->A is almost parallel to A->B, turned by -delta or +delta, so with suitable first
/// halfedges (h0 = D->A in R, A->B in L) phi is about delta in one key-frame and about
/// 2 pi - delta in the other. R is then
/// folded about A-C by `fold`. `rotation_L` and `rotation_R` rotate the vertex listings of the
/// faces, which chooses their first halfedges.
Triangle_soup phi_case(double delta, double fold, int rotation_L, int rotation_R)
{
  const Eigen::Vector3d A(0., 0., 0.), C(1., 1., 0.);
  Eigen::Vector3d D(-1., delta, 0.);
  D = A + Eigen::AngleAxisd(fold, (C - A).normalized()) * (D - A);
  Triangle_soup s;
  s.points = {{0., 0., 0.}, {1., 0., 0.}, {1., 1., 0.}, {D.x(), D.y(), D.z()}};
  std::array<std::size_t, 3> L = {0, 1, 2}, R = {3, 0, 2};
  std::rotate(L.begin(), L.begin() + rotation_L, L.end());
  std::rotate(R.begin(), R.begin() + rotation_R, R.end());
  s.triangles = {L, R};
  return s;
}

} // namespace

TEST(Angle_wrap, In_plane_angle_crossing_zero_is_blended_the_short_way)
{
  const double delta = 0.1;
  // Find the listing whose first halfedges put phi on either side of 0 / 2 pi; which halfedge
  // is halfedge(f) is the data structure's choice.
  int found_L = -1, found_R = -1;
  std::size_t edge = 0;
  for(int rl = 0; rl < 3 && found_L < 0; ++rl)
    for(int rr = 0; rr < 3 && found_L < 0; ++rr) {
      const auto x0 = coordinates_of(mesh(phi_case(-delta, 0.6, rl, rr)));
      const auto x1 = coordinates_of(mesh(phi_case(delta, 0.2, rl, rr)));
      for(std::size_t k = 0; k < x0.number_of_edges(); ++k)
        if(!x0.is_border[k] && ((x0.in_plane_angles[k] < 2. * delta && x1.in_plane_angles[k] > 2. * PI - 2. * delta) ||
                                (x1.in_plane_angles[k] < 2. * delta && x0.in_plane_angles[k] > 2. * PI - 2. * delta))) {
          found_L = rl;
          found_R = rr;
          edge = k;
        }
    }
  ASSERT_GE(found_L, 0) << "no vertex listing gives phi near 0 in one key and near 2 pi in the other";

  for(ISI::In_plane_angle mode : {ISI::In_plane_angle::CONSISTENT, ISI::In_plane_angle::BLENDED}) {
    const bool is_blended = mode == ISI::In_plane_angle::BLENDED;
    SCOPED_TRACE(is_blended ? "blended phi" : "consistent phi");
    Options options;
    options.in_plane_angle = mode;
    const Mesh k0 = mesh(phi_case(-delta, 0.6, found_L, found_R)), k1 = mesh(phi_case(delta, 0.2, found_L, found_R));
    Interpolation interpolation(k0, options);
    interpolation.add_key_frame(k0);
    interpolation.add_key_frame(k1);
    const double diagonal = bbox_diagonal(positions(k0));
    EXPECT_LE(max_distance(in_between(interpolation, k0, 0.), positions(k0)), 1e-9 * diagonal);
    EXPECT_LE(max_distance(in_between(interpolation, k0, 1.), positions(k1)), 1e-9 * diagonal);

    const Coordinates target = blended_coordinates(interpolation, k0, {0.5, 0.5});
    // A lerp of the raw angles would give about pi; the short way gives about 0.
    EXPECT_LT(angle_distance(target.in_plane_angles[edge], 0.), delta);
    const Coordinates x0 = key_frame_coordinates(interpolation, k0, 0), x1 = key_frame_coordinates(interpolation, k0, 1);
    EXPECT_NEAR(target.dihedral_angles[edge],
                x0.dihedral_angles[edge] + 0.5 * (x1.dihedral_angles[edge] - x0.dihedral_angles[edge]), 1e-12);
    const Positions P = in_between(interpolation, k0, 0.5);
    ASSERT_TRUE(all_finite(P));
    const Coordinates xr = coordinates_of(with_positions(k0, P));
    EXPECT_LT(angle_distance(xr.in_plane_angles[edge], 0.), delta);
    EXPECT_LT(angle_distance(xr.dihedral_angles[edge], target.dihedral_angles[edge]), is_blended ? 1e-2 : 1e-9);
    // Two faces, one interior edge: with consistent phi the blend is integrable, hence exact.
    EXPECT_LE(max_relative_length_difference(xr, target), is_blended ? 1e-2 : 1e-9);
  }
}

// =============================================================================================
// Mesh data structures: Surface_mesh and Polyhedron_3 with and without ids

namespace {

template <typename TriangleMesh>
Positions in_between_on(const Triangle_soup& s0, const Triangle_soup& s1, double t, const Options& options = Options())
{
  const TriangleMesh k0 = isi_support::to_mesh<TriangleMesh>(s0), k1 = isi_support::to_mesh<TriangleMesh>(s1);
  CGAL::Isometric_shape_interpolation<TriangleMesh> interpolation(k0, options);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  TriangleMesh out = isi_support::to_mesh<TriangleMesh>(s0);
  interpolation.interpolate(t, out);
  return positions(out);
}

} // namespace

TEST(Data_structures, Surface_mesh_and_polyhedron_give_the_same_in_between)
{
  typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
  typedef CGAL::Polyhedron_3<Kernel, CGAL::Polyhedron_items_with_id_3> Polyhedron_with_id;
  // A non-isometric morph of a mesh with two components, so the least-squares solves matter.
  const Triangle_soup s0 = two_components(0., 0.3 * PI);
  const Triangle_soup s1 = concatenated(closed_tube(2.5, 1.), translated(open_strip(1.5 * PI), 2., 1., 0.));
  for(const Options& options : {Options(), [] { Options o; o.placement = ISI::Placement::ANCHOR; o.refinement_iterations = 2; return o; }()}) {
    const Positions a = in_between_on<Mesh>(s0, s1, 0.4, options);
    const Positions b = in_between_on<Polyhedron>(s0, s1, 0.4, options);
    const Positions c = in_between_on<Polyhedron_with_id>(s0, s1, 0.4, options);
    const double diagonal = bbox_diagonal(a);
    ASSERT_TRUE(all_finite(a));
    EXPECT_LE(max_distance(a, b), 1e-12 * diagonal);
    EXPECT_LE(max_distance(a, c), 1e-12 * diagonal);
    report_figure("surface_mesh_vs_polyhedron_max_distance_over_diagonal", max_distance(a, b) / diagonal);
  }
}

TEST(Data_structures, Free_function_gives_the_class_result)
{
  const Mesh k0 = mesh(open_tube(0.)), k1 = mesh(open_tube(2.5));
  Mesh out;
  const auto report = ISI::interpolate_isometrically(k0, k1, 0.3, out);
  EXPECT_EQ(report.number_of_clamped_faces, 0u);
  ASSERT_EQ(num_vertices(out), num_vertices(k0));
  ASSERT_EQ(num_faces(out), num_faces(k0));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  EXPECT_LE(max_distance(positions(out), in_between(interpolation, k0, 0.3)), 1e-12 * bbox_diagonal(positions(k0)));
}

TEST(Data_structures, Key_frame_through_a_vertex_point_map)
{
  const Mesh k0 = mesh(open_tube(0.)), k1 = mesh(open_tube(2.5));
  // Key-frame 1 as points of the reference's vertices, through a property map of the reference.
  Mesh holder(k0);
  auto vpm = get(CGAL::vertex_point, holder);
  const Positions P1 = positions(k1);
  Eigen::Index i = 0;
  for(auto v : vertices(holder)) { put(vpm, v, Point_3(P1(0, i), P1(1, i), P1(2, i))); ++i; }
  Interpolation a(k0), b(k0);
  a.add_key_frame(k0);
  a.add_key_frame(k1);
  b.add_key_frame(k0);
  b.add_key_frame(get(CGAL::vertex_point, static_cast<const Mesh&>(holder)));
  EXPECT_LE(max_distance(in_between(a, k0, 0.6), in_between(b, k0, 0.6)), 1e-14 * bbox_diagonal(P1));
}

// =============================================================================================
// Value semantics: the object holds factorizations whose solvers point into it

namespace {

/// A non-isometric pair, so that the conjugate-gradient frame solve iterates.
std::vector<Mesh> value_semantics_key_frames()
{
  return {mesh(closed_tube(0., 0.)), mesh(closed_tube(2., 1.))};
}

Interpolation make_interpolation(const std::vector<Mesh>& keys, const Options& options = Options())
{
  Interpolation interpolation(keys[0], options);
  for(const Mesh& k : keys) interpolation.add_key_frame(k);
  return interpolation; // a move (or elided): factories are an ordinary use
}

/// Bitwise equality of two shapes: a moved object must be the same object, not a close one.
void expect_identical(const Positions& a, const Positions& b)
{
  ASSERT_EQ(a.cols(), b.cols());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * std::size_t(a.size())));
}

} // namespace

TEST(Value_semantics, Not_copyable_but_movable)
{
  static_assert(!std::is_copy_constructible<Interpolation>::value, "it holds factorizations");
  static_assert(!std::is_copy_assignable<Interpolation>::value, "it holds factorizations");
  static_assert(std::is_nothrow_move_constructible<Interpolation>::value, "containers move it");
  static_assert(std::is_move_assignable<Interpolation>::value, "");
}

TEST(Value_semantics, A_vector_that_reallocates_gives_the_in_betweens_of_fresh_objects)
{
  const std::vector<Mesh> keys = value_semantics_key_frames();
  for(ISI::Frame_solver solver : {ISI::Frame_solver::CONJUGATE_GRADIENT, ISI::Frame_solver::DIRECT}) {
    Options options;
    options.frame_solver = solver;
    options.polish = true; // the polish keeps pointers too
    options.polish_iterations = 2;
    Interpolation fresh = make_interpolation(keys, options);
    const Positions expected = in_between(fresh, keys[0], 0.5);
    std::vector<Interpolation> interpolations;
    for(int i = 0; i < 4; ++i) interpolations.push_back(make_interpolation(keys, options)); // reallocates
    interpolations.insert(interpolations.begin(), make_interpolation(keys, options));       // moves every element
    for(Interpolation& interpolation : interpolations) expect_identical(in_between(interpolation, keys[0], 0.5), expected);
  }
}

TEST(Value_semantics, A_moved_from_object_assigned_again_works)
{
  const std::vector<Mesh> keys = value_semantics_key_frames();
  Interpolation a = make_interpolation(keys);
  const Positions expected = in_between(a, keys[0], 0.3);
  Interpolation b(std::move(a));
  expect_identical(in_between(b, keys[0], 0.3), expected);
  a = std::move(b); // the moved-from object takes a state again
  expect_identical(in_between(a, keys[0], 0.3), expected);
  // Assigning over a working object replaces it whole: its own set-up is released.
  Interpolation c = make_interpolation({mesh(open_tube(0.)), mesh(open_tube(2.))});
  c = std::move(a);
  expect_identical(in_between(c, keys[0], 0.3), expected);
  EXPECT_EQ(c.number_of_key_frames(), 2u);
}

// =============================================================================================
// Named parameters: every mesh may bring its own point map

TEST(Named_parameters, Point_maps_of_each_mesh_are_read_and_written)
{
  const Mesh k0 = mesh(open_tube(0.)), k1 = mesh(open_tube(2.5));
  // Key-frame 1's points live in a second property of the reference mesh, not in its points.
  Mesh holder(k0);
  auto other_points = holder.add_property_map<Mesh::Vertex_index, Point_3>("v:other_points").first;
  const Positions P1 = positions(k1);
  Eigen::Index i = 0;
  for(auto v : vertices(holder)) other_points[v] = Point_3(P1(0, i), P1(1, i), P1(2, i)), ++i;

  Interpolation expected(k0);
  expected.add_key_frame(k0);
  expected.add_key_frame(k1);
  const Positions reference = in_between(expected, k0, 0.6);
  const double diagonal = bbox_diagonal(P1);

  // The class: add_key_frame(mesh, np) and interpolate(t, mesh, np).
  Interpolation interpolation(holder);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(holder, CGAL::parameters::vertex_point_map(other_points));
  Mesh out(holder);
  auto out_points = out.add_property_map<Mesh::Vertex_index, Point_3>("v:out_points").first;
  interpolation.interpolate(0.6, out, CGAL::parameters::vertex_point_map(out_points));
  Positions written(3, Eigen::Index(num_vertices(out)));
  i = 0;
  for(auto v : vertices(out)) written.col(i++) = Eigen::Vector3d(out_points[v].x(), out_points[v].y(), out_points[v].z());
  EXPECT_LE(max_distance(written, reference), 1e-14 * diagonal);
  EXPECT_EQ(max_distance(positions(out), positions(holder)), 0.) << "the points of the output were not to change";

  // The free function: np_source, np_target.
  Mesh result;
  ISI::interpolate_isometrically(k0, holder, 0.6, result, Options(), CGAL::parameters::default_values(),
                                 CGAL::parameters::vertex_point_map(other_points));
  EXPECT_LE(max_distance(positions(result), reference), 1e-14 * diagonal);

  // The coordinates through a point map other than the points.
  const Coordinates direct = coordinates_of(k1);
  Edge_coordinate_storage<Mesh> storage;
  ISI::compute_isometry_invariant_coordinates(holder, edge_map<Mesh>(storage), CGAL::parameters::vertex_point_map(other_points));
  EXPECT_LE(max_relative_length_difference(to_arrays(holder, storage), direct), 1e-15);
}

// =============================================================================================
// Solver traits

namespace {

typedef CGAL::Eigen_sparse_matrix<double>::EigenType Eigen_matrix;
typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen_matrix>> SparseLU_traits;
#ifdef CGAL_ISI_HAS_CHOLMOD
typedef CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<Eigen_matrix>> Cholmod_traits;
#endif

/// A model of SparseLinearAlgebraWithFactorTraits_d that is not a CGAL::Eigen_solver_traits,
/// so the package can only use what the concept guarantees (factor, linear_solver).
/// It counts its factorizations, to show that the package went through this generic path.
struct Generic_traits : CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen_matrix>>
{
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen_matrix>> Base;
  static std::size_t& number_of_factorizations()
  {
    static std::size_t n = 0;
    return n;
  }
  bool factor(const Matrix& A, NT& D)
  {
    ++number_of_factorizations();
    return Base::factor(A, D);
  }
};

template <typename SolverTraits>
Positions in_between_with(const Mesh& k0, const Mesh& k1, double t, const Options& options)
{
  CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, SolverTraits> interpolation(k0, options);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  return in_between(interpolation, k0, t);
}

} // namespace

TEST(Solver_traits, Other_solvers_give_the_same_in_between)
{
  const Mesh k0 = mesh(two_components(0., 0.3 * PI));
  const Mesh k1 = mesh(concatenated(closed_tube(2.5, 1.), translated(open_strip(1.5 * PI), 2., 1., 0.)));
  // Both frame solvers: the direct one factors the frame system with the traits, the
  // conjugate-gradient one (the default) factors its dual-graph preconditioner with them.
  std::vector<Options> all_options;
  for(ISI::Frame_solver frame_solver : {ISI::Frame_solver::CONJUGATE_GRADIENT, ISI::Frame_solver::DIRECT})
    for(unsigned int iterations : {0u, 2u}) {
      Options o;
      o.frame_solver = frame_solver;
      o.refinement_iterations = iterations;
      all_options.push_back(o);
    }
  for(const Options& options : all_options) {
    SCOPED_TRACE(std::string(options.frame_solver == ISI::Frame_solver::DIRECT ? "direct" : "conjugate gradient") +
                 " frame solver, refinement iterations " + std::to_string(options.refinement_iterations));
    const Positions reference = in_between_with<CGAL::Default>(k0, k1, 0.4, options);
    ASSERT_TRUE(all_finite(reference));
    const double diagonal = bbox_diagonal(reference);
    const Positions lu = in_between_with<SparseLU_traits>(k0, k1, 0.4, options);
    EXPECT_LE(max_distance(reference, lu), 1e-9 * diagonal);
    report_figure("sparse_lu_vs_ldlt_max_distance_over_diagonal", max_distance(reference, lu) / diagonal);
    Generic_traits::number_of_factorizations() = 0;
    const Positions generic = in_between_with<Generic_traits>(k0, k1, 0.4, options);
    EXPECT_GT(Generic_traits::number_of_factorizations(), 0u) << "the generic traits were not used";
    EXPECT_LE(max_distance(reference, generic), 1e-9 * diagonal);
#ifdef CGAL_ISI_HAS_CHOLMOD
    const Positions cholmod = in_between_with<Cholmod_traits>(k0, k1, 0.4, options);
    EXPECT_LE(max_distance(reference, cholmod), 1e-9 * diagonal);
    report_figure("cholmod_vs_ldlt_max_distance_over_diagonal", max_distance(reference, cholmod) / diagonal);
#else
    std::cout << "CHOLMOD not found: the CHOLMOD traits are not tested" << std::endl;
#endif
  }
}

TEST(Solver_traits, Repeated_in_betweens_reuse_the_factorizations_correctly)
{
  // The frame system is refactored per in-between on a fixed pattern: a second call with
  // other weights, then the first weights again, must give the first result again.
  const Mesh k0 = mesh(closed_tube(0., 0.)), k1 = mesh(closed_tube(2.5, 1.));
  Options options;
  options.frame_solver = ISI::Frame_solver::DIRECT;
  CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, SparseLU_traits> lu(k0, options);
  Interpolation ldlt(k0, options);
  for(Mesh const* k : {&k0, &k1}) { lu.add_key_frame(*k); ldlt.add_key_frame(*k); }
  const Positions a = in_between(ldlt, k0, 0.3);
  in_between(ldlt, k0, 0.9);
  EXPECT_LE(max_distance(a, in_between(ldlt, k0, 0.3)), 1e-14 * bbox_diagonal(a));
  const Positions b = in_between(lu, k0, 0.3);
  in_between(lu, k0, 0.9);
  EXPECT_LE(max_distance(b, in_between(lu, k0, 0.3)), 1e-14 * bbox_diagonal(a));
}

// =============================================================================================
// Options

TEST(Options, Anchor_placement_fixes_the_anchor_and_gives_the_same_shape)
{
  const Mesh k0 = mesh(closed_tube(0., 0.));
  const Mesh k1 = mesh(isi_support::rotated(closed_tube(2., 1.), 0., 0., 1., 0.7));
  const double diagonal = bbox_diagonal(positions(k0));
  for(std::size_t anchor : {std::size_t(0), std::size_t(300)}) {
    SCOPED_TRACE(anchor);
    Options options;
    options.placement = ISI::Placement::ANCHOR;
    const std::vector<Mesh::Face_index> anchor_faces = {*std::next(faces(k0).begin(), std::ptrdiff_t(anchor))};
    Interpolation by_anchor(k0, anchor_faces, options);
    ASSERT_EQ(by_anchor.anchor_faces().size(), 1u);
    EXPECT_EQ(by_anchor.anchor_faces()[0], anchor_faces[0]);
    by_anchor.add_key_frame(k0);
    by_anchor.add_key_frame(k1);
    // Key-frames are reproduced: their coordinates are integrable and the anchor is theirs.
    EXPECT_LE(max_distance(in_between(by_anchor, k0, 0.), positions(k0)), 1e-9 * diagonal);
    EXPECT_LE(max_distance(in_between(by_anchor, k0, 1.), positions(k1)), 1e-9 * diagonal);

    // The anchor vertex (source of halfedge(anchor face)) is at the blend of its key positions.
    auto f = *std::next(faces(k0).begin(), std::ptrdiff_t(anchor));
    const auto anchor_vertex = source(halfedge(f, k0), k0);
    const std::size_t v = std::size_t(std::distance(vertices(k0).begin(), std::find(vertices(k0).begin(), vertices(k0).end(), anchor_vertex)));
    for(double t : {0.3, 0.5}) {
      const Positions P = in_between(by_anchor, k0, t);
      const Eigen::Vector3d expected = (1. - t) * positions(k0).col(Eigen::Index(v)) + t * positions(k1).col(Eigen::Index(v));
      EXPECT_LE((P.col(Eigen::Index(v)) - expected).norm(), 1e-12 * diagonal) << "t = " << t;
    }

    // Placement changes the rigid motion only: same shape as the default placement with the same anchors.
    Options same_anchors = options;
    same_anchors.placement = ISI::Placement::KEY_FRAME_ALIGNMENT;
    Interpolation by_alignment(k0, anchor_faces, same_anchors);
    by_alignment.add_key_frame(k0);
    by_alignment.add_key_frame(k1);
    const Positions a = in_between(by_anchor, k0, 0.5), b = in_between(by_alignment, k0, 0.5);
    EXPECT_LE(rigid_distance(a, b), 1e-9 * diagonal);
    EXPECT_GT(max_distance(a, b), 1e-6 * diagonal) << "both placements put the in-between at the same place";
  }
}

TEST(Options, Anchor_faces_do_not_matter_for_integrable_blends)
{
  // Rigid key-frames: every blend is integrable, so any anchor gives the same in-between.
  const Triangle_soup s0 = two_components();
  const Mesh k0 = mesh(s0), k1 = mesh(translated(isi_support::rotated(s0, 0., 1., 0., 1.), 1., 2., 3.));
  const std::size_t tube_faces = closed_tube().triangles.size();
  auto face = [&](std::size_t i) { return *std::next(faces(k0).begin(), std::ptrdiff_t(i)); };
  Interpolation custom(k0, std::vector<Mesh::Face_index>{face(tube_faces + 17), face(123)}, Options()), standard(k0);
  ASSERT_EQ(custom.anchor_faces().size(), 2u);
  EXPECT_EQ(custom.anchor_faces()[0], face(123));            // component 0 is the tube
  EXPECT_EQ(custom.anchor_faces()[1], face(tube_faces + 17)); // component 1 is the strip
  for(Interpolation* i : {&custom, &standard}) { i->add_key_frame(k0); i->add_key_frame(k1); }
  const double diagonal = bbox_diagonal(positions(k0));
  EXPECT_LE(max_distance(in_between(custom, k0, 0.4), in_between(standard, k0, 0.4)), 1e-9 * diagonal);
  EXPECT_LE(max_distance(in_between(custom, k0, 1.), positions(k1)), 1e-9 * diagonal);
}

TEST(Options, Refinement_does_not_increase_the_edge_length_error)
{
  // A strongly non-isometric morph: a straight tube into a 270 degree bend.
  const Mesh k0 = mesh(open_tube(0.)), k1 = mesh(open_tube(1.5 * PI));
  double previous = 0.;
  for(unsigned int iterations : {0u, 1u, 4u}) {
    SCOPED_TRACE(iterations);
    Options options;
    options.refinement_iterations = iterations;
    Interpolation interpolation(k0, options);
    interpolation.add_key_frame(k0);
    interpolation.add_key_frame(k1);
    const Coordinates target = blended_coordinates(interpolation, k0, {0.5, 0.5});
    const Positions P = in_between(interpolation, k0, 0.5);
    ASSERT_TRUE(all_finite(P));
    const double rms = rms_error(k0, P, target);
    report_figure("bent_tube_rms_edge_error_percent_refinement_" + std::to_string(iterations), 100. * rms);
    if(iterations > 0) {
      EXPECT_LE(rms, previous * (1. + 1e-9));
    }
    previous = rms;
    const double diagonal = bbox_diagonal(positions(k0));
    EXPECT_LE(max_distance(in_between(interpolation, k0, 0.), positions(k0)), 1e-9 * diagonal);
    EXPECT_LE(max_distance(in_between(interpolation, k0, 1.), positions(k1)), 1e-9 * diagonal);
  }
}

TEST(Options, Catmull_Rom_weights_interpolate_and_are_smooth)
{
  const std::vector<Mesh> keys = {mesh(open_tube(0.)), mesh(open_tube(1.)), mesh(open_tube(2.5)), mesh(open_tube(1.5))};
  Options options;
  options.time_curve = ISI::Time_curve::CATMULL_ROM;
  Interpolation interpolation(keys[0], options);
  for(const Mesh& k : keys) interpolation.add_key_frame(k);
  for(double t = -1.; t <= 4.; t += 0.125) {
    const std::vector<double> w = interpolation.time_weights(t);
    ASSERT_EQ(w.size(), 4u);
    EXPECT_NEAR(std::accumulate(w.begin(), w.end(), 0.), 1., 1e-14) << "t = " << t;
  }
  for(std::size_t i = 0; i < 4; ++i) {
    const std::vector<double> w = interpolation.time_weights(double(i));
    for(std::size_t j = 0; j < 4; ++j) EXPECT_NEAR(w[j], i == j ? 1. : 0., 1e-15) << "t = " << i;
  }
  // C1 at the key-frames: one-sided difference quotients agree.
  const double h = 1e-6;
  for(double t : {1., 2.}) {
    const auto wm = interpolation.time_weights(t - h), w0 = interpolation.time_weights(t), wp = interpolation.time_weights(t + h);
    for(std::size_t j = 0; j < 4; ++j) EXPECT_NEAR((wp[j] - w0[j]) / h, (w0[j] - wm[j]) / h, 1e-4) << "t = " << t;
  }
  // It is a cubic, not the piecewise-linear curve, between the keys.
  const std::vector<double> w = interpolation.time_weights(1.5);
  EXPECT_GT(std::abs(w[0]) + std::abs(w[3]), 1e-3);
  const double diagonal = bbox_diagonal(positions(keys[0]));
  for(std::size_t i = 0; i < 4; ++i)
    EXPECT_LE(max_distance(in_between(interpolation, keys[0], double(i)), positions(keys[i])), 1e-9 * diagonal);
  EXPECT_TRUE(all_finite(in_between(interpolation, keys[0], 1.5)));
}

TEST(Options, Piecewise_linear_time_weights_extrapolate)
{
  const Mesh k0 = mesh(open_tube(0.));
  Interpolation interpolation(k0);
  for(int i = 0; i < 3; ++i) interpolation.add_key_frame(mesh(open_tube(double(i))));
  const std::vector<double> w = interpolation.time_weights(-0.5), v = interpolation.time_weights(2.5);
  EXPECT_NEAR(w[0], 1.5, 1e-15);
  EXPECT_NEAR(w[1], -0.5, 1e-15);
  EXPECT_EQ(w[2], 0.);
  EXPECT_EQ(v[0], 0.);
  EXPECT_NEAR(v[1], -0.5, 1e-15);
  EXPECT_NEAR(v[2], 1.5, 1e-15);
  const std::vector<double> u = interpolation.time_weights(1.25);
  EXPECT_EQ(u[0], 0.);
  EXPECT_NEAR(u[1], 0.75, 1e-15);
  EXPECT_NEAR(u[2], 0.25, 1e-15);
}

TEST(Options, Extrapolation_clamps_faces_and_never_gives_nan)
{
  // A triangle whose base shrinks from 1 to 0.5 while its sides shrink less: weights (5, -4)
  // give base 3 and sides 1.47, which violates the triangle inequality.
  Triangle_soup s0, s1;
  s0.points = {{0., 0., 0.}, {1., 0., 0.}, {0.5, 1., 0.}, {0.5, -1., 0.3}};
  s1.points = {{0., 0., 0.}, {0.5, 0., 0.}, {0.25, 1., 0.}, {0.25, -1., 0.3}};
  s0.triangles = s1.triangles = {{0, 1, 2}, {1, 0, 3}};
  const Mesh k0 = mesh(s0), k1 = mesh(s1);
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  Report report;
  const Positions P = blended(interpolation, k0, {5., -4.}, &report);
  EXPECT_TRUE(all_finite(P));
  EXPECT_GE(report.number_of_clamped_faces, 1u);
  report_figure("extrapolated_triangle_clamped_faces", double(report.number_of_clamped_faces));
  const Coordinates x = blended_coordinates(interpolation, k0, {5., -4.});
  for(std::size_t k = 0; k < x.number_of_edges(); ++k)
    EXPECT_TRUE(std::isfinite(x.lengths[k]) && std::isfinite(x.dihedral_angles[k]) && std::isfinite(x.in_plane_angles[k]));
  // Within range nothing is clamped.
  blended(interpolation, k0, {0.5, 0.5}, &report);
  EXPECT_EQ(report.number_of_clamped_faces, 0u);

  // A whole mesh extrapolated far: finite, and the clamped faces are counted, not hidden.
  const Mesh t0 = mesh(open_tube(0.)), t1 = mesh(open_tube(2.5));
  Interpolation tube(t0);
  tube.add_key_frame(t0);
  tube.add_key_frame(t1);
  const Positions Q = blended(tube, t0, {5., -4.}, &report);
  EXPECT_TRUE(all_finite(Q));
  report_figure("extrapolated_tube_clamped_faces", double(report.number_of_clamped_faces));
  EXPECT_LE(report.number_of_clamped_faces, num_faces(t0));
}

TEST(Options, Three_key_frames_with_blend_weights)
{
  // Example-based blending of three poses with arbitrary affine weights.
  const std::vector<Mesh> keys = {mesh(closed_tube(0., 0.)), mesh(closed_tube(1.5, 0.)), mesh(closed_tube(0., 1.5))};
  Interpolation interpolation(keys[0]);
  for(const Mesh& k : keys) interpolation.add_key_frame(k);
  const std::vector<double> w = {0.2, 0.5, 0.3};
  const Positions P = blended(interpolation, keys[0], w);
  ASSERT_TRUE(all_finite(P));
  const Coordinates target = blended_coordinates(interpolation, keys[0], w);
  std::vector<Coordinates> key;
  for(std::size_t i = 0; i < 3; ++i) key.push_back(key_frame_coordinates(interpolation, keys[0], i));
  // The blended lengths are the weighted sums.
  for(std::size_t k = 0; k < target.number_of_edges(); ++k) {
    double l = 0.;
    for(std::size_t i = 0; i < 3; ++i) l += w[i] * key[i].lengths[k];
    ASSERT_NEAR(target.lengths[k], l, 1e-14 * l);
  }
  const double rms = rms_error(keys[0], P, target);
  Positions lerped = w[0] * positions(keys[0]) + w[1] * positions(keys[1]) + w[2] * positions(keys[2]);
  const double lerp_rms = rms_error(keys[0], lerped, target);
  report_figure("three_key_blend_rms_edge_error_iic_percent", 100. * rms);
  report_figure("three_key_blend_rms_edge_error_lerp_percent", 100. * lerp_rms);
  EXPECT_LT(rms, lerp_rms);
}

// =============================================================================================
// Quality certificate: flipped faces and self-intersections of every in-between

namespace {

/// A strip of three unit-square panels (each 4 x 1 quads, width along y) folded about two lines
/// across it, both by `fold` radians the same way: the panels go in the directions 0, `fold`
/// and 2 `fold` of the x-z plane. Exactly isometric for every `fold`. Up to 120 degrees the
/// third panel stays clear of the first; beyond, it passes through it. At 130 degrees the
/// third panel crosses the first along the line x = 0.222, inside one quad of each panel and
/// away from their diagonals' crossings (at y = 0.89 and 0.11): three pairs of triangles
/// intersect (both lower, both upper, and the third's upper with the first's lower), none of
/// them only by touching, so rounding cannot change the count.
Triangle_soup folded_strip(double fold)
{
  const std::size_t along = 4, across = 1, n = 3 * along + 1;
  std::vector<std::array<double, 2>> polyline(1, {0., 0.});
  for(std::size_t i = 1; i < n; ++i) {
    const double direction = fold * double((i - 1) / along);
    polyline.push_back({polyline.back()[0] + std::cos(direction) / double(along),
                        polyline.back()[1] + std::sin(direction) / double(along)});
  }
  Triangle_soup s;
  for(std::size_t j = 0; j <= across; ++j)
    for(const auto& p : polyline) s.points.push_back({p[0], double(j) / double(across), p[1]});
  for(std::size_t j = 0; j < across; ++j)
    for(std::size_t i = 0; i + 1 < n; ++i) {
      const std::size_t a = j * n + i, b = a + 1, c = a + n + 1, d = a + n;
      s.triangles.push_back({a, b, c});
      s.triangles.push_back({a, c, d});
    }
  return s;
}

Options counting_self_intersections()
{
  Options options;
  options.count_self_intersections = true;
  return options;
}

} // namespace

TEST(Certificate, Key_frames_have_no_flipped_faces_and_no_self_intersections)
{
  const Mesh k0 = mesh(folded_strip(0.)), k1 = mesh(folded_strip(0.7));
  Interpolation interpolation(k0, counting_self_intersections());
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  for(double t : {0., 1.}) {
    Mesh out(k0);
    const Report report = interpolation.interpolate(t, out);
    EXPECT_EQ(report.number_of_flipped_faces, 0u) << "t = " << t;
    EXPECT_EQ(report.number_of_self_intersecting_face_pairs, 0u) << "t = " << t;
  }
  EXPECT_EQ(distortion(k1, coordinates_of(k1)).number_of_flipped_faces, 0u);
  EXPECT_EQ(ISI::count_self_intersecting_face_pairs(k1), 0u);
}

TEST(Certificate, Faces_on_a_fold_against_the_target_are_counted)
{
  // The strip folded by 130 degrees measured against the coordinates of the strip folded by
  // -130 degrees: its dihedral error is 260 degrees, or 100 modulo a turn, at the edges of the
  // two fold lines and 0 elsewhere. The faces on a fold are the faces of the edges whose
  // dihedral error, computed here from both shapes' coordinates, exceeds 90 degrees.
  const Mesh up = mesh(folded_strip(130. * PI / 180.)), down = mesh(folded_strip(-130. * PI / 180.));
  const Coordinates x_up = coordinates_of(up), x_down = coordinates_of(down);
  std::set<Mesh::Face_index> expected;
  std::size_t k = 0;
  for(Mesh::Edge_index e : edges(up)) {
    if(!x_up.is_border[k] && std::abs(std::remainder(x_up.dihedral_angles[k] - x_down.dihedral_angles[k], 2 * PI)) > PI / 2) {
      expected.insert(face(halfedge(e, up), up));
      expected.insert(face(opposite(halfedge(e, up), up), up));
    }
    ++k;
  }
  ASSERT_GE(expected.size(), 4u); // both fold lines, at least one edge each
  EXPECT_EQ(distortion(up, x_down).number_of_flipped_faces, expected.size());
  EXPECT_EQ(distortion(up, x_up).number_of_flipped_faces, 0u);
  // Folded by 80 degrees against 0: a dihedral error of 80 degrees is not a fold.
  EXPECT_EQ(distortion(mesh(folded_strip(80. * PI / 180.)), coordinates_of(mesh(folded_strip(0.)))).number_of_flipped_faces, 0u);
}

TEST(Certificate, Parts_turned_beyond_a_right_angle_are_not_flips)
{
  // A closed tube and its 270-degree bend: the far end turns by 270 degrees between the
  // key-frames, and vertex interpolation folds the middle of the bend; the isometric
  // in-betweens follow the bend without a fold.
  const Mesh straight = mesh(closed_tube(0., 0.)), bent = mesh(closed_tube(1.5 * PI, 0.));
  Interpolation interpolation(straight);
  interpolation.add_key_frame(straight);
  interpolation.add_key_frame(bent);
  for(double t : {0., 0.25, 0.5, 0.75, 1.}) {
    Mesh out(straight);
    const Report report = interpolation.interpolate(t, out);
    EXPECT_EQ(report.number_of_flipped_faces, 0u) << "t = " << t;
    EXPECT_EQ(distortion(out, blended_coordinates(interpolation, straight, {1. - t, t})).number_of_flipped_faces,
              report.number_of_flipped_faces) << "t = " << t;
  }
  const Mesh lerped = with_positions(straight, 0.5 * positions(straight) + 0.5 * positions(bent));
  const std::size_t lerp_flips =
    distortion(lerped, blended_coordinates(interpolation, straight, {0.5, 0.5})).number_of_flipped_faces;
  report_figure("bent_tube_lerp_flipped_faces", double(lerp_flips));
  EXPECT_GT(lerp_flips, 0u);
}

TEST(Certificate, Extrapolated_fold_through_itself_is_counted)
{
  // Key-frames folded by 0 and 40 degrees; the weights (-2.25, 3.25) extrapolate to 130
  // degrees, where the third panel passes through the first. The blend is exactly isometric,
  // so the in-between is the strip folded by 130 degrees, up to a rigid motion: what the
  // weights ask for, so no face is on a fold, but it passes through itself.
  const Mesh k0 = mesh(folded_strip(0.)), k1 = mesh(folded_strip(40. * PI / 180.));
  const Mesh folded = mesh(folded_strip(130. * PI / 180.));
  const std::size_t expected_pairs = ISI::count_self_intersecting_face_pairs(folded);
  ASSERT_EQ(expected_pairs, 3u);
  report_figure("folded_strip_self_intersecting_face_pairs", double(expected_pairs));

  Interpolation interpolation(k0, counting_self_intersections());
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  const std::vector<double> w = {-2.25, 3.25};
  Mesh out(k0);
  const Report report = interpolation.blend(w, out);
  EXPECT_LE(rigid_distance(positions(out), positions(folded)), 1e-9);
  EXPECT_EQ(report.number_of_self_intersecting_face_pairs, expected_pairs);
  EXPECT_EQ(report.number_of_flipped_faces, 0u);
  EXPECT_EQ(ISI::count_self_intersecting_face_pairs(out), report.number_of_self_intersecting_face_pairs);

  // reconstruct() of the folded shape's coordinates: the same shape, placed like key-frame 0.
  Mesh rebuilt(k0);
  const Report rebuilt_report = reconstruct(interpolation, k0, coordinates_of(folded), get(CGAL::vertex_point, rebuilt));
  EXPECT_EQ(rebuilt_report.number_of_self_intersecting_face_pairs, expected_pairs);
  EXPECT_EQ(rebuilt_report.number_of_flipped_faces, 0u);

  // Vertex LERP at the same weights shears the strip instead: the same functions measure it.
  const Mesh lerped = with_positions(k0, w[0] * positions(k0) + w[1] * positions(k1));
  report_figure("folded_strip_lerp_flipped_faces",
                double(distortion(lerped, blended_coordinates(interpolation, k0, w)).number_of_flipped_faces));
  report_figure("folded_strip_lerp_self_intersecting_face_pairs", double(ISI::count_self_intersecting_face_pairs(lerped)));
}

TEST(Certificate, Coordinates_the_shape_cannot_follow_give_flipped_faces)
{
  // The closed tube's coordinates with the dihedral angle of every n-th edge turned by 180
  // degrees: no shape has them (the faces around a vertex no longer close up), the solves give
  // in, and the report counts the faces on a fold exactly as measure_distortion() does against
  // those coordinates.
  const Mesh tube = mesh(closed_tube());
  std::size_t most_flips = 0;
  for(std::size_t n : {2, 3, 7}) {
    Coordinates x = coordinates_of(tube);
    for(std::size_t k = 0; k < x.number_of_edges(); k += n) x.dihedral_angles[k] += PI;
    Interpolation interpolation(tube);
    Mesh out(tube);
    const Report report = reconstruct(interpolation, tube, x, get(CGAL::vertex_point, out));
    report_figure("tube_every_" + std::to_string(n) + "th_edge_reversed_flipped_faces", double(report.number_of_flipped_faces));
    EXPECT_EQ(distortion(out, x).number_of_flipped_faces, report.number_of_flipped_faces) << "n = " << n;
    most_flips = (std::max)(most_flips, report.number_of_flipped_faces);
  }
  EXPECT_GT(most_flips, 0u);
}

TEST(Certificate, Self_intersections_are_counted_only_with_the_option)
{
  const Mesh k0 = mesh(folded_strip(0.)), k1 = mesh(folded_strip(40. * PI / 180.));
  const std::vector<double> w = {-2.25, 3.25};
  Interpolation by_default(k0);
  by_default.add_key_frame(k0);
  by_default.add_key_frame(k1);
  EXPECT_FALSE(by_default.options().count_self_intersections);
  Mesh out(k0);
  const Report off = by_default.blend(w, out);
  EXPECT_EQ(off.number_of_self_intersecting_face_pairs, 0u);
  EXPECT_EQ(off.number_of_flipped_faces, 0u); // counted always, but the blend is isometric

  Interpolation counting(k0, counting_self_intersections());
  counting.add_key_frame(k0);
  counting.add_key_frame(k1);
  const Report on = counting.blend(w, out);
  EXPECT_GT(on.number_of_self_intersecting_face_pairs, 0u);
  // Through an output point map, after a move of the object, and by the one-call function.
  Interpolation moved_object(std::move(counting));
  Mesh other(k0);
  EXPECT_EQ(moved_object.blend(w, get(CGAL::vertex_point, other)).number_of_self_intersecting_face_pairs,
            on.number_of_self_intersecting_face_pairs);
  const Report one_call = ISI::interpolate_isometrically(k0, k1, 3.25, other, counting_self_intersections());
  EXPECT_EQ(one_call.number_of_self_intersecting_face_pairs, on.number_of_self_intersecting_face_pairs);
  // Without key-frames there is nothing to flip against.
  Interpolation no_key_frames(k0, counting_self_intersections());
  const Report alone = reconstruct(no_key_frames, k0, coordinates_of(mesh(folded_strip(130. * PI / 180.))),
                                   get(CGAL::vertex_point, other));
  EXPECT_EQ(alone.number_of_flipped_faces, 0u);
  EXPECT_EQ(alone.number_of_self_intersecting_face_pairs, on.number_of_self_intersecting_face_pairs);
}
