// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_SOLVE_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_SOLVE_H

// The reduced solve of the convex hull of many key-frames (manual section isi_reduced, "The
// convex hull of five or more key-frames"): where the in-betweens of many key-frames are far
// from polynomial in the weights, they still lie close to the span of a few dozen solved ones,
// and the two linear least-squares problems of the reconstruction can be solved there.
//
// Offline, from solved snapshots (canonical: anchor frame the identity, anchor vertex the origin):
//  - U, an orthonormal basis of the frame unknowns X (POD of the snapshots' frames, three columns
//    each). The reduced frame energy is sum_k |D_k a|^2 over the edges, D_k = U_L - Q_k^T U_R
//    (3 x r), Q_k the relative rotation of edge k;
//  - an edge cubature of that energy (as in energy-conserving sampling and weighting): a few
//    edges S and weights w_k >= 0 such that sum over S of w_k D_k^T D_k a matches the sum over all
//    edges at the snapshots' solutions a (non-negative least squares). It keeps the energy a
//    weighted sum of squares of exact relative rotations: an interpolation of the rotations'
//    field (DEIM) in a matrix linear in them, A_0 - sum_j c_j T_j, does not, and its error moves
//    the smallest eigenvalues of a connection Laplacian (measured: 1.8e-2 of the diagonal on
//    19 200 faces where the cubature is within 1e-3);
//  - the halfedge targets F_f d_c of the vertex system by DEIM (modes W, fitted on a few faces),
//    and the vertex solve of every mode, Z_j, so that positions are Z e.
// Online, per in-between: the relative rotations of the edges in S and of the anchor faces' edges,
// an r x r matrix (one product of a 3|S| x r matrix with itself) and solve, the frames of the
// sampled faces (projected to rotations as the full solve does), P = Z e, and its placement onto
// the key-frames from covariances linear in e (align_to_key_frames() without a pass over P).

#include <CGAL/Isometric_shape_interpolation/internal/Frame_unknowns.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Placement.h>
#include <CGAL/Isometric_shape_interpolation/internal/Reduced_bases.h>
#include <CGAL/Isometric_shape_interpolation/internal/Sparse_solver.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_weights.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <random>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

struct Reduced_solve_settings
{
  double frame_energy = 1e-8;          // POD modes of the frames kept down to this eigenvalue ratio
  std::size_t cubature_edges = 150;    // at most this many edges in the cubature
  double cubature_tolerance = 1e-4;    // or fewer, once the forces match to this (relative)
  std::size_t cubature_candidates = 3000; // the edges it chooses from (a fixed random subset)
  std::size_t cubature_snapshots = 8;  // the snapshots it is fitted on (evenly spaced)
  std::size_t target_modes = 45;       // DEIM modes of the halfedge targets
  // The snapshots of the targets' POD (at most, evenly spaced): its 45 modes need fewer than the
  // frames' hundred (sixteen key-frames, 152 snapshots: every other one gives deviations within
  // 6 % of those from all, in a third of the time; every third one is worse).
  std::size_t target_snapshots = 80;
};

/// At most `count` of 0 ... n - 1, evenly spaced from 0 over all of them.
inline std::vector<std::size_t> evenly_spaced(std::size_t n, std::size_t count)
{
  const std::size_t step = (std::max)(std::size_t(1), (n + count - 1) / (std::max)(std::size_t(1), count));
  std::vector<std::size_t> chosen;
  for(std::size_t s = 0; s < n; s += step) chosen.push_back(s);
  return chosen;
}

/// The snapshots' face frames while the reduced solve is built, the largest array of the build:
/// the rotation of every unknown face at every snapshot as a unit quaternion in single precision
/// (16 bytes per face and snapshot; a 3 x 3 matrix in single precision takes 36). Read as the
/// blocks Y_us = F_f^T of the matrix of the POD, three columns per snapshot.
class Snapshot_frames
{
public:
  Snapshot_frames(const Frame_unknowns& unknowns, std::size_t n)
    : m_unknowns(&unknowns), m_quaternions(Eigen::Index(4 * unknowns.size), Eigen::Index(n))
  {}

  std::size_t number_of_snapshots() const { return std::size_t(m_quaternions.cols()); }
  std::size_t number_of_unknowns() const { return m_unknowns->size; }

  /// Sets snapshot s from the frames of every face (rotations).
  void set(std::size_t s, const std::vector<Matrix3>& frames)
  {
    for(std::size_t u = 0; u < m_unknowns->size; ++u) {
      const Eigen::Quaterniond q(frames[m_unknowns->face_of_unknown[u]]);
      m_quaternions.block<4, 1>(Eigen::Index(4 * u), Eigen::Index(s)) = q.coeffs().cast<float>();
    }
  }

  /// The frame of unknown face u at snapshot s.
  Matrix3 frame(std::size_t u, std::size_t s) const
  {
    const Eigen::Vector4d c = m_quaternions.block<4, 1>(Eigen::Index(4 * u), Eigen::Index(s)).cast<double>();
    return Eigen::Quaterniond(c(3), c(0), c(1), c(2)).normalized().toRotationMatrix();
  }

  /// Rows [3 first, 3 (first + count)) of the matrix of the POD (three rows per unknown face,
  /// three columns per snapshot).
  Dense_matrix rows(std::size_t first, std::size_t count) const
  {
    const std::size_t n = number_of_snapshots();
    Dense_matrix Y(Eigen::Index(3 * count), Eigen::Index(3 * n));
    for(std::size_t s = 0; s < n; ++s)
      for(std::size_t i = 0; i < count; ++i)
        Y.block<3, 3>(Eigen::Index(3 * i), Eigen::Index(3 * s)) = frame(first + i, s).transpose();
    return Y;
  }

  void clear() { m_quaternions.resize(0, 0); }

private:
  const Frame_unknowns* m_unknowns;
  Eigen::MatrixXf m_quaternions; // (x, y, z, w) per unknown face, a column per snapshot
};

class Reduced_solve
{
  // Row major: a face's three rows are contiguous, and the products per edge read them.
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Rows;
  // The frame basis of every face while it builds, in single precision.
  typedef Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Float_rows;

public:
  /// The relative rotations of every edge at snapshot s's weights (they cost a blend: asked for
  /// again, for the cubature's snapshots, rather than kept).
  typedef std::function<void(std::size_t, std::vector<Matrix3>&)> Rotation_source;
  /// The local triangles of faces [first, first + count) at snapshot s's weights (they cost a
  /// blend of their edges: asked for again rather than kept).
  typedef std::function<void(std::size_t s, std::size_t first, std::size_t count, std::vector<Local_triangle>&)>
    Triangle_source;
  /// The halfedge targets of a shape: per face f and corner c, the target of p_{c+1} - p_c.
  typedef std::vector<Vector3> Targets;
  /// Solves the vertex system for the halfedge targets given, anchor vertices at the origin.
  typedef std::function<void(const Targets&, Positions&)> Vertex_solve;

  /// Builds from the solved snapshots `Y` (canonical frames; emptied as it builds), their
  /// rotations and triangles from `rotations` and `triangles`; `keys`: the key-frames, onto
  /// which in-betweens are placed as the full solve places them.
  void build(const Mesh_topology& topo, const Frame_unknowns& unknowns, const std::vector<Key_frame_pose>& keys,
             Snapshot_frames& Y, const Rotation_source& rotations, const Triangle_source& triangles,
             const Vertex_solve& vertex_solve, const Reduced_solve_settings& settings)
  {
    m_topo = &topo;
    m_unknowns = &unknowns;
    m_keys = &keys;
    const std::size_t n = Y.number_of_snapshots();
    const std::size_t step = (std::max)(std::size_t(1), n / (std::max)(std::size_t(1), settings.cubature_snapshots));
    std::vector<std::size_t> training; // the cubature's snapshots: every step-th, the first ones
    for(std::size_t s = 0; s < n && training.size() < settings.cubature_snapshots; s += step) training.push_back(s);
    // In this order, so that the largest arrays are not all held at once: the targets' modes
    // (with Y), the frame basis (with Y), then the cubature (with the basis, without Y).
    build_target_interpolation(Y, triangles, vertex_solve, settings);
    std::vector<Dense_matrix> solutions; // the training snapshots' frames projected on the basis
    Float_rows U = frame_basis(Y, training, settings, solutions);
    Y.clear();
    build_cubature(U, training, solutions, rotations, find_coupling_and_anchor_edges(), settings);
    keep_rows_needed(U);
    build_placement();
  }

  std::size_t number_of_frame_modes() const { return std::size_t(m_U.cols()); }
  std::size_t number_of_cubature_edges() const { return m_cubature_edges.size(); }
  double cubature_residual() const { return m_cubature_residual; }
  std::size_t number_of_target_modes() const { return std::size_t(m_Zt.rows()); }
  /// The edges whose relative rotations an in-between needs (the cubature's and those of the
  /// anchor faces) and the faces whose local triangles it needs.
  const std::vector<std::size_t>& edges_needed() const { return m_edges_needed; }
  const std::vector<std::size_t>& faces_needed() const { return m_sampled_faces; }

  std::size_t memory_bytes() const
  {
    std::size_t covariances = 0;
    for(const auto& per_key : m_key_covariances)
      for(const Dense_matrix& D : per_key) covariances += std::size_t(D.size());
    std::size_t residuals = 0;
    for(const Positions& r : m_key_residuals) residuals += std::size_t(r.size());
    return 8 * (std::size_t(m_U.size() + m_Zt.size() + m_target_fit.size()) + covariances + residuals + m_row_of.size()) +
           m_cubature_edges.size() * (sizeof(std::size_t) + sizeof(double));
  }

  /// Makes the in-betweens exact at the key-frames: `residuals[i]`, key-frame i less this
  /// solve's in-between at its weights, is added faded in as w_i goes from 1/2 to 1
  /// (smoothstep): continuous, and at most one key-frame's at any weights (pass it empty to drop).
  void set_key_frame_residuals(std::vector<Positions> residuals) { m_key_residuals = std::move(residuals); }

  /// The positions of the in-between of `weights`, placed, whose relative rotations are `Q`
  /// (read at the edges_needed() only) and whose local triangles are `triangles` (read at the
  /// faces_needed() only).
  void evaluate(const std::vector<double>& weights, const std::vector<Matrix3>& Q,
                const std::vector<Local_triangle>& triangles, Positions& P) const
  {
    const Mesh_topology& topo = *m_topo;
    const Frame_unknowns& unknowns = *m_unknowns;
    const Eigen::Index r = m_U.cols();
    // The cubature's edges: A = M^T M with M's rows sqrt(w_k) D_k.
    Rows& M = m_work.M;
    M.resize(Eigen::Index(3 * m_cubature_edges.size()), r);
    for(std::size_t i = 0; i < m_cubature_edges.size(); ++i) {
      const std::size_t k = m_cubature_edges[i];
      const std::size_t L = unknowns.unknown[topo.edge_left[k]], R = unknowns.unknown[topo.edge_right[k]];
      const Matrix3 qt = m_root_weights[i] * Q[k].transpose();
      auto rows = M.middleRows(Eigen::Index(3 * i), 3);
      rows = m_root_weights[i] * basis(L);
      rows.noalias() -= qt * basis(R);
    }
    Dense_matrix& A = m_work.A;
    A.setZero(r, r);
    A.selfadjointView<Eigen::Lower>().rankUpdate(M.transpose());
    // The edges to an anchor frame (the identity), exactly: |U_f a - target|^2.
    Dense_matrix& b = m_work.b;
    b.setZero(r, 3);
    for(std::size_t k : m_anchor_edges) {
      const std::size_t L = unknowns.unknown[topo.edge_left[k]], R = unknowns.unknown[topo.edge_right[k]];
      const Matrix3& q = Q[k];
      const std::size_t u = L != NONE ? L : R;
      const auto Uf = basis(u);
      A.triangularView<Eigen::Lower>() += Uf.transpose() * Uf;
      b += Uf.transpose() * (L != NONE ? Matrix3(q.transpose()) : q);
    }
    m_work.llt.compute(A);
    const Dense_matrix& a = m_work.a = m_work.llt.solve(b);
    // The targets of the sampled faces, from their frames projected to rotations.
    Dense_matrix& t = m_work.t;
    t.resize(Eigen::Index(3 * m_sampled_faces.size()), 3);
    for(std::size_t i = 0; i < m_sampled_faces.size(); ++i) {
      const std::size_t f = m_sampled_faces[i], u = unknowns.unknown[f];
      const Matrix3 F = u == NONE ? Matrix3::Identity()
                                  : nearest_rotation(Matrix3((basis(u) * a).transpose()));
      const Local_triangle& triangle = triangles[f];
      for(int corner = 0; corner < 3; ++corner) t.row(Eigen::Index(3 * i + corner)) = (F * triangle.d(corner)).transpose();
    }
    Dense_matrix& e = m_work.e;
    e.noalias() = m_target_fit * t; // modes x 3
    // The placement, from the covariances of the modes with the key-frames: linear in e, so that
    // the shape is written once, placed (in one product where there is one component).
    std::vector<Matrix3>& covariances = m_work.covariances;
    covariances.assign(m_keys->size(), Matrix3::Zero());
    const std::size_t nc = topo.number_of_components;
    std::vector<Matrix3>& rotation = m_work.rotation;
    std::vector<Vector3>& offset = m_work.offset;
    rotation.resize(nc);
    offset.resize(nc);
    for(std::size_t c = 0; c < nc; ++c) {
      const Vector3 cP = e.transpose() * m_mode_centroids[c];
      for(std::size_t i = 0; i < m_keys->size(); ++i)
        if(weights[i] != 0.) covariances[i] = m_key_covariances[c][i] * e;
      Vector3 target_centroid;
      key_frame_alignment(*m_keys, c, weights, covariances, rotation[c], target_centroid);
      offset[c] = target_centroid - rotation[c] * cP;
    }
    if(nc == 1) {
      m_work.placed.noalias() = rotation[0] * e.transpose(); // 3 x modes
      P.noalias() = m_work.placed * m_Zt;
      P.colwise() += offset[0];
    } else {
      P.noalias() = e.transpose() * m_Zt;
      for(std::size_t c = 0; c < nc; ++c)
        for(std::size_t v : topo.component_vertices[c])
          P.col(Eigen::Index(v)) = rotation[c] * P.col(Eigen::Index(v)) + offset[c];
    }
    for(std::size_t i = 0; i < m_key_residuals.size(); ++i)
      if(weights[i] > 0.5) P += smoothstep(2. * weights[i] - 1.) * m_key_residuals[i];
    uniform_placement_weights(topo, weights, m_work.placement);
    place_isolated_vertices(topo, *m_keys, m_work.placement, P);
  }

private:
  /// The frame basis of every face, in single precision: the POD of Y, its Gram matrix and the
  /// basis computed in double over blocks of rows; and the projections on it of the `training`
  /// snapshots (r x 3 each).
  Float_rows frame_basis(const Snapshot_frames& Y, const std::vector<std::size_t>& training,
                         const Reduced_solve_settings& settings, std::vector<Dense_matrix>& solutions) const
  {
    const std::size_t unknowns = Y.number_of_unknowns(), block = 4096;
    const Eigen::Index columns = Eigen::Index(3 * Y.number_of_snapshots());
    Dense_matrix gram = Dense_matrix::Zero(columns, columns);
    for(std::size_t first = 0; first < unknowns; first += block) {
      const Dense_matrix part = Y.rows(first, (std::min)(block, unknowns - first));
      gram.selfadjointView<Eigen::Lower>().rankUpdate(part.transpose());
    }
    const Dense_matrix coefficients = pod_coefficients(gram, settings.frame_energy, std::size_t(columns));
    Float_rows U(Eigen::Index(3 * unknowns), coefficients.cols());
    solutions.assign(training.size(), Dense_matrix::Zero(coefficients.cols(), 3));
    for(std::size_t first = 0; first < unknowns; first += block) {
      const std::size_t count = (std::min)(block, unknowns - first);
      const Dense_matrix part = Y.rows(first, count);
      const Dense_matrix modes = part * coefficients;
      for(std::size_t i = 0; i < training.size(); ++i)
        solutions[i].noalias() += modes.transpose() * part.middleCols(Eigen::Index(3 * training[i]), 3);
      U.middleRows(Eigen::Index(3 * first), Eigen::Index(3 * count)) = modes.cast<float>();
    }
    return U;
  }

  /// Sets the anchor edges (interior, one face an anchor) and returns the coupling edges (both
  /// faces unknown).
  std::vector<std::size_t> find_coupling_and_anchor_edges()
  {
    const Mesh_topology& topo = *m_topo;
    const Frame_unknowns& unknowns = *m_unknowns;
    std::vector<std::size_t> coupling;
    m_anchor_edges.clear();
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(topo.is_border_edge(k)) continue;
      const bool left_free = unknowns.unknown[topo.edge_left[k]] != NONE, right_free = unknowns.unknown[topo.edge_right[k]] != NONE;
      if(left_free && right_free) coupling.push_back(k);
      else if(left_free || right_free) m_anchor_edges.push_back(k);
    }
    return coupling;
  }

  /// The rows of the frame basis of unknown face u.
  Eigen::Block<const Rows, Eigen::Dynamic, Eigen::Dynamic, true> basis(std::size_t u) const
  {
    return m_U.middleRows(Eigen::Index(3 * m_row_of[u]), 3);
  }

  /// Keeps, in double precision, the rows of the frame basis `U` that an in-between reads: the
  /// faces of the cubature's edges and of the anchor edges, and the sampled faces.
  void keep_rows_needed(const Float_rows& U)
  {
    const Mesh_topology& topo = *m_topo;
    const Frame_unknowns& unknowns = *m_unknowns;
    std::vector<std::size_t> faces;
    for(std::size_t k : m_edges_needed) {
      faces.push_back(topo.edge_left[k]);
      faces.push_back(topo.edge_right[k]);
    }
    faces.insert(faces.end(), m_sampled_faces.begin(), m_sampled_faces.end());
    std::vector<std::size_t> row_of(unknowns.size, NONE), kept;
    for(std::size_t f : faces) {
      const std::size_t u = unknowns.unknown[f];
      if(u == NONE || row_of[u] != NONE) continue;
      row_of[u] = kept.size();
      kept.push_back(u);
    }
    m_U.resize(Eigen::Index(3 * kept.size()), U.cols());
    for(std::size_t i = 0; i < kept.size(); ++i)
      m_U.middleRows(Eigen::Index(3 * i), 3) = U.middleRows(Eigen::Index(3 * kept[i]), 3).cast<double>();
    m_row_of = std::move(row_of);
  }

  /// The cubature, fitted on the forces sum_k D_k^T D_k a_s at the solutions a_s (r x 3) of the
  /// snapshots `training`, their frames projected onto the basis.
  void build_cubature(const Float_rows& U, const std::vector<std::size_t>& training,
                      const std::vector<Dense_matrix>& solutions, const Rotation_source& rotations,
                      const std::vector<std::size_t>& coupling, const Reduced_solve_settings& settings)
  {
    const Mesh_topology& topo = *m_topo;
    const Frame_unknowns& unknowns = *m_unknowns;
    const Eigen::Index r = U.cols();
    std::vector<std::size_t> candidates = coupling;
    std::mt19937 random(20261223);
    std::shuffle(candidates.begin(), candidates.end(), random);
    if(candidates.size() > settings.cubature_candidates) candidates.resize(settings.cubature_candidates);
    std::vector<std::ptrdiff_t> column(topo.number_of_edges(), -1);
    for(std::size_t i = 0; i < candidates.size(); ++i) column[candidates[i]] = std::ptrdiff_t(i);
    const Eigen::Index block = 3 * r, rows = U.rows(), row_block = 12288;
    Dense_matrix G = Dense_matrix::Zero(block * Eigen::Index(training.size()), Eigen::Index(candidates.size()));
    Eigen::VectorXd total = Eigen::VectorXd::Zero(G.rows());
    Rows X(rows, 3);
    Dense_matrix force(r, 3), UL(3, r), UR(3, r);
    std::vector<Matrix3> Q;
    for(std::size_t i = 0; i < training.size(); ++i) {
      rotations(training[i], Q);
      for(Eigen::Index first = 0; first < rows; first += row_block) {
        const Eigen::Index count = (std::min)(row_block, rows - first);
        X.middleRows(first, count).noalias() = U.middleRows(first, count).cast<double>() * solutions[i];
      }
      Eigen::Map<Dense_matrix> sum(total.data() + block * Eigen::Index(i), r, 3);
      for(std::size_t k : coupling) {
        const std::size_t L = unknowns.unknown[topo.edge_left[k]], R = unknowns.unknown[topo.edge_right[k]];
        const Matrix3& q = Q[k];
        const Matrix3 residual = X.middleRows(Eigen::Index(3 * L), 3) - q.transpose() * X.middleRows(Eigen::Index(3 * R), 3);
        const Matrix3 turned = q * residual;
        UL = U.middleRows(Eigen::Index(3 * L), 3).cast<double>();
        UR = U.middleRows(Eigen::Index(3 * R), 3).cast<double>();
        force.noalias() = UL.transpose() * residual;
        force.noalias() -= UR.transpose() * turned;
        sum += force;
        if(column[k] >= 0) Eigen::Map<Dense_matrix>(G.col(column[k]).data() + block * Eigen::Index(i), r, 3) = force;
      }
    }
    std::vector<double> weights;
    const std::vector<std::size_t> chosen = nonnegative_least_squares(G, total, settings.cubature_edges,
                                                                      settings.cubature_tolerance, weights, m_cubature_residual);
    m_cubature_edges.clear();
    m_root_weights.clear();
    for(std::size_t i = 0; i < chosen.size(); ++i) {
      m_cubature_edges.push_back(candidates[chosen[i]]);
      m_root_weights.push_back(std::sqrt(weights[i]));
    }
    m_edges_needed = m_cubature_edges;
    m_edges_needed.insert(m_edges_needed.end(), m_anchor_edges.begin(), m_anchor_edges.end());
  }

  /// The targets of faces [first, first + count) of every snapshot, one row per halfedge and
  /// three columns per snapshot (one per coordinate): F_f d_c, F_f from Y (the identity for an
  /// anchor face).
  Dense_matrix target_rows(const Snapshot_frames& Y, const std::vector<std::size_t>& snapshots,
                           const Triangle_source& triangles, std::size_t first, std::size_t count) const
  {
    const Frame_unknowns& unknowns = *m_unknowns;
    Dense_matrix S(Eigen::Index(3 * count), Eigen::Index(3 * snapshots.size()));
    std::vector<Local_triangle> block;
    for(std::size_t j = 0; j < snapshots.size(); ++j) {
      const std::size_t s = snapshots[j];
      triangles(s, first, count, block);
      for(std::size_t i = 0; i < count; ++i) {
        const std::size_t f = first + i, u = unknowns.unknown[f];
        const Matrix3 F = u == NONE ? Matrix3::Identity() : Y.frame(u, s);
        for(int c = 0; c < 3; ++c)
          S.block<1, 3>(Eigen::Index(3 * i + c), Eigen::Index(3 * j)) = (F * block[i].d(c)).transpose();
      }
    }
    return S;
  }

  /// The POD of the targets, in blocks of faces (the targets of all faces are never held), and
  /// their DEIM.
  void build_target_interpolation(const Snapshot_frames& Y, const Triangle_source& triangles,
                                  const Vertex_solve& vertex_solve, const Reduced_solve_settings& settings)
  {
    const std::size_t nf = m_topo->number_of_faces(), nh = 3 * nf, block = 4096;
    const std::vector<std::size_t> snapshots = evenly_spaced(Y.number_of_snapshots(), settings.target_snapshots);
    const Eigen::Index columns = Eigen::Index(3 * snapshots.size());
    Dense_matrix gram = Dense_matrix::Zero(columns, columns);
    for(std::size_t first = 0; first < nf; first += block) {
      const Dense_matrix S = target_rows(Y, snapshots, triangles, first, (std::min)(block, nf - first));
      gram.selfadjointView<Eigen::Lower>().rankUpdate(S.transpose());
    }
    const Dense_matrix coefficients = pod_coefficients(gram, 1e-20, settings.target_modes);
    Dense_matrix W(Eigen::Index(nh), coefficients.cols());
    for(std::size_t first = 0; first < nf; first += block) {
      const std::size_t count = (std::min)(block, nf - first);
      W.middleRows(Eigen::Index(3 * first), Eigen::Index(3 * count)) = target_rows(Y, snapshots, triangles, first, count) * coefficients;
    }
    const std::vector<std::size_t> picked = deim_groups(W, 3);
    m_sampled_faces = picked;
    Dense_matrix rows(Eigen::Index(3 * picked.size()), W.cols());
    for(std::size_t i = 0; i < picked.size(); ++i) rows.middleRows(Eigen::Index(3 * i), 3) = W.middleRows(Eigen::Index(3 * picked[i]), 3);
    m_target_fit = rows.completeOrthogonalDecomposition().pseudoInverse();
    // The positions of every mode: three modes per vertex solve, one per coordinate.
    const std::size_t nv = m_topo->number_of_vertices;
    m_Zt.resize(W.cols(), Eigen::Index(nv));
    Targets t(nh);
    Positions P;
    for(Eigen::Index j = 0; j < W.cols(); j += 3) {
      const Eigen::Index width = (std::min)(Eigen::Index(3), W.cols() - j);
      for(std::size_t h = 0; h < nh; ++h) {
        t[h].setZero();
        for(Eigen::Index g = 0; g < width; ++g) t[h](g) = W(Eigen::Index(h), j + g);
      }
      vertex_solve(t, P);
      for(Eigen::Index g = 0; g < width; ++g) m_Zt.row(j + g) = P.row(g);
    }
  }

  /// Per component: the centroid of every target mode's positions, and with each key-frame the
  /// covariance sum_v (y_v - c_y) z_v^T (3 x modes), so that a shape e^T Z has covariance D e.
  void build_placement()
  {
    const Mesh_topology& topo = *m_topo;
    m_mode_centroids.assign(topo.number_of_components, Eigen::VectorXd::Zero(m_Zt.rows()));
    m_key_covariances.assign(topo.number_of_components, std::vector<Dense_matrix>());
    for(std::size_t c = 0; c < topo.number_of_components; ++c) {
      const std::vector<std::size_t>& idx = topo.component_vertices[c];
      for(std::size_t v : idx) m_mode_centroids[c] += m_Zt.col(Eigen::Index(v));
      m_mode_centroids[c] /= double(idx.size());
      for(const Key_frame_pose& key : *m_keys) {
        Dense_matrix D = Dense_matrix::Zero(3, m_Zt.rows());
        for(std::size_t v : idx)
          D.noalias() += (key.positions.col(Eigen::Index(v)) - key.component_centroids[c]) * m_Zt.col(Eigen::Index(v)).transpose();
        m_key_covariances[c].push_back(std::move(D));
      }
    }
  }

  const Mesh_topology* m_topo = nullptr;
  const Frame_unknowns* m_unknowns = nullptr;
  Rows m_U;                        // frame basis: 3 rows per unknown face that an in-between reads
  std::vector<std::size_t> m_row_of; // per unknown face: its rows in m_U (of 3), NONE if not kept
  std::vector<std::size_t> m_anchor_edges, m_cubature_edges, m_edges_needed, m_sampled_faces;
  std::vector<double> m_root_weights; // square roots of the cubature's weights
  double m_cubature_residual = 0.;
  Dense_matrix m_target_fit; // sampled halfedges -> target coefficients
  Dense_matrix m_Zt;         // positions (target modes x vertices)
  const std::vector<Key_frame_pose>* m_keys = nullptr;
  std::vector<Eigen::VectorXd> m_mode_centroids;          // per component
  std::vector<std::vector<Dense_matrix>> m_key_covariances; // per component and key-frame
  std::vector<Positions> m_key_residuals;                  // per key-frame, or none
  // Work arrays of an in-between, kept so that it does not allocate.
  struct Work
  {
    Rows M;
    Dense_matrix A, a, b, t, e, placed;
    Eigen::LLT<Dense_matrix> llt;
    std::vector<Matrix3> covariances, rotation;
    std::vector<Vector3> offset;
    Placement_weights placement;
  };
  mutable Work m_work;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_SOLVE_H
