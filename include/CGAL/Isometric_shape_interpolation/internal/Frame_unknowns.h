// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FRAME_UNKNOWNS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FRAME_UNKNOWNS_H

// Reconstruction stage 1 (manual section isi_frame_solve), what every frame solver shares: the face
// frames F_f minimize sum_k |F_L - F_R Q_k|^2 (+ w sum_f |F_f - T_f|^2 when refining) with one
// anchor frame per component, then are projected to rotations.
//
// With u_f = (row g of F_f)^T each edge reads u_L - Q_k^T u_R = 0 for the three rows g, so the
// normal matrix M (3 unknowns per non-anchor face) serves three right-hand sides: the columns
// of the 3x3 block X_f = F_f^T. M has diagonal blocks (deg(f) + w) I, blocks -Q_k^T at (L, R)
// and -Q_k at (R, L); edges to an anchor move to the right-hand side.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Parallel.h>
#include <CGAL/Isometric_shape_interpolation/internal/Sparse_solver.h>

#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// The input of one frame solve.
struct Frame_problem
{
  const std::vector<Matrix3>* Q = nullptr;            // per edge
  const std::vector<Matrix3>* anchor_frames = nullptr; // per component
  const std::vector<Matrix3>* soft_targets = nullptr;  // per face, or null
  double soft_weight = 0.;
};

class Frame_unknowns
{
public:
  void set_up(const Mesh_topology& topo)
  {
    m_topo = &topo;
    const std::size_t nf = topo.number_of_faces();
    unknown.assign(nf, NONE);
    std::vector<bool> is_anchor(nf, false);
    for(std::size_t f : topo.component_anchor_face) is_anchor[f] = true;
    size = 0;
    for(std::size_t f = 0; f < nf; ++f)
      if(!is_anchor[f]) unknown[f] = size++;
    face_of_unknown.resize(size);
    for(std::size_t f = 0; f < nf; ++f)
      if(unknown[f] != NONE) face_of_unknown[unknown[f]] = f;
  }

  const Mesh_topology& topology() const { return *m_topo; }

  /// The face across edge k from face f, and whether f is the left face of k.
  std::size_t neighbor(std::size_t f, std::size_t k, bool& is_left) const
  {
    is_left = m_topo->edge_left[k] == f;
    return is_left ? m_topo->edge_right[k] : m_topo->edge_left[k];
  }

  /// The right-hand side B (3 size x 3): the anchor terms and the soft targets, gathered per face.
  template <typename ConcurrencyTag>
  void assemble_rhs(const Frame_problem& problem, const std::vector<Matrix3>& frames, Dense_matrix& B) const
  {
    const Mesh_topology& topo = *m_topo;
    B.resize(Eigen::Index(3 * size), 3);
    parallel_for<ConcurrencyTag>(size, [&](std::size_t u) {
      const std::size_t f = face_of_unknown[u];
      Matrix3 b = Matrix3::Zero();
      for(int c = 0; c < 3; ++c) {
        const std::size_t k = topo.face_edges[f][c];
        if(topo.is_border_edge(k)) continue;
        bool is_left;
        const std::size_t g = neighbor(f, k, is_left);
        if(unknown[g] != NONE) continue;
        const Matrix3& q = (*problem.Q)[k];
        // f = L, anchor R: + Q^T F_R^T;  f = R, anchor L: + Q F_L^T.
        b += is_left ? Matrix3(q.transpose() * frames[g].transpose()) : Matrix3(q * frames[g].transpose());
      }
      if(problem.soft_targets != nullptr) b += problem.soft_weight * (*problem.soft_targets)[f].transpose();
      B.block<3, 3>(Eigen::Index(3 * u), 0) = b;
    });
  }

  /// Sets the anchor frames of `frames`.
  void set_anchor_frames(const Frame_problem& problem, std::vector<Matrix3>& frames) const
  {
    frames.resize(m_topo->number_of_faces());
    for(std::size_t c = 0; c < m_topo->number_of_components; ++c)
      frames[m_topo->component_anchor_face[c]] = (*problem.anchor_frames)[c];
  }

  /// Frames from the solution X (F_f = X_f^T), projected to the nearest rotations.
  template <typename ConcurrencyTag>
  void project(const Dense_matrix& X, std::vector<Matrix3>& frames) const
  {
    parallel_for<ConcurrencyTag>(size, [&](std::size_t u) {
      frames[face_of_unknown[u]] = nearest_rotation(X.block<3, 3>(Eigen::Index(3 * u), 0).transpose());
    });
  }

  std::vector<std::size_t> unknown;         // per face: its block index, NONE for anchors
  std::vector<std::size_t> face_of_unknown; // per block: its face
  std::size_t size = 0;

private:
  const Mesh_topology* m_topo = nullptr;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FRAME_UNKNOWNS_H
