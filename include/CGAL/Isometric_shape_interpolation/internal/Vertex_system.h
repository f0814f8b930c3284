// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VERTEX_SYSTEM_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VERTEX_SYSTEM_H

// Reconstruction stage 2 (manual section isi_vertex_solve): vertex positions minimizing
// sum_f sum_c |p_{c+1} - p_c - F_f d_c|^2 with one anchor vertex per component. The matrix is a
// graph Laplacian (edge weight = number of incident faces) that depends on connectivity only:
// it is factored once in set_up() and every in-between pays three back-substitutions.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Parallel.h>
#include <CGAL/Isometric_shape_interpolation/internal/Sparse_solver.h>

#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// The matrix of the vertex solve on the `n` vertices numbered by `unknown` (see
/// number_free_vertices()): the graph Laplacian with edge weight = number of incident faces.
/// It depends on connectivity only; any least-squares fit of halfedge vectors shares it.
inline Sparse_matrix vertex_laplacian(const Mesh_topology& topo, const std::vector<std::size_t>& unknown,
                                      std::size_t n)
{
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(12 * topo.number_of_faces());
  for(const auto& fv : topo.face_vertices)
    for(int c = 0; c < 3; ++c) {
      const std::size_t i = unknown[fv[c]], j = unknown[fv[(c + 1) % 3]];
      if(i != NONE) entries.emplace_back(int(i), int(i), 1.);
      if(j != NONE) entries.emplace_back(int(j), int(j), 1.);
      if(i != NONE && j != NONE) {
        entries.emplace_back(int(i), int(j), -1.);
        entries.emplace_back(int(j), int(i), -1.);
      }
    }
  Sparse_matrix L(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  L.setFromTriplets(entries.begin(), entries.end());
  L.makeCompressed();
  return L;
}

template <typename SolverTraits, typename ConcurrencyTag>
class Vertex_system
{
public:
  void set_up(const Mesh_topology& topo)
  {
    m_topo = &topo;
    const std::size_t n = number_free_vertices(topo, m_unknown);
    m_matrix = vertex_laplacian(topo, m_unknown, n);
    if(n > 0 && !m_solver.factor(m_matrix)) throw solver_error("vertex system");
  }

  /// Positions from the frames and local triangles; the anchor vertices are placed at
  /// `anchor_positions` (per component). Isolated vertices are left as they are in P.
  void solve(const std::vector<Matrix3>& frames, const std::vector<Local_triangle>& triangles,
             const std::vector<Vector3>& anchor_positions, Positions& P)
  {
    const Mesh_topology& topo = *m_topo;
    m_targets.resize(3 * topo.number_of_faces());
    parallel_for<ConcurrencyTag>(topo.number_of_faces(), [&](std::size_t f) {
      for(int c = 0; c < 3; ++c) m_targets[3 * f + c] = frames[f] * triangles[f].d(c); // target of p_j - p_i
    });
    solve_targets(m_targets, anchor_positions, P);
  }

  /// Positions from the targets of the halfedge vectors (`targets[3 f + c]`: the target of
  /// p_{c+1} - p_c in face f), the anchor vertices at `anchor_positions`.
  void solve_targets(const std::vector<Vector3>& targets, const std::vector<Vector3>& anchor_positions, Positions& P)
  {
    const Mesh_topology& topo = *m_topo;
    P.conservativeResize(3, Eigen::Index(topo.number_of_vertices));
    for(std::size_t c = 0; c < topo.number_of_components; ++c)
      P.col(topo.component_anchor_vertex[c]) = anchor_positions[c];
    const Eigen::Index n = m_matrix.rows();
    if(n == 0) return;
    // A sequential scatter of the targets (deterministic).
    m_rhs.setZero(n, 3);
    for(std::size_t f = 0; f < topo.number_of_faces(); ++f) {
      const auto& fv = topo.face_vertices[f];
      for(int c = 0; c < 3; ++c) {
        const std::size_t vi = fv[c], vj = fv[(c + 1) % 3];
        const Vector3& g = targets[3 * f + c];
        const std::size_t i = m_unknown[vi], j = m_unknown[vj];
        if(j != NONE) m_rhs.row(Eigen::Index(j)) += (i != NONE ? g : Vector3(g + P.col(vi))).transpose();
        if(i != NONE) m_rhs.row(Eigen::Index(i)) -= (j != NONE ? g : Vector3(g - P.col(vj))).transpose();
      }
    }
    if(!m_solver.solve_rows(m_rhs)) throw solver_error("vertex system");
    parallel_for<ConcurrencyTag>(topo.number_of_vertices, [&](std::size_t v) {
      if(m_unknown[v] != NONE) P.col(v) = m_rhs.row(Eigen::Index(m_unknown[v])).transpose();
    });
  }

private:
  const Mesh_topology* m_topo = nullptr;
  std::vector<std::size_t> m_unknown; // per vertex: its row, NONE for anchors and isolated vertices
  Sparse_matrix m_matrix;             // kept alive: some traits keep a pointer to it
  std::vector<Vector3> m_targets;
  Row_matrix m_rhs; // right-hand sides, then the solution
  Sparse_solver<SolverTraits> m_solver;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_VERTEX_SYSTEM_H
