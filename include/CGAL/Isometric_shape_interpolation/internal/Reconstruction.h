// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H

// From coordinates and their local triangles to a shape: the relative rotations, the frame
// solve, the vertex solve, and the optional linear refinement (manual sections
// isi_frame_solve, isi_vertex_solve and isi_refinement). Placement and polish are left to the caller.

#include <CGAL/Isometric_shape_interpolation/Report.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Direct_frame_solver.h>
#include <CGAL/Isometric_shape_interpolation/internal/Frame_unknowns.h>
#include <CGAL/Isometric_shape_interpolation/internal/Gauge_preconditioned_frame_solver.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_system.h>

#include <memory>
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
      m_cg.tolerance = options.frame_solver_tolerance;
      m_cg.set_up(m_frame_unknowns);
    }
    m_vertex_system.set_up(topo);
  }

  /// Rebuilds the shape of the coordinates x, whose faces are laid out in `triangles`, into P
  /// with the anchors fixed as given, then runs the refinement iterations of the options.
  /// Adds the frame solver's figures to `report`.
  void reconstruct(const Coordinate_arrays& x, const std::vector<Local_triangle>& triangles,
                   const std::vector<Matrix3>& anchor_frames, const std::vector<Vector3>& anchor_positions,
                   Positions& P, Report& report)
  {
    relative_rotations<ConcurrencyTag>(*m_topo, triangles, x, m_Q);
    Frame_problem problem;
    problem.Q = &m_Q;
    problem.anchor_frames = &anchor_frames;
    solve_frames(problem, report);
    m_vertex_system.solve(m_frames, triangles, anchor_positions, P);
    for(unsigned int it = 0; it < m_options.refinement_iterations; ++it) {
      current_frames(P, triangles);
      problem.soft_targets = &m_current_frames;
      problem.soft_weight = m_options.refinement_weight;
      solve_frames(problem, report);
      m_vertex_system.solve(m_frames, triangles, anchor_positions, P);
    }
  }

private:
  void set_up_direct()
  {
    m_direct.reset(new Direct_frame_solver<SolverTraits, ConcurrencyTag>());
    m_direct->set_up(m_frame_unknowns);
  }

  void solve_frames(const Frame_problem& problem, Report& report)
  {
    if(m_options.frame_solver == Frame_solver::CONJUGATE_GRADIENT) {
      const std::size_t iterations = m_cg.solve(problem, m_frames);
      if(iterations <= m_cg.maximum_iterations) {
        report.frame_solver_iterations += iterations;
        return;
      }
      // Not converged (a strongly non-integrable blend): the direct solve always answers.
      report.frame_solver_iterations += m_cg.maximum_iterations;
      report.used_direct_frame_solver_fallback = true;
      if(!m_direct) set_up_direct();
    }
    m_direct->solve(problem, m_frames);
  }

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
  Vertex_system<SolverTraits, ConcurrencyTag> m_vertex_system;
  // Per in-between work arrays, kept to avoid reallocations.
  std::vector<Matrix3> m_Q, m_frames, m_current_frames;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H
