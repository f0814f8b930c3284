// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARTIAL_BLEND_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARTIAL_BLEND_H

// The blend of a few edges (manual section isi_reduced): the relative rotations of some edges
// and the local triangles of some faces, as blend_coordinates() and relative_rotations() would
// give them, for the reduced solve, which reads a few hundred edges of a mesh of any size. The
// key-frames' coordinates of those edges are copied together, so that a blend reads only them.

#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/internal/Blending.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

class Partial_blend
{
public:
  /// The blend of the relative rotations of `edges` (interior edges) and of the local triangles
  /// of `faces` and of the edges' faces, from the key-frames' coordinates `keys`.
  void set_up(const Mesh_topology& topo, const std::vector<Coordinate_arrays>& keys, In_plane_angle phi_mode,
              double min_length, const std::vector<std::size_t>& edges, const std::vector<std::size_t>& faces)
  {
    m_topo = &topo;
    m_blends_phi = phi_mode == In_plane_angle::BLENDED;
    m_min_length = min_length;
    m_edges = edges;
    std::vector<bool> face_in(topo.number_of_faces(), false);
    for(std::size_t k : m_edges) face_in[topo.edge_left[k]] = face_in[topo.edge_right[k]] = true;
    for(std::size_t f : faces) face_in[f] = true;
    m_compact.assign(topo.number_of_edges(), NONE);
    m_faces.clear();
    m_blended_edges.clear();
    for(std::size_t f = 0; f < topo.number_of_faces(); ++f)
      if(face_in[f]) {
        m_faces.push_back(f);
        for(std::size_t k : topo.face_edges[f])
          if(m_compact[k] == NONE) {
            m_compact[k] = m_blended_edges.size();
            m_blended_edges.push_back(k);
          }
      }
    m_keys.clear();
    for(const Coordinate_arrays& key : keys) {
      Coordinate_arrays few;
      few.resize(m_blended_edges.size());
      for(std::size_t j = 0; j < m_blended_edges.size(); ++j) {
        const std::size_t k = m_blended_edges[j];
        few.lengths[j] = key.lengths[k];
        few.dihedral_angles[j] = key.dihedral_angles[k];
        few.in_plane_angles[j] = key.in_plane_angles[k];
      }
      m_keys.push_back(std::move(few));
    }
    m_needs_angles.assign(m_blended_edges.size(), false);
    for(std::size_t k : m_edges) m_needs_angles[m_compact[k]] = true;
    m_lengths.assign(m_blended_edges.size(), 0.);
    m_thetas.assign(m_blended_edges.size(), 0.);
    m_phis.assign(m_blended_edges.size(), 0.);
    triangles.assign(topo.number_of_faces(), Local_triangle());
    rotations.assign(topo.number_of_edges(), Matrix3::Identity());
  }

  /// Blends with `weights` (the K weights of every edge) into `triangles` and `rotations`.
  void blend(const std::vector<double>& weights)
  {
    const Mesh_topology& topo = *m_topo;
    // The angles only where a rotation is asked for (a triangle needs the lengths alone): the
    // other edges are blended as border edges are.
    for(std::size_t j = 0; j < m_blended_edges.size(); ++j)
      blend_edge(m_keys, j, !m_needs_angles[j], weights.data(), m_blends_phi, m_lengths[j], m_thetas[j], m_phis[j]);
    for(std::size_t f : m_faces) {
      const auto& fe = topo.face_edges[f];
      lay_out_triangle(m_lengths[m_compact[fe[0]]], m_lengths[m_compact[fe[1]]], m_lengths[m_compact[fe[2]]], m_min_length,
                       triangles[f]);
    }
    for(std::size_t k : m_edges) {
      const std::size_t j = m_compact[k];
      const double phi = m_blends_phi ? m_phis[j] : consistent_in_plane_angle(topo, triangles, k);
      rotations[k] = relative_rotation(topo, triangles, k, m_thetas[j], phi);
    }
  }

  std::size_t memory_bytes() const
  {
    return sizeof(Local_triangle) * triangles.size() + sizeof(Matrix3) * rotations.size() +
           sizeof(std::size_t) * (m_compact.size() + m_faces.size() + m_blended_edges.size() + m_edges.size()) +
           sizeof(double) * 3 * m_blended_edges.size() * (m_keys.size() + 1);
  }

  std::vector<Local_triangle> triangles; // per face, set at the faces blended
  std::vector<Matrix3> rotations;        // per edge, set at the edges asked for

private:
  const Mesh_topology* m_topo = nullptr;
  bool m_blends_phi = false;
  double m_min_length = 0.;
  std::vector<std::size_t> m_edges, m_faces, m_blended_edges;
  std::vector<std::size_t> m_compact;        // per edge: its place among m_blended_edges, or NONE
  std::vector<Coordinate_arrays> m_keys;     // the key-frames' coordinates of m_blended_edges
  std::vector<bool> m_needs_angles;          // per edge of m_blended_edges: one of m_edges
  std::vector<double> m_lengths, m_thetas, m_phis; // blended, of m_blended_edges
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARTIAL_BLEND_H
