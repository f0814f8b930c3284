// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H

// From coordinates to a shape: local triangles and relative rotations, the frame solve, the
// vertex solve, and the optional linear refinement (METHOD.md sections 4, 5 and 7).
// Placement is left to the caller.

#include <CGAL/Isometric_shape_interpolation/Isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Frame_system.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_system.h>

#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename SolverTraits>
class Reconstructor
{
public:
  /// The work that depends on connectivity only: the vertex factorization, the frame pattern.
  void set_up(const Mesh_topology& topo)
  {
    m_topo = &topo;
    m_frame_system.set_up(topo);
    m_vertex_system.set_up(topo);
  }

  /// Rebuilds the shape of the coordinates x into P with the anchors fixed as given, then runs
  /// `refinement_iterations` soft-tied re-solves. Returns the number of clamped faces.
  std::size_t reconstruct(const Isometry_invariant_coordinates& x, double min_length,
                          const std::vector<Matrix3>& anchor_frames, const std::vector<Vector3>& anchor_positions,
                          unsigned int refinement_iterations, double refinement_weight, Positions& P)
  {
    const Mesh_topology& topo = *m_topo;
    const std::size_t clamped = lay_out_triangles(topo, x.lengths, min_length, m_triangles);
    relative_rotations(topo, m_triangles, x, m_Q);
    m_frame_system.solve(m_Q, anchor_frames, nullptr, 0., m_frames);
    m_vertex_system.solve(m_frames, m_triangles, anchor_positions, P);
    for(unsigned int it = 0; it < refinement_iterations; ++it) {
      current_frames(P);
      m_frame_system.solve(m_Q, anchor_frames, &m_current_frames, refinement_weight, m_frames);
      m_vertex_system.solve(m_frames, m_triangles, anchor_positions, P);
    }
    return clamped;
  }

private:
  /// Frames of the faces of P; a face that collapsed keeps its last solved frame.
  void current_frames(const Positions& P)
  {
    const Mesh_topology& topo = *m_topo;
    m_current_frames.resize(topo.number_of_faces());
    for(std::size_t f = 0; f < topo.number_of_faces(); ++f) {
      const auto& fv = topo.face_vertices[f];
      const Matrix3 F = triangle_frame(P.col(fv[0]), P.col(fv[1]), P.col(fv[2]));
      // Eigen normalizes a zero vector to zero, so a collapsed face has a zero column.
      const bool is_frame = F.allFinite() && F.col(0).squaredNorm() > 0.5 && F.col(2).squaredNorm() > 0.5;
      m_current_frames[f] = is_frame ? F : m_frames[f];
    }
  }

  const Mesh_topology* m_topo = nullptr;
  Frame_system<SolverTraits> m_frame_system;
  Vertex_system<SolverTraits> m_vertex_system;
  // Per in-between work arrays, kept to avoid reallocations.
  std::vector<Local_triangle> m_triangles;
  std::vector<Matrix3> m_Q, m_frames, m_current_frames;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_RECONSTRUCTION_H
