// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// A study of the reduced solve (internal/Reduced_solve.h), the library's model of the convex hull
// of five or more key-frames: the frame and vertex systems solved in the span of solved
// in-betweens, where interpolating in-betweens over the weights cannot reach the tolerance within
// a budget linear in the number of key-frames (benchmark README, "The interactive mode with many
// key-frames"). It runs the parts apart, with settings the library fixes (snapshots, cubature,
// modes), and times the blend and the solve separately.
//
// For each case: the snapshots, solved in full canonically (anchor frame the identity, anchor
// vertex the origin): the key-frames (no solve: their own frames) and 4K + 16 random weights,
// every other one uniform on the simplex and the others Dirichlet(0.2), near its faces and
// corners (with --midpoints, the midpoints of every pair too); the reduced solve built from
// them; then at weights drawn uniformly on the simplex (other than the snapshots'), the reduced
// in-between (the coordinates it needs blended, the reduced solve, the placement onto the
// key-frames as the full solve places) against the public class's full in-between: rms and max
// vertex distance over the bounding-box diagonal, and times (the precomputation in full
// in-betweens: its time over the mean full in-between of the test weights).
//
// Usage: reduced_solve_study [--quick | --large] [--keys K] [--random N] [--midpoints] [--sparse A]
//                            [--tests N] [--sweeps]
//                            [--cubature-edges N] [--cubature-candidates N] [--cubature-snapshots N]
//                            [--target-modes N] [--frame-energy E]
//                            [--data DIR] [--real-only cactus|leaf]
//   --quick: 1 728 faces, 8 key-frames, 10 test weights and the sweeps; it fails (exit 1) if a
//   test weight is beyond rms 1e-3 or max 5e-3 of the diagonal, a key-frame is not reproduced
//   to 1e-12 of it, or a step of the sweeps is more than 3 times its larger neighbour. Otherwise 19 200 faces (the cases of
//   reduced_many_keys), 8 and 16 key-frames, 50 test weights, and the real key-frames of the
//   directory of --data (default <source>/../shared/data) where it has them: the GOAST cactus
//   (K = 6) and the leaf (K = 4); --real-only runs one of them alone. --large: 100 000 faces
//   (n_around 100, n_along 500), 8 key-frames, 5 test weights, and the peak memory of one full
//   in-between in a fresh process (this program re-run). For each case it also prints the
//   deviation at the key-frames' own weights and, with --sweeps, the largest step along two lines
//   of 1 001 weights against its neighbours' (continuity).

#include "program_support.h"

#include <isi_support/generated_key_frames.h>
#include <isi_support/positions.h>

#include <CGAL/Isometric_shape_interpolation.h>
#include <CGAL/Isometric_shape_interpolation/internal/Partial_blend.h>
#include <CGAL/Isometric_shape_interpolation/internal/Reduced_solve.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#ifndef ISI_SOURCE_DIR
#define ISI_SOURCE_DIR "."
#endif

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
  bool large = false;  // 100 000 faces (n_around 100, n_along 500), 8 key-frames, 5 test weights
  bool sweeps = false; // the continuity sweeps
  std::vector<std::size_t> keys{8, 16};
  std::size_t random = 0;             // random snapshots; 0: 4K + 16
  bool midpoints = false;             // snapshots at the midpoints of every pair of key-frames
  double sparse_concentration = 0.2;  // every other random snapshot: Dirichlet(this)
  std::size_t tests = 50;
  std::string data_dir = std::string(ISI_SOURCE_DIR) + "/../shared/data";
  std::string only; // of the real cases, only this one ("cactus", "leaf")
  I::Reduced_solve_settings reduced;
};

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Weights drawn uniformly on the simplex of K key-frames (Dirichlet(1)), or, with a
/// `concentration` below 1, nearer its faces and corners (Dirichlet(concentration)).
std::vector<double> random_hull_weights(std::size_t K, std::mt19937& rng, double concentration = 1.)
{
  return I::dirichlet_weights(K, rng, concentration);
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

  /// The canonical frames of key-frame i: its faces' frames seen from its anchor face's.
  std::vector<Matrix3> key_frames(std::size_t i) const
  {
    const Positions& P = poses[i].positions;
    std::vector<Matrix3> F(topo.number_of_faces());
    for(std::size_t f = 0; f < F.size(); ++f) {
      const auto& fv = topo.face_vertices[f];
      F[f] = poses[i].anchor_frames[topo.face_component[f]].transpose() * I::triangle_frame(P.col(fv[0]), P.col(fv[1]), P.col(fv[2]));
    }
    return F;
  }

  I::Mesh_topology topo;
  std::vector<I::Coordinate_arrays> coordinates;
  std::vector<I::Key_frame_pose> poses;
  double clamping = 0.;
  CGAL::Isometric_interpolation::Options options;
  I::Reconstructor<Solver_traits, CGAL::Sequential_tag> reconstructor; // as the public class solves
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
  double at_key_frames = 0.;   // the largest deviation at a key-frame's weights (with the residuals)
  double largest_step_ratio = 0.; // of the sweeps, if run
};

std::vector<Mesh> articulated_key_frames(std::size_t K, std::size_t n_around, std::size_t n_along)
{
  std::vector<Mesh> keys;
  for(std::size_t k = 0; k < K; ++k)
    keys.push_back(isi_support::to_mesh<Mesh>(
      isi_support::articulated_tube(n_around, n_along, 0.5, 8., isi_support::articulated_motion(k, 3))));
  return keys;
}

Case_result run_case(const std::string& name, const std::vector<Mesh>& keys, const Settings& settings)
{
  const std::size_t K = keys.size();
  Canonical_solve canonical(keys);
  const std::size_t nf = canonical.topo.number_of_faces();
  const double diagonal = I::bounding_box_diagonal(canonical.poses[0].positions);

  // The snapshots: every key-frame, with --midpoints every pair's midpoint, and random weights.
  std::mt19937 rng(20261223);
  std::vector<std::vector<double>> weights;
  for(std::size_t i = 0; i < K; ++i)
    for(std::size_t j = i; j < K; ++j) {
      if(j > i && !settings.midpoints) continue;
      std::vector<double> w(K, 0.);
      w[i] += 0.5;
      w[j] += 0.5;
      weights.push_back(w);
    }
  const std::size_t first_random = weights.size();
  const std::size_t random = settings.random > 0 ? settings.random : 4 * K + 16;
  for(std::size_t i = 0; i < random; ++i)
    weights.push_back(random_hull_weights(K, rng, i % 2 == 0 ? 1. : settings.sparse_concentration));
  // The snapshots, solved before the build (it keeps their frames as quaternions).
  std::size_t solves = 0;
  const auto snapshot_start = std::chrono::steady_clock::now();
  I::Snapshot_frames snapshots(canonical.reconstructor.frame_unknowns(), weights.size());
  for(std::size_t s = 0; s < weights.size(); ++s) {
    const std::vector<double>& w = weights[s];
    // A key-frame needs no solve: the full one reproduces it, its frames those of its faces.
    const std::size_t key = s < first_random ? std::size_t(std::find(w.begin(), w.end(), 1.) - w.begin()) : K;
    if(key < K) {
      snapshots.set(s, canonical.key_frames(key));
    } else {
      canonical.solve(w);
      snapshots.set(s, canonical.reconstructor.frames());
      ++solves;
    }
  }
  const double snapshot_seconds = seconds_since(snapshot_start);
  const auto rotations = [&](std::size_t s, std::vector<Matrix3>& Q) {
    canonical.blend(weights[s]);
    Q = canonical.Q;
  };
  // The triangles of a block of faces at a snapshot's weights: a blend of their edges' lengths.
  const auto triangles = [&](std::size_t s, std::size_t first, std::size_t count, std::vector<I::Local_triangle>& out) {
    I::lay_out_blended_triangles(canonical.topo, canonical.coordinates, weights[s].data(), canonical.clamping, first,
                                 count, out);
  };
  const auto start_build = std::chrono::steady_clock::now();
  I::Reduced_solve reduced;
  reduced.build(canonical.topo, canonical.reconstructor.frame_unknowns(), canonical.poses, snapshots, rotations, triangles,
                [&](const I::Reduced_solve::Targets& t, Positions& P) {
                  P.setZero(3, Eigen::Index(canonical.topo.number_of_vertices));
                  canonical.reconstructor.vertex_system().solve_targets(t, canonical.anchor_positions, P);
                },
                settings.reduced);
  const double build_seconds = seconds_since(start_build);
  // The process so far: the key-frames, one set-up and the build (the public class comes after).
  const long build_peak_kb = ISI_bench::status_kb("VmHWM:");
  Interpolation full(keys[0]);
  for(const Mesh& key : keys) full.add_key_frame(key);

  // Test weights: full in-betweens of the public class against the reduced ones.
  std::mt19937 test_rng(7);
  Case_result result;
  double full_seconds = 0., blend_seconds = 0., reduced_seconds = 0.;
  Positions P;
  Mesh output = keys[0];
  I::Partial_blend local;
  local.set_up(canonical.topo, canonical.coordinates, canonical.options.in_plane_angle, canonical.clamping, reduced.edges_needed(),
               reduced.faces_needed());
  const auto evaluate = [&](const std::vector<double>& w, Positions& out) {
    local.blend(w);
    reduced.evaluate(w, local.rotations, local.triangles, out);
  };
  // Exact at the key-frames: their residuals, faded in near them (the deviation there before).
  double at_keys = 0., at_keys_after = 0.;
  {
    const auto key_weights = [K](std::size_t i) {
      std::vector<double> w(K, 0.);
      w[i] = 1.;
      return w;
    };
    std::vector<Positions> residuals(K);
    for(std::size_t i = 0; i < K; ++i) {
      evaluate(key_weights(i), P);
      residuals[i] = canonical.poses[i].positions - P;
      at_keys = std::max(at_keys, residuals[i].colwise().norm().maxCoeff() / diagonal);
    }
    reduced.set_key_frame_residuals(std::move(residuals));
    for(std::size_t i = 0; i < K; ++i) {
      evaluate(key_weights(i), P);
      at_keys_after = std::max(at_keys_after, (P - canonical.poses[i].positions).colwise().norm().maxCoeff() / diagonal);
    }
  }
  for(std::size_t t = 0; t < settings.tests; ++t) {
    const std::vector<double> w = random_hull_weights(K, test_rng);
    auto start = std::chrono::steady_clock::now();
    full.blend(w, output);
    full_seconds += seconds_since(start);
    const Positions reference = isi_support::read_positions(output);
    start = std::chrono::steady_clock::now();
    local.blend(w);
    blend_seconds += seconds_since(start);
    start = std::chrono::steady_clock::now();
    reduced.evaluate(w, local.rotations, local.triangles, P);
    reduced_seconds += seconds_since(start);
    const Eigen::VectorXd d = (P - reference).colwise().norm();
    const double rms = std::sqrt(d.squaredNorm() / double(d.size())) / diagonal, max = d.maxCoeff() / diagonal;
    result.worst_rms = std::max(result.worst_rms, rms);
    result.worst_max = std::max(result.worst_max, max);
    result.mean_rms += rms / double(settings.tests);
    if(rms > 1e-3 || max > 5e-3) ++result.beyond_target;
  }

  // Continuity: straight lines in weight space (1 001 points each), from the midpoint of key-frames
  // 0 and 1 to that of 2 and 3 (crossing the inside), and from key-frame 0 to key-frame K - 1
  // (along an edge of the hull); the largest step against both its neighbours' steps.
  double worst_ratio = 0.;
  if(settings.sweeps) {
    std::vector<std::pair<std::vector<double>, std::vector<double>>> lines(2, {std::vector<double>(K, 0.), std::vector<double>(K, 0.)});
    lines[0].first[0] = lines[0].first[1] = 0.5;
    lines[0].second[2 % K] += 0.5;
    lines[0].second[3 % K] += 0.5;
    lines[1].first[0] = 1.;
    lines[1].second[K - 1] = 1.;
    for(const auto& line : lines) {
      std::vector<double> steps;
      Positions previous;
      for(int j = 0; j <= 1000; ++j) {
        const double s = j / 1000.;
        std::vector<double> w(K);
        for(std::size_t i = 0; i < K; ++i) w[i] = (1. - s) * line.first[i] + s * line.second[i];
        evaluate(w, P);
        if(j > 0) steps.push_back((P - previous).colwise().norm().maxCoeff());
        previous = P;
      }
      for(std::size_t j = 1; j + 1 < steps.size(); ++j)
        worst_ratio = std::max(worst_ratio, steps[j] / std::max(steps[j - 1], steps[j + 1]));
    }
  }
  result.at_key_frames = at_keys_after;
  result.largest_step_ratio = worst_ratio;
  std::printf("%s: at the key-frames' weights, max deviation from the key-frame %.2e of the diagonal without their "
              "residuals, %.2e with them", name.c_str(), at_keys, at_keys_after);
  if(settings.sweeps) std::printf("; on 2 lines of 1 001 weights, the largest step is %.3f times its larger neighbour", worst_ratio);
  std::printf("\n");
  const double n = double(settings.tests);
  const double full_ms = 1e3 * full_seconds / n;
  const double online_ms = 1e3 * (blend_seconds + reduced_seconds) / n;
  std::printf("| %s | %zu | %zu | %zu + %zu | %zu / %zu (%.2g) / %zu | %.1f + %.1f | %.2e | %.2e | %.2e | %zu of %zu | %.1f | "
              "%.3f + %.3f | %.0f | %.1f | %.0f |\n",
              name.c_str(), K, nf, solves, weights.size() - solves, reduced.number_of_frame_modes(), reduced.number_of_cubature_edges(),
              reduced.cubature_residual(), reduced.number_of_target_modes(),
              1e3 * snapshot_seconds / full_ms,
              1e3 * build_seconds / full_ms, result.mean_rms, result.worst_rms, result.worst_max, result.beyond_target,
              settings.tests, full_ms, 1e3 * blend_seconds / n, 1e3 * reduced_seconds / n,
              full_ms / online_ms, double(reduced.memory_bytes()) / 1048576., double(build_peak_kb) / 1024.);
  std::fflush(stdout);
  return result;
}

/// The baseline of the memory: in a fresh process (this program, re-run with a hidden flag), the
/// key-frames, the public class and one full in-between at the midpoint of key-frames 0 and 1
/// (whose frames take the direct solve, as some snapshots do); its VmHWM in MB, -1 on failure.
long full_solve_peak_mb(const char* program, std::size_t n_around, std::size_t n_along, std::size_t K)
{
  const std::string command = std::string(program) + " --full-peak-probe " + std::to_string(n_around) + " " +
                              std::to_string(n_along) + " " + std::to_string(K);
  FILE* pipe = popen(command.c_str(), "r");
  if(pipe == nullptr) return -1;
  long mb = -1;
  if(std::fscanf(pipe, "%ld", &mb) != 1) mb = -1;
  return pclose(pipe) == 0 ? mb : -1;
}

int full_peak_probe(std::size_t n_around, std::size_t n_along, std::size_t K)
{
  const std::vector<Mesh> keys = articulated_key_frames(K, n_around, n_along);
  Interpolation full(keys[0]);
  for(const Mesh& key : keys) full.add_key_frame(key);
  std::vector<double> w(K, 0.);
  w[0] = w[1] = 0.5;
  Mesh output = keys[0];
  full.blend(w, output);
  std::printf("%ld\n", ISI_bench::status_kb("VmHWM:") / 1024);
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc == 5 && std::string(argv[1]) == "--full-peak-probe")
    return full_peak_probe(std::stoul(argv[2]), std::stoul(argv[3]), std::stoul(argv[4]));
  Settings settings;
  try {
    for(int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if(a == "--quick") settings.quick = true;
      else if(a == "--large") settings.large = true;
      else if(a == "--sweeps") settings.sweeps = true;
      else if(a == "--keys") settings.keys = {std::stoul(value())};
      else if(a == "--real-only") { settings.keys.clear(); settings.only = value(); }
      else if(a == "--data") settings.data_dir = value();
      else if(a == "--random") settings.random = std::stoul(value());
      else if(a == "--midpoints") settings.midpoints = true;
      else if(a == "--sparse") settings.sparse_concentration = std::stod(value());
      else if(a == "--tests") settings.tests = std::stoul(value());
      else if(a == "--cubature-edges") settings.reduced.cubature_edges = std::stoul(value());
      else if(a == "--cubature-candidates") settings.reduced.cubature_candidates = std::stoul(value());
      else if(a == "--cubature-snapshots") settings.reduced.cubature_snapshots = std::stoul(value());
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
    settings.sweeps = true;
  } else if(settings.large) {
    n_around = 100;
    n_along = 500;
    settings.keys = {8};
    settings.only = "none";
    settings.tests = std::min<std::size_t>(settings.tests, 5);
  }
  std::printf("| case | K | faces | snapshots: solved + key-frames | frame modes / cubature edges (its residual) / target modes | "
              "precompute (full in-betweens): snapshots + the rest | mean rms | worst rms | worst max | beyond "
              "target | full in-between (ms) | reduced (ms): blend + solve and placement | speed-up | model (MB) | peak after the build (MB) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  bool within = true;
  for(std::size_t K : settings.keys) {
    const Case_result r =
      run_case("articulated" + std::to_string(K), articulated_key_frames(K, n_around, n_along), settings);
    within = within && r.beyond_target == 0 && r.at_key_frames <= 1e-12 && r.largest_step_ratio <= 3.;
  }
  if(!settings.quick) {
    const std::vector<std::pair<std::string, std::vector<std::string>>> real = {
      {"cactus", {"goast/cactus/cactus0.ply", "goast/cactus/cactus1.ply", "goast/cactus/cactus2.ply",
                  "goast/cactus/cactus3.ply", "goast/cactus/cactus4.ply", "goast/cactus/cactus5.ply"}},
      {"leaf", {"leaf/original.obj", "leaf/bend-0.obj", "leaf/bend-1.obj", "leaf/bend-2.obj"}}};
    for(const auto& c : real) {
      if(!settings.only.empty() && settings.only != c.first) continue;
      try {
        run_case(c.first, ISI_bench::read_key_frames(settings.data_dir, c.second), settings);
      } catch(const std::runtime_error& e) {
        std::printf("%s: skipped: %s\n", c.first.c_str(), e.what());
      }
    }
  }
  std::printf("peak memory (VmHWM) %ld MB\n", ISI_bench::status_kb("VmHWM:") / 1024);
  if(settings.large)
    std::printf("a full in-between's peak memory in a fresh process (the midpoint of key-frames 0 and 1): %ld MB\n",
                full_solve_peak_mb(argv[0], n_around, n_along, settings.keys[0]));
  if(settings.quick && !within) {
    std::cerr << "reduced_solve_study: a test weight is beyond the targets, a key-frame is not reproduced to 1e-12 "
                 "or a step of the sweeps is more than 3 times its neighbours\n";
    return 1;
  }
  return 0;
}
