// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H

// From coordinates and their local triangles to a shape: the relative rotations, the frame
// solve, the vertex solve, and the optional linear refinement (manual sections
// isi_frame_solve, isi_vertex_solve and isi_refinement). Placement and polish are left to the caller.

#include <CGAL/Isometric_shape_interpolation/Report.h>
#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Direct_frame_solver.h>
#include <CGAL/Isometric_shape_interpolation/internal/Frame_unknowns.h>
#include <CGAL/Isometric_shape_interpolation/internal/Gauge_preconditioned_frame_solver.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_system.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename SolverTraits, typename ConcurrencyTag>
class Reconstructor
{
public:
  /// The work that depends on connectivity only: factorizations, patterns, spanning trees.
  Reconstructor() = default;
  // The solvers point into this object: it must stay where it was set up.
  Reconstructor(const Reconstructor&) = delete;
  Reconstructor& operator=(const Reconstructor&) = delete;

  void set_up(const Mesh_topology& topo, const Options& options)
  {
    m_topo = &topo;
    m_options = options;
    m_frame_unknowns.set_up(topo);
    if(options.frame_solver == Frame_solver::DIRECT) {
      set_up_direct();
    } else {
      m_cg.set_up(m_frame_unknowns); // its tolerance is set per solve (Frame_solve_use)
      m_direct_in_iterations = m_cg.direct_solve_in_iterations();
    }
    m_vertex_system.set_up(topo);
  }

  /// What AUTOMATIC weighs when it chooses the frame solver (manual section isi_frame_solve).
  /// ONE_SOLVE: one in-between, whose time is what counts; conjugate gradients are given up as
  /// soon as a direct solve is predicted cheaper. BATCH: one of the many full solves a reduced
  /// model is built from, whose total counts: conjugate gradients are tried on every one, up to
  /// BATCH_BUDGET times what a direct solve costs, since the predictions made after a few
  /// iterations err towards the direct solve (measured on blends of two of sixteen key-frames
  /// of articulated motion, 19 200 faces: 43 of 120 sent to the direct solve, at 143 ms each,
  /// by a gauge defect of 1 to 1.6 or a predicted 47 to 108 more iterations, converged in 24 to
  /// 39 iterations, 61 to 92 ms, where a direct solve costs 46); a batch that needs no direct
  /// solve never holds its factorization. SNAPSHOT: one of a batch whose frames only enter a
  /// subspace truncated far above the solver's tolerance (the reduced solve's POD keeps modes
  /// down to 1e-8 of the energy, 1e-4 in amplitude): the conjugate gradients stop at a relative
  /// residual of SNAPSHOT_TOLERANCE unless the options ask for less (measured there: the same
  /// estimate and deviations to three digits, 13 % less time for sixteen key-frames).
  enum class Frame_solve_use { ONE_SOLVE, BATCH, SNAPSHOT };
  static constexpr double BATCH_BUDGET = 3., SNAPSHOT_TOLERANCE = 1e-6;

  /// Rebuilds the shape of the coordinates x, whose faces are laid out in `triangles`, into P
  /// with the anchors fixed as given, then runs the refinement iterations of the options.
  /// Adds the frame solver's figures to `report`.
  void reconstruct(const Coordinate_arrays& x, const std::vector<Local_triangle>& triangles,
                   const std::vector<Matrix3>& anchor_frames, const std::vector<Vector3>& anchor_positions,
                   Positions& P, Report& report, Frame_solve_use use = Frame_solve_use::ONE_SOLVE)
  {
    relative_rotations<ConcurrencyTag>(*m_topo, triangles, x, m_Q);
    Frame_problem problem;
    problem.Q = &m_Q;
    problem.anchor_frames = &anchor_frames;
    solve_frames(problem, report, use);
    m_vertex_system.solve(m_frames, triangles, anchor_positions, P);
    for(unsigned int it = 0; it < m_options.refinement_iterations; ++it) {
      current_frames(P, triangles);
      problem.soft_targets = &m_current_frames;
      problem.soft_weight = m_options.refinement_weight;
      solve_frames(problem, report, use);
      m_vertex_system.solve(m_frames, triangles, anchor_positions, P);
    }
  }

  /// Frees the direct frame solver where the conjugate gradients set it up for a frame system
  /// far from integrable (it is set up again when one needs it); kept where the options ask for it.
  void release_direct_frame_solver()
  {
    if(m_options.frame_solver != Frame_solver::DIRECT) m_direct.reset();
  }

  /// The frames of the last reconstruction, one per face.
  const std::vector<Matrix3>& frames() const { return m_frames; }
  /// The numbering of the frame unknowns, and the vertex system (for targets of one's own).
  const Frame_unknowns& frame_unknowns() const { return m_frame_unknowns; }
  Vertex_system<SolverTraits, ConcurrencyTag>& vertex_system() { return m_vertex_system; }

private:
  void set_up_direct()
  {
    m_direct.reset(new Direct_frame_solver<SolverTraits, ConcurrencyTag>());
    m_direct->set_up(m_frame_unknowns);
  }

  void solve_frames(const Frame_problem& problem, Report& report, Frame_solve_use use)
  {
    typedef Gauge_preconditioned_frame_solver<SolverTraits, ConcurrencyTag> Cg;
    const Frame_solver choice = m_options.frame_solver;
    const bool is_automatic = choice == Frame_solver::AUTOMATIC;
    std::string why; // built only on the path taken
    if(choice == Frame_solver::DIRECT) {
      why = "the direct solve, as the options ask";
    } else if(is_automatic && m_direct_in_iterations < SMALL_MESH_ITERATIONS) {
      why = "the direct solve: on this mesh it costs as much as the set-up of the conjugate gradients and " +
            rounded(m_direct_in_iterations) + " iterations, too few to converge";
    } else {
      const bool is_batch = use != Frame_solve_use::ONE_SOLVE;
      m_cg.tolerance = use == Frame_solve_use::SNAPSHOT ? (std::max)(m_options.frame_solver_tolerance, SNAPSHOT_TOLERANCE)
                                                        : m_options.frame_solver_tolerance;
      const double budget = is_automatic ? (is_batch ? BATCH_BUDGET : 1.) * m_direct_in_iterations
                                         : std::numeric_limits<double>::infinity();
      const double defect_limit =
        is_automatic && !is_batch ? Cg::DEFAULT_DEFECT_LIMIT : std::numeric_limits<double>::infinity();
      const typename Cg::Result result = m_cg.solve(problem, m_frames, budget, defect_limit);
      report.frame_solver_iterations += result.iterations;
      auto direct_cost = [&] {
        return "gauge defect " + scientific(result.gauge_defect) + ", a direct solve costs as much as " +
               rounded(m_direct_in_iterations);
      };
      switch(result.status) {
      case Cg::CONVERGED:
        report.frame_solver_used = Frame_solver::CONJUGATE_GRADIENT;
        report.frame_solver_choice = "conjugate gradients, converged in " + iterations(result.iterations) +
                                     (is_automatic ? " (" + direct_cost() + ")" : std::string());
        return;
      case Cg::TOO_FAR:
        if(result.gauge_defect > Cg::DEFAULT_DEFECT_LIMIT)
          why = "the direct solve: the gauge defect " + scientific(result.gauge_defect) + " is above " +
                scientific(Cg::DEFAULT_DEFECT_LIMIT) + ", where conjugate gradients need many iterations (" +
                rounded(m_direct_in_iterations) + " cost as much as a direct solve)";
        else
          why = "the direct solve: the gauge defect " + scientific(result.gauge_defect) + " means at least " +
                decimal(Cg::minimum_iterations(result.gauge_defect)) +
                " conjugate-gradient iterations, and a direct solve costs as much as " + decimal(m_direct_in_iterations);
        break;
      case Cg::PREDICTED_SLOWER:
        why = "the direct solve: after " + iterations(result.iterations, "conjugate-gradient ") +
              " their rate predicted " + rounded(result.predicted_remaining_iterations) +
              " more (" + direct_cost() + ")";
        break;
      case Cg::BUDGET_SPENT:
        why = "the direct solve: the conjugate gradients did not converge in " + iterations(result.iterations) +
              " (" + direct_cost() + ")";
        break;
      case Cg::NOT_CONVERGED:
        // Not converged (a strongly non-integrable blend): the direct solve always answers.
        report.used_direct_frame_solver_fallback = true;
        why = "the direct solve: the conjugate gradients did not converge in " + iterations(result.iterations);
        break;
      }
    }
    if(!m_direct) set_up_direct();
    m_direct->solve(problem, m_frames);
    report.frame_solver_used = Frame_solver::DIRECT;
    report.frame_solver_choice = why;
  }

  static std::string iterations(std::size_t k, const char* kind = "")
  {
    return std::to_string(k) + " " + kind + (k == 1 ? "iteration" : "iterations");
  }
  static std::string rounded(double x) { return std::to_string(std::isfinite(x) ? std::lround(x) : -1L); }
  static std::string formatted(const char* format, double x)
  {
    char s[32];
    std::snprintf(s, sizeof(s), format, x);
    return s;
  }
  static std::string scientific(double x) { return formatted("%.2g", x); }
  static std::string decimal(double x) { return formatted("%.1f", x); }

  /// The soft targets of the refinement: per face, the rotation that best maps the target
  /// local triangle onto the face of P (its edge vectors, plus the normal onto z so that the
  /// rotation is determined). Not the frame of the face of P: that lines the frame up with the
  /// first edge, which is the best fit only when P already has the target shape. A face that
  /// collapsed keeps its last solved frame.
  void current_frames(const Positions& P, const std::vector<Local_triangle>& triangles)
  {
    const Mesh_topology& topo = *m_topo;
    m_current_frames.resize(topo.number_of_faces());
    parallel_for<ConcurrencyTag>(topo.number_of_faces(), [&](std::size_t f) {
      const auto& fv = topo.face_vertices[f];
      Matrix3 H = Matrix3::Zero();
      for(int c = 0; c < 3; ++c)
        H += (P.col(fv[(c + 1) % 3]) - P.col(fv[c])) * triangles[f].d(c).transpose();
      const Vector3 n = (P.col(fv[1]) - P.col(fv[0])).cross(P.col(fv[2]) - P.col(fv[0]));
      const double n_norm = n.norm();
      if(!(n_norm > 0.) || !H.allFinite()) { m_current_frames[f] = m_frames[f]; return; }
      H += (H.norm() / n_norm) * n * Vector3::UnitZ().transpose();
      m_current_frames[f] = nearest_rotation(H);
    });
  }

  const Mesh_topology* m_topo = nullptr;
  Options m_options;
  Frame_unknowns m_frame_unknowns;
  Gauge_preconditioned_frame_solver<SolverTraits, ConcurrencyTag> m_cg;
  std::unique_ptr<Direct_frame_solver<SolverTraits, ConcurrencyTag>> m_direct; // set up when chosen or needed
  // What a direct frame solve costs in conjugate-gradient iterations (AUTOMATIC's budget).
  double m_direct_in_iterations = 0.;
  // Below this budget AUTOMATIC does not try conjugate gradients: their set-up and a single
  // iteration would cost more than the direct solve (only on meshes of a few dozen faces).
  static constexpr double SMALL_MESH_ITERATIONS = 1.5;
  Vertex_system<SolverTraits, ConcurrencyTag> m_vertex_system;
  // Per in-between work arrays, kept to avoid reallocations.
  std::vector<Matrix3> m_Q, m_frames, m_current_frames;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H
