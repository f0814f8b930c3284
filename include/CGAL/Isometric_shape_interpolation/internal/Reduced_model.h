// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_MODEL_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_MODEL_H

// The reduced model of the in-betweens (manual section isi_reduced): polynomial interpolation,
// over the blend weights, of full in-betweens sampled at interpolation nodes, stored as a mean
// shape plus a truncated orthonormal basis of the samples' deviations from it (their principal
// components) and the coefficients of every sample in that basis. An in-between of the model is
// a few Lagrange weights, one small matrix-vector product and the expansion of the positions.
//
// Pieces: along the time curve, one Chebyshev-Lobatto interpolation per key-frame segment, in
// the segment's parameter, of degree 3, 6, 12, 24..., refined by doubling the degree, which
// keeps every node of the coarser level, so that the full in-betweens at the new nodes both
// extend the model and measure the error of the coarser one. Over the convex hull of K >= 3
// key-frames, one interpolation on the principal lattice of the simplex of order L = 1, 2, 4...
// (as far as the budget allows a lattice; it holds the key-frames and, from L = 2, the
// midpoints of every pair), then nodes inside the simplex, added in batches at the candidate
// weights farthest from the nodes so far: every batch measures the model before it joins it.
// The interpolation over the nodes is a polyharmonic spline (|w - w_j|^5) with the
// polynomials of total degree L: exact at the nodes, of degree L where they are the lattice
// only, and continuously differentiable in the weights.
//
// Over the convex hull of five or more key-frames, where such an interpolation cannot reach the
// tolerance with a number of samples linear in K, the model is instead a reduced solve
// (Reduced_solve.h): the two linear systems solved in subspaces of solved in-betweens, its
// estimated deviation measured at full in-betweens of weights it was not built from.

#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/Reduced_model.h>
#include <CGAL/Isometric_shape_interpolation/internal/Blending.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Parallel.h>
#include <CGAL/Isometric_shape_interpolation/internal/Partial_blend.h>
#include <CGAL/Isometric_shape_interpolation/internal/Reduced_solve.h>

#include <CGAL/assertions.h>

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numeric>
#include <random>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// Node j of the Chebyshev-Lobatto interpolation of degree d on [0, 1], computed from the
/// reduced fraction j/d so that a node shared by two levels gets the same double in both.
inline double chebyshev_lobatto_node(unsigned int j, unsigned int d)
{
  const unsigned int g = std::gcd(j, d);
  return 0.5 * (1. - std::cos(CGAL_PI * double(j / g) / double(d / g)));
}

/// The Lagrange weights at s of the Chebyshev-Lobatto nodes of degree d (the barycentric
/// formula, stable at any degree; exact at the nodes).
inline void chebyshev_lobatto_weights(unsigned int d, double s, std::vector<double>& l)
{
  l.assign(d + 1, 0.);
  double sum = 0.;
  for(unsigned int j = 0; j <= d; ++j) {
    const double x = chebyshev_lobatto_node(j, d);
    if(s == x) {
      l.assign(d + 1, 0.);
      l[j] = 1.;
      return;
    }
    const double beta = ((j % 2) ? -1. : 1.) * ((j == 0 || j == d) ? 0.5 : 1.);
    l[j] = beta / (s - x);
    sum += l[j];
  }
  for(double& v : l) v /= sum;
}

/// The tuples of `size` non-negative integers summing to `total` (`exact_sum`: the lattice points
/// of the simplex of order `total`) or to at most `total` (the exponents of the monomials of
/// total degree at most `total`), in lexicographic order.
inline void integer_tuples(std::size_t size, unsigned int total, bool exact_sum, std::vector<std::vector<unsigned int>>& out)
{
  out.clear();
  std::vector<unsigned int> t(size, 0);
  // Fills t[k...] with at most `left` in all.
  auto fill = [&](auto& self, std::size_t k, unsigned int left) -> void {
    if(k == size) {
      if(!exact_sum || left == 0) out.push_back(t);
      return;
    }
    for(unsigned int v = 0; v <= left; ++v) {
      t[k] = v;
      self(self, k + 1, left - v);
    }
    t[k] = 0;
  };
  fill(fill, 0, total);
}

/// K weights drawn from the Dirichlet distribution of this concentration on the simplex
/// (uniform for 1, nearer its faces and corners below 1).
inline std::vector<double> dirichlet_weights(std::size_t K, std::mt19937& random, double concentration)
{
  std::gamma_distribution<double> gamma(concentration, 1.);
  std::vector<double> w(K);
  double sum = 0.;
  for(double& x : w) sum += (x = gamma(random));
  for(double& x : w) x /= sum;
  return w;
}

/// One interpolation of the model: its nodes (indices into the samples) and how to get their
/// Lagrange weights.
struct Reduced_piece
{
  unsigned int degree = 0;                          // time curve: of the segment; convex hull: the lattice's order
  std::size_t segment = 0;                          // time curve: key-frame segment [segment, segment + 1]
  std::vector<std::size_t> nodes;                   // sample of every node
  std::vector<std::vector<unsigned int>> exponents; // convex hull: the monomials, in w_1 ... w_{K-1}
  // Convex hull: the rows of the inverse of the interpolation matrix that give the Lagrange
  // weights of the nodes from the kernel values and the monomials at the weights.
  Eigen::MatrixXd lagrange_operator;
  std::vector<std::size_t> key_frame_node;          // convex hull: the node of every key-frame (a vertex of the simplex)
  // Time curve: of the level before this one (for a segment's first level, from its Chebyshev
  // coefficients); convex hull: at its last batch of interior nodes before they joined (or of the
  // coarser lattice at the finest one's nodes, if there is no batch).
  double estimated_deviation = std::numeric_limits<double>::quiet_NaN();

  bool on_lattice() const { return !exponents.empty(); }
};

/// What the reduced solve's build asks of the whole method: the full solve's parts, all in
/// terms of blend weights.
struct Reduced_solve_sources
{
  const Mesh_topology* topology = nullptr;
  const Frame_unknowns* frame_unknowns = nullptr;
  const std::vector<Key_frame_pose>* key_frame_poses = nullptr;
  const std::vector<Coordinate_arrays>* key_frame_coordinates = nullptr;
  In_plane_angle in_plane_angle = In_plane_angle::CONSISTENT;
  double clamping_length = 0.;
  /// The face frames of key-frame i seen from its anchor faces' (the frames of its solve with
  /// the anchor frames the identity: no solve needed).
  std::function<void(std::size_t, std::vector<Matrix3>&)> key_frame_frames;
  /// The face frames of the full solve of some weights, the anchor frames the identity.
  std::function<void(const std::vector<double>&, std::vector<Matrix3>&)> frames;
  /// The relative rotations of every edge at some weights.
  std::function<void(const std::vector<double>&, std::vector<Matrix3>&)> rotations;
  /// The local triangles of faces [first, first + count) at some weights.
  std::function<void(const std::vector<double>&, std::size_t, std::size_t, std::vector<Local_triangle>&)> triangles;
  /// The vertex solve of halfedge targets, the anchor vertices at the origin.
  Reduced_solve::Vertex_solve vertex_solve;
  /// The full in-between of some weights, placed as blend() places it, unpolished.
  std::function<const Positions&(const std::vector<double>&)> full_in_between;
  /// Frees what the full solve holds only for some weights (the direct frame solver that a
  /// frame system far from integrable takes), once the full solves of the build are done.
  std::function<void()> release_full_solve_memory;
};

/// Where a reduced model stands at some weights: the piece that covers them (`NOT_COVERED`
/// if none), the parameter of its Lagrange weights on a segment, and whether the piece's
/// estimated deviation is within the model's tolerance.
struct Reduced_coverage
{
  static constexpr std::size_t NOT_COVERED = std::size_t(-1);
  std::size_t piece = NOT_COVERED;
  double s = 0.; // time curve: the parameter in the segment
  bool is_certified = false;
  double estimated_deviation = std::numeric_limits<double>::quiet_NaN();
  // Convex hull: 0 inside it; just outside, the share of the full solve in an in-between blended
  // from the model's and the full solve's, rising from 0 on the hull to 1 at HAND_OVER_MARGIN.
  double full_solve_share = 0.;
  static constexpr double HAND_OVER_MARGIN = 0.01; // in the most negative weight

  bool is_covered() const { return piece != NOT_COVERED; }
};

template <typename ConcurrencyTag>
class Reduced_model
{
public:
  /// Builds the model of the in-betweens of K key-frames on `curve`: `full(weights)` returns the
  /// full in-between (positions, 3 x #V) of `weights`; `diagonal` is the length deviations are
  /// measured against.
  template <typename FullInBetween>
  Reduced_model_report build(std::size_t K, Time_curve curve, const Reduced_model_options& options, double diagonal,
                             FullInBetween full)
  {
    const auto start = std::chrono::steady_clock::now();
    m_K = K;
    m_curve = curve;
    m_domain = options.domain;
    m_tolerance = options.tolerance;
    m_accepts_uncertified = options.accept_uncertified;
    m_diagonal = diagonal;
    m_samples.clear();
    m_sample_weights.clear();
    m_index.clear();
    m_pieces.clear();
    m_solve.reset();
    if(is_time_curve()) build_time_curve(options.max_samples, full);
    else build_convex_hull(options.max_samples, full);
    Reduced_model_report report;
    report.number_of_samples = m_samples.size();
    report.estimated_max_deviation = 0.;
    report.reached_tolerance = true;
    for(const Reduced_piece& p : m_pieces) {
      report.degrees.push_back(p.degree);
      if(!(p.estimated_deviation <= m_tolerance)) report.reached_tolerance = false;
      if(std::isnan(p.estimated_deviation) || std::isnan(report.estimated_max_deviation))
        report.estimated_max_deviation = std::numeric_limits<double>::quiet_NaN();
      else
        report.estimated_max_deviation = (std::max)(report.estimated_max_deviation, p.estimated_deviation);
    }
    compress();
    report.number_of_modes = std::size_t(m_basis.cols());
    report.memory_bytes = memory_bytes();
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

  /// Full solves of the reduced solve of K key-frames: its snapshots (beside the key-frames,
  /// which need none: the midpoint of every pair and 16 random weights) and the held-out
  /// in-betweens that measure it.
  static std::size_t reduced_solve_random_snapshots() { return 16; }
  static std::size_t reduced_solve_snapshots(std::size_t K) { return K * (K - 1) / 2 + reduced_solve_random_snapshots(); }
  static std::size_t reduced_solve_held_out(std::size_t K) { return (K + 1) / 2; }
  static std::size_t reduced_solve_cost(std::size_t K) { return reduced_solve_snapshots(K) + reduced_solve_held_out(K); }

  /// Builds the convex hull's model of K key-frames as a reduced solve (manual section
  /// isi_reduced, "The convex hull of five or more key-frames"), from the parts of `sources`.
  Reduced_model_report build_reduced_solve(std::size_t K, const Reduced_model_options& options, double diagonal,
                                           const Reduced_solve_sources& sources)
  {
    const auto start = std::chrono::steady_clock::now();
    m_K = K;
    m_domain = Reduced_domain::CONVEX_HULL;
    m_tolerance = options.tolerance;
    m_accepts_uncertified = options.accept_uncertified;
    m_diagonal = diagonal;
    m_pieces.assign(1, Reduced_piece()); // the hull, without nodes: its estimate
    // The snapshots: the key-frames; the midpoint of every pair, one on every edge of the simplex
    // (blends of two key-frames, as sliders give, are one-dimensional families of shapes each of
    // its own: without them the subspace misses them, by up to 8e-3 of the diagonal where random
    // weights were within 2e-3); and random weights, every other one uniform on the simplex
    // (Dirichlet(1)) and the others near its faces and corners (Dirichlet(0.2)), from a fixed
    // seed, so that a model is reproducible.
    std::vector<std::vector<double>> weights;
    for(std::size_t i = 0; i < K; ++i) weights.push_back(one_hot(i));
    for(std::size_t i = 0; i < K; ++i)
      for(std::size_t j = i + 1; j < K; ++j) weights.push_back(pair_weights(i, j, 0.5));
    std::mt19937 random(20261223);
    for(std::size_t i = 0; i < reduced_solve_random_snapshots(); ++i)
      weights.push_back(dirichlet_weights(K, random, i % 2 == 0 ? 1. : 0.2));
    // The full solves first (the snapshots, then the held-out in-betweens of the estimate), so
    // that what the full solve holds for them is released before the build.
    Snapshot_frames snapshots = solve_snapshots(weights, sources);
    const std::vector<std::vector<double>> held_out_weights = reduced_solve_held_out_weights();
    std::vector<Positions> held_out_in_betweens;
    for(const std::vector<double>& w : held_out_weights) held_out_in_betweens.push_back(sources.full_in_between(w));
    if(sources.release_full_solve_memory) sources.release_full_solve_memory();
    m_solve.reset(new Hull_solve());
    Reduced_solve& solve = m_solve->solve;
    solve.build(
      *sources.topology, *sources.frame_unknowns, *sources.key_frame_poses, snapshots,
      [&](std::size_t s, std::vector<Matrix3>& Q) { sources.rotations(weights[s], Q); },
      [&](std::size_t s, std::size_t first, std::size_t count, std::vector<Local_triangle>& out) {
        sources.triangles(weights[s], first, count, out);
      },
      sources.vertex_solve, Reduced_solve_settings());
    m_solve->blend.set_up(*sources.topology, *sources.key_frame_coordinates, sources.in_plane_angle,
                          sources.clamping_length, solve.edges_needed(), solve.faces_needed());
    // Exact at the key-frames: what the solve misses there, faded in near each.
    std::vector<Positions> residuals(K);
    Positions P;
    for(std::size_t i = 0; i < K; ++i) {
      evaluate_reduced_solve(one_hot(i), P);
      residuals[i] = (*sources.key_frame_poses)[i].positions - P;
    }
    solve.set_key_frame_residuals(std::move(residuals));
    // The estimate: the largest deviation at the held-out in-betweens.
    double worst = 0.;
    for(std::size_t i = 0; i < held_out_weights.size(); ++i) {
      evaluate_reduced_solve(held_out_weights[i], P);
      worst = (std::max)(worst, (P - held_out_in_betweens[i]).colwise().norm().maxCoeff() / m_diagonal);
    }
    m_pieces.front().estimated_deviation = worst;
    Reduced_model_report report;
    report.uses_reduced_solve = true;
    report.number_of_samples = reduced_solve_cost(K);
    report.estimated_max_deviation = worst;
    report.reached_tolerance = worst <= m_tolerance;
    report.number_of_modes = solve.number_of_target_modes();
    report.memory_bytes = memory_bytes();
    report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  }

  /// Whether blend() and interpolate() may use a piece whose estimated deviation is above the
  /// tolerance (Reduced_model_options::accept_uncertified).
  bool accepts_uncertified() const { return m_accepts_uncertified; }
  /// Whether the model is the convex hull's reduced solve (its estimate measured at held-out
  /// full in-betweens) rather than an interpolation.
  bool is_reduced_solve() const { return m_solve != nullptr; }
  double tolerance() const { return m_tolerance; }

  /// The piece that covers `weights`, if any.
  Reduced_coverage cover_weights(const std::vector<double>& weights) const
  {
    const double eps = 1e-12;
    const double outside = -*std::min_element(weights.begin(), weights.end());
    if(!is_time_curve() && outside > eps && outside < Reduced_coverage::HAND_OVER_MARGIN) {
      // Just outside the hull the full solve takes over gradually (smoothstep), so that an
      // in-between does not jump by the model's deviation where the hull ends.
      Reduced_coverage c = covered(0, 0., weights);
      c.full_solve_share = smoothstep(outside / Reduced_coverage::HAND_OVER_MARGIN);
      return c;
    }
    if(outside > eps) return Reduced_coverage(); // outside the hull: extrapolation is left to the full solve
    if(!is_time_curve()) return covered(0, 0., weights);
    // Time curve: the weights of a point of a segment, which only a piecewise-linear curve
    // (or two key-frames) has.
    if(m_curve != Time_curve::PIECEWISE_LINEAR && m_K > 2) return Reduced_coverage();
    std::size_t first = m_K, last = 0;
    for(std::size_t k = 0; k < m_K; ++k)
      if(std::abs(weights[k]) > eps) {
        first = (std::min)(first, k);
        last = k;
      }
    if(first == m_K || last > first + 1) return Reduced_coverage();
    const std::size_t segment = (std::min)(first, m_K - 2);
    return covered(segment, weights[segment + 1], weights);
  }

  /// The piece that covers time t, if any; `weights` are those of t (time_weights(t, K, curve)).
  Reduced_coverage cover_time(double t, const std::vector<double>& weights) const
  {
    const double last = double(m_K - 1);
    if(!(t >= 0. && t <= last)) return Reduced_coverage();
    if(!is_time_curve()) return cover_weights(weights);
    const std::size_t segment = (std::min)(std::size_t(std::floor(t)), m_K - 2);
    return covered(segment, t - double(segment), weights);
  }

  /// The model's in-between of `weights`, which `coverage` (of these weights) covers, into P.
  void evaluate(const Reduced_coverage& coverage, const std::vector<double>& weights, Positions& P) const
  {
    CGAL_precondition(coverage.is_covered());
    const Reduced_piece& piece = m_pieces[coverage.piece];
    if(is_reduced_solve()) {
      evaluate_reduced_solve(weights, P);
      return;
    }
    if(piece.on_lattice()) lattice_weights(piece, weights, m_lagrange);
    else chebyshev_lobatto_weights(piece.degree, coverage.s, m_lagrange);
    expand(piece, P);
  }

  std::size_t memory_bytes() const
  {
    std::size_t interpolation = m_sample_weights.size() * m_K; // the convex hull's node weights
    for(const Reduced_piece& p : m_pieces) interpolation += std::size_t(p.lagrange_operator.size());
    const std::size_t solve = m_solve ? m_solve->solve.memory_bytes() + m_solve->blend.memory_bytes() : 0;
    return std::size_t(m_basis.size()) * sizeof(float) +
           (std::size_t(m_mean.size() + m_coefficients.size()) + interpolation) * sizeof(double) +
           m_key_residuals.size() * std::size_t(m_mean.size()) * sizeof(double) + solve;
  }

private:
  typedef Eigen::MatrixXf Basis;

  bool is_time_curve() const { return m_domain == Reduced_domain::TIME_CURVE || m_K == 2; }

  /// The reduced solve and the blend of the few edges it reads.
  struct Hull_solve
  {
    Reduced_solve solve;
    Partial_blend blend;
  };

  /// The canonical frames of the snapshots of `weights`: the first K the key-frames' own.
  Snapshot_frames solve_snapshots(const std::vector<std::vector<double>>& weights, const Reduced_solve_sources& sources) const
  {
    Snapshot_frames snapshots(*sources.frame_unknowns, weights.size());
    std::vector<Matrix3> frames;
    for(std::size_t s = 0; s < weights.size(); ++s) {
      if(s < m_K) sources.key_frame_frames(s, frames);
      else sources.frames(weights[s], frames);
      snapshots.set(s, frames);
    }
    return snapshots;
  }

  /// The weights of the reduced solve's estimate, which it is not built from: every other one
  /// uniform on the simplex, the others a blend of two random key-frames (where it errs most).
  std::vector<std::vector<double>> reduced_solve_held_out_weights() const
  {
    std::mt19937 random(20261224);
    std::uniform_real_distribution<double> share(0.2, 0.8);
    std::vector<std::vector<double>> weights;
    for(std::size_t i = 0; i < reduced_solve_held_out(m_K); ++i) {
      if(i % 2 == 0) {
        weights.push_back(dirichlet_weights(m_K, random, 1.));
      } else {
        const std::size_t a = random() % m_K, b = (a + 1 + random() % (m_K - 1)) % m_K;
        weights.push_back(pair_weights(a, b, share(random)));
      }
    }
    return weights;
  }

  void evaluate_reduced_solve(const std::vector<double>& weights, Positions& P) const
  {
    m_solve->blend.blend(weights);
    m_solve->solve.evaluate(weights, m_solve->blend.rotations, m_solve->blend.triangles, P);
  }

  std::vector<double> one_hot(std::size_t i) const
  {
    std::vector<double> w(m_K, 0.);
    w[i] = 1.;
    return w;
  }

  /// The weights 1 - s of key-frame i and s of key-frame j.
  std::vector<double> pair_weights(std::size_t i, std::size_t j, double s) const
  {
    std::vector<double> w(m_K, 0.);
    w[i] = 1. - s;
    w[j] = s;
    return w;
  }

  /// The key-frame whose own weights `w` are (one weight exactly 1, the others exactly 0), or NOT_COVERED.
  static std::size_t key_frame_of(const std::vector<double>& w)
  {
    std::size_t key = Reduced_coverage::NOT_COVERED;
    for(std::size_t k = 0; k < w.size(); ++k) {
      if(w[k] == 1. && key == Reduced_coverage::NOT_COVERED) key = k;
      else if(w[k] != 0.) return Reduced_coverage::NOT_COVERED;
    }
    return key;
  }

  Reduced_coverage covered(std::size_t piece, double s, const std::vector<double>& weights) const
  {
    Reduced_coverage c;
    c.piece = piece;
    c.s = s;
    if(key_frame_of(weights) != Reduced_coverage::NOT_COVERED) {
      // Every piece reproduces its key-frames (see compress()).
      c.estimated_deviation = 0.;
      c.is_certified = true;
      return c;
    }
    c.estimated_deviation = m_pieces[piece].estimated_deviation;
    c.is_certified = c.estimated_deviation <= m_tolerance; // false for NaN: no estimate
    return c;
  }

  /// The index of the sample at `weights`, computed by `full` if it is new.
  template <typename FullInBetween>
  std::size_t sample(const std::vector<double>& weights, FullInBetween& full)
  {
    const auto found = m_index.find(weights);
    if(found != m_index.end()) return found->second;
    const Positions& P = full(weights);
    m_samples.push_back(Eigen::Map<const Eigen::VectorXd>(P.data(), P.size()));
    m_sample_weights.push_back(weights);
    m_index.emplace(weights, m_samples.size() - 1);
    return m_samples.size() - 1;
  }

  /// Largest vertex distance / diagonal between the interpolation of `piece` (samples as they
  /// are, before compression) with the Lagrange weights of column b of `l`, and sample
  /// `targets[b]`, over b: one pass over the nodes' samples for all the targets, by blocks of
  /// whole vertices.
  double largest_deviation(const Reduced_piece& piece, const Eigen::MatrixXd& l, const std::vector<std::size_t>& targets) const
  {
    const Eigen::Index n3 = m_samples.front().size(), B = l.cols();
    constexpr Eigen::Index rows_per_block = 3 * 1024;
    Eigen::MatrixXd P;
    double worst = 0.;
    for(Eigen::Index begin = 0; begin < n3; begin += rows_per_block) {
      const Eigen::Index rows = (std::min)(rows_per_block, n3 - begin);
      P.setZero(rows, B);
      for(std::size_t j = 0; j < piece.nodes.size(); ++j)
        P.noalias() += m_samples[piece.nodes[j]].segment(begin, rows) * l.row(Eigen::Index(j));
      for(Eigen::Index t = 0; t < B; ++t)
        for(Eigen::Index v = 0; v < rows; v += 3)
          worst = (std::max)(worst, (P.col(t).segment<3>(v) - m_samples[targets[std::size_t(t)]].segment<3>(begin + v)).norm());
    }
    return worst / m_diagonal;
  }

  // --- time curve ---------------------------------------------------------------------------

  std::vector<double> segment_weights(std::size_t segment, double s) const
  {
    if(s == 0.) return time_weights(double(segment), m_K, m_curve);
    if(s == 1.) return time_weights(double(segment + 1), m_K, m_curve);
    return time_weights(double(segment) + s, m_K, m_curve);
  }

  template <typename FullInBetween>
  void set_segment_level(Reduced_piece& piece, unsigned int degree, FullInBetween& full)
  {
    piece.degree = degree;
    piece.nodes.resize(degree + 1);
    for(unsigned int j = 0; j <= degree; ++j)
      piece.nodes[j] = sample(segment_weights(piece.segment, chebyshev_lobatto_node(j, degree)), full);
  }

  template <typename FullInBetween>
  void build_time_curve(std::size_t max_samples, FullInBetween& full)
  {
    const std::size_t segments = m_K - 1;
    m_pieces.resize(segments);
    for(std::size_t i = 0; i < segments; ++i) {
      m_pieces[i].segment = i;
      set_segment_level(m_pieces[i], 3, full);
      m_pieces[i].estimated_deviation = chebyshev_tail(m_pieces[i]);
    }
    // Refine the segment of largest error while the budget allows.
    while(true) {
      Reduced_piece* worst = nullptr;
      double worst_error = -1.;
      for(Reduced_piece& p : m_pieces) {
        const double e = std::isnan(p.estimated_deviation) ? std::numeric_limits<double>::infinity() : p.estimated_deviation;
        if(e > m_tolerance && e > worst_error && m_samples.size() + p.degree <= max_samples) {
          worst = &p;
          worst_error = e;
        }
      }
      if(worst == nullptr) return;
      const Reduced_piece coarse = *worst;
      set_segment_level(*worst, 2 * coarse.degree, full);
      // The coarser level at the new nodes.
      Eigen::MatrixXd l(Eigen::Index(coarse.degree + 1), Eigen::Index(coarse.degree));
      std::vector<std::size_t> targets;
      for(unsigned int j = 1; j < worst->degree; j += 2) {
        chebyshev_lobatto_weights(coarse.degree, chebyshev_lobatto_node(j, worst->degree), m_lagrange);
        l.col(Eigen::Index(targets.size())) = Eigen::Map<const Eigen::VectorXd>(m_lagrange.data(), l.rows());
        targets.push_back(worst->nodes[j]);
      }
      worst->estimated_deviation = largest_deviation(coarse, l, targets);
    }
  }

  /// The error estimate of a segment's first level, which has no coarser level to compare
  /// with: the size of its last two Chebyshev coefficients (largest vertex norm / diagonal),
  /// which bounds the error of the interpolation of one degree less where the coefficients
  /// decay (two, because a path symmetric about the middle of the segment has no odd ones).
  double chebyshev_tail(const Reduced_piece& piece) const
  {
    const unsigned int d = piece.degree;
    const Eigen::Index n3 = m_samples[piece.nodes.front()].size();
    Eigen::VectorXd last = Eigen::VectorXd::Zero(n3), before_last = Eigen::VectorXd::Zero(n3);
    for(unsigned int j = 0; j <= d; ++j) {
      const double end = (j == 0 || j == d) ? 0.5 : 1.; // the halved end terms of the Lobatto sums
      last += (end * std::cos(CGAL_PI * double(j)) / double(d)) * m_samples[piece.nodes[j]];
      before_last += (2. * end * std::cos(CGAL_PI * double((d - 1) * j) / double(d)) / double(d)) * m_samples[piece.nodes[j]];
    }
    double worst = 0.;
    for(Eigen::Index v = 0; v < n3 / 3; ++v)
      worst = (std::max)({worst, last.segment<3>(3 * v).norm(), before_last.segment<3>(3 * v).norm()});
    return worst / m_diagonal;
  }

  // --- convex hull ----------------------------------------------------------------------------

  std::size_t lattice_size(unsigned int L) const
  {
    double c = 1.; // binomial(K - 1 + L, L)
    for(unsigned int i = 1; i <= L; ++i) c = c * double(m_K - 1 + i) / double(i);
    return std::size_t(std::lround(c));
  }

  void monomials(const Reduced_piece& piece, const std::vector<double>& w, Eigen::VectorXd& phi) const
  {
    phi.resize(Eigen::Index(piece.exponents.size()));
    for(std::size_t j = 0; j < piece.exponents.size(); ++j) {
      double m = 1.;
      for(std::size_t k = 0; k + 1 < m_K; ++k)
        for(unsigned int e = 0; e < piece.exponents[j][k]; ++e) m *= w[k + 1];
      phi[Eigen::Index(j)] = m;
    }
  }

  /// The interpolation kernel between weights at squared distance r2: r^5 with the polynomials
  /// of degree L >= 2, r^3 with L = 1; each is conditionally positive definite of the order that
  /// makes the interpolation with these polynomials unique. r^5 (four times continuously
  /// differentiable) came out about 1.4 times as accurate as r^3 inside the simplex of eight
  /// key-frames of articulated motion.
  static double kernel(unsigned int lattice_order, double r2)
  {
    return lattice_order >= 2 ? r2 * r2 * std::sqrt(r2) : r2 * std::sqrt(r2);
  }

  void lattice_weights(const Reduced_piece& piece, const std::vector<double>& w, std::vector<double>& l) const
  {
    // At a key-frame the Lagrange weights are exactly one-hot (the inverse of the interpolation
    // matrix gives them to rounding only), so that the model reproduces the key-frame (see
    // compress()).
    const std::size_t N = piece.nodes.size();
    const std::size_t key = key_frame_of(w);
    if(key != Reduced_coverage::NOT_COVERED) {
      l.assign(N, 0.);
      l[piece.key_frame_node[key]] = 1.;
      return;
    }
    monomials(piece, w, m_monomials);
    m_kernel_values.resize(Eigen::Index(N + piece.exponents.size()));
    for(std::size_t j = 0; j < N; ++j) m_kernel_values[Eigen::Index(j)] = kernel(piece.degree, squared_distance(w, m_sample_weights[piece.nodes[j]]));
    m_kernel_values.tail(m_monomials.size()) = m_monomials;
    l.resize(N);
    Eigen::Map<Eigen::VectorXd>(l.data(), Eigen::Index(N)).noalias() = piece.lagrange_operator * m_kernel_values;
  }

  /// The Lagrange operator of the piece's nodes (lattice and interior): the first N rows of
  /// the inverse of [Phi P; P^T 0], Phi the kernel between the nodes and P their monomials.
  void set_interpolation(Reduced_piece& piece) const
  {
    const Eigen::Index N = Eigen::Index(piece.nodes.size()), M = Eigen::Index(piece.exponents.size());
    Eigen::MatrixXd S = Eigen::MatrixXd::Zero(N + M, N + M);
    Eigen::VectorXd phi;
    for(Eigen::Index i = 0; i < N; ++i) {
      const std::vector<double>& wi = m_sample_weights[piece.nodes[std::size_t(i)]];
      for(Eigen::Index j = 0; j < i; ++j) S(i, j) = S(j, i) = kernel(piece.degree, squared_distance(wi, m_sample_weights[piece.nodes[std::size_t(j)]]));
      monomials(piece, wi, phi);
      S.block(i, N, 1, M) = phi.transpose();
      S.block(N, i, M, 1) = phi;
    }
    // The lattice among the nodes is unisolvent for the polynomials of degree L: S is invertible.
    piece.lagrange_operator = S.fullPivLu().inverse().topRows(N);
  }

  template <typename FullInBetween>
  void set_lattice_level(Reduced_piece& piece, unsigned int L, FullInBetween& full)
  {
    piece.degree = L;
    std::vector<std::vector<unsigned int>> points;
    integer_tuples(m_K, L, true, points);
    integer_tuples(m_K - 1, L, false, piece.exponents);
    piece.nodes.clear();
    piece.key_frame_node.assign(m_K, 0);
    for(std::size_t i = 0; i < points.size(); ++i) {
      std::vector<double> w(m_K);
      for(std::size_t k = 0; k < m_K; ++k) {
        w[k] = double(points[i][k]) / double(L);
        if(points[i][k] == L) piece.key_frame_node[k] = i;
      }
      piece.nodes.push_back(sample(w, full));
    }
    set_interpolation(piece);
  }

  /// Nodes per batch of the interior of the simplex: each batch measures the model first.
  std::size_t interior_batch() const { return (std::max)(std::size_t(4), (m_K + 1) / 2); }

  template <typename FullInBetween>
  void build_convex_hull(std::size_t max_samples, FullInBetween& full)
  {
    m_pieces.resize(1);
    Reduced_piece& piece = m_pieces.front();
    const std::size_t batch = interior_batch();
    set_lattice_level(piece, 1, full);
    // Finer lattices while one leaves room for a batch inside.
    while(!(piece.estimated_deviation <= m_tolerance) && lattice_size(2 * piece.degree) + batch <= max_samples) {
      const Reduced_piece coarse = piece;
      const std::size_t known = m_samples.size();
      set_lattice_level(piece, 2 * coarse.degree, full);
      piece.estimated_deviation = largest_deviation(coarse, known);
    }
    // Batches inside: the farthest candidates from the nodes so far, measured, then joined.
    const std::vector<std::vector<double>> candidates = interior_candidates();
    std::vector<double> distance(candidates.size(), std::numeric_limits<double>::infinity());
    std::size_t measured = 0; // nodes whose distance to the candidates is accounted for
    while(!(piece.estimated_deviation <= m_tolerance) && m_samples.size() + batch <= max_samples) {
      const std::size_t known = m_samples.size();
      for(std::size_t b = 0; b < batch; ++b) {
        for(; measured < m_samples.size(); ++measured)
          for(std::size_t c = 0; c < candidates.size(); ++c)
            distance[c] = (std::min)(distance[c], squared_distance(candidates[c], m_sample_weights[measured]));
        const std::size_t farthest = std::size_t(std::max_element(distance.begin(), distance.end()) - distance.begin());
        if(!(distance[farthest] > 0.)) break; // every candidate is a node
        sample(candidates[farthest], full);
      }
      if(m_samples.size() == known) break;
      // The model as it stands at the new samples, which then join it.
      piece.estimated_deviation = largest_deviation(piece, known);
      for(std::size_t n = known; n < m_samples.size(); ++n) piece.nodes.push_back(n);
      set_interpolation(piece);
    }
  }

  /// Largest deviation/diagonal of the convex hull's `piece` at the samples from `first` on
  /// (not among its nodes).
  double largest_deviation(const Reduced_piece& piece, std::size_t first)
  {
    Eigen::MatrixXd l(Eigen::Index(piece.nodes.size()), Eigen::Index(m_samples.size() - first));
    std::vector<std::size_t> targets;
    for(std::size_t s = first; s < m_samples.size(); ++s) {
      lattice_weights(piece, m_sample_weights[s], m_lagrange);
      l.col(Eigen::Index(targets.size())) = Eigen::Map<const Eigen::VectorXd>(m_lagrange.data(), l.rows());
      targets.push_back(s);
    }
    return largest_deviation(piece, l, targets);
  }

  static double squared_distance(const std::vector<double>& a, const std::vector<double>& b)
  {
    double d2 = 0.;
    for(std::size_t k = 0; k < a.size(); ++k) d2 += (a[k] - b[k]) * (a[k] - b[k]);
    return d2;
  }

  /// Where the interior nodes may go: weights uniform on the simplex (where a blend of all the
  /// key-frames lies) and on its edges and triangles (blends of two or three key-frames, as
  /// sliders give), from a fixed pseudo-random sequence so that a model is reproducible.
  std::vector<std::vector<double>> interior_candidates() const
  {
    const std::size_t count = 64 * m_K;
    std::vector<std::vector<double>> out;
    std::uint64_t state = 0x9E3779B97F4A7C15ull;
    auto uniform = [&state] { // splitmix64, in (0, 1)
      std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      z ^= z >> 31;
      return (double(z >> 11) + 0.5) / 9007199254740992.;
    };
    for(std::size_t i = 0; i < count; ++i) {
      std::vector<double> w(m_K, 0.);
      // Two in three uniform on the whole simplex, the others on an edge or a triangle of it.
      const std::size_t support = (i % 3 != 2) ? m_K : (std::min)(m_K, std::size_t(2 + (i / 3) % 2));
      std::vector<std::size_t> keys(m_K);
      std::iota(keys.begin(), keys.end(), std::size_t(0));
      for(std::size_t j = 0; j < support; ++j) // a partial Fisher-Yates shuffle picks the support
        std::swap(keys[j], keys[j + std::size_t(uniform() * double(m_K - j)) % (m_K - j)]);
      double sum = 0.;
      for(std::size_t j = 0; j < support; ++j) sum += (w[keys[j]] = -std::log(uniform()));
      for(double& x : w) x /= sum;
      out.push_back(std::move(w));
    }
    return out;
  }

  // --- compression and expansion --------------------------------------------------------------

  /// The mean shape and the principal components of the samples' deviations from it, truncated
  /// where the samples' rms vertex error stays below a hundredth of the tolerance; the samples
  /// are released.
  void compress()
  {
    const Eigen::Index N = Eigen::Index(m_samples.size());
    const Eigen::Index n3 = m_samples.front().size();
    std::vector<std::size_t> key_samples;
    for(std::size_t i = 0; i < m_samples.size(); ++i)
      if(key_frame_of(m_sample_weights[i]) != Reduced_coverage::NOT_COVERED) key_samples.push_back(i);
    m_mean = Eigen::VectorXd::Zero(n3);
    for(const Eigen::VectorXd& s : m_samples) m_mean += s;
    m_mean /= double(N);
    // The Gram matrix of the deviations from the mean and, below, the basis, by matrix products
    // over blocks of rows of the deviations (several times faster than a loop of vector
    // operations); a block is copied from the samples, so that they are never held twice.
    constexpr Eigen::Index rows_per_block = 4096;
    Eigen::MatrixXd block;
    auto deviations = [&](Eigen::Index begin, Eigen::Index rows) -> const Eigen::MatrixXd& {
      block.resize(rows, N);
      for(Eigen::Index i = 0; i < N; ++i)
        block.col(i) = m_samples[std::size_t(i)].segment(begin, rows) - m_mean.segment(begin, rows);
      return block;
    };
    Eigen::MatrixXd G = Eigen::MatrixXd::Zero(N, N);
    for(Eigen::Index begin = 0; begin < n3; begin += rows_per_block)
      G.selfadjointView<Eigen::Lower>().rankUpdate(deviations(begin, (std::min)(rows_per_block, n3 - begin)).transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(G); // reads the lower triangle
    const Eigen::VectorXd& lambda = eigen.eigenvalues(); // ascending
    const Eigen::MatrixXd& vectors = eigen.eigenvectors();
    // Sum over the samples of their squared distance to the basis = the discarded eigenvalues.
    const double vertices = double(n3 / 3);
    const double allowed = vertices * std::pow(0.01 * m_tolerance * m_diagonal, 2);
    Eigen::Index discarded = 0;
    double discarded_sum = 0.;
    while(discarded < N) {
      const double l = (std::max)(lambda[discarded], 0.);
      if(discarded_sum + l > allowed && l > 1e-14 * lambda[N - 1]) break;
      discarded_sum += l;
      ++discarded;
    }
    const Eigen::Index r = N - discarded;
    // Mode c (largest first) is S v / sigma for the eigenpair (sigma^2, v); sample s has the
    // coefficient sigma v_s on it.
    Eigen::MatrixXd to_basis(N, r);
    m_coefficients.resize(r, N);
    for(Eigen::Index c = 0; c < r; ++c) {
      const Eigen::Index e = N - 1 - c;
      const double sigma = std::sqrt(lambda[e]);
      to_basis.col(c) = vectors.col(e) / sigma;
      m_coefficients.row(c) = sigma * vectors.col(e).transpose();
    }
    m_basis.resize(n3, r);
    for(Eigen::Index begin = 0; begin < n3; begin += rows_per_block) {
      const Eigen::Index rows = (std::min)(rows_per_block, n3 - begin);
      m_basis.middleRows(begin, rows) = (deviations(begin, rows) * to_basis).template cast<float>();
    }
    // What the truncation and the single precision of the basis lose at the key-frames, kept
    // in double and added with the key-frames' Lagrange weights: the model then reproduces
    // every key-frame (its expansion there is the one computed here, to the bit), and it stays
    // as smooth in the weights as the Lagrange weights are.
    m_residual_of_sample.assign(std::size_t(N), Reduced_coverage::NOT_COVERED);
    m_key_residuals.clear();
    Positions E;
    for(std::size_t i = 0; i < key_samples.size(); ++i) {
      const Eigen::VectorXf a = m_coefficients.col(Eigen::Index(key_samples[i])).cast<float>();
      expand_modes(a, std::vector<Correction>(), E);
      m_residual_of_sample[key_samples[i]] = m_key_residuals.size();
      m_key_residuals.push_back(m_samples[key_samples[i]] - Eigen::Map<const Eigen::VectorXd>(E.data(), E.size()));
    }
    m_samples.clear();
    m_samples.shrink_to_fit();
    m_index.clear();
  }

  /// P = mean + basis * (coefficients of the piece's nodes, weighted by m_lagrange), plus the
  /// key-frames' residuals with their Lagrange weights.
  void expand(const Reduced_piece& piece, Positions& P) const
  {
    Eigen::VectorXf& a = m_mode_coefficients;
    a.setZero(m_basis.cols());
    m_corrections.clear();
    for(std::size_t j = 0; j < piece.nodes.size(); ++j) {
      a += (m_lagrange[j] * m_coefficients.col(Eigen::Index(piece.nodes[j]))).cast<float>();
      const std::size_t residual = m_residual_of_sample[piece.nodes[j]];
      if(m_lagrange[j] != 0. && residual != Reduced_coverage::NOT_COVERED)
        m_corrections.push_back({m_lagrange[j], &m_key_residuals[residual]});
    }
    expand_modes(a, m_corrections, P);
  }

  /// A key-frame's residual and its Lagrange weight in an in-between.
  struct Correction
  {
    double weight;
    const Eigen::VectorXd* residual;
  };

  /// P = mean + basis * a + the weighted residuals of `corrections`.
  void expand_modes(const Eigen::VectorXf& a, const std::vector<Correction>& corrections, Positions& P) const
  {
    const Eigen::Index r = m_basis.cols();
    P.resize(3, m_mean.size() / 3);
    // By blocks of rows small enough to stay in cache: one pass over the basis, vectorized over
    // the rows of each column. A block's sum lives on the stack (its size is bounded), so that
    // the blocks may run in parallel and no in-between allocates.
    constexpr Eigen::Index block = 4096;
    const Eigen::Index rows = m_mean.size();
    parallel_for<ConcurrencyTag>(std::size_t((rows + block - 1) / block), [&](std::size_t b) {
      const Eigen::Index begin = Eigen::Index(b) * block, length = (std::min)(block, rows - begin);
      Eigen::Matrix<float, Eigen::Dynamic, 1, Eigen::ColMajor, block, 1> sum(length);
      sum.setZero();
      for(Eigen::Index c = 0; c < r; ++c) sum += a[c] * m_basis.col(c).segment(begin, length);
      auto out = Eigen::Map<Eigen::VectorXd>(P.data() + begin, length);
      out = m_mean.segment(begin, length) + sum.cast<double>();
      for(const Correction& c : corrections) out += c.weight * c.residual->segment(begin, length);
    });
  }

  std::size_t m_K = 0;
  Time_curve m_curve = Time_curve::PIECEWISE_LINEAR;
  Reduced_domain m_domain = Reduced_domain::TIME_CURVE;
  double m_tolerance = 0., m_diagonal = 1.;
  bool m_accepts_uncertified = false;
  std::vector<Reduced_piece> m_pieces;
  // Set-up only: the full in-betweens and the sample of given weights.
  std::vector<Eigen::VectorXd> m_samples;
  std::map<std::vector<double>, std::size_t> m_index;
  // The weights of every sample (the convex hull's interpolation needs them).
  std::vector<std::vector<double>> m_sample_weights;
  // The model.
  Eigen::VectorXd m_mean;
  Basis m_basis;                 // 3 #V x modes, float: it is the memory traffic of every in-between
  Eigen::MatrixXd m_coefficients; // modes x samples
  // Work arrays of an in-between.
  mutable std::vector<double> m_lagrange;
  mutable Eigen::VectorXd m_monomials;        // convex hull: the monomials at the weights
  mutable Eigen::VectorXd m_kernel_values;    // convex hull: the kernel to every node, then the monomials
  mutable Eigen::VectorXf m_mode_coefficients; // the Lagrange-weighted coefficients of the nodes
  // The key-frames' residuals (compress()) and the residual of every sample (NOT_COVERED but
  // for the key-frames).
  std::vector<Eigen::VectorXd> m_key_residuals;
  std::vector<std::size_t> m_residual_of_sample;
  mutable std::vector<Correction> m_corrections; // of an in-between: its key-frames' residuals
  // Convex hull of five or more key-frames: the reduced solve instead of the pieces' nodes (an
  // in-between writes to its work arrays).
  std::unique_ptr<Hull_solve> m_solve;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_MODEL_H
