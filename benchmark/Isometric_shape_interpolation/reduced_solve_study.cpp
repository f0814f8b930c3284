// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// A study of a reduced solve (reduced_solve.h), which the library does not have: the frame and vertex systems solved in the span of solved in-betweens, for the convex hull
// of many key-frames of articulated motion, where interpolating in-betweens over the weights
// cannot reach the tolerance within a budget linear in the number of key-frames (see the
// benchmark README, "The interactive mode with many key-frames").
//
// For each case: the snapshots (the key-frames' and pairs' midpoints' in-betweens, plus some at
// random weights) solved in full, canonically (anchor frame the identity, anchor vertex the
// origin); the reduced solve built from them; then at weights drawn uniformly on the simplex
// (other than the snapshots'), the reduced in-between (blended coordinates, reduced solve,
// placement onto the key-frames as the full solve places) against the full in-between of the
// public class: rms and max vertex distance over the bounding-box diagonal, and times.
//
// Usage: reduced_solve_study [--quick] [--keys K] [--random N] [--tests N]
//                            [--rotation-modes N] [--target-modes N] [--frame-energy E]
//   --quick: 1 728 faces, 8 key-frames, 10 test weights; it fails (exit 1) if a test weight is
//   beyond rms 1e-3 or max 5e-3 of the diagonal. Otherwise 19 200 faces (the cases of
//   reduced_many_keys), 8 and 16 key-frames, 50 test weights.

#include "program_support.h"
#include "reduced_solve.h"

#include <isi_support/generated_key_frames.h>
#include <isi_support/positions.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace {

namespace I = CGAL::Isometric_interpolation::internal;
typedef ISI_bench::Mesh Mesh;
typedef CGAL::Isometric_shape_interpolation<Mesh> Interpolation;
typedef Interpolation::Solver_traits Solver_traits;
using I::Matrix3;
using I::Positions;
using I::Vector3;

struct Settings
{
  bool quick = false;
  std::vector<std::size_t> keys{8, 16};
  std::size_t random = 0; // random snapshots; 0: 2K + 4
  std::size_t tests = 50;
  ISI_bench::Reduced_solve_settings reduced;
};

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<double> random_hull_weights(std::size_t K, std::mt19937& rng)
{
  std::exponential_distribution<double> exponential(1.);
  std::vector<double> w(K);
  double sum = 0.;
  for(double& x : w) sum += (x = exponential(rng));
  for(double& x : w) x /= sum;
  return w;
}

/// The pipeline of a full in-between from the library's internal parts, canonically placed
/// (anchor frame the identity, anchor vertex the origin): what the snapshots need, their frames.
class Canonical_solve
{
public:
  Canonical_solve(const std::vector<Mesh>& keys)
  {
    I::Mesh_descriptors<Mesh> descriptors;
    I::build_topology(keys[0], CGAL::parameters::default_values(), topo, descriptors);
    I::find_components(topo, {});
    for(const Mesh& key : keys) {
      I::Key_frame_pose pose;
      pose.positions = isi_support::read_positions(key);
      I::compute_pose(topo, pose);
      I::Coordinate_arrays key_coordinates;
      I::compute_coordinates(topo, pose.positions, key_coordinates);
      coordinates.push_back(std::move(key_coordinates));
      poses.push_back(std::move(pose));
    }
    clamping = I::clamping_length(coordinates[0].lengths);
    reconstructor.set_up(topo, options);
    unknowns.set_up(topo);
    vertex_system.set_up(topo);
    anchor_frames.assign(topo.number_of_components, Matrix3::Identity());
    anchor_positions.assign(topo.number_of_components, Vector3::Zero());
  }

  /// Blended coordinates, local triangles and relative rotations of `w`.
  void blend(const std::vector<double>& w)
  {
    I::blend_coordinates(topo, coordinates, [&](std::size_t) { return w.data(); }, options.in_plane_angle, clamping, x,
                         triangles);
    I::relative_rotations(topo, triangles, x, Q);
  }

  void solve(const std::vector<double>& w)
  {
    blend(w);
    CGAL::Isometric_interpolation::Report report;
    reconstructor.reconstruct(x, triangles, anchor_frames, anchor_positions, P, report);
  }

  void place(const std::vector<double>& w, Positions& positions) const
  {
    I::Placement_weights placement;
    I::uniform_placement_weights(topo, w, placement);
    I::align_to_key_frames(topo, poses, placement, positions);
  }

  I::Mesh_topology topo;
  std::vector<I::Coordinate_arrays> coordinates;
  std::vector<I::Key_frame_pose> poses;
  double clamping = 0.;
  CGAL::Isometric_interpolation::Options options;
  I::Reconstructor<Solver_traits, CGAL::Sequential_tag> reconstructor; // as the public class solves
  I::Frame_unknowns unknowns;                                            // the same numbering as its own
  I::Vertex_system<Solver_traits, CGAL::Sequential_tag> vertex_system;   // for the modes of the targets
  std::vector<Matrix3> anchor_frames;
  std::vector<Vector3> anchor_positions;
  // Of the last blend() or solve().
  I::Coordinate_arrays x;
  std::vector<I::Local_triangle> triangles;
  std::vector<Matrix3> Q;
  Positions P;
};

struct Case_result
{
  double worst_rms = 0., worst_max = 0., mean_rms = 0.;
  std::size_t beyond_target = 0;
};

Case_result run_case(std::size_t K, std::size_t n_around, std::size_t n_along, const Settings& settings)
{
  std::vector<Mesh> keys;
  for(std::size_t k = 0; k < K; ++k)
    keys.push_back(isi_support::to_mesh<Mesh>(
      isi_support::articulated_tube(n_around, n_along, 0.5, 8., isi_support::articulated_motion(k, 3))));
  Interpolation full(keys[0]);
  for(const Mesh& key : keys) full.add_key_frame(key);
  Canonical_solve canonical(keys);
  const std::size_t nf = canonical.topo.number_of_faces();
  const double diagonal = I::bounding_box_diagonal(canonical.poses[0].positions);

  // The snapshots: every key-frame, every pair's midpoint, some random weights.
  std::mt19937 rng(20261223);
  std::vector<std::vector<double>> weights;
  for(std::size_t i = 0; i < K; ++i)
    for(std::size_t j = i; j < K; ++j) {
      std::vector<double> w(K, 0.);
      w[i] += 0.5;
      w[j] += 0.5;
      weights.push_back(w);
    }
  const std::size_t random = settings.random > 0 ? settings.random : 2 * K + 4;
  for(std::size_t i = 0; i < random; ++i) weights.push_back(random_hull_weights(K, rng));
  auto start = std::chrono::steady_clock::now();
  std::vector<std::vector<Matrix3>> frames, rotations;
  std::vector<ISI_bench::Reduced_solve::Targets> targets;
  for(const std::vector<double>& w : weights) {
    canonical.solve(w);
    frames.push_back(canonical.reconstructor.frames());
    rotations.push_back(canonical.Q);
    ISI_bench::Reduced_solve::Targets t(3 * nf);
    for(std::size_t f = 0; f < nf; ++f)
      for(int c = 0; c < 3; ++c) t[3 * f + c] = canonical.reconstructor.frames()[f] * canonical.triangles[f].d(c);
    targets.push_back(std::move(t));
  }
  const double snapshot_seconds = seconds_since(start);
  // More relative rotations: they cost no solve.
  start = std::chrono::steady_clock::now();
  const std::size_t rotation_snapshots = 4 * settings.reduced.rotation_modes;
  while(rotations.size() < rotation_snapshots) {
    canonical.blend(random_hull_weights(K, rng));
    rotations.push_back(canonical.Q);
  }
  ISI_bench::Reduced_solve reduced;
  reduced.build(canonical.topo, canonical.unknowns, frames, targets, rotations,
                [&](const ISI_bench::Reduced_solve::Targets& t, Positions& P) {
                  P.setZero(3, Eigen::Index(canonical.topo.number_of_vertices));
                  canonical.vertex_system.solve_targets(t, canonical.anchor_positions, P);
                },
                settings.reduced);
  const double build_seconds = seconds_since(start);
  frames.clear();
  rotations.clear();
  targets.clear();

  // Test weights: full in-betweens of the public class against the reduced ones.
  std::mt19937 test_rng(7);
  Case_result result;
  double full_seconds = 0., blend_seconds = 0., reduced_seconds = 0., place_seconds = 0.;
  Positions P;
  Mesh output = keys[0];
  for(std::size_t t = 0; t < settings.tests; ++t) {
    const std::vector<double> w = random_hull_weights(K, test_rng);
    start = std::chrono::steady_clock::now();
    full.blend(w, output);
    full_seconds += seconds_since(start);
    const Positions reference = isi_support::read_positions(output);
    start = std::chrono::steady_clock::now();
    canonical.blend(w);
    blend_seconds += seconds_since(start);
    start = std::chrono::steady_clock::now();
    reduced.evaluate([&](std::size_t k) { return canonical.Q[k]; },
                     [&](std::size_t f) { return canonical.triangles[f]; }, P);
    reduced_seconds += seconds_since(start);
    start = std::chrono::steady_clock::now();
    canonical.place(w, P);
    place_seconds += seconds_since(start);
    const Eigen::VectorXd d = (P - reference).colwise().norm();
    const double rms = std::sqrt(d.squaredNorm() / double(d.size())) / diagonal, max = d.maxCoeff() / diagonal;
    result.worst_rms = std::max(result.worst_rms, rms);
    result.worst_max = std::max(result.worst_max, max);
    result.mean_rms += rms / double(settings.tests);
    if(rms > 1e-3 || max > 5e-3) ++result.beyond_target;
  }
  const double n = double(settings.tests);
  const double full_ms = 1e3 * full_seconds / n;
  const double online_ms = 1e3 * (blend_seconds + reduced_seconds + place_seconds) / n;
  std::printf("| %zu | %zu | %zu + %zu | %zu / %zu / %zu | %.1f + %.1f | %.2e | %.2e | %.2e | %zu of %zu | %.1f | "
              "%.3f + %.3f + %.3f | %.0f | %.1f |\n",
              K, nf, weights.size(), rotation_snapshots - weights.size(),
              reduced.number_of_frame_modes(), reduced.number_of_rotation_modes(), reduced.number_of_target_modes(),
              1e3 * snapshot_seconds / full_ms,
              1e3 * build_seconds / full_ms, result.mean_rms, result.worst_rms, result.worst_max, result.beyond_target,
              settings.tests, full_ms, 1e3 * blend_seconds / n, 1e3 * reduced_seconds / n, 1e3 * place_seconds / n,
              full_ms / online_ms, double(reduced.memory_bytes()) / 1048576.);
  std::fflush(stdout);
  return result;
}

} // namespace

int main(int argc, char** argv)
{
  Settings settings;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if(a == "--quick") settings.quick = true;
      else if(a == "--keys") settings.keys = {std::stoul(value())};
      else if(a == "--random") settings.random = std::stoul(value());
      else if(a == "--tests") settings.tests = std::stoul(value());
      else if(a == "--rotation-modes") settings.reduced.rotation_modes = std::stoul(value());
      else if(a == "--target-modes") settings.reduced.target_modes = std::stoul(value());
      else if(a == "--frame-energy") settings.reduced.frame_energy = std::stod(value());
      else throw std::invalid_argument("unknown option " + a);
    }
  } catch(const std::exception& e) {
    std::cerr << "reduced_solve_study: " << e.what() << "\n";
    return 2;
  }
  std::size_t n_around = 40, n_along = 240;
  if(settings.quick) {
    n_around = 12;
    n_along = 72;
    if(settings.keys.size() > 1) settings.keys = {8};
    settings.tests = std::min<std::size_t>(settings.tests, 10);
  }
  std::printf("| K | faces | solved snapshots + rotation snapshots | modes: frames / rotations / targets | "
              "precompute (full in-betweens): snapshots + the rest | mean rms | worst rms | worst max | beyond "
              "target | full in-between (ms) | reduced (ms): blend + solve + placement | speed-up | model (MB) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  bool within = true;
  for(std::size_t K : settings.keys) {
    const Case_result r = run_case(K, n_around, n_along, settings);
    within = within && r.beyond_target == 0;
  }
  std::printf("peak memory (VmHWM) %ld MB\n", ISI_bench::status_kb("VmHWM:") / 1024);
  if(settings.quick && !within) {
    std::cerr << "reduced_solve_study: a test weight is beyond the targets\n";
    return 1;
  }
  return 0;
}
