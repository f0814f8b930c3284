// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_DIRECT_FRAME_SOLVER_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_DIRECT_FRAME_SOLVER_H

// The frame system solved by a sparse factorization of M for every in-between (the paper's
// way). M's pattern depends on connectivity only: it is built once, its values are written in
// place per in-between, and the symbolic analysis is reused where the solver traits allow it.

#include <CGAL/Isometric_shape_interpolation/internal/Frame_unknowns.h>

#include <algorithm>
#include <array>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename SolverTraits, typename ConcurrencyTag>
class Direct_frame_solver
{
public:
  void set_up(const Frame_unknowns& unknowns)
  {
    m_unknowns = &unknowns;
    const Mesh_topology& topo = unknowns.topology();
    const std::size_t n = unknowns.size;
    std::vector<Eigen::Triplet<double>> pattern;
    pattern.reserve(3 * n + 18 * topo.number_of_edges());
    for(std::size_t i = 0; i < 3 * n; ++i) pattern.emplace_back(int(i), int(i), 1.);
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(!is_coupling(k)) continue;
      const std::size_t L = unknowns.unknown[topo.edge_left[k]], R = unknowns.unknown[topo.edge_right[k]];
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) {
          pattern.emplace_back(int(3 * L + a), int(3 * R + b), 1.);
          pattern.emplace_back(int(3 * R + a), int(3 * L + b), 1.);
        }
    }
    m_matrix.resize(Eigen::Index(3 * n), Eigen::Index(3 * n));
    m_matrix.setFromTriplets(pattern.begin(), pattern.end());
    m_matrix.makeCompressed();

    // Where each entry lives in the value array, so that assembly writes in place.
    auto slot = [&](std::size_t r, std::size_t c) {
      return std::size_t(&m_matrix.coeffRef(Eigen::Index(r), Eigen::Index(c)) - m_matrix.valuePtr());
    };
    m_diagonal_slot.resize(3 * n);
    for(std::size_t i = 0; i < 3 * n; ++i) m_diagonal_slot[i] = slot(i, i);
    m_edge_slots.assign(topo.number_of_edges(), {});
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(!is_coupling(k)) continue;
      const std::size_t L = unknowns.unknown[topo.edge_left[k]], R = unknowns.unknown[topo.edge_right[k]];
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) {
          m_edge_slots[k][3 * a + b] = slot(3 * L + a, 3 * R + b);
          m_edge_slots[k][9 + 3 * a + b] = slot(3 * R + a, 3 * L + b);
        }
    }
  }

  /// Solves and projects; `frames` receives every face's frame.
  void solve(const Frame_problem& problem, std::vector<Matrix3>& frames)
  {
    const Frame_unknowns& unknowns = *m_unknowns;
    const Mesh_topology& topo = unknowns.topology();
    unknowns.set_anchor_frames(problem, frames);
    if(unknowns.size == 0) return;

    // Accumulated, not overwritten: two faces may share more than one edge.
    double* values = m_matrix.valuePtr();
    std::fill(values, values + m_matrix.nonZeros(), 0.);
    for(std::size_t u = 0; u < unknowns.size; ++u)
      for(int a = 0; a < 3; ++a)
        values[m_diagonal_slot[3 * u + a]] += double(topo.face_degree[unknowns.face_of_unknown[u]]) + problem.soft_weight;
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(!is_coupling(k)) continue;
      const Matrix3& q = (*problem.Q)[k];
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) {
          values[m_edge_slots[k][3 * a + b]] -= q(b, a);     // block (L,R) = -Q^T
          values[m_edge_slots[k][9 + 3 * a + b]] -= q(a, b); // block (R,L) = -Q
        }
    }
    unknowns.assemble_rhs<ConcurrencyTag>(problem, frames, m_rhs);
    if(!m_solver.factor(m_matrix) || !m_solver.solve(m_rhs, m_solution)) throw solver_error("frame system");
    unknowns.project<ConcurrencyTag>(m_solution, frames);
  }

private:
  bool is_coupling(std::size_t k) const
  {
    const Mesh_topology& topo = m_unknowns->topology();
    return !topo.is_border_edge(k) && m_unknowns->unknown[topo.edge_left[k]] != NONE &&
           m_unknowns->unknown[topo.edge_right[k]] != NONE;
  }

  const Frame_unknowns* m_unknowns = nullptr;
  Sparse_matrix m_matrix; // kept alive: some traits keep a pointer to it
  std::vector<std::size_t> m_diagonal_slot;
  std::vector<std::array<std::size_t, 18>> m_edge_slots;
  Dense_matrix m_rhs, m_solution;
  Sparse_solver<SolverTraits> m_solver;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_DIRECT_FRAME_SOLVER_H
