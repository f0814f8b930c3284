// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_REDUCED_SOLVE_H
#define ISI_BENCHMARK_REDUCED_SOLVE_H

// A study, not part of the library: the frame and vertex systems solved in subspaces of solved
// in-betweens (manual section isi_reduced, "What bounds the convex hull of many key-frames"):
// where the in-betweens of many key-frames are far from polynomial in the weights, they still
// lie close to the span of a few dozen solved ones, and the two linear least-squares problems of
// the reconstruction can be solved there. reduced_solve_study.cpp measures it.
//
// What it showed (benchmark README, "A reduced solve: a study"): with the relative rotations
// exact, the Galerkin frame solve and the interpolated targets are within the interactive mode's
// targets; with the rotations interpolated, the reduced frame matrix below, linear in them,
// loses the sum-of-squares form of the frame energy and is not (on 19 200 faces): a hyper-
// reduction that keeps sum_k |D_k a|^2, D_k = U_L - Q_k^T U_R (an edge cubature), is the next step.
//
// Offline, from solved snapshots (canonical: anchor frame the identity, anchor vertex the origin):
//  - U, an orthonormal basis of the frame unknowns X (POD of the snapshots' frames, three columns
//    each); the reduced frame matrix of relative rotations Q is U^T M(Q) U = D_U - B(Q) - B(Q)^T
//    with B(Q) = sum over coupling edges of U_L^T Q_k^T U_R, linear in Q;
//  - the field of relative rotations, which costs no solve, by discrete empirical interpolation
//    (DEIM): Q ~ Q_mean + sum_j c_j V_j with c fitted on a few edges, so that the reduced matrix
//    is A_0 - sum_j c_j T_j with A_0 and T_j = B(V_j) + B(V_j)^T precomputed (r x r each);
//  - the halfedge targets F_f d_c of the vertex system by DEIM as well (modes W, fitted on a few
//    faces), and the vertex solve of every mode, Z_j, so that positions are Z e.
// Online, per in-between: the relative rotations of the sampled edges, an r x r solve, the frames
// of the sampled faces (projected to rotations as the full solve does) and P = Z e: the cost
// does not depend on the number of faces but through the last product.

#include <CGAL/Isometric_shape_interpolation/internal/Frame_unknowns.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace ISI_bench {

using CGAL::Isometric_interpolation::internal::Dense_matrix;
using CGAL::Isometric_interpolation::internal::Frame_unknowns;
using CGAL::Isometric_interpolation::internal::Local_triangle;
using CGAL::Isometric_interpolation::internal::Matrix3;
using CGAL::Isometric_interpolation::internal::Mesh_topology;
using CGAL::Isometric_interpolation::internal::NONE;
using CGAL::Isometric_interpolation::internal::Positions;
using CGAL::Isometric_interpolation::internal::Vector3;
using CGAL::Isometric_interpolation::internal::nearest_rotation;

struct Reduced_solve_settings
{
  double frame_energy = 1e-8;     // POD modes of the frames kept down to this eigenvalue ratio
  std::size_t rotation_modes = 40; // DEIM modes of the relative rotations
  std::size_t target_modes = 60;   // DEIM modes of the halfedge targets
};

/// DEIM of the columns of `modes` (orthonormal): the rows where the greedy selection
/// interpolates each mode in turn, grouped by `group` (an edge's 9 entries, a face's 3
/// halfedges): returns the groups chosen, in order, without repetition.
inline std::vector<std::size_t> deim_groups(const Dense_matrix& modes, std::size_t group)
{
  std::vector<Eigen::Index> rows;
  std::vector<std::size_t> groups;
  for(Eigen::Index j = 0; j < modes.cols(); ++j) {
    Eigen::VectorXd residual = modes.col(j);
    if(j > 0) {
      Dense_matrix picked(j, j);
      Eigen::VectorXd value(j);
      for(Eigen::Index i = 0; i < j; ++i) {
        picked.row(i) = modes.row(rows[std::size_t(i)]).head(j);
        value(i) = modes(rows[std::size_t(i)], j);
      }
      residual -= modes.leftCols(j) * picked.fullPivLu().solve(value);
    }
    Eigen::Index row;
    residual.cwiseAbs().maxCoeff(&row);
    rows.push_back(row);
    const std::size_t g = std::size_t(row) / group;
    if(std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  return groups;
}

/// The leading left singular vectors of the columns of S (POD by their Gram matrix), those
/// whose squared singular value is above `energy` times the largest, at most `max_modes`.
inline Dense_matrix pod_modes(const Dense_matrix& S, double energy, std::size_t max_modes)
{
  const Eigen::SelfAdjointEigenSolver<Dense_matrix> eigen(S.transpose() * S);
  const Eigen::VectorXd& lambda = eigen.eigenvalues(); // ascending
  const Eigen::Index n = lambda.size();
  Eigen::Index kept = 0;
  while(kept < n && std::size_t(kept) < max_modes && lambda(n - 1 - kept) > energy * lambda(n - 1)) ++kept;
  Dense_matrix modes(S.rows(), kept);
  for(Eigen::Index j = 0; j < kept; ++j)
    modes.col(j) = S * eigen.eigenvectors().col(n - 1 - j) / std::sqrt(lambda(n - 1 - j));
  return modes;
}

class Reduced_solve
{
  // Row major: a face's three rows are contiguous, and the products per edge read them.
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Rows;

public:
  /// The halfedge targets of one snapshot: per face f and corner c, the target of p_{c+1} - p_c.
  typedef std::vector<Vector3> Targets;
  /// Solves the vertex system for the halfedge targets given, anchor vertices at the origin.
  typedef std::function<void(const Targets&, Positions&)> Vertex_solve;

  /// `frames[s]`: the canonical frames of every face of snapshot s; `targets[s]` its halfedge
  /// targets; `rotations[s]`: the relative rotations of every edge at more weights (they cost
  /// no solve), the snapshots' included.
  void build(const Mesh_topology& topo, const Frame_unknowns& unknowns,
             const std::vector<std::vector<Matrix3>>& frames, const std::vector<Targets>& targets,
             const std::vector<std::vector<Matrix3>>& rotations, const Vertex_solve& vertex_solve,
             const Reduced_solve_settings& settings)
  {
    m_topo = &topo;
    m_unknowns = &unknowns;
    build_frame_basis(frames, settings);
    build_rotation_interpolation(rotations, settings);
    build_target_interpolation(targets, vertex_solve, settings);
  }

  std::size_t number_of_frame_modes() const { return std::size_t(m_U.cols()); }
  std::size_t number_of_rotation_modes() const { return m_T.size(); }
  std::size_t number_of_target_modes() const { return std::size_t(m_Z.cols()); }
  /// The edges whose relative rotations an in-between needs (the sampled ones and those of
  /// the anchor faces) and the faces whose local triangles it needs.
  const std::vector<std::size_t>& edges_needed() const { return m_edges_needed; }
  const std::vector<std::size_t>& faces_needed() const { return m_sampled_faces; }

  std::size_t memory_bytes() const
  {
    std::size_t doubles = std::size_t(m_U.size() + m_A0.size() + m_Z.size() + m_rotation_fit.size() +
                                      m_target_fit.size() + m_rotation_mean.size());
    for(const Dense_matrix& T : m_T) doubles += std::size_t(T.size());
    return 8 * doubles;
  }

  /// The canonical positions of the in-between whose relative rotations are `rotation_of(k)`
  /// (asked for the edges_needed() only) and whose local triangles are `triangle_of(f)` (the
  /// faces_needed() only).
  void evaluate(const std::function<Matrix3(std::size_t)>& rotation_of,
                const std::function<Local_triangle(std::size_t)>& triangle_of, Positions& P) const
  {
    const Mesh_topology& topo = *m_topo;
    const Frame_unknowns& unknowns = *m_unknowns;
    const Eigen::Index r = m_U.cols();
    // The rotation field's coefficients, from the sampled edges.
    Eigen::VectorXd sampled(Eigen::Index(9 * m_sampled_edges.size()));
    for(std::size_t i = 0; i < m_sampled_edges.size(); ++i) {
      const Matrix3 q = rotation_of(m_sampled_edges[i]);
      for(int a = 0; a < 9; ++a) sampled(Eigen::Index(9 * i + a)) = q(a / 3, a % 3);
    }
    sampled -= m_rotation_mean;
    const Eigen::VectorXd c = m_rotation_fit * sampled;
    Dense_matrix A = m_A0;
    for(std::size_t j = 0; j < m_T.size(); ++j) A -= c(Eigen::Index(j)) * m_T[j];
    // The edges to an anchor frame (the identity) move to the right-hand side, exactly.
    Dense_matrix b = Dense_matrix::Zero(r, 3);
    for(std::size_t k : m_anchor_edges) {
      const std::size_t L = unknowns.unknown[topo.edge_left[k]], R = unknowns.unknown[topo.edge_right[k]];
      const Matrix3 q = rotation_of(k);
      if(L != NONE) b += m_U.middleRows(Eigen::Index(3 * L), 3).transpose() * q.transpose();
      else if(R != NONE) b += m_U.middleRows(Eigen::Index(3 * R), 3).transpose() * q;
    }
    const Dense_matrix a = A.llt().solve(b);
    // The targets of the sampled faces, from their frames projected to rotations.
    Dense_matrix t(Eigen::Index(3 * m_sampled_faces.size()), 3);
    for(std::size_t i = 0; i < m_sampled_faces.size(); ++i) {
      const std::size_t f = m_sampled_faces[i], u = unknowns.unknown[f];
      const Matrix3 F = u == NONE ? Matrix3::Identity()
                                  : nearest_rotation(Matrix3((m_U.middleRows(Eigen::Index(3 * u), 3) * a).transpose()));
      const Local_triangle triangle = triangle_of(f);
      for(int corner = 0; corner < 3; ++corner) t.row(Eigen::Index(3 * i + corner)) = (F * triangle.d(corner)).transpose();
    }
    const Dense_matrix e = m_target_fit * t; // modes x 3
    P = (m_Z * e).transpose();
  }

private:
  void build_frame_basis(const std::vector<std::vector<Matrix3>>& frames, const Reduced_solve_settings& settings)
  {
    const Mesh_topology& topo = *m_topo;
    const Frame_unknowns& unknowns = *m_unknowns;
    const std::size_t n = unknowns.size;
    Dense_matrix Y(Eigen::Index(3 * n), Eigen::Index(3 * frames.size()));
    for(std::size_t s = 0; s < frames.size(); ++s)
      for(std::size_t u = 0; u < n; ++u)
        Y.block<3, 3>(Eigen::Index(3 * u), Eigen::Index(3 * s)) = frames[s][unknowns.face_of_unknown[u]].transpose();
    m_U = pod_modes(Y, settings.frame_energy, std::size_t(Y.cols()));
    m_anchor_edges.clear();
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(topo.is_border_edge(k)) continue;
      if((unknowns.unknown[topo.edge_left[k]] == NONE) != (unknowns.unknown[topo.edge_right[k]] == NONE))
        m_anchor_edges.push_back(k);
    }
  }

  /// B(v) + B(v)^T for a field v of 3 x 3 blocks on the interior edges (9 per edge, row major),
  /// by one product with U: G_f = sum over the coupling edges k with f on the left of v_k^T U_R.
  Dense_matrix symmetric_coupling(const Eigen::VectorXd& v) const
  {
    const Mesh_topology& topo = *m_topo;
    const Frame_unknowns& unknowns = *m_unknowns;
    Rows G = Rows::Zero(m_U.rows(), m_U.cols());
    for(std::size_t i = 0; i < m_interior_edges.size(); ++i) {
      const std::size_t k = m_interior_edges[i];
      const std::size_t L = unknowns.unknown[topo.edge_left[k]], R = unknowns.unknown[topo.edge_right[k]];
      if(L == NONE || R == NONE) continue;
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> q(v.data() + 9 * i);
      G.middleRows(Eigen::Index(3 * L), 3).noalias() += q.transpose() * m_U.middleRows(Eigen::Index(3 * R), 3);
    }
    Dense_matrix B = m_U.transpose() * G;
    return B + B.transpose();
  }

  void build_rotation_interpolation(const std::vector<std::vector<Matrix3>>& rotations,
                                    const Reduced_solve_settings& settings)
  {
    const Mesh_topology& topo = *m_topo;
    const Frame_unknowns& unknowns = *m_unknowns;
    m_interior_edges.clear();
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k)
      if(!topo.is_border_edge(k)) m_interior_edges.push_back(k);
    const std::size_t ni = m_interior_edges.size();
    Dense_matrix S(Eigen::Index(9 * ni), Eigen::Index(rotations.size()));
    for(std::size_t s = 0; s < rotations.size(); ++s)
      for(std::size_t i = 0; i < ni; ++i)
        for(int a = 0; a < 9; ++a) S(Eigen::Index(9 * i + a), Eigen::Index(s)) = rotations[s][m_interior_edges[i]](a / 3, a % 3);
    const Eigen::VectorXd mean = S.rowwise().mean();
    S.colwise() -= mean;
    const Dense_matrix V = pod_modes(S, 1e-20, settings.rotation_modes);
    S.resize(0, 0);
    // The reduced matrix at the mean field: the degrees, less the coupling of the mean.
    Rows by_degree = m_U;
    for(std::size_t u = 0; u < unknowns.size; ++u)
      by_degree.middleRows(Eigen::Index(3 * u), 3) *= double(topo.face_degree[unknowns.face_of_unknown[u]]);
    m_A0 = m_U.transpose() * by_degree;
    m_A0 -= symmetric_coupling(mean);
    m_T.clear();
    for(Eigen::Index j = 0; j < V.cols(); ++j) m_T.push_back(symmetric_coupling(V.col(j)));
    // Fitted on every entry of the sampled edges (least squares: a few more rows than modes).
    const std::vector<std::size_t> picked = deim_groups(V, 9);
    m_sampled_edges.clear();
    Dense_matrix rows(Eigen::Index(9 * picked.size()), V.cols());
    m_rotation_mean.resize(Eigen::Index(9 * picked.size()));
    for(std::size_t i = 0; i < picked.size(); ++i) {
      m_sampled_edges.push_back(m_interior_edges[picked[i]]);
      rows.middleRows(Eigen::Index(9 * i), 9) = V.middleRows(Eigen::Index(9 * picked[i]), 9);
      m_rotation_mean.segment(Eigen::Index(9 * i), 9) = mean.segment(Eigen::Index(9 * picked[i]), 9);
    }
    m_rotation_fit = rows.completeOrthogonalDecomposition().pseudoInverse();
    m_edges_needed = m_sampled_edges;
    for(std::size_t k : m_anchor_edges)
      if(std::find(m_edges_needed.begin(), m_edges_needed.end(), k) == m_edges_needed.end()) m_edges_needed.push_back(k);
  }

  void build_target_interpolation(const std::vector<Targets>& targets, const Vertex_solve& vertex_solve,
                                  const Reduced_solve_settings& settings)
  {
    const std::size_t nh = 3 * m_topo->number_of_faces();
    // Three columns per snapshot, one per coordinate: the modes serve the three alike.
    Dense_matrix S(Eigen::Index(nh), Eigen::Index(3 * targets.size()));
    for(std::size_t s = 0; s < targets.size(); ++s)
      for(std::size_t h = 0; h < nh; ++h) S.block<1, 3>(Eigen::Index(h), Eigen::Index(3 * s)) = targets[s][h].transpose();
    const Dense_matrix W = pod_modes(S, 1e-20, settings.target_modes);
    S.resize(0, 0);
    const std::vector<std::size_t> picked = deim_groups(W, 3);
    m_sampled_faces = picked;
    Dense_matrix rows(Eigen::Index(3 * picked.size()), W.cols());
    for(std::size_t i = 0; i < picked.size(); ++i) rows.middleRows(Eigen::Index(3 * i), 3) = W.middleRows(Eigen::Index(3 * picked[i]), 3);
    m_target_fit = rows.completeOrthogonalDecomposition().pseudoInverse();
    // The positions of every mode: three modes per vertex solve, one per coordinate.
    const std::size_t nv = m_topo->number_of_vertices;
    m_Z.resize(Eigen::Index(nv), W.cols());
    Targets t(nh);
    Positions P;
    for(Eigen::Index j = 0; j < W.cols(); j += 3) {
      const Eigen::Index width = (std::min)(Eigen::Index(3), W.cols() - j);
      for(std::size_t h = 0; h < nh; ++h) {
        t[h].setZero();
        for(Eigen::Index g = 0; g < width; ++g) t[h](g) = W(Eigen::Index(h), j + g);
      }
      vertex_solve(t, P);
      for(Eigen::Index g = 0; g < width; ++g) m_Z.col(j + g) = P.row(g).transpose();
    }
  }

  const Mesh_topology* m_topo = nullptr;
  const Frame_unknowns* m_unknowns = nullptr;
  Rows m_U;                           // frame basis, 3 rows per unknown face
  std::vector<std::size_t> m_interior_edges, m_anchor_edges, m_sampled_edges, m_edges_needed, m_sampled_faces;
  Dense_matrix m_A0;                  // reduced frame matrix at the mean rotations
  std::vector<Dense_matrix> m_T;      // its change per rotation mode
  Eigen::VectorXd m_rotation_mean;    // at the sampled edges
  Dense_matrix m_rotation_fit;        // sampled entries -> rotation coefficients
  Dense_matrix m_target_fit;          // sampled halfedges -> target coefficients
  Dense_matrix m_Z;                   // positions (vertices x target modes)
};

} // namespace ISI_bench

#endif // ISI_BENCHMARK_REDUCED_SOLVE_H
