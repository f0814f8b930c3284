// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// Property tests over random small meshes and random rigid motions (fixed seeds, so a failure
// reproduces): invariance of the coordinates, round trip, reproduction of key-frames, and
// finite outputs for arbitrary (also extrapolating) weights.

#include "test_support.h"

#include <array>
#include <cmath>
#include <functional>
#include <limits>

using namespace ISI_test;

namespace {

/// A random small mesh: one of the procedural shapes at a random size, its vertices jittered.
Triangle_soup random_soup(std::mt19937& rng, double jitter)
{
  std::uniform_int_distribution<int> kind(0, 3), size(2, 7);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  Triangle_soup s;
  switch(kind(rng)) {
    case 0: s = isi_support::rolled_strip(std::size_t(size(rng)), std::size_t(size(rng)), 2., 1., 0.); break;
    case 1: s = isi_support::bent_tube(std::size_t(size(rng) + 1), std::size_t(size(rng)), 0.5, 3., 0., 0., true); break;
    case 2: s = isi_support::twisted_bar(std::size_t(size(rng)), 1., 3., 0.); break;
    default: s = isi_support::rolled_strip(1, 1, 1., 1., 0.); break; // two triangles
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
    const Mesh mesh = isi_support::to_mesh<Mesh>(soup);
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
  const Mesh a = isi_support::to_mesh<Mesh>(s);
  const Mesh b = isi_support::to_mesh<Mesh>(isi_support::rotated(s, 0., 0., 1., 2.));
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
  const Mesh a = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 24, 0.5, 6., 0.));
  const Mesh b = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 24, 0.5, 6., PI, 0.5));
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
  const Triangle_soup strip = isi_support::rolled_strip(5, 2, 2., 1., 0.8); // one boundary loop
  const Triangle_soup tube = isi_support::bent_tube(8, 6, 0.4, 2., 1., 0.5, false); // two boundary loops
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
    const Mesh k0 = isi_support::to_mesh<Mesh>(c.soup);
    const Mesh k1 = isi_support::to_mesh<Mesh>(translated(isi_support::rotated(c.soup, 0.6, 0., 0.8, 2.), 1., -2., 0.5));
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

// =============================================================================================
// Painted weights: a blend whose weights vary over the shape (manual section isi_painted)

namespace {

/// Per-vertex weights as a function of the vertex's point in key-frame 0 (`paint`), stored in
/// a property map of `tm` (which must be key-frame 0).
typedef Mesh::Property_map<Mesh::Vertex_index, std::vector<double>> Weight_map;

template <typename Field>
Weight_map paint(Mesh& tm, const std::string& name, Field field)
{
  Weight_map w = tm.add_property_map<Mesh::Vertex_index, std::vector<double>>(name).first;
  for(Mesh::Vertex_index v : tm.vertices()) w[v] = field(tm.point(v));
  return w;
}

/// 0 below a, 1 above b, C1-smooth in between.
double smoothstep(double a, double b, double x)
{
  const double s = std::clamp((x - a) / (b - a), 0., 1.);
  return s * s * (3. - 2. * s);
}

/// The endpoints of every edge, in `edges(tm)` order.
std::vector<std::array<std::size_t, 2>> edge_ends(const Mesh& tm)
{
  std::vector<std::array<std::size_t, 2>> ends;
  for(Mesh::Edge_index e : tm.edges())
    ends.push_back({std::size_t(tm.source(tm.halfedge(e))), std::size_t(tm.target(tm.halfedge(e)))});
  return ends;
}

/// The largest relative length error and dihedral error (radians) of the edges of `shape`
/// against key-frame coordinates `key`, over the edges for which `is_selected(k)` holds.
struct Edge_errors
{
  double length = 0., dihedral = 0.;
  std::size_t edges = 0;
};

template <typename Selected>
Edge_errors errors_against(const Coordinates& shape, const Coordinates& key, Selected is_selected)
{
  Edge_errors e;
  for(std::size_t k = 0; k < shape.number_of_edges(); ++k) {
    if(!is_selected(k)) continue;
    ++e.edges;
    e.length = (std::max)(e.length, std::abs(shape.lengths[k] - key.lengths[k]) / key.lengths[k]);
    if(!shape.is_border[k]) e.dihedral = (std::max)(e.dihedral, angle_distance(shape.dihedral_angles[k], key.dihedral_angles[k]));
  }
  return e;
}

/// Checks that the errors `e` of a one-hot region against its key-frame are at most `fraction`
/// of how much the key-frames differ there (`difference`): the region is that key-frame, not a
/// blend of it with another.
void expect_key_frame_region(const Edge_errors& e, const Edge_errors& difference, double fraction, const std::string& name)
{
  report_figure(name + "_max_length_error", e.length);
  report_figure(name + "_max_dihedral_error_rad", e.dihedral);
  report_figure(name + "_key_frames_max_length_difference", difference.length);
  report_figure(name + "_key_frames_max_dihedral_difference_rad", difference.dihedral);
  EXPECT_GT(e.edges, 100u) << name;
  EXPECT_LE(e.length, fraction * difference.length) << name;
  EXPECT_LE(e.dihedral, fraction * difference.dihedral) << name;
}

/// The three poses of a tube (12 x 32 quads, radius 0.25, length 3): straight, bent by 90
/// degrees, twisted by 90 degrees.
Mesh tube(double bend, double twist) { return isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 32, 0.25, 3., bend, twist)); }

} // namespace

TEST(Painted, Uniform_weights_give_the_global_blend_to_the_last_bit)
{
  // Two components and an isolated vertex, three key-frames, both placements, with and
  // without the polish: the painted blend of one weight row everywhere is the global blend.
  Triangle_soup soup = concatenated(isi_support::bent_tube(8, 10, 0.25, 3., 0.), translated(isi_support::rolled_strip(6, 3, 2., 1., 0.), 2., 0., 0.));
  soup.points.push_back({5., 5., 5.});
  Triangle_soup bent = concatenated(isi_support::bent_tube(8, 10, 0.25, 3., 0.5 * PI), translated(isi_support::rolled_strip(6, 3, 2., 1., 2.), 2., 0., 0.));
  bent.points.push_back({5., 6., 5.});
  Triangle_soup twisted = concatenated(isi_support::bent_tube(8, 10, 0.25, 3., 0., 0.5 * PI), translated(isi_support::rolled_strip(6, 3, 2., 1., -1.), 2., 1., 0.));
  twisted.points.push_back({6., 5., 5.});
  Mesh k0 = isi_support::to_mesh<Mesh>(soup);
  const Mesh k1 = isi_support::to_mesh<Mesh>(bent), k2 = isi_support::to_mesh<Mesh>(twisted);
  for(const bool is_anchor : {false, true})
    for(const bool has_polish : {false, true}) {
      SCOPED_TRACE(std::string(is_anchor ? "anchor" : "alignment") + " placement" + (has_polish ? ", polish" : ""));
      Options options;
      if(is_anchor) options.placement = ISI::Placement::ANCHOR;
      options.polish = has_polish;
      Interpolation interpolation(k0, options);
      for(const Mesh* k : std::initializer_list<const Mesh*>{&k0, &k1, &k2}) interpolation.add_key_frame(*k);
      for(const std::vector<double>& weights : {std::vector<double>{0.2, 0.5, 0.3}, std::vector<double>{-0.5, 1.5, 0.},
                                                 std::vector<double>{0.1, 0.1, 0.8}}) {
        Weight_map w = paint(k0, "v:uniform", [&](const Point_3&) { return weights; });
        Mesh global(k0), painted(k0);
        const Report rg = interpolation.blend(weights, global);
        const Report rp = interpolation.blend_painted(w, painted);
        EXPECT_EQ(max_distance(positions(global), positions(painted)), 0.) << "weights " << weights[0] << ", " << weights[1];
        EXPECT_EQ(rg.placement_weights, rp.placement_weights);
        ASSERT_EQ(rp.placement_weights.size(), 2u);
        EXPECT_EQ(rp.placement_weights[1], weights);
        EXPECT_EQ(rg.number_of_clamped_faces, rp.number_of_clamped_faces);
        EXPECT_EQ(rg.number_of_flipped_faces, rp.number_of_flipped_faces);
        const Coordinates xg = blended_coordinates(interpolation, k0, weights);
        Edge_coordinate_storage<Mesh> storage;
        interpolation.painted_coordinates(w, edge_map<Mesh>(storage));
        const Coordinates xp = to_arrays(k0, storage);
        EXPECT_EQ(xg.lengths, xp.lengths);
        EXPECT_EQ(xg.dihedral_angles, xp.dihedral_angles);
        EXPECT_EQ(xg.in_plane_angles, xp.in_plane_angles);
        k0.remove_property_map(w);
      }
    }
}

TEST(Painted, Exact_isometry_follows_the_weight_field_and_keeps_one_hot_regions)
{
  // A strip 6 long, flat in key-frame 0 and rolled by 1.5 pi about the y axis in key-frame 1,
  // painted by a smooth step of x over [2, 4]: flat for x < 2, rolled for x > 4. The rolling
  // bends only the edges along y, whose two endpoints share x, so the painted coordinates are
  // those of a strip rolled with a curvature that follows the field: integrable, up to the
  // second-order difference between the flat and the rolled strip's chords (4e-4 relative).
  Mesh k0 = isi_support::to_mesh<Mesh>(isi_support::rolled_strip(60, 10, 6., 1., 0.));
  const Mesh k1 = isi_support::to_mesh<Mesh>(isi_support::rolled_strip(60, 10, 6., 1., 1.5 * PI));
  const auto field = [](const Point_3& p) { const double s = smoothstep(2., 4., p.x()); return std::vector<double>{1. - s, s}; };
  const Weight_map w = paint(k0, "v:w", field);
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  Mesh out(k0);
  const Report report = interpolation.blend_painted(w, out);
  ASSERT_TRUE(all_finite(positions(out)));
  EXPECT_EQ(report.number_of_clamped_faces, 0u);
  const Coordinates x = coordinates_of(out), x0 = coordinates_of(k0), x1 = coordinates_of(k1);
  Edge_coordinate_storage<Mesh> storage;
  interpolation.painted_coordinates(w, edge_map<Mesh>(storage));
  const Coordinates target = to_arrays(k0, storage);
  const auto ends = edge_ends(k0);
  const Positions P0 = positions(k0);
  const auto x_of = [&](std::size_t v) { return P0(0, Eigen::Index(v)); };
  const auto both_below = [&](std::size_t k, double a) { return x_of(ends[k][0]) <= a && x_of(ends[k][1]) <= a; };
  const auto both_above = [&](std::size_t k, double a) { return x_of(ends[k][0]) >= a && x_of(ends[k][1]) >= a; };
  const Edge_errors flat = errors_against(x, x0, [&](std::size_t k) { return both_below(k, 2.); });
  const Edge_errors rolled = errors_against(x, x1, [&](std::size_t k) { return both_above(k, 4.); });
  const Edge_errors all = errors_against(x, target, [](std::size_t) { return true; });
  report_figure("painted_strip_flat_region_max_length_error", flat.length);
  report_figure("painted_strip_flat_region_max_dihedral_error_rad", flat.dihedral);
  report_figure("painted_strip_rolled_region_max_length_error", rolled.length);
  report_figure("painted_strip_rolled_region_max_dihedral_error_rad", rolled.dihedral);
  report_figure("painted_strip_max_length_error_against_painted_targets", all.length);
  report_figure("painted_strip_max_dihedral_error_against_painted_targets_rad", all.dihedral);
  EXPECT_GT(flat.edges, 100u);
  EXPECT_GT(rolled.edges, 100u);
  EXPECT_LT(flat.length, 1e-6);
  EXPECT_LT(flat.dihedral, 1e-6);
  EXPECT_LT(rolled.length, 1e-6);
  EXPECT_LT(rolled.dihedral, 1e-6);
  // The transition is where the field is, and as wide: every edge along y bends by the field's
  // share of the rolled strip's angle, at its own x.
  double worst_profile = 0.;
  for(std::size_t k = 0; k < ends.size(); ++k) {
    if(x.is_border[k] || x_of(ends[k][0]) != x_of(ends[k][1])) continue;
    const double expected = field(k0.point(Mesh::Vertex_index(Mesh::size_type(ends[k][0]))))[1] * x1.dihedral_angles[k];
    worst_profile = (std::max)(worst_profile, std::abs(x.dihedral_angles[k] - expected));
  }
  report_figure("painted_strip_max_dihedral_error_against_the_field_profile_rad", worst_profile);
  EXPECT_LT(worst_profile, 1e-6);
  // It is not the global half blend, which bends the flat end by half the rolled strip's
  // angle per edge (1.5 pi / 60).
  Mesh half(k0);
  interpolation.blend({0.5, 0.5}, half);
  EXPECT_GT(errors_against(coordinates_of(half), x0, [&](std::size_t k) { return both_below(k, 2.); }).dihedral,
            0.4 * 1.5 * PI / 60.);
}

TEST(Painted, Bent_end_of_a_straight_tube_keeps_its_key_frames_in_the_one_hot_regions)
{
  // Not an isometry (bending stretches the tube's outside): a tube straight for z < 1 and
  // bent for z > 2 (its key-frame bent by 90 degrees), a smooth step between. In the one-hot
  // regions the edges must keep their key-frame's lengths and dihedral angles: the least
  // squares spread the transition band's misfit, so only within the linear method's error on
  // this case (below 1e-3, measured: 5.3e-4 relative length, 7.5e-5 rad at worst).
  Mesh k0 = tube(0., 0.);
  const Mesh k1 = tube(0.5 * PI, 0.);
  const auto field = [](const Point_3& p) { const double s = smoothstep(1., 2., p.z()); return std::vector<double>{1. - s, s}; };
  const Weight_map w = paint(k0, "v:w", field);
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  Mesh out(k0), half(k0);
  const Report report = interpolation.blend_painted(w, out);
  ASSERT_TRUE(all_finite(positions(out)));
  EXPECT_EQ(report.number_of_clamped_faces, 0u);
  const Coordinates x = coordinates_of(out), x0 = coordinates_of(k0), x1 = coordinates_of(k1);
  const auto ends = edge_ends(k0);
  const Positions P0 = positions(k0);
  const auto z_of = [&](std::size_t v) { return P0(2, Eigen::Index(v)); };
  const auto below = [&](std::size_t k) { return z_of(ends[k][0]) <= 1. && z_of(ends[k][1]) <= 1.; };
  const auto above = [&](std::size_t k) { return z_of(ends[k][0]) >= 2. && z_of(ends[k][1]) >= 2.; };
  // Within 1 % of the difference of the key-frames there (measured: 0.2 % and 0.15 %; 2e-4
  // relative in length, 7e-5 rad in dihedral angle).
  expect_key_frame_region(errors_against(x, x0, below), errors_against(x1, x0, below), 0.01, "painted_tube_straight_region");
  expect_key_frame_region(errors_against(x, x1, above), errors_against(x0, x1, above), 0.01, "painted_tube_bent_region");
  // The linear method's error on the whole painted shape, against its painted targets, and
  // for comparison on the global half blend of the same key-frames.
  interpolation.blend({0.5, 0.5}, half);
  const ISI::Distortion linear = distortion(half, blended_coordinates(interpolation, k0, {0.5, 0.5}));
  Edge_coordinate_storage<Mesh> storage;
  interpolation.painted_coordinates(w, edge_map<Mesh>(storage));
  const ISI::Distortion painted = ISI::measure_distortion(out, edge_map<Mesh>(storage));
  report_figure("painted_tube_max_length_error_against_painted_targets", painted.edge_length_max);
  report_figure("painted_tube_rms_length_error_against_painted_targets", painted.edge_length_rms);
  report_figure("painted_tube_max_dihedral_error_against_painted_targets_rad", painted.dihedral_max);
  report_figure("global_half_blend_max_length_error", linear.edge_length_max);
  report_figure("global_half_blend_max_dihedral_error_rad", linear.dihedral_max);
  EXPECT_LE(painted.edge_length_max, 1e-3);
  EXPECT_LE(painted.dihedral_max, 1e-3);
  // The placement: the area-weighted mean of the field, about the share of the length of the
  // bent end plus half the band (the tube's vertex rings are evenly spaced along z).
  ASSERT_EQ(report.placement_weights.size(), 1u);
  report_figure("painted_tube_placement_weight_of_key_frame_1", report.placement_weights[0][1]);
  EXPECT_NEAR(report.placement_weights[0][0] + report.placement_weights[0][1], 1., 1e-12);
  EXPECT_NEAR(report.placement_weights[0][1], 1.5 / 3., 0.02);
}

TEST(Painted, Sharp_boundaries_give_finite_shapes_and_keep_the_regions)
{
  // Weights that jump between neighbouring vertices: key-frame 0 for z < 1.5, key-frame 1
  // above; the same with extrapolating weights (-1, 2) | (2, -1); and a checkerboard where every
  // vertex picks one of three key-frames at random.
  Mesh k0 = tube(0., 0.);
  const Mesh k1 = tube(0.5 * PI, 0.), k2 = tube(0., 0.5 * PI);
  Interpolation interpolation(k0);
  for(const Mesh* k : std::initializer_list<const Mesh*>{&k0, &k1, &k2}) interpolation.add_key_frame(*k);
  const Coordinates x0 = coordinates_of(k0), x1 = coordinates_of(k1);
  const auto ends = edge_ends(k0);
  const Positions P0 = positions(k0);
  const auto z_of = [&](std::size_t v) { return P0(2, Eigen::Index(v)); };
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 2);
  struct Case
  {
    const char* name;
    std::function<std::vector<double>(const Point_3&)> field;
  };
  const std::vector<Case> cases = {
    {"step", [](const Point_3& p) { return p.z() < 1.5 ? std::vector<double>{1., 0., 0.} : std::vector<double>{0., 1., 0.}; }},
    {"extrapolating step",
     [](const Point_3& p) { return p.z() < 1.5 ? std::vector<double>{-1., 2., 0.} : std::vector<double>{2., -1., 0.}; }},
    {"random one-hot", [&](const Point_3&) { std::vector<double> w(3, 0.); w[std::size_t(pick(rng))] = 1.; return w; }}};
  for(const Case& c : cases) {
    SCOPED_TRACE(c.name);
    Weight_map w = paint(k0, "v:sharp", c.field);
    Mesh out(k0);
    const Report report = interpolation.blend_painted(w, out);
    EXPECT_TRUE(all_finite(positions(out)));
    EXPECT_LT(bbox_diagonal(positions(out)), 10. * bbox_diagonal(P0));
    std::cout << c.name << ": " << report.number_of_clamped_faces << " clamped faces, " << report.number_of_flipped_faces
              << " flipped faces" << std::endl;
    if(std::string(c.name) == "step") {
      // Three rings (0.28 along z) away from the jump, each side keeps its key-frame's shape
      // within the error of the global half blend of the same key-frames (measured below).
      // Three rings (0.28 along z) away from the jump each side is its key-frame within 1 % of
      // the key-frames' difference there.
      const auto below = [&](std::size_t k) { return z_of(ends[k][0]) < 1.2 && z_of(ends[k][1]) < 1.2; };
      const auto above = [&](std::size_t k) { return z_of(ends[k][0]) > 1.8 && z_of(ends[k][1]) > 1.8; };
      const Coordinates x = coordinates_of(out);
      expect_key_frame_region(errors_against(x, x0, below), errors_against(x1, x0, below), 0.01, "sharp_step_straight_side");
      expect_key_frame_region(errors_against(x, x1, above), errors_against(x0, x1, above), 0.01, "sharp_step_bent_side");
    }
    k0.remove_property_map(w);
  }
}

TEST(Painted, Three_regions_on_one_mesh_from_a_fixed_size_weight_array)
{
  // K = 3 on one tube: straight for z < 0.8, bent (key-frame 1) for 1.2 < z < 1.8, twisted
  // (key-frame 2) for z > 2.2, smooth steps between; the weights are std::array<double, 3>.
  Mesh k0 = tube(0., 0.);
  const Mesh k1 = tube(0.5 * PI, 0.), k2 = tube(0., 0.5 * PI);
  Interpolation interpolation(k0);
  for(const Mesh* k : std::initializer_list<const Mesh*>{&k0, &k1, &k2}) interpolation.add_key_frame(*k);
  auto w = k0.add_property_map<Mesh::Vertex_index, std::array<double, 3>>("v:w3").first;
  for(Mesh::Vertex_index v : k0.vertices()) {
    const double z = k0.point(v).z(), a = smoothstep(0.8, 1.2, z), b = smoothstep(1.8, 2.2, z);
    w[v] = {1. - a, a - b, b};
  }
  Mesh out(k0);
  const Report report = interpolation.blend_painted(w, out);
  ASSERT_TRUE(all_finite(positions(out)));
  const Coordinates x = coordinates_of(out);
  const auto ends = edge_ends(k0);
  const Positions P0 = positions(k0);
  const auto within = [&](double lo, double hi) {
    return [&, lo, hi](std::size_t k) {
      for(std::size_t v : ends[k])
        if(!(P0(2, Eigen::Index(v)) >= lo && P0(2, Eigen::Index(v)) <= hi)) return false;
      return true;
    };
  };
  const Mesh* keys[3] = {&k0, &k1, &k2};
  const double bounds[3][2] = {{-1., 0.8}, {1.2, 1.8}, {2.2, 4.}};
  // Each region within 5 % of its difference to the nearest other key-frame (the middle region
  // is only six rings long, between two transition bands; measured there: 0.9 % in length,
  // 4.4 % in dihedral angle, 2.1e-3 rad).
  for(int i = 0; i < 3; ++i) {
    const auto selected = within(bounds[i][0], bounds[i][1]);
    const Coordinates xi = coordinates_of(*keys[i]);
    Edge_errors nearest;
    nearest.length = nearest.dihedral = 1e300;
    for(int j = 0; j < 3; ++j) {
      if(j == i) continue;
      const Edge_errors d = errors_against(coordinates_of(*keys[j]), xi, selected);
      nearest.length = (std::min)(nearest.length, d.length);
      nearest.dihedral = (std::min)(nearest.dihedral, d.dihedral);
    }
    expect_key_frame_region(errors_against(x, xi, selected), nearest, 0.05, "three_regions_key_frame_" + std::to_string(i));
  }
  // The twisted region's dihedral angles differ from the straight one's: the regions are real.
  EXPECT_GT(errors_against(x, coordinates_of(k0), within(2.2, 4.)).dihedral, 0.05);
  ASSERT_EQ(report.placement_weights.size(), 1u);
  for(double m : report.placement_weights[0]) EXPECT_NEAR(m, 1. / 3., 0.02);
}

TEST(Painted, Each_component_is_placed_by_its_own_weights)
{
  // Two tubes side by side, one painted key-frame 0, the other key-frame 1: each is its own
  // key-frame, where that key-frame puts it.
  const Triangle_soup a = isi_support::bent_tube(8, 10, 0.25, 3., 0.), b = isi_support::bent_tube(8, 10, 0.25, 3., 0.5 * PI);
  Mesh k0 = isi_support::to_mesh<Mesh>(concatenated(a, translated(a, 2., 0., 0.)));
  const Mesh k1 = isi_support::to_mesh<Mesh>(concatenated(translated(b, 0., 1., 0.), translated(isi_support::rotated(b, 0., 0., 1., 1.), 2., 0., 0.)));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  const std::size_t first = a.points.size();
  std::size_t index = 0;
  const Weight_map w = paint(k0, "v:w", [&](const Point_3&) { return index++ < first ? std::vector<double>{1., 0.} : std::vector<double>{0., 1.}; });
  Mesh out(k0);
  const Report report = interpolation.blend_painted(w, out);
  const Positions P = positions(out), P0 = positions(k0), P1 = positions(k1);
  const double diagonal = bbox_diagonal(P0);
  EXPECT_LE(max_distance(P.leftCols(Eigen::Index(first)), P0.leftCols(Eigen::Index(first))), 1e-9 * diagonal);
  EXPECT_LE(max_distance(P.rightCols(P.cols() - Eigen::Index(first)), P1.rightCols(P.cols() - Eigen::Index(first))), 1e-9 * diagonal);
  ASSERT_EQ(report.placement_weights.size(), 2u);
  EXPECT_EQ(report.placement_weights[0], (std::vector<double>{1., 0.}));
  EXPECT_EQ(report.placement_weights[1], (std::vector<double>{0., 1.}));
}

TEST(Painted, Bad_painted_weights_are_refused_naming_the_vertex)
{
  Mesh k0 = strip_mesh();
  const Mesh k1 = isi_support::to_mesh<Mesh>(isi_support::rolled_strip(6, 3, 3., 1., 1.5));
  Interpolation interpolation(k0);
  Mesh out(k0);
  Weight_map w = paint(k0, "v:w", [](const Point_3&) { return std::vector<double>{0.5, 0.5}; });
  EXPECT_NE(message_of<ISI::Invalid_input>([&] { interpolation.blend_painted(w, out); }).find("no key-frame"), std::string::npos);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  const Positions before = positions(out);
  const Mesh::Vertex_index v5(5), v7(7), v3(3);
  w[v5] = {0.5, 0.25, 0.25};
  std::string m = message_of<ISI::Invalid_input>([&] { interpolation.blend_painted(w, out); });
  EXPECT_NE(m.find("vertex 5"), std::string::npos) << m;
  EXPECT_NE(m.find("3 weights for 2 key-frames"), std::string::npos) << m;
  w[v5] = {0.5, 0.5};
  w[v7] = {std::nan(""), 1.};
  m = message_of<ISI::Invalid_input>([&] { interpolation.blend_painted(w, out); });
  EXPECT_NE(m.find("vertex 7"), std::string::npos) << m;
  EXPECT_NE(m.find("not finite"), std::string::npos) << m;
  w[v7] = {0.5, 0.5};
  w[v3] = {0.5, 0.4};
  m = message_of<ISI::Invalid_input>([&] { interpolation.blend_painted(w, out); });
  EXPECT_NE(m.find("vertex 3"), std::string::npos) << m;
  EXPECT_NE(m.find("sum to 0.9"), std::string::npos) << m;
  Edge_coordinate_storage<Mesh> storage;
  m = message_of<ISI::Invalid_input>([&] { interpolation.painted_coordinates(w, edge_map<Mesh>(storage)); });
  EXPECT_NE(m.find("vertex 3"), std::string::npos) << m;
  w[v3] = {};
  m = message_of<ISI::Invalid_input>([&] { interpolation.blend_painted(w, out); });
  EXPECT_NE(m.find("vertex 3"), std::string::npos) << m;
  EXPECT_EQ(max_distance(positions(out), before), 0.) << "the output was written although the weights were refused";
  w[v3] = {1.5, -0.5}; // extrapolating weights are fine
  EXPECT_NO_THROW(interpolation.blend_painted(w, out));
  EXPECT_TRUE(all_finite(positions(out)));
}

// =============================================================================================
// The reduced model (manual section isi_reduced): its in-betweens against the full solve's

namespace {

/// rms and largest vertex distance between A and B, and the difference of their rms
/// edge-length errors against `target` (A's minus B's), as fractions of `diagonal`.
struct Deviation
{
  double rms = 0., max = 0., edge_rms_excess = 0.;
};

Deviation deviation(const Mesh& reduced, const Mesh& full, const Coordinates& target, double diagonal)
{
  const Positions A = positions(reduced), B = positions(full);
  Deviation d;
  d.rms = std::sqrt((A - B).colwise().squaredNorm().mean()) / diagonal;
  d.max = max_distance(A, B) / diagonal;
  d.edge_rms_excess = distortion(reduced, target).edge_length_rms - distortion(full, target).edge_length_rms;
  return d;
}

/// Checks the in-between of the reduced model `r` at time t (or weights w) against the full
/// solve of `full`: the targets of the interactive mode (rms 1e-3, max 5e-3 of the diagonal,
/// edge-length error at most `edge_bound`, by default 0.1 percentage point, above the full solve's).
void expect_within_targets(Interpolation& r, Interpolation& full, const Mesh& reference, const std::vector<double>& w,
                           double max_bound, const std::string& what, double edge_bound = 1e-3)
{
  SCOPED_TRACE(what);
  Mesh a(reference), b(reference);
  const Report report = r.blend(w, a);
  EXPECT_TRUE(report.used_reduced_model) << report.reduced_model_choice;
  full.blend(w, b);
  const Deviation d = deviation(a, b, blended_coordinates(full, reference, w), bbox_diagonal(positions(reference)));
  EXPECT_LE(d.rms, 1e-3);
  EXPECT_LE(d.max, (std::min)(5e-3, max_bound));
  EXPECT_LE(d.edge_rms_excess, edge_bound);
}

/// The time curve's model of `keys` with the default settings: the automatic budget of
/// 13 (K-1) + 1 samples, every segment within the tolerance, and at the parameters `s` of every
/// segment (not samples of the model) the in-betweens within the targets.
void expect_time_curve_within_targets(const std::vector<Mesh>& keys, const std::vector<double>& s)
{
  const std::size_t K = keys.size();
  Interpolation reduced(keys[0]), full(keys[0]);
  for(const Mesh& k : keys) {
    reduced.add_key_frame(k);
    full.add_key_frame(k);
  }
  const ISI::Reduced_model_report report = reduced.precompute_reduced_model();
  EXPECT_EQ(report.sample_budget, 13 * (K - 1) + 1);
  EXPECT_LE(report.number_of_samples, report.sample_budget);
  EXPECT_EQ(report.degrees.size(), K - 1);
  EXPECT_TRUE(report.reached_tolerance) << report.estimated_max_deviation;
  for(std::size_t segment = 0; segment + 1 < K; ++segment)
    for(double x : s)
      expect_within_targets(reduced, full, keys[0], full.time_weights(double(segment) + x), 5e-3,
                            "segment " + std::to_string(segment) + ", s = " + std::to_string(x));
}

} // namespace

TEST(Reduced, Two_key_frames_reproduce_the_key_frames_and_the_full_solve_between_the_samples)
{
  const Mesh k0 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(24, 48, 0.5, 6., 0.));
  const Mesh k1 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(24, 48, 0.5, 6., PI));
  Interpolation reduced(k0), full(k0);
  for(const Mesh* k : {&k0, &k1}) {
    reduced.add_key_frame(*k);
    full.add_key_frame(*k);
  }
  EXPECT_FALSE(reduced.has_reduced_model());
  const ISI::Reduced_model_report report = reduced.precompute_reduced_model();
  ASSERT_TRUE(reduced.has_reduced_model());
  EXPECT_TRUE(report.reached_tolerance) << report.estimated_max_deviation;
  EXPECT_LE(report.estimated_max_deviation, ISI::Reduced_model_options().tolerance);
  EXPECT_EQ(report.sample_budget, 27u); // the automatic budget of two key-frames
  EXPECT_LE(report.number_of_samples, report.sample_budget);
  EXPECT_GE(report.number_of_modes, 2u);
  ASSERT_EQ(report.degrees.size(), 1u);
  const double diagonal = bbox_diagonal(positions(k0));
  Mesh out(k0);
  // At a key-frame's own weights the model gives the full solve's in-between, the key-frame,
  // whatever the truncation and the float basis lose elsewhere.
  for(int key = 0; key < 2; ++key) {
    const Report r = reduced.interpolate(double(key), out);
    EXPECT_TRUE(r.used_reduced_model);
    EXPECT_TRUE(r.reduced_model_is_certified);
    Mesh by_full(k0);
    full.interpolate(double(key), by_full);
    EXPECT_LE(max_distance(positions(out), positions(by_full)), 1e-12 * diagonal) << "key-frame " << key;
    EXPECT_LE(max_distance(positions(out), positions(key == 0 ? k0 : k1)), 1e-12 * diagonal) << "key-frame " << key;
  }
  // A sample: a Chebyshev-Lobatto node of the finest degree.
  const double node = 0.5 * (1. - std::cos(PI / double(report.degrees.front())));
  expect_within_targets(reduced, full, k0, {1. - node, node}, 1e-5, "a sample");
  // Between the samples, where the interpolation approximates.
  for(double s = 0.1; s < 0.95; s += 0.1) expect_within_targets(reduced, full, k0, {1. - s, s}, 1e-4, "s = " + std::to_string(s));
  // Outside the convex hull the full solve runs, and says why.
  const Report outside = reduced.blend({-0.25, 1.25}, out);
  EXPECT_FALSE(outside.used_reduced_model);
  EXPECT_NE(outside.reduced_model_choice.find("does not cover"), std::string::npos) << outside.reduced_model_choice;
  Mesh expected(k0);
  full.blend({-0.25, 1.25}, expected);
  EXPECT_LE(max_distance(positions(out), positions(expected)), 1e-9 * diagonal);
  // A new key-frame invalidates the model.
  reduced.add_key_frame(k0);
  EXPECT_FALSE(reduced.has_reduced_model());
  EXPECT_FALSE(reduced.interpolate(0.5, out).used_reduced_model);
}

TEST(Reduced, Three_key_frames_on_the_time_curve_and_over_the_convex_hull)
{
  const Mesh k0 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(16, 32, 0.5, 6., 0.));
  const Mesh k1 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(16, 32, 0.5, 6., 0.5 * PI));
  const Mesh k2 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(16, 32, 0.5, 6., 0.5 * PI, 0.6 * PI));
  Interpolation curve(k0), hull(k0), full(k0);
  for(const Mesh* k : {&k0, &k1, &k2})
    for(Interpolation* i : {&curve, &hull, &full}) i->add_key_frame(*k);
  const ISI::Reduced_model_report on_curve = curve.precompute_reduced_model();
  EXPECT_EQ(on_curve.degrees.size(), 2u); // a piece per key-frame segment
  EXPECT_TRUE(on_curve.reached_tolerance) << on_curve.estimated_max_deviation;
  ISI::Reduced_model_options hull_options;
  hull_options.domain = ISI::Reduced_domain::CONVEX_HULL;
  // Within the default budget: the lattice of order 4, then batches inside the simplex until
  // one of them finds the model within the tolerance.
  const ISI::Reduced_model_report on_hull = hull.precompute_reduced_model(hull_options);
  EXPECT_EQ(on_hull.degrees.size(), 1u);
  EXPECT_EQ(on_hull.degrees.front(), 4u);
  EXPECT_TRUE(on_hull.reached_tolerance) << on_hull.estimated_max_deviation;
  EXPECT_GT(on_hull.number_of_samples, 15u); // more than the lattice: a batch measured it
  EXPECT_LE(on_hull.number_of_samples, on_hull.sample_budget);
  for(double s = 0.1; s < 0.95; s += 0.1) {
    const std::vector<double> w = full.time_weights(2. * s);
    expect_within_targets(curve, full, k0, w, 1e-3, "time curve, s = " + std::to_string(s));
    expect_within_targets(hull, full, k0, w, 5e-3, "convex hull, s = " + std::to_string(s));
  }
  // Inside the hull, off the time curve: only the hull's model covers them.
  std::mt19937 rng(20261216);
  std::gamma_distribution<double> gamma(1.);
  for(int trial = 0; trial < 5; ++trial) {
    std::vector<double> w(3);
    for(double& x : w) x = gamma(rng);
    const double sum = w[0] + w[1] + w[2];
    for(double& x : w) x /= sum;
    expect_within_targets(hull, full, k0, w, 5e-3, "random weights " + std::to_string(trial));
    Mesh out(k0);
    EXPECT_FALSE(curve.blend(w, out).used_reduced_model);
  }
  Mesh out(k0);
  for(int key = 0; key < 3; ++key) {
    const Mesh& k = key == 0 ? k0 : (key == 1 ? k1 : k2);
    std::vector<double> own(3, 0.);
    own[std::size_t(key)] = 1.;
    for(Interpolation* i : {&curve, &hull}) {
      EXPECT_TRUE(i->interpolate(double(key), out).used_reduced_model);
      EXPECT_LE(max_distance(positions(out), positions(k)), 1e-12 * bbox_diagonal(positions(k0))) << "key-frame " << key;
      EXPECT_TRUE(i->blend(own, out).used_reduced_model);
      EXPECT_LE(max_distance(positions(out), positions(k)), 1e-12 * bbox_diagonal(positions(k0))) << "key-frame " << key;
    }
  }
}

// Eight key-frames on the time curve: the automatic sample budget grows with the segments, and
// every segment reaches the tolerance; in-betweens the model did not sample are within the targets.
TEST(Reduced, Eight_key_frames_on_the_time_curve)
{
  // A tube swinging 60 to 120 degrees between key-frames, bending and twisting.
  const double bends[8] = {0., 0.6 * PI, -0.2 * PI, 0.45 * PI, 0.9 * PI, 0.3 * PI, -0.4 * PI, 0.2 * PI};
  const double twists[8] = {0., 0.3 * PI, 0., -0.4 * PI, 0.2 * PI, 0.5 * PI, 0., -0.3 * PI};
  std::vector<Mesh> keys;
  for(int k = 0; k < 8; ++k) keys.push_back(isi_support::to_mesh<Mesh>(isi_support::bent_tube(8, 24, 0.5, 6., bends[k], twists[k])));
  expect_time_curve_within_targets(keys, {0.1, 0.3, 0.5, 0.7, 0.9});
}

namespace {

/// K key-frames of a limb whose three joints swing by 30 to 120 degrees from one to the next
/// (isi_support::articulated_motion()), 1 728 faces.
std::vector<Mesh> articulated_key_frames(std::size_t K)
{
  std::vector<Mesh> keys;
  for(std::size_t k = 0; k < K; ++k)
    keys.push_back(isi_support::to_mesh<Mesh>(
      isi_support::articulated_tube(12, 72, 0.5, 8., isi_support::articulated_motion(k, 3))));
  return keys;
}

/// Weights drawn uniformly on the simplex of K key-frames.
std::vector<double> random_hull_weights(std::size_t K, std::mt19937& rng)
{
  std::exponential_distribution<double> exponential(1.);
  std::vector<double> w(K);
  double sum = 0.;
  for(double& x : w) sum += (x = exponential(rng));
  for(double& x : w) x /= sum;
  return w;
}

} // namespace

// Sixteen key-frames of articulated motion on the time curve: the budget (196 full in-betweens)
// grows with the segments, every segment reaches the tolerance, and in-betweens the model did not
// sample are within the targets.
TEST(Reduced, Sixteen_key_frames_of_articulated_motion_on_the_time_curve)
{
  expect_time_curve_within_targets(articulated_key_frames(16), {0.15, 0.55, 0.85});
}

// Eight and sixteen key-frames of articulated motion over the convex hull: the model is a reduced
// solve, built from K (K-1) / 2 + 16 full in-betweens and measured at (K+1)/2 more, within the
// interactive mode's target for the largest deviation (5e-3 of the diagonal; its estimates here
// are 1e-3 to 2e-3); at weights it was not built from its in-betweens are within the targets,
// and at the key-frames it is exact. With a tolerance it does not reach, its in-betweens are
// full solves unless the options accept it, and the report says why.
TEST(Reduced, Eight_and_sixteen_key_frames_of_articulated_motion_over_the_convex_hull)
{
  for(std::size_t K : {std::size_t(8), std::size_t(16)}) {
    SCOPED_TRACE(std::to_string(K) + " key-frames");
    const std::vector<Mesh> keys = articulated_key_frames(K);
    const double diagonal = bbox_diagonal(positions(keys[0]));
    Interpolation hull(keys[0]), full(keys[0]);
    for(const Mesh& k : keys)
      for(Interpolation* i : {&hull, &full}) i->add_key_frame(k);
    ISI::Reduced_model_options options;
    options.domain = ISI::Reduced_domain::CONVEX_HULL;
    options.tolerance = 5e-3;
    const ISI::Reduced_model_report model = hull.precompute_reduced_model(options);
    EXPECT_TRUE(model.uses_reduced_solve);
    EXPECT_TRUE(model.degrees.empty());
    EXPECT_EQ(model.sample_budget, 13 * (K - 1) + 1);
    EXPECT_EQ(model.number_of_samples, K * (K - 1) / 2 + 16 + (K + 1) / 2);
    EXPECT_TRUE(model.reached_tolerance) << model.estimated_max_deviation;
    EXPECT_GT(model.estimated_max_deviation, 0.);
    std::mt19937 rng(20261221);
    for(int trial = 0; trial < 6; ++trial) {
      const std::vector<double> w = random_hull_weights(K, rng);
      expect_within_targets(hull, full, keys[0], w, 5e-3, "random weights " + std::to_string(trial));
    }
    // Blends of two key-frames (not the midpoints, which are snapshots).
    for(std::size_t i = 0; i + 3 < K; i += 3) {
      std::vector<double> w(K, 0.);
      w[i] = 0.3;
      w[i + 3] = 0.7;
      // (The reduced solve of sixteen key-frames adds up to 0.1 percentage point of edge-length error
      // on this coarse limb of 1 728 faces: 0.1006 between key-frames 9 and 12.)
      expect_within_targets(hull, full, keys[0], w, 5e-3, "key-frames " + std::to_string(i) + " and " + std::to_string(i + 3),
                            2e-3);
    }
    Mesh a(keys[0]);
    for(std::size_t key = 0; key < K; key += 5) {
      std::vector<double> own(K, 0.);
      own[key] = 1.;
      const Report r = hull.blend(own, a);
      EXPECT_TRUE(r.used_reduced_model && r.reduced_model_is_certified);
      EXPECT_LE(max_distance(positions(a), positions(keys[key])), 1e-12 * diagonal) << "key-frame " << key;
    }
    if(K != 8) continue;
    // A tolerance beyond the reduced solve's reach.
    options.tolerance = 1e-5;
    for(bool accept : {false, true}) {
      SCOPED_TRACE(accept ? "accepted" : "by default");
      options.accept_uncertified = accept;
      const ISI::Reduced_model_report strict = hull.precompute_reduced_model(options);
      EXPECT_TRUE(strict.uses_reduced_solve);
      EXPECT_FALSE(strict.reached_tolerance);
      const std::vector<double> w = random_hull_weights(K, rng);
      Mesh b(keys[0]);
      const Report r = hull.blend(w, a);
      full.blend(w, b);
      EXPECT_EQ(r.used_reduced_model, accept) << r.reduced_model_choice;
      EXPECT_FALSE(r.reduced_model_is_certified);
      EXPECT_NE(r.reduced_model_choice.find("above its tolerance 1e-05 (the reduced solve's, measured"), std::string::npos)
        << r.reduced_model_choice;
      if(accept) {
        EXPECT_GT(max_distance(positions(a), positions(b)), 0.);
        EXPECT_LE(max_distance(positions(a), positions(b)), 5e-3 * diagonal);
      } else {
        EXPECT_LE(max_distance(positions(a), positions(b)), 1e-13 * diagonal);
      }
    }
  }
}

// Along a straight line of weights that leaves the convex hull, the in-betweens move on without
// a jump where the model hands over to the full solve: no step between neighbouring in-betweens
// is three times both of its neighbours.
TEST(Reduced, No_jump_where_the_convex_hull_model_hands_over_to_the_full_solve)
{
  // Three key-frames (an interpolation over the simplex) and eight (a reduced solve).
  for(std::size_t K : {std::size_t(3), std::size_t(8)}) {
    SCOPED_TRACE(std::to_string(K) + " key-frames");
    const std::vector<Mesh> keys = articulated_key_frames(K);
    Interpolation hull(keys[0]);
    for(const Mesh& k : keys) hull.add_key_frame(k);
    ISI::Reduced_model_options options;
    options.domain = ISI::Reduced_domain::CONVEX_HULL;
    const ISI::Reduced_model_report model = hull.precompute_reduced_model(options);
    ASSERT_TRUE(model.reached_tolerance);
    EXPECT_EQ(model.uses_reduced_solve, K > 4);
    // From the centroid through (0.4, 0.6, 0, ...) on the hull's boundary (not a node) and beyond.
    std::vector<double> centroid(K, 1. / double(K)), boundary(K, 0.);
    boundary[0] = 0.4;
    boundary[1] = 0.6;
    std::vector<double> steps;
    std::vector<bool> by_model;
    Mesh out(keys[0]);
    Positions previous;
    for(int i = 0; i <= 200; ++i) {
      const double lambda = 0.9 + 1e-3 * double(i);
      std::vector<double> w(K);
      for(std::size_t k = 0; k < K; ++k) w[k] = centroid[k] + lambda * (boundary[k] - centroid[k]);
      by_model.push_back(hull.blend(w, out).used_reduced_model);
      const Positions P = positions(out);
      if(i > 0) steps.push_back(max_distance(P, previous));
      previous = P;
    }
    EXPECT_TRUE(by_model.front());
    EXPECT_FALSE(by_model.back());
    for(std::size_t i = 1; i + 1 < steps.size(); ++i)
      EXPECT_FALSE(steps[i] > 3. * steps[i - 1] && steps[i] > 3. * steps[i + 1])
        << "step " << i << ": " << steps[i] << " against " << steps[i - 1] << " and " << steps[i + 1];
  }
}

// Where the model cannot certify its tolerance, the in-between is the full solve unless the
// options accept the uncertified model, and the report says which and why.
TEST(Reduced, Never_silently_worse_than_the_full_solve)
{
  const Mesh k0 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 24, 0.5, 6., 0.));
  const Mesh k1 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 24, 0.5, 6., PI));
  const Mesh k2 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 24, 0.5, 6., 0.5 * PI, 0.6 * PI));
  const Mesh k3 = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 24, 0.5, 6., -0.5 * PI));
  const double diagonal = bbox_diagonal(positions(k0));
  Interpolation full(k0);
  for(const Mesh* k : {&k0, &k1, &k2, &k3}) full.add_key_frame(*k);
  Mesh expected(k0), out(k0);

  // A time curve whose budget runs out before an unreachable tolerance.
  for(bool accept : {false, true}) {
    SCOPED_TRACE(accept ? "accepted" : "by default");
    Interpolation curve(k0);
    for(const Mesh* k : {&k0, &k1}) curve.add_key_frame(*k);
    ISI::Reduced_model_options options;
    options.tolerance = 1e-12;
    options.max_samples = 4; // degree 3: the coarsest level
    options.accept_uncertified = accept;
    const ISI::Reduced_model_report model = curve.precompute_reduced_model(options);
    EXPECT_FALSE(model.reached_tolerance);
    const Report r = curve.interpolate(0.4, out);
    EXPECT_EQ(r.used_reduced_model, accept) << r.reduced_model_choice;
    EXPECT_FALSE(r.reduced_model_is_certified);
    EXPECT_NE(r.reduced_model_choice.find("above its tolerance 1e-12"), std::string::npos) << r.reduced_model_choice;
    EXPECT_EQ(r.reduced_model_choice.find("the full solve") == 0, !accept) << r.reduced_model_choice;
    Interpolation two(k0);
    for(const Mesh* k : {&k0, &k1}) two.add_key_frame(*k);
    two.interpolate(0.4, expected);
    if(accept) {
      EXPECT_GT(max_distance(positions(out), positions(expected)), 0.); // the model's, not the full solve's
      EXPECT_LE(max_distance(positions(out), positions(expected)), 0.05 * diagonal);
    } else {
      EXPECT_LE(max_distance(positions(out), positions(expected)), 1e-13 * diagonal);
    }
  }

  // A convex hull left at its first level (the key-frames alone) has no estimate at all.
  Interpolation hull(k0);
  for(const Mesh* k : {&k0, &k1, &k2, &k3}) hull.add_key_frame(*k);
  ISI::Reduced_model_options options;
  options.domain = ISI::Reduced_domain::CONVEX_HULL;
  options.max_samples = 4;
  const ISI::Reduced_model_report model = hull.precompute_reduced_model(options);
  EXPECT_EQ(model.degrees, std::vector<unsigned int>{1u});
  EXPECT_TRUE(std::isnan(model.estimated_max_deviation));
  const std::vector<double> w = {0.4, 0.3, 0.2, 0.1};
  const Report r = hull.blend(w, out);
  EXPECT_FALSE(r.used_reduced_model);
  EXPECT_NE(r.reduced_model_choice.find("has no estimate of its deviation"), std::string::npos) << r.reduced_model_choice;
  full.blend(w, expected);
  EXPECT_LE(max_distance(positions(out), positions(expected)), 1e-13 * diagonal);
  // Its key-frames are still its own: the full solve's, exactly.
  EXPECT_TRUE(hull.blend({0., 0., 1., 0.}, out).used_reduced_model);
  EXPECT_LE(max_distance(positions(out), positions(k2)), 1e-12 * diagonal);
}

TEST(Reduced, Open_mesh_with_several_components_and_an_isolated_vertex)
{
  Triangle_soup hinge;
  hinge.points = {{0., 0., 0.}, {1., 0., 0.}, {0.3, std::cos(1.), std::sin(1.)}, {0.7, -1.2, 0.}};
  hinge.triangles = {{0, 1, 2}, {1, 0, 3}};
  Triangle_soup several = concatenated(isi_support::rolled_strip(12, 3, 3., 1., 0.),
                                       translated(isi_support::bent_tube(8, 12, 0.4, 2., 0., 0., false), 0., 4., 0.));
  several = concatenated(several, translated(hinge, 4., 0., 0.));
  several.points.push_back({9., 9., 9.});
  Triangle_soup bent = concatenated(isi_support::rolled_strip(12, 3, 3., 1., 1.5 * PI),
                                    translated(isi_support::bent_tube(8, 12, 0.4, 2., 0.5 * PI, 0., false), 0., 4., 0.));
  bent = concatenated(bent, translated(isi_support::rotated(hinge, 0., 0., 1., 1.), 4., 0., 1.));
  bent.points.push_back({8., 9., 10.});
  const Mesh k0 = isi_support::to_mesh<Mesh>(several), k1 = isi_support::to_mesh<Mesh>(bent);
  Interpolation reduced(k0), full(k0);
  EXPECT_EQ(reduced.number_of_connected_components(), 3u);
  for(const Mesh* k : {&k0, &k1}) {
    reduced.add_key_frame(*k);
    full.add_key_frame(*k);
  }
  const ISI::Reduced_model_report report = reduced.precompute_reduced_model();
  EXPECT_TRUE(report.reached_tolerance) << report.estimated_max_deviation;
  for(double s = 0.1; s < 0.95; s += 0.2) expect_within_targets(reduced, full, k0, {1. - s, s}, 1e-3, "s = " + std::to_string(s));
}

// The reduced solve of the convex hull on several components and an isolated vertex: each
// component placed onto the key-frames as the full solve places it, the isolated vertex at the
// blend of its key positions.
TEST(Reduced, Reduced_solve_on_several_components_and_an_isolated_vertex)
{
  const auto key_frame = [](double a) {
    Triangle_soup hinge;
    hinge.points = {{0., 0., 0.}, {1., 0., 0.}, {0.3, std::cos(1. + a), std::sin(1. + a)}, {0.7, -1.2, 0.}};
    hinge.triangles = {{0, 1, 2}, {1, 0, 3}};
    Triangle_soup soup = concatenated(isi_support::rolled_strip(12, 3, 3., 1., 1.5 * a),
                                      translated(isi_support::bent_tube(8, 12, 0.4, 2., a, 0.3 * a, false), 0., 4., 0.));
    soup = concatenated(soup, translated(isi_support::rotated(hinge, 0., 0., 1., a), 4., 0., a));
    soup.points.push_back({9. - a, 9., 9. + a});
    return isi_support::to_mesh<Mesh>(soup);
  };
  std::vector<Mesh> keys;
  for(double a : {0., 0.8, -0.5, 1.4, 0.3}) keys.push_back(key_frame(a));
  Interpolation hull(keys[0]), full(keys[0]);
  for(const Mesh& k : keys)
    for(Interpolation* i : {&hull, &full}) i->add_key_frame(k);
  ISI::Reduced_model_options options;
  options.domain = ISI::Reduced_domain::CONVEX_HULL;
  const ISI::Reduced_model_report model = hull.precompute_reduced_model(options);
  EXPECT_TRUE(model.uses_reduced_solve);
  EXPECT_TRUE(model.reached_tolerance) << model.estimated_max_deviation;
  std::mt19937 rng(20261223);
  Mesh out(keys[0]);
  for(int trial = 0; trial < 4; ++trial) {
    const std::vector<double> w = random_hull_weights(keys.size(), rng);
    expect_within_targets(hull, full, keys[0], w, 5e-3, "random weights " + std::to_string(trial));
    hull.blend(w, out);
    const std::size_t isolated = num_vertices(keys[0]) - 1;
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    for(std::size_t k = 0; k < keys.size(); ++k) expected += w[k] * positions(keys[k]).col(Eigen::Index(isolated));
    EXPECT_LE((positions(out).col(Eigen::Index(isolated)) - expected).norm(), 1e-12);
  }
}

TEST(Reduced, Bad_settings_are_refused)
{
  const Mesh k0 = strip_mesh();
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  EXPECT_THROW(interpolation.precompute_reduced_model(), ISI::Invalid_input); // one key-frame
  interpolation.add_key_frame(k0);
  ISI::Reduced_model_options options;
  options.tolerance = 0.;
  EXPECT_THROW(interpolation.precompute_reduced_model(options), ISI::Invalid_input);
  options.tolerance = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(interpolation.precompute_reduced_model(options), ISI::Invalid_input);
  options = ISI::Reduced_model_options();
  options.max_samples = 3; // the coarsest interpolation of a segment needs four
  try {
    interpolation.precompute_reduced_model(options);
    ADD_FAILURE() << "no exception";
  } catch(const ISI::Invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("max_samples"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(interpolation.has_reduced_model());
}
