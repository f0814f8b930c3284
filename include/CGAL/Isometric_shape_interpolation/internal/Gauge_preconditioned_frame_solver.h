// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_GAUGE_PRECONDITIONED_FRAME_SOLVER_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_GAUGE_PRECONDITIONED_FRAME_SOLVER_H

// The frame system solved by conjugate gradients with a constant factorization
// (manual section isi_frame_solve). Frames G_f propagated along a spanning tree of the dual graph satisfy
// G_R^T G_L = Q_k on tree edges; were Q integrable on every edge, M would equal
// G^T (L_dual (x) I_3) G with L_dual the scalar Laplacian of the dual graph, which does not
// depend on the in-between. P^-1 = G^T (L_dual^-1 (x) I_3) G is therefore a preconditioner
// that costs one solve with a matrix factored once (nine right-hand sides), and M itself is
// never assembled: its product is applied edge by edge.

#include <CGAL/Isometric_shape_interpolation/internal/Frame_unknowns.h>

#include <cmath>
#include <algorithm>
#include <deque>
#include <limits>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename SolverTraits, typename ConcurrencyTag>
class Gauge_preconditioned_frame_solver
{
public:
  /// Relative residual (against the initial residual) at which the iterations stop.
  double tolerance = 1e-10; // set from the options
  std::size_t maximum_iterations = 1000;

  /// The relative residual of the gauge frames (the initial guess, see `solve()`) above which
  /// the conjugate gradients are not started: above 1 the frames propagated along the tree are
  /// a worse guess than none, and the preconditioner, built in their gauge, is a poor
  /// approximation. Measured on the benchmark cases from 80 to 100k faces: at most 0.66 where
  /// they converged in at most 19 iterations, 1.4 to 28 where they needed 34 to 840.
  static constexpr double DEFAULT_DEFECT_LIMIT = 1.;

  /// A lower bound of the iterations needed at a given gauge defect: the lower envelope of the
  /// benchmark cases from 80 to 100k faces (3 iterations at 7e-4, 6 at 0.02, 8 at 0.05, 11 at
  /// 0.15, 15 at 0.5: about three more per decade). Below 1 it decides alone only where the
  /// budget is smaller, on meshes of a few hundred faces.
  static double minimum_iterations(double gauge_defect)
  {
    return gauge_defect > 0. ? (std::max)(0., 8. + 3. * std::log10(10. * gauge_defect)) : 0.;
  }

  enum Status {
    CONVERGED,
    NOT_CONVERGED,
    PREDICTED_SLOWER, // given up: their rate predicted more iterations than the budget
    BUDGET_SPENT,     // given up: as many iterations as the budget, not converged
    TOO_FAR           // not started: the gauge defect is above the limit, or predicts more than the budget
  };
  struct Result
  {
    Status status = CONVERGED;
    std::size_t iterations = 0;
    double predicted_remaining_iterations = 0.; // when PREDICTED_SLOWER
    double gauge_defect = 0.; // relative residual of the gauge frames, |b - M G| / |b|
  };

  /// The number of iterations that, with the constant work of a solve by conjugate gradients
  /// (gauge, right-hand side, initial residual, first preconditioner: about one iteration and a
  /// half), cost as much as one direct solve of the frame system (assembly, numerical
  /// factorization of M, a solve with three right-hand sides, projection). Estimated from
  /// operation counts of the factor of the dual Laplacian, never from timings, so that the
  /// choice it drives is reproducible. M has the dual Laplacian's pattern with 3 x 3 blocks:
  /// its factorization has about 27 times the multiply-adds. The constants were fitted to the
  /// measured ratio of the two costs on this package's benchmark cases from 80 to 100k faces
  /// (manual section isi_frame_solve), where it is 4 to 270: the per-face terms (assembly and
  /// projection in the direct solve, the 3 x 3 block products of an iteration) dominate on
  /// small meshes, the factorization on large ones. Without the factor's statistics (solver
  /// traits other than Eigen's SimplicialLDLT) the estimate assumes the growth of the factor of
  /// a surface mesh's graph.
  double direct_solve_in_iterations() const
  {
    const double n = double(m_unknowns->size);
    if(n == 0.) return 0.; // nothing to solve: every face is an anchor
    double nonzeros = 0., factor_flops = 0.;
    if(!m_dual_solver.factor_statistics(nonzeros, factor_flops)) {
      nonzeros = 12. * n * std::log2(n + 2.);
      factor_flops = 4. * n * std::sqrt(n);
    }
    const double solve = 4. * nonzeros + 2. * n;     // operations of one right-hand side
    const double iteration = 9. * solve + 1200. * n; // preconditioner, product with M, updates
    const double direct = 100. * factor_flops + 27. * solve + 8000. * n;
    return direct / iteration;
  }

  void set_up(const Frame_unknowns& unknowns)
  {
    m_unknowns = &unknowns;
    const Mesh_topology& topo = unknowns.topology();
    const std::size_t n = unknowns.size;

    // Neighbours of every unknown face through its interior edges (anchors included, they
    // only enter the right-hand side).
    m_neighbors.assign(n, {});
    for(std::size_t u = 0; u < n; ++u) {
      const std::size_t f = unknowns.face_of_unknown[u];
      for(int c = 0; c < 3; ++c) {
        const std::size_t k = topo.face_edges[f][c];
        if(topo.is_border_edge(k)) continue;
        bool is_left;
        const std::size_t g = unknowns.neighbor(f, k, is_left);
        m_neighbors[u].push_back({unknowns.unknown[g], k, is_left});
      }
    }

    // Breadth-first spanning tree of the dual graph from each component's anchor.
    m_tree_order.clear();
    m_tree_parent_edge.assign(topo.number_of_faces(), NONE);
    std::vector<bool> is_reached(topo.number_of_faces(), false);
    std::deque<std::size_t> queue;
    for(std::size_t a : topo.component_anchor_face) { is_reached[a] = true; queue.push_back(a); }
    while(!queue.empty()) {
      const std::size_t f = queue.front();
      queue.pop_front();
      for(int c = 0; c < 3; ++c) {
        const std::size_t k = topo.face_edges[f][c];
        if(topo.is_border_edge(k)) continue;
        bool is_left;
        const std::size_t g = unknowns.neighbor(f, k, is_left);
        if(is_reached[g]) continue;
        is_reached[g] = true;
        m_tree_parent_edge[g] = k;
        m_tree_order.push_back(g);
        queue.push_back(g);
      }
    }

    m_dual_laplacian = dual_laplacian(0.);
    if(n > 0 && !m_dual_solver.factor(m_dual_laplacian)) throw solver_error("dual Laplacian");
    m_soft_weight = 0.;
  }

  /// Solves and projects; `frames` receives every face's frame unless the status is not
  /// CONVERGED. A finite `iteration_budget` means that the caller has a cheaper way to the
  /// answer than that many iterations (manual section isi_frame_solve): the iterations stop
  /// (PREDICTED_SLOWER) as soon as the observed rate of convergence predicts that more than that
  /// many remain, and (BUDGET_SPENT) once that many were made. Without a soft target, the
  /// relative residual of the gauge frames (the initial guess) measures how far the blended
  /// rotations are from those of a shape; above `defect_limit`, or where even the lower bound
  /// of the iterations it implies (`minimum_iterations()`) exceeds the budget, no iteration is
  /// made (TOO_FAR).
  Result solve(const Frame_problem& problem, std::vector<Matrix3>& frames,
               double iteration_budget = std::numeric_limits<double>::infinity(),
               double defect_limit = std::numeric_limits<double>::infinity())
  {
    Result result;
    const Frame_unknowns& unknowns = *m_unknowns;
    unknowns.set_anchor_frames(problem, frames);
    if(unknowns.size == 0) return result;
    Sparse_solver<SolverTraits>& preconditioner = preconditioner_for(problem.soft_weight);
    const double r0 = start_from_gauge_frames(problem, frames, result);
    // Decided before the first preconditioner: it costs as much as half an iteration. The
    // limit is not applied with soft targets, whose right-hand side is not the anchors' alone.
    if(problem.soft_weight == 0. && (result.gauge_defect > defect_limit ||
                                     minimum_iterations(result.gauge_defect) > iteration_budget)) {
      result.status = TOO_FAR;
      return result;
    }
    if(r0 > 0.) {
      result.status = iterate(problem, preconditioner, r0, iteration_budget, result);
      if(result.status != CONVERGED) return result;
    }
    unknowns.project<ConcurrencyTag>(m_x, frames);
    return result;
  }

private:
  /// The preconditioner of the frame matrix with the soft tie of weight `soft_weight`: the
  /// refinement adds w I to M, hence to the preconditioner, one more constant factorization.
  Sparse_solver<SolverTraits>& preconditioner_for(double soft_weight)
  {
    if(soft_weight == 0.) return m_dual_solver;
    if(soft_weight != m_soft_weight) {
      m_soft_weight = 0.; // none is factored until this factorization succeeds
      m_soft_laplacian = dual_laplacian(soft_weight);
      if(!m_soft_solver.factor(m_soft_laplacian)) throw solver_error("dual Laplacian");
      m_soft_weight = soft_weight;
    }
    return m_soft_solver;
  }

  /// Sets the initial guess, the propagated frames themselves (exact when the blended
  /// rotations are integrable), and its residual; records the gauge defect, the residual
  /// relative to the right-hand side. The right-hand side comes from the anchors' frames only
  /// (soft targets excepted): |b| is the coupling of the anchors, a few rotations' worth.
  /// Returns the initial residual's norm.
  double start_from_gauge_frames(const Frame_problem& problem, std::vector<Matrix3>& frames, Result& result)
  {
    const std::size_t n = m_unknowns->size;
    propagate_gauge(problem, frames);
    m_unknowns->assemble_rhs<ConcurrencyTag>(problem, frames, m_b);
    m_x.resize(Eigen::Index(3 * n), 3);
    parallel_for<ConcurrencyTag>(n, [&](std::size_t u) {
      m_x.block<3, 3>(Eigen::Index(3 * u), 0) = m_gauge[u].transpose();
    });
    apply_matrix(problem, m_x, m_ax);
    m_r = m_b - m_ax;
    const double r0 = m_r.norm();
    const double b_norm = m_b.norm();
    result.gauge_defect = b_norm > 0. ? r0 / b_norm : 0.;
    return r0;
  }

  /// Preconditioned conjugate gradients from the initial guess of residual norm r0, counting
  /// into `result.iterations`; gives up when the budget or the observed rate says a direct
  /// solve is cheaper (see solve()).
  Status iterate(const Frame_problem& problem, Sparse_solver<SolverTraits>& preconditioner, double r0,
                 double iteration_budget, Result& result)
  {
    const double stop = tolerance * (std::max)(r0, 1e-300);
    std::size_t& iterations = result.iterations;
    apply_preconditioner(preconditioner, m_r, m_z);
    m_p = m_z;
    double rz = dot(m_r, m_z);
    m_residuals.assign(1, r0);
    // Judged again late enough that erratic early residuals do not mislead (the second and
    // third iterations predict up to four times the iterations needed), early enough that the
    // iterations given up cost little against the budget (a seventh of it at most, from 4 to 8).
    const std::size_t first_checkpoint =
      std::size_t(std::clamp(iteration_budget / 7., double(MIN_CHECKPOINT), double(MAX_CHECKPOINT)));
    while(iterations < maximum_iterations) {
      ++iterations;
      apply_matrix(problem, m_p, m_ax);
      const double alpha = rz / dot(m_p, m_ax);
      m_x += alpha * m_p;
      m_r -= alpha * m_ax;
      const double r = m_r.norm();
      m_residuals.push_back(r);
      if(r <= stop) return m_x.allFinite() ? CONVERGED : NOT_CONVERGED;
      // Not converged after what a direct solve costs: the loss is bounded by that cost.
      if(double(iterations) >= iteration_budget) return BUDGET_SPENT;
      // The first iteration's rate is judged too: it overestimates the later rates (the first
      // step removes the bulk of the initial residual), so a finite prediction above the
      // budget there is one the later iterations would confirm, at a higher price.
      const bool is_first = iterations == 1;
      if(is_first || (iterations >= first_checkpoint && (iterations - first_checkpoint) % CHECKPOINT_STEP == 0)) {
        const double remaining = predicted_remaining_iterations(stop);
        if(remaining > iteration_budget && (!is_first || std::isfinite(remaining))) {
          result.predicted_remaining_iterations = remaining;
          return PREDICTED_SLOWER;
        }
      }
      apply_preconditioner(preconditioner, m_r, m_z);
      const double rz_next = dot(m_r, m_z);
      m_p = m_z + (rz_next / rz) * m_p;
      rz = rz_next;
    }
    return NOT_CONVERGED;
  }

  // The rate of convergence is judged on the second half of the iterations so far, every
  // second iteration from a first checkpoint between these two.
  static constexpr std::size_t MIN_CHECKPOINT = 4, MAX_CHECKPOINT = 8, CHECKPOINT_STEP = 2;

  /// Iterations still needed to bring the residual to `stop` at the rate of the second half
  /// of the iterations so far (infinite if the residual did not decrease there).
  double predicted_remaining_iterations(double stop) const
  {
    const std::size_t k = m_residuals.size() - 1, half = k / 2;
    const double now = m_residuals[k], before = m_residuals[half];
    if(!(now < before) || !(now > 0.)) return std::numeric_limits<double>::infinity();
    const double log_rate = std::log(now / before) / double(k - half);
    return std::log(stop / now) / log_rate;
  }

  struct Neighbor
  {
    std::size_t unknown; // NONE for an anchor
    std::size_t edge;
    bool is_left;        // whether the face is the left face of the edge
  };

  static double dot(const Dense_matrix& a, const Dense_matrix& b) { return a.cwiseProduct(b).sum(); }

  /// L_dual + w I on the unknown faces; edges to anchors only add to the diagonal.
  Sparse_matrix dual_laplacian(double w) const
  {
    const Frame_unknowns& unknowns = *m_unknowns;
    const Mesh_topology& topo = unknowns.topology();
    std::vector<Eigen::Triplet<double>> entries;
    for(std::size_t u = 0; u < unknowns.size; ++u) {
      entries.emplace_back(int(u), int(u), double(topo.face_degree[unknowns.face_of_unknown[u]]) + w);
      for(const Neighbor& nb : m_neighbors[u])
        if(nb.unknown != NONE) entries.emplace_back(int(u), int(nb.unknown), -1.);
    }
    Sparse_matrix L(Eigen::Index(unknowns.size), Eigen::Index(unknowns.size));
    L.setFromTriplets(entries.begin(), entries.end());
    L.makeCompressed();
    return L;
  }

  /// G along the spanning tree: G_L = G_R Q_k, G_R = G_L Q_k^T.
  void propagate_gauge(const Frame_problem& problem, const std::vector<Matrix3>& frames)
  {
    const Frame_unknowns& unknowns = *m_unknowns;
    const Mesh_topology& topo = unknowns.topology();
    m_face_gauge.resize(topo.number_of_faces());
    for(std::size_t a : topo.component_anchor_face) m_face_gauge[a] = frames[a];
    for(std::size_t f : m_tree_order) {
      const std::size_t k = m_tree_parent_edge[f];
      bool is_left;
      const std::size_t parent = unknowns.neighbor(f, k, is_left);
      const Matrix3& q = (*problem.Q)[k];
      m_face_gauge[f] = is_left ? Matrix3(m_face_gauge[parent] * q) : Matrix3(m_face_gauge[parent] * q.transpose());
    }
    m_gauge.resize(unknowns.size);
    for(std::size_t u = 0; u < unknowns.size; ++u) m_gauge[u] = m_face_gauge[unknowns.face_of_unknown[u]];
  }

  /// Y = M X, edge by edge, without assembling M.
  void apply_matrix(const Frame_problem& problem, const Dense_matrix& X, Dense_matrix& Y) const
  {
    const Frame_unknowns& unknowns = *m_unknowns;
    const Mesh_topology& topo = unknowns.topology();
    Y.resize(X.rows(), 3);
    parallel_for<ConcurrencyTag>(unknowns.size, [&](std::size_t u) {
      const double diagonal = double(topo.face_degree[unknowns.face_of_unknown[u]]) + problem.soft_weight;
      Matrix3 y = diagonal * X.block<3, 3>(Eigen::Index(3 * u), 0);
      for(const Neighbor& nb : m_neighbors[u]) {
        if(nb.unknown == NONE) continue;
        const Matrix3& q = (*problem.Q)[nb.edge];
        const auto x = X.block<3, 3>(Eigen::Index(3 * nb.unknown), 0);
        if(nb.is_left) y.noalias() -= q.transpose() * x; // block (L,R) = -Q^T
        else y.noalias() -= q * x;                       // block (R,L) = -Q
      }
      Y.block<3, 3>(Eigen::Index(3 * u), 0) = y;
    });
  }

  /// Z = G^T (L^-1 (x) I_3) G R: one solve with nine right-hand sides, stored row by row so
  /// that the nine values of a face are contiguous (one pass over the factor for all nine).
  void apply_preconditioner(Sparse_solver<SolverTraits>& solver, const Dense_matrix& R, Dense_matrix& Z)
  {
    const std::size_t n = m_unknowns->size;
    m_gauged.resize(Eigen::Index(n), 9);
    parallel_for<ConcurrencyTag>(n, [&](std::size_t u) {
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m_gauged.data() + 9 * u) =
        m_gauge[u] * R.block<3, 3>(Eigen::Index(3 * u), 0);
    });
    if(!solver.solve_rows(m_gauged)) throw solver_error("dual Laplacian");
    Z.resize(R.rows(), 3);
    parallel_for<ConcurrencyTag>(n, [&](std::size_t u) {
      Z.block<3, 3>(Eigen::Index(3 * u), 0) =
        m_gauge[u].transpose() * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m_gauged.data() + 9 * u);
    });
  }

  const Frame_unknowns* m_unknowns = nullptr;
  std::vector<std::vector<Neighbor>> m_neighbors;
  std::vector<std::size_t> m_tree_order;       // non-anchor faces reached by the BFS, in order
  std::vector<std::size_t> m_tree_parent_edge; // per face: edge to its tree parent
  Sparse_matrix m_dual_laplacian, m_soft_laplacian; // kept alive: some traits keep a pointer
  Sparse_solver<SolverTraits> m_dual_solver, m_soft_solver;
  double m_soft_weight = 0.;
  // Per in-between work arrays.
  std::vector<Matrix3> m_face_gauge, m_gauge;
  Dense_matrix m_b, m_x, m_r, m_z, m_p, m_ax;
  std::vector<double> m_residuals; // per iteration, the first the initial residual
  Row_matrix m_gauged;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_GAUGE_PRECONDITIONED_FRAME_SOLVER_H
