// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_EDGE_VECTOR_POISSON_SOLVER_H
#define ISI_BENCHMARK_EDGE_VECTOR_POISSON_SOLVER_H

// Vertex positions from target edge vectors, the Poisson step of gradient-domain methods:
//   minimize sum_f sum_c |p_{c+1} - p_c - g_{f,c}|^2
// over the vertex positions, one vertex per connected component fixed at the origin (the
// energy only sees differences, so this removes exactly the translation null space).
//
// Its normal matrix is the graph Laplacian with edge weight = number of incident faces, the
// same matrix as the library's vertex system (METHOD.md section 5; internal/Vertex_system.h),
// with the same anchors and the same solver (Eigen SimplicialLDLT, the default solver traits,
// through the library's solver wrapper, so that both back-substitute with the same kernel).
// It is rebuilt here rather than borrowed because the benchmark needs to time the bare
// back-substitution, which the library keeps private.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Sparse_solver.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_system.h>

#include <CGAL/Eigen_solver_traits.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <stdexcept>
#include <vector>

namespace ISI_bench {

namespace ISI_internal = CGAL::Isometric_interpolation::internal;
using ISI_internal::Matrix3;
using ISI_internal::Positions;
using ISI_internal::Vector3;

class Edge_vector_poisson_solver
{
public:
  typedef ISI_internal::Sparse_matrix Sparse_matrix;
  typedef ISI_internal::Row_matrix Row_matrix;
  typedef ISI_internal::Sparse_solver<CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Sparse_matrix>>> Solver;

  /// Builds and factors the Laplacian of `topo` (which must outlive the object).
  void set_up(const ISI_internal::Mesh_topology& topo)
  {
    m_topo = &topo;
    // The same matrix as our vertex solve: both fit halfedge vectors in the least-squares sense.
    const std::size_t n = ISI_internal::number_free_vertices(topo, m_unknown);
    m_matrix = ISI_internal::vertex_laplacian(topo, m_unknown, n);
    if(n > 0 && !m_solver.factor(m_matrix)) throw std::runtime_error("Poisson baseline: factorization failed");
  }

  /// Number of unknown vertices (rows of the right-hand sides).
  Eigen::Index size() const { return m_matrix.rows(); }

  /// The three right-hand sides (x, y, z columns) of the target edge vectors g[3 f + c].
  void assemble(const std::vector<Vector3>& g, Row_matrix& B) const
  {
    const std::size_t NONE = ISI_internal::NONE;
    B.setZero(size(), 3);
    for(std::size_t f = 0; f < m_topo->number_of_faces(); ++f) {
      const auto& fv = m_topo->face_vertices[f];
      for(int c = 0; c < 3; ++c) {
        // Fixed vertices sit at the origin, so they add nothing to the right-hand side.
        const std::size_t i = m_unknown[fv[c]], j = m_unknown[fv[(c + 1) % 3]];
        if(j != NONE) B.row(Eigen::Index(j)) += g[3 * f + c].transpose();
        if(i != NONE) B.row(Eigen::Index(i)) -= g[3 * f + c].transpose();
      }
    }
  }

  /// One back-substitution with the factored Laplacian for all columns of B at once, in place.
  void back_substitute(Row_matrix& B)
  {
    if(!m_solver.solve_rows(B)) throw std::runtime_error("Poisson baseline: solve failed");
  }

  /// Positions of the vertices of the components (anchors at the origin); isolated vertices
  /// are left as they are in P.
  void solve(const std::vector<Vector3>& g, Positions& P)
  {
    P.conservativeResize(3, Eigen::Index(m_topo->number_of_vertices));
    assemble(g, m_rhs);
    if(size() > 0) back_substitute(m_rhs);
    for(std::size_t v : m_topo->component_anchor_vertex) P.col(v).setZero();
    for(std::size_t v = 0; v < m_topo->number_of_vertices; ++v)
      if(m_unknown[v] != ISI_internal::NONE) P.col(v) = m_rhs.row(Eigen::Index(m_unknown[v])).transpose();
  }

private:
  const ISI_internal::Mesh_topology* m_topo = nullptr;
  std::vector<std::size_t> m_unknown;
  Sparse_matrix m_matrix; // kept: the factorization refers to its pattern
  Solver m_solver;
  Row_matrix m_rhs; // right-hand sides, then the solution
};

} // namespace ISI_bench

#endif // ISI_BENCHMARK_EDGE_VECTOR_POISSON_SOLVER_H
