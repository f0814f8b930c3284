// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_NONLINEAR_POLISH_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_NONLINEAR_POLISH_H

// Optional nonlinear refinement of a reconstructed shape towards its target coordinates:
// Levenberg-Marquardt (damped Gauss-Newton) on the scale-invariant energy of Froehlich and
// Botsch (2011)
//   E(x) = sum_e ((l_e(x) - l*_e) / l*_e)^2 + mu sum_{interior e} (theta_e(x) - theta*_e)^2 l*_e^2 / A_e
// with A_e a third of the area of the two faces of e in the target metric. Started from the
// linear in-between it is already close to the answer, so a few iterations suffice.
// The anchor vertices are fixed (translations); the damping removes the rotational gauge.

#include <CGAL/Isometric_shape_interpolation/Report.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Fill_adaptive_solver.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>

#include <algorithm>
#include <array>
#include <limits>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// Gradient of the signed dihedral angle theta (Coordinates.h convention) of the hinge with
/// edge i -> j, opposite vertex a in the left face (i, j, a) and b in the right face (j, i, b).
/// Returns false on a degenerate hinge (zero-area face).
inline bool dihedral_gradient(const Vector3& pi, const Vector3& pj, const Vector3& pa, const Vector3& pb,
                              std::array<Vector3, 4>& grad)
{
  const Vector3 e = pj - pi;
  const double e2 = e.squaredNorm();
  const Vector3 nL = e.cross(pa - pi);  // |nL| = 2 area(L)
  const Vector3 nR = (pb - pi).cross(e); // normal of (j, i, b), |nR| = 2 area(R)
  const double aL = nL.squaredNorm(), aR = nR.squaredNorm();
  if(!(aL > 0.) || !(aR > 0.) || !(e2 > 0.)) return false;
  const double le = std::sqrt(e2);
  // Moving an opposite vertex along its face normal by its height turns the face by one radian.
  const Vector3 ga = le / aL * nL;
  const Vector3 gb = le / aR * nR;
  const double sa = (pa - pi).dot(e) / e2, sb = (pb - pi).dot(e) / e2;
  grad[0] = -(1. - sa) * ga - (1. - sb) * gb; // i
  grad[1] = -sa * ga - sb * gb;               // j
  grad[2] = ga;
  grad[3] = gb;
  return true;
}

/// Signed dihedral angle of the hinge, by the formula of the coordinates (Coordinates.h).
inline double dihedral_angle(const Vector3& pi, const Vector3& pj, const Vector3& pa, const Vector3& pb)
{
  return dihedral_angle((pj - pi).normalized(), (pj - pi).cross(pa - pi).normalized(),
                        (pb - pi).cross(pj - pi).normalized());
}

template <typename SolverTraits>
class Nonlinear_polish
{
public:
  Nonlinear_polish() = default;
  Nonlinear_polish(const Nonlinear_polish&) = delete; // it points to the topology it was set up on
  Nonlinear_polish& operator=(const Nonlinear_polish&) = delete;

  void set_up(const Mesh_topology& topo)
  {
    m_topo = &topo;
    m_size = number_free_vertices(topo, m_unknown);
    m_hinges.resize(topo.number_of_edges());
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      Hinge& h = m_hinges[k];
      h.v = {topo.edge_vertices[k][0], topo.edge_vertices[k][1], NONE, NONE};
      h.v[2] = topo.face_vertices[topo.edge_left[k]][(topo.edge_left_corner[k] + 2) % 3];
      if(!topo.is_border_edge(k))
        h.v[3] = topo.face_vertices[topo.edge_right[k]][(topo.edge_right_corner[k] + 2) % 3];
    }
    build_pattern();
  }

  /// Polishes P towards the target coordinates x; `triangles` are x's local triangles (for the
  /// areas). Writes the polish's figures into `report`.
  void polish(const Coordinate_arrays& x, const std::vector<Local_triangle>& triangles, double bending_weight,
              unsigned int maximum_iterations, double tolerance, Positions& P, Report& report)
  {
    const Mesh_topology& topo = *m_topo;
    // Per-edge weights of the bending term: l*^2 / A_e, A_e a third of the two target areas.
    m_bending.assign(topo.number_of_edges(), 0.);
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      if(topo.is_border_edge(k)) continue;
      const Local_triangle& tl = triangles[topo.edge_left[k]];
      const Local_triangle& tr = triangles[topo.edge_right[k]];
      const double area = (0.5 * tl.l0 * tl.y + 0.5 * tr.l0 * tr.y) / 3.;
      // A flattened (clamped) target has no area: fall back to the squared length.
      const double l2 = x.lengths[k] * x.lengths[k];
      m_bending[k] = bending_weight * l2 / (area > 1e-12 * l2 ? area : l2);
    }

    report.polish_iterations = report.polish_factorizations = 0;
    report.polish_energies.clear();
    report.polish_solver_choice = m_solver.choice();
    double energy = evaluate(x, P, false);
    report.polish_initial_energy = report.polish_final_energy = energy;
    // Small at first: the polish starts near a minimum, where damping only slows the soft (low
    // curvature) bending modes down; far from it rejected steps raise it quickly. Measured on
    // the finger: 1e-4 needs 7 iterations to the minimum, 1e-6 three.
    double damping = 1e-6;
    // Residuals of 1e-10 per edge are rounding noise of the reconstruction: nothing to polish
    // (the relative decrease would never fall below the tolerance there).
    const double negligible_energy = 1e-20 * double(topo.number_of_edges());
    Positions trial;
    for(unsigned int it = 0; it < maximum_iterations && energy > negligible_energy; ++it) {
      evaluate(x, P, true); // J^T J into the fixed pattern, and J^T r
      save_diagonal();
      bool is_accepted = false;
      for(int attempt = 0; attempt < 12 && !is_accepted; ++attempt) {
        ++report.polish_factorizations;
        if(!solve_step(damping)) { damping *= 10.; continue; }
        // A step that raises the energy is shortened before the damping is raised: an energy
        // costs one pass over the edges, a damping attempt a factorization.
        double trial_energy = energy + 1.;
        double scale = 2.;
        for(int halving = 0; halving <= STEP_HALVINGS && !(trial_energy < energy); ++halving) {
          scale *= 0.5;
          trial = P;
          for(std::size_t v = 0; v < topo.number_of_vertices; ++v)
            if(m_unknown[v] != NONE) trial.col(v) -= scale * m_step.row(Eigen::Index(m_unknown[v])).transpose();
          trial_energy = trial.allFinite() ? evaluate(x, trial, false) : energy + 1.;
        }
        if(trial_energy < energy) {
          const double decrease = (energy - trial_energy) / energy;
          P.swap(trial);
          energy = trial_energy;
          report.polish_energies.push_back(energy);
          // A full step says the damping may fall; a shortened one that it should rise.
          damping = scale == 1. ? (std::max)(damping / 3., 1e-9) : damping * 2.;
          is_accepted = true;
          report.polish_iterations = it + 1;
          if(decrease < tolerance) it = maximum_iterations; // converged
        } else {
          damping *= 4.;
        }
      }
      if(!is_accepted) break; // no descent step left: at a (local) minimum
    }
    report.polish_final_energy = energy;
  }

  /// The energy of P; if `assemble`, also J^T J (into the values of the fixed pattern) and J^T r.
  double evaluate(const Coordinate_arrays& x, const Positions& P, bool assemble)
  {
    const Mesh_topology& topo = *m_topo;
    if(assemble) {
      std::fill(m_matrix.valuePtr(), m_matrix.valuePtr() + m_matrix.nonZeros(), 0.);
      m_jtr.setZero(Eigen::Index(m_size), 3);
    }
    double energy = 0.;
    std::array<Vector3, 4> grad;
    for(std::size_t k = 0; k < topo.number_of_edges(); ++k) {
      const Hinge& h = m_hinges[k];
      const Vector3 e = P.col(h.v[1]) - P.col(h.v[0]);
      const double l = e.norm();
      const double r = (l - x.lengths[k]) / x.lengths[k];
      energy += r * r;
      // Degenerate elements still add (zero) blocks: the pattern, hence the analysis, never changes.
      if(assemble) {
        const Vector3 g = l > 0. ? Vector3(e / (l * x.lengths[k])) : Vector3::Zero();
        grad[0] = -g;
        grad[1] = g;
        add_residual(r, grad, 2, k);
      }
      if(topo.is_border_edge(k)) continue;
      const Vector3 &pi = P.col(h.v[0]), &pj = P.col(h.v[1]), &pa = P.col(h.v[2]), &pb = P.col(h.v[3]);
      const double s = std::sqrt(m_bending[k]);
      const double theta = dihedral_angle(pi, pj, pa, pb);
      const double rt = s * wrap_angle(theta - x.dihedral_angles[k]);
      if(!std::isfinite(rt)) return std::numeric_limits<double>::infinity();
      energy += rt * rt;
      if(assemble) {
        if(!dihedral_gradient(pi, pj, pa, pb, grad)) grad.fill(Vector3::Zero());
        for(Vector3& g : grad) g *= s;
        add_residual(rt, grad, 4, k);
      }
    }
    return energy;
  }

private:
  static constexpr int STEP_HALVINGS = 3;

  struct Hinge
  {
    std::array<std::size_t, 4> v; // i, j, a (left opposite), b (right opposite or NONE)
  };

  /// The pattern of J^T J: a 3x3 block for every pair of unknown vertices of a hinge. Built
  /// and analysed once; per block the position of its first row in its first column, which
  /// is the same in the block's three columns (they have the same rows).
  void build_pattern()
  {
    const Eigen::Index n = Eigen::Index(3 * m_size);
    std::vector<Eigen::Triplet<double>> entries;
    auto for_each_block = [&](auto&& visit) {
      for(std::size_t k = 0; k < m_hinges.size(); ++k) {
        const int count = m_topo->is_border_edge(k) ? 2 : 4;
        for(int p = 0; p < count; ++p)
          for(int q = 0; q < count; ++q) {
            const std::size_t up = m_unknown[m_hinges[k].v[p]], uq = m_unknown[m_hinges[k].v[q]];
            if(up != NONE && uq != NONE) visit(k, 4 * p + q, up, uq);
          }
      }
    };
    for_each_block([&](std::size_t, int, std::size_t up, std::size_t uq) {
      for(int a = 0; a < 3; ++a)
        for(int b = 0; b < 3; ++b) entries.emplace_back(int(3 * up + a), int(3 * uq + b), 0.);
    });
    m_matrix.resize(n, n);
    m_matrix.setFromTriplets(entries.begin(), entries.end());
    m_matrix.makeCompressed();
    m_block_slot.assign(16 * m_hinges.size(), -1);
    for_each_block([&](std::size_t k, int pq, std::size_t up, std::size_t uq) {
      const int column = int(3 * uq);
      const int* begin = m_matrix.innerIndexPtr() + m_matrix.outerIndexPtr()[column];
      const int* end = m_matrix.innerIndexPtr() + m_matrix.outerIndexPtr()[column + 1];
      m_block_slot[16 * k + pq] = int(std::lower_bound(begin, end, int(3 * up)) - begin);
    });
    m_diagonal_slot.resize(std::size_t(n));
    m_diagonal.resize(std::size_t(n));
    m_damping_scale.resize(m_size);
    for(Eigen::Index i = 0; i < n; ++i) // present: every unknown vertex has an edge
      m_diagonal_slot[std::size_t(i)] = std::size_t(&m_matrix.coeffRef(i, i) - m_matrix.valuePtr());
    if(n > 0) m_solver.analyze(m_matrix);
  }

  void add_residual(double r, const std::array<Vector3, 4>& grad, int count, std::size_t k)
  {
    const Hinge& h = m_hinges[k];
    const int* outer = m_matrix.outerIndexPtr();
    double* value = m_matrix.valuePtr();
    for(int p = 0; p < count; ++p) {
      const std::size_t up = m_unknown[h.v[p]];
      if(up == NONE) continue;
      m_jtr.row(Eigen::Index(up)) += r * grad[p].transpose();
      for(int q = 0; q < count; ++q) {
        const std::size_t uq = m_unknown[h.v[q]];
        if(uq == NONE) continue;
        const int slot = m_block_slot[16 * k + 4 * p + q];
        for(int b = 0; b < 3; ++b) {
          double* column = value + outer[3 * uq + b] + slot;
          for(int a = 0; a < 3; ++a) column[a] += grad[p][a] * grad[q][b];
        }
      }
    }
  }

  /// The undamped diagonal of J^T J, once per iteration, and the damping scale of each vertex
  /// (the mean of its three diagonal entries); the damping attempts only change the diagonal.
  void save_diagonal()
  {
    for(std::size_t i = 0; i < m_diagonal.size(); ++i) m_diagonal[i] = m_matrix.valuePtr()[m_diagonal_slot[i]];
    for(std::size_t u = 0; u < m_size; ++u)
      m_damping_scale[u] = (std::max)((m_diagonal[3 * u] + m_diagonal[3 * u + 1] + m_diagonal[3 * u + 2]) / 3., 1e-12);
  }

  /// Solves (J^T J + damping S) step = J^T r into m_step (one row per unknown vertex), S the
  /// damping scales as a diagonal. Marquardt's diag(J^T J) would depend on how the shape is
  /// oriented (an edge along x puts nothing on the y and z entries of its vertices), so the
  /// same in-between, rotated, would be polished differently: on plate121 rolledA -> rolledB
  /// the rotational gauge went undamped and the polish stopped at E = 2.24 instead of 0.018.
  /// The mean of a vertex's three entries is the trace of its block / 3: rotation invariant.
  bool solve_step(double damping)
  {
    const Eigen::Index n = Eigen::Index(3 * m_size);
    for(std::size_t i = 0; i < m_diagonal.size(); ++i)
      m_matrix.valuePtr()[m_diagonal_slot[i]] = m_diagonal[i] + damping * m_damping_scale[i / 3];
    Dense_matrix rhs(n, 1), solution;
    for(std::size_t u = 0; u < m_size; ++u)
      for(int a = 0; a < 3; ++a) rhs(Eigen::Index(3 * u + a), 0) = m_jtr(Eigen::Index(u), a);
    if(!m_solver.factor(m_matrix) || !m_solver.solve(rhs, solution)) return false;
    m_step.resize(Eigen::Index(m_size), 3);
    for(std::size_t u = 0; u < m_size; ++u)
      for(int a = 0; a < 3; ++a) m_step(Eigen::Index(u), a) = solution(Eigen::Index(3 * u + a), 0);
    return m_step.allFinite();
  }

  const Mesh_topology* m_topo = nullptr;
  std::vector<std::size_t> m_unknown;
  std::size_t m_size = 0;
  std::vector<Hinge> m_hinges;
  std::vector<double> m_bending;
  Dense_matrix m_jtr, m_step;
  Sparse_matrix m_matrix;       // J^T J, pattern fixed at set-up
  std::vector<int> m_block_slot; // per hinge, 4 p + q: see build_pattern()
  std::vector<std::size_t> m_diagonal_slot;
  std::vector<double> m_diagonal;
  std::vector<double> m_damping_scale; // per unknown vertex: see save_diagonal()
  Fill_adaptive_solver<SolverTraits> m_solver;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_NONLINEAR_POLISH_H
