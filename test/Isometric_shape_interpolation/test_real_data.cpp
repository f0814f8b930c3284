// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// Real key-frames from ../shared/data: round trip, key-frame reproduction, rigid
// in-betweens, and the edge-length error against vertex LERP. The data are read in place,
// never copied into the repository; without them every test here is skipped, saying why.

#include "test_support.h"

#include <isi_support/read_key_frame.h>

using namespace ISI_test;

#ifndef ISI_DATA_DIR
#error "ISI_DATA_DIR must name the shared data directory"
#endif

namespace {

/// The data directory: ISI_DATA_DIR of the environment if set (to point the tests elsewhere,
/// or to check that they skip), else the one configured at build time.
std::string data_directory()
{
  const char* env = std::getenv("ISI_DATA_DIR");
  return (env != nullptr && *env != '\0') ? std::string(env) : std::string(ISI_DATA_DIR);
}

class Real_data : public ::testing::Test
{
protected:
  void SetUp() override
  {
    if(!std::filesystem::is_directory(data_directory()))
      GTEST_SKIP() << data_directory() << " (../shared/data) not found: skipping real-data tests";
  }

  /// Reads the key-frames `names` (relative to the data directory); skips the test if one is missing.
  bool read(const std::vector<std::string>& names, std::vector<Mesh>& meshes)
  {
    meshes.clear();
    for(const std::string& name : names) {
      const std::string fname = data_directory() + "/" + name;
      if(!std::filesystem::exists(fname)) {
        std::cout << fname << " not found: skipping" << std::endl;
        return false;
      }
      meshes.emplace_back();
      isi_support::read_key_frame(fname, meshes.back());
    }
    return true;
  }
};

/// Round trip of one mesh: reconstruct(coordinates) without key-frames (then aligned rigidly)
/// and with the mesh as key-frame 0 (then placed like it). Returns the worst error / diagonal.
double round_trip_error(const Mesh& tm)
{
  const Positions P = positions(tm);
  const double diagonal = bbox_diagonal(P);
  const Coordinates x = coordinates_of(tm);
  Interpolation interpolation(tm);
  Mesh out(tm);
  reconstruct(interpolation, tm, x, get(CGAL::vertex_point, out));
  double worst = 0.;
  if(interpolation.number_of_connected_components() == 1) {
    const double d = rigid_distance(positions(out), P);
    EXPECT_LE(d, 1e-9 * diagonal);
    worst = d / diagonal;
  }
  interpolation.add_key_frame(tm);
  reconstruct(interpolation, tm, x, get(CGAL::vertex_point, out));
  const double d = max_distance(positions(out), P);
  EXPECT_LE(d, 1e-9 * diagonal);
  return (std::max)(worst, d / diagonal);
}

/// Checks that interpolate(i) gives key-frame i for every i; returns the worst error / diagonal.
double key_frame_reproduction_error(Interpolation& interpolation, const std::vector<Mesh>& keys)
{
  const double diagonal = bbox_diagonal(positions(keys[0]));
  double worst = 0.;
  for(std::size_t i = 0; i < keys.size(); ++i) {
    Mesh out(keys[0]);
    interpolation.interpolate(double(i), out);
    const double d = max_distance(positions(out), positions(keys[i]));
    EXPECT_LE(d, 1e-9 * diagonal) << "key-frame " << i;
    worst = (std::max)(worst, d / diagonal);
  }
  return worst;
}

struct Comparison
{
  double iic_rms, lerp_rms, iic_max, lerp_max;
};

/// rms and max relative edge-length errors at weights (1 - t, t) between keys a and b, against
/// the blended target lengths: the package's in-between and vertex LERP.
Comparison compare_with_lerp(Interpolation& interpolation, const std::vector<Mesh>& keys, std::size_t a,
                             std::size_t b, double t)
{
  std::vector<double> w(keys.size(), 0.);
  w[a] = 1. - t;
  w[b] = t;
  const Coordinates target = blended_coordinates(interpolation, keys[0], w);
  Mesh out(keys[0]);
  interpolation.blend(w, out);
  EXPECT_TRUE(all_finite(positions(out)));
  const auto iic = distortion(out, target);
  const auto lin = distortion(
    with_positions(keys[0], lerp(positions(keys[a]), positions(keys[b]), t)), target);
  return {iic.edge_length_rms, lin.edge_length_rms, iic.edge_length_max, lin.edge_length_max};
}

void report_comparison(const std::string& name, const Comparison& c)
{
  report_figure(name + "_rms_edge_error_iic_percent", 100. * c.iic_rms);
  report_figure(name + "_rms_edge_error_lerp_percent", 100. * c.lerp_rms);
  report_figure(name + "_max_edge_error_iic_percent", 100. * c.iic_max);
  report_figure(name + "_max_edge_error_lerp_percent", 100. * c.lerp_max);
}

/// The interpolation of `keys` (key-frame 0 the reference), after reporting how well it
/// reproduces them under `name`.
Interpolation interpolation_of(const std::vector<Mesh>& keys, const std::string& name)
{
  Interpolation interpolation(keys[0]);
  for(const Mesh& k : keys) interpolation.add_key_frame(k);
  report_figure(name + "_key_frame_reproduction_error_over_diagonal", key_frame_reproduction_error(interpolation, keys));
  return interpolation;
}

/// The in-between halfway from key a to key b distorts the blended lengths less than vertex
/// LERP does; the figures are reported under `name`.
void expect_better_than_lerp(Interpolation& interpolation, const std::vector<Mesh>& keys, std::size_t a, std::size_t b,
                             const std::string& name)
{
  const Comparison c = compare_with_lerp(interpolation, keys, a, b, 0.5);
  report_comparison(name, c);
  EXPECT_LT(c.iic_rms, c.lerp_rms) << name;
}

} // namespace

TEST_F(Real_data, Finger)
{
  std::vector<Mesh> keys;
  if(!read({"goast/finger/finger0.ply", "goast/finger/finger1.ply"}, keys)) GTEST_SKIP() << "finger data missing";
  report_figure("finger_round_trip_error_over_diagonal", (std::max)(round_trip_error(keys[0]), round_trip_error(keys[1])));
  Interpolation interpolation = interpolation_of(keys, "finger");
  expect_better_than_lerp(interpolation, keys, 0, 1, "finger");
}

TEST_F(Real_data, Finger_refinement_does_not_increase_the_error)
{
  std::vector<Mesh> keys;
  if(!read({"goast/finger/finger0.ply", "goast/finger/finger1.ply"}, keys)) GTEST_SKIP() << "finger data missing";
  double previous = 0.;
  for(unsigned int iterations : {0u, 2u}) {
    Options options;
    options.refinement_iterations = iterations;
    Interpolation interpolation(keys[0], options);
    for(const Mesh& k : keys) interpolation.add_key_frame(k);
    const Comparison c = compare_with_lerp(interpolation, keys, 0, 1, 0.5);
    report_figure("finger_rms_edge_error_percent_refinement_" + std::to_string(iterations), 100. * c.iic_rms);
    if(iterations > 0) {
      EXPECT_LE(c.iic_rms, previous * (1. + 1e-9));
    }
    previous = c.iic_rms;
  }
}

TEST_F(Real_data, Cactus_three_key_frames)
{
  std::vector<Mesh> keys;
  if(!read({"goast/cactus/cactus0.ply", "goast/cactus/cactus1.ply", "goast/cactus/cactus2.ply"}, keys))
    GTEST_SKIP() << "cactus data missing";
  report_figure("cactus_round_trip_error_over_diagonal", round_trip_error(keys[0]));
  Interpolation interpolation = interpolation_of(keys, "cactus");
  ASSERT_EQ(interpolation.number_of_key_frames(), 3u);
  for(std::size_t segment = 0; segment < 2; ++segment)
    expect_better_than_lerp(interpolation, keys, segment, segment + 1,
                            "cactus_" + std::to_string(segment) + "_" + std::to_string(segment + 1));
}

TEST_F(Real_data, Plates)
{
  std::vector<Mesh> keys;
  if(!read({"goast/plate/plate121.ply", "goast/plate/plate121_rolledA.ply", "goast/plate/plate121_rolledB.ply"}, keys))
    GTEST_SKIP() << "plate data missing";
  double worst = 0.;
  for(const Mesh& k : keys) worst = (std::max)(worst, round_trip_error(k));
  report_figure("plate121_round_trip_error_over_diagonal", worst);
  Interpolation interpolation = interpolation_of(keys, "plate121");
  // rolledA -> rolledB: half a roll in x plus half a roll in y is doubly curved (manual section isi_limits).
  expect_better_than_lerp(interpolation, keys, 1, 2, "plate121_rolledA_rolledB");
  expect_better_than_lerp(interpolation, keys, 0, 1, "plate121_flat_rolledA");
}

TEST_F(Real_data, Fine_plate)
{
  std::vector<Mesh> keys;
  if(!read({"goast/plate/plate4SD.ply", "goast/plate/plate4SD_rolledA.ply", "goast/plate/plate4SD_rolledB.ply"}, keys))
    GTEST_SKIP() << "plate4SD data missing";
  report_figure("plate4SD_round_trip_error_over_diagonal", round_trip_error(keys[1]));
  Interpolation interpolation = interpolation_of(keys, "plate4SD");
  expect_better_than_lerp(interpolation, keys, 1, 2, "plate4SD_rolledA_rolledB");
}

TEST_F(Real_data, Leaf)
{
  std::vector<Mesh> keys;
  if(!read({"leaf/original.obj", "leaf/bend-0.obj", "leaf/bend-1.obj", "leaf/bend-2.obj"}, keys))
    GTEST_SKIP() << "leaf data missing";
  report_figure("leaf_round_trip_error_over_diagonal", round_trip_error(keys[0]));
  Interpolation interpolation = interpolation_of(keys, "leaf");
  expect_better_than_lerp(interpolation, keys, 0, 3, "leaf_original_bend2");
}

TEST_F(Real_data, Rigid_cylinders)
{
  std::vector<Mesh> keys;
  if(!read({"rigid/xcylinder.obj", "rigid/ycylinder.obj", "rigid/zcylinder.obj"}, keys))
    GTEST_SKIP() << "rigid cylinder data missing";
  report_figure("cylinder_round_trip_error_over_diagonal", round_trip_error(keys[0]));
  const Coordinates x0 = coordinates_of(keys[0]);
  const double diagonal = bbox_diagonal(positions(keys[0]));
  double worst_length = 0., worst_shape = 0., lerp_rms = 0.;
  for(std::size_t target : {std::size_t(1), std::size_t(2)}) {
    Interpolation interpolation(keys[0]);
    interpolation.add_key_frame(keys[0]);
    interpolation.add_key_frame(keys[target]);
    key_frame_reproduction_error(interpolation, {keys[0], keys[target]});
    for(double t : {0.25, 0.5, 0.75}) {
      Mesh out(keys[0]);
      interpolation.interpolate(t, out);
      const double dl = max_relative_length_difference(coordinates_of(out), x0);
      EXPECT_LE(dl, 1e-9) << "cylinder 0 -> " << target << ", t = " << t;
      worst_length = (std::max)(worst_length, dl);
      const double ds = rigid_distance(positions(out), positions(keys[0]));
      EXPECT_LE(ds, 1e-9 * diagonal);
      worst_shape = (std::max)(worst_shape, ds / diagonal);
    }
    lerp_rms = (std::max)(lerp_rms, distortion(
      with_positions(keys[0], lerp(positions(keys[0]), positions(keys[target]), 0.5)), x0).edge_length_rms);
  }
  report_figure("cylinder_max_relative_edge_length_change_iic", worst_length);
  report_figure("cylinder_max_rigid_shape_error_over_diagonal", worst_shape);
  report_figure("cylinder_rms_edge_error_lerp_percent", 100. * lerp_rms);
}

TEST_F(Real_data, Mirror_image_key_frames_give_finite_in_betweens_with_the_documented_error)
{
  // The manual (section "Limits of a Linear Method") documents this case: the rms edge-length
  // error at t = 0.5 is 28 % (maximum 166 %; vertex LERP 48 %), and the output stays finite.
  std::vector<Mesh> keys;
  if(!read({"goast/hyperbolic/monkey_saddle_1.ply", "goast/hyperbolic/monkey_saddle_2.ply"}, keys))
    GTEST_SKIP() << "monkey saddle data missing";
  // The premise: the key-frames are isometric (same lengths), reflected (every dihedral angle
  // changes sign), and no rigid motion joins them.
  const Coordinates x0 = coordinates_of(keys[0]);
  const Coordinates x1 = coordinates_of(keys[1]);
  const double length_difference = max_relative_length_difference(x1, x0);
  double largest_angle = 0., sign_change = 0.;
  for(std::size_t k = 0; k < x0.number_of_edges(); ++k) {
    largest_angle = (std::max)(largest_angle, std::abs(x0.dihedral_angles[k]));
    sign_change = (std::max)(sign_change, angle_distance(x1.dihedral_angles[k], -x0.dihedral_angles[k]));
  }
  const double diagonal = bbox_diagonal(positions(keys[0]));
  report_figure("monkey_saddle_key_frames_max_relative_length_difference", length_difference);
  report_figure("monkey_saddle_key_frames_max_dihedral_sum_over_largest_angle", sign_change / largest_angle);
  EXPECT_LE(length_difference, 1e-4);
  EXPECT_LE(sign_change, 1e-3 * largest_angle);
  EXPECT_GE(rigid_distance(positions(keys[0]), positions(keys[1])), 0.05 * diagonal);

  Interpolation interpolation(keys[0]);
  for(const Mesh& k : keys) interpolation.add_key_frame(k);
  key_frame_reproduction_error(interpolation, keys);
  for(double t : {0.25, 0.5, 0.75, -1., 2.}) {
    Mesh out(keys[0]);
    interpolation.interpolate(t, out);
    EXPECT_TRUE(all_finite(positions(out))) << "t = " << t;
  }
  const Comparison c = compare_with_lerp(interpolation, keys, 0, 1, 0.5);
  report_comparison("monkey_saddle", c);
  EXPECT_GE(c.iic_rms, 0.25);
  EXPECT_LE(c.iic_rms, 0.31);
  EXPECT_LE(c.iic_max, 2.);
  EXPECT_LT(c.iic_rms, c.lerp_rms);
}
