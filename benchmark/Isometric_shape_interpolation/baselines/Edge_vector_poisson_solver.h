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
// Its normal matrix is the graph Laplacian with edge weight = number of incident faces: the
// matrix of the library's vertex solve too (manual section isi_vertex_solve), with the same
// kind of anchors. It is factored once with Eigen's SimplicialLDLT (the solver of the library's
// default solver traits) and every solve is Eigen's `solve()` with the three coordinates as
// three columns. The speed benchmark times that back-substitution alone as its floor.

#include "Mesh_arrays.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <stdexcept>
#include <vector>

namespace ISI_bench {

class Edge_vector_poisson_solver
{
public:
  typedef Eigen::SparseMatrix<double> Sparse_matrix;
  typedef Eigen::SimplicialLDLT<Sparse_matrix> Solver;

  /// Builds and factors the Laplacian of `mesh` (which must outlive the object).
  void set_up(const Mesh_arrays& mesh)
  {
    m_mesh = &mesh;
    m_unknown.assign(mesh.number_of_vertices, NO_INDEX);
    std::vector<bool> is_fixed(mesh.number_of_vertices, false);
    for(std::size_t v : mesh.component_anchor_vertex) is_fixed[v] = true;
    for(std::size_t v : mesh.isolated_vertices) is_fixed[v] = true;
    std::size_t n = 0;
    for(std::size_t v = 0; v < mesh.number_of_vertices; ++v)
      if(!is_fixed[v]) m_unknown[v] = n++;

    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(12 * mesh.number_of_faces());
    for(const auto& fv : mesh.face_vertices)
      for(int c = 0; c < 3; ++c) { // the halfedge from corner c to corner c + 1
        const std::size_t i = m_unknown[fv[c]], j = m_unknown[fv[(c + 1) % 3]];
        if(i != NO_INDEX) entries.emplace_back(int(i), int(i), 1.);
        if(j != NO_INDEX) entries.emplace_back(int(j), int(j), 1.);
        if(i != NO_INDEX && j != NO_INDEX) {
          entries.emplace_back(int(i), int(j), -1.);
          entries.emplace_back(int(j), int(i), -1.);
        }
      }
    m_matrix.resize(Eigen::Index(n), Eigen::Index(n));
    m_matrix.setFromTriplets(entries.begin(), entries.end());
    m_matrix.makeCompressed();
    if(n > 0) {
      m_solver.compute(m_matrix);
      if(m_solver.info() != Eigen::Success) throw std::runtime_error("Poisson baseline: factorization failed");
    }
  }

  /// Number of unknown vertices (rows of the right-hand sides).
  Eigen::Index size() const { return m_matrix.rows(); }

  /// The three right-hand sides (x, y, z columns) of the target edge vectors g[3 f + c].
  void assemble(const std::vector<Vector3>& g, Eigen::MatrixXd& B) const
  {
    B.setZero(size(), 3);
    for(std::size_t f = 0; f < m_mesh->number_of_faces(); ++f) {
      const auto& fv = m_mesh->face_vertices[f];
      for(int c = 0; c < 3; ++c) {
        // Fixed vertices sit at the origin, so they add nothing to the right-hand side.
        const std::size_t i = m_unknown[fv[c]], j = m_unknown[fv[(c + 1) % 3]];
        if(j != NO_INDEX) B.row(Eigen::Index(j)) += g[3 * f + c].transpose();
        if(i != NO_INDEX) B.row(Eigen::Index(i)) -= g[3 * f + c].transpose();
      }
    }
  }

  /// X = L^-1 B with the factored Laplacian: Eigen's back-substitution, one column after the other.
  void back_substitute(const Eigen::MatrixXd& B, Eigen::MatrixXd& X) const
  {
    X = m_solver.solve(B);
    if(m_solver.info() != Eigen::Success) throw std::runtime_error("Poisson baseline: solve failed");
  }

  /// Positions of the vertices of the components (anchors at the origin); isolated vertices
  /// are left as they are in P.
  void solve(const std::vector<Vector3>& g, Positions& P)
  {
    P.conservativeResize(3, Eigen::Index(m_mesh->number_of_vertices));
    assemble(g, m_rhs);
    if(size() > 0) back_substitute(m_rhs, m_solution);
    for(std::size_t v : m_mesh->component_anchor_vertex) P.col(Eigen::Index(v)).setZero();
    for(std::size_t v = 0; v < m_mesh->number_of_vertices; ++v)
      if(m_unknown[v] != NO_INDEX) P.col(Eigen::Index(v)) = m_solution.row(Eigen::Index(m_unknown[v])).transpose();
  }

private:
  const Mesh_arrays* m_mesh = nullptr;
  std::vector<std::size_t> m_unknown; // row of each vertex, NO_INDEX for the fixed ones
  Sparse_matrix m_matrix;
  Solver m_solver;
  Eigen::MatrixXd m_rhs, m_solution;
};

} // namespace ISI_bench

#endif // ISI_BENCHMARK_EDGE_VECTOR_POISSON_SOLVER_H
