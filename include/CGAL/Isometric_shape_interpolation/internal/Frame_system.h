// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FRAME_SYSTEM_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FRAME_SYSTEM_H

// Reconstruction stage 1 (METHOD.md section 4): the face frames F_f minimizing
// sum_k |F_L - F_R Q_k|^2 with one anchor frame per component, then projected to rotations.
//
// With u_f = (row g of F_f)^T each edge reads u_L - Q_k^T u_R = 0 for the three rows g, so the
// normal matrix M (3 unknowns per non-anchor face) serves three right-hand sides: the columns
// of U_f = F_f^T. Its pattern depends on connectivity only and is built once here; per
// in-between only its values are written, in place.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Sparse_solver.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename SolverTraits>
class Frame_system
{
public:
  void set_up(const Mesh_topology& topo)
  {
    m_topo = &topo;
    const std::size_t nf = topo.number_of_faces();
    m_unknown.assign(nf, NONE);
    std::vector<bool> is_anchor(nf, false);
    for(std::size_t f : topo.component_anchor_face) is_anchor[f] = true;
    std::size_t n = 0;
    for(std::size_t f = 0; f < nf; ++f)
      if(!is_anchor[f]) m_unknown[f] = n++;
    m_size = n;

    std::vector<Eigen::Triplet<double>> pattern;
    pattern.reserve(3 * n + 18 * topo.number_of_edges());
    for(std::size_t f = 0; f < nf; ++f)
      if(m_unknown[f] != NONE)
        for(int a = 0; a < 3; ++a) pattern.emplace_back(int(3 * m_unknown[f] + a), int(3 * m_unknown[f] + a), 1.);
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(!is_coupling(k)) continue;
      const std::size_t L = m_unknown[topo.edge_left[k]], R = m_unknown[topo.edge_right[k]];
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) {
          pattern.emplace_back(int(3 * L + a), int(3 * R + b), 1.);
          pattern.emplace_back(int(3 * R + a), int(3 * L + b), 1.);
        }
    }
    m_matrix.resize(Eigen::Index(3 * n), Eigen::Index(3 * n));
    m_matrix.setFromTriplets(pattern.begin(), pattern.end());
    m_matrix.makeCompressed();

    // Where each entry lives in the value array, so that assembly is a plain overwrite.
    auto slot = [&](std::size_t r, std::size_t c) {
      return std::size_t(&m_matrix.coeffRef(Eigen::Index(r), Eigen::Index(c)) - m_matrix.valuePtr());
    };
    m_diagonal_slot.assign(3 * n, 0);
    for(std::size_t i = 0; i < 3 * n; ++i) m_diagonal_slot[i] = slot(i, i);
    m_edge_slots.assign(topo.number_of_edges(), {});
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(!is_coupling(k)) continue;
      const std::size_t L = m_unknown[topo.edge_left[k]], R = m_unknown[topo.edge_right[k]];
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) {
          m_edge_slots[k][3 * a + b] = slot(3 * L + a, 3 * R + b);
          m_edge_slots[k][9 + 3 * a + b] = slot(3 * R + a, 3 * L + b);
        }
    }
  }

  /// Solves for the frames given the relative rotations Q (per edge), the anchor frames (per
  /// component) and, if `soft_weight > 0`, soft targets (per face) the frames are tied to.
  /// The result is projected to rotations.
  void solve(const std::vector<Matrix3>& Q, const std::vector<Matrix3>& anchor_frames,
             const std::vector<Matrix3>* soft_targets, double soft_weight, std::vector<Matrix3>& frames)
  {
    const Mesh_topology& topo = *m_topo;
    const std::size_t nf = topo.number_of_faces();
    frames.resize(nf);
    for(std::size_t c = 0; c < topo.number_of_components; ++c)
      frames[topo.component_anchor_face[c]] = anchor_frames[c];
    if(m_size == 0) return;

    // Accumulated, not overwritten: two faces may share more than one edge.
    double* values = m_matrix.valuePtr();
    std::fill(values, values + m_matrix.nonZeros(), 0.);
    for(std::size_t f = 0; f < nf; ++f)
      if(m_unknown[f] != NONE)
        for(int a = 0; a < 3; ++a)
          values[m_diagonal_slot[3 * m_unknown[f] + a]] += double(topo.face_degree[f]) + soft_weight;
    m_rhs.setZero(Eigen::Index(3 * m_size), 3);
    auto rhs_block = [&](std::size_t u) { return m_rhs.block<3, 3>(Eigen::Index(3 * u), 0); };
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(topo.is_border_edge(k)) continue;
      const std::size_t L = m_unknown[topo.edge_left[k]], R = m_unknown[topo.edge_right[k]];
      const Matrix3& q = Q[k];
      if(L != NONE && R != NONE) {
        for(int a = 0; a < 3; ++a)
          for(int b = 0; b < 3; ++b) {
            values[m_edge_slots[k][3 * a + b]] -= q(b, a);     // block (L,R) = -Q^T
            values[m_edge_slots[k][9 + 3 * a + b]] -= q(a, b); // block (R,L) = -Q
          }
      } else if(L != NONE) { // R is an anchor: its term moves to the right-hand side
        rhs_block(L) += q.transpose() * frames[topo.edge_right[k]].transpose();
      } else if(R != NONE) {
        rhs_block(R) += q * frames[topo.edge_left[k]].transpose();
      }
    }
    if(soft_targets != nullptr)
      for(std::size_t f = 0; f < nf; ++f)
        if(m_unknown[f] != NONE) rhs_block(m_unknown[f]) += soft_weight * (*soft_targets)[f].transpose();

    if(!m_solver.factor(m_matrix)) throw solver_error("frame system");
    if(!m_solver.solve(m_rhs, m_solution)) throw solver_error("frame system");
    for(std::size_t f = 0; f < nf; ++f)
      if(m_unknown[f] != NONE)
        frames[f] = nearest_rotation(m_solution.block<3, 3>(Eigen::Index(3 * m_unknown[f]), 0).transpose());
  }

private:
  bool is_coupling(std::size_t k) const
  {
    return !m_topo->is_border_edge(k) && m_unknown[m_topo->edge_left[k]] != NONE &&
           m_unknown[m_topo->edge_right[k]] != NONE;
  }

  const Mesh_topology* m_topo = nullptr;
  std::vector<std::size_t> m_unknown; // per face: its block index, NONE for anchors
  std::size_t m_size = 0;
  Sparse_matrix m_matrix;
  std::vector<std::size_t> m_diagonal_slot;
  std::vector<std::array<std::size_t, 18>> m_edge_slots;
  Dense_matrix m_rhs, m_solution;
  Sparse_solver<SolverTraits> m_solver;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FRAME_SYSTEM_H
