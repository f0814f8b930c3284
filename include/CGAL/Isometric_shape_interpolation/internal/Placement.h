// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PLACEMENT_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PLACEMENT_H

// The rigid placement of an in-between (manual section isi_placement), component by component.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_weights.h>

#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// What placement needs to know of one key-frame.
struct Key_frame_pose
{
  Positions positions;
  std::vector<Matrix3> anchor_frames;        // per component: frame of its anchor face
  std::vector<Vector3> component_centroids;  // per component
};

inline void compute_pose(const Mesh_topology& topo, Key_frame_pose& pose)
{
  const Positions& P = pose.positions;
  pose.anchor_frames.resize(topo.number_of_components);
  pose.component_centroids.resize(topo.number_of_components);
  for(std::size_t c = 0; c < topo.number_of_components; ++c) {
    const auto& fv = topo.face_vertices[topo.component_anchor_face[c]];
    pose.anchor_frames[c] = triangle_frame(P.col(fv[0]), P.col(fv[1]), P.col(fv[2]));
    pose.component_centroids[c] = centroid(P, topo.component_vertices[c]);
  }
}

/// The anchor frames and anchor positions of the blend: rotation blend of the key-frames'
/// anchor frames, weighted sum of the anchor vertex's key positions, with each component's
/// placement weights.
inline void blend_anchors(const Mesh_topology& topo, const std::vector<Key_frame_pose>& keys,
                          const Placement_weights& placement, std::vector<Matrix3>& anchor_frames,
                          std::vector<Vector3>& anchor_positions)
{
  const std::size_t nc = topo.number_of_components;
  anchor_frames.resize(nc);
  anchor_positions.assign(nc, Vector3::Zero());
  std::vector<Matrix3> rotations(keys.size());
  for(std::size_t c = 0; c < nc; ++c) {
    const std::vector<double> weights = placement.components.row_vector(c);
    for(std::size_t i = 0; i < keys.size(); ++i) {
      rotations[i] = keys[i].anchor_frames[c];
      anchor_positions[c] += weights[i] * keys[i].positions.col(topo.component_anchor_vertex[c]);
    }
    anchor_frames[c] = blend_rotations(rotations, weights);
  }
}

/// Moves every component of P rigidly by the blend of its alignments onto the key-frames,
/// with the component's placement weights.
inline void align_to_key_frames(const Mesh_topology& topo, const std::vector<Key_frame_pose>& keys,
                                const Placement_weights& placement, Positions& P)
{
  std::vector<Matrix3> rotations(keys.size(), Matrix3::Identity());
  for(std::size_t c = 0; c < topo.number_of_components; ++c) {
    const std::vector<double> weights = placement.components.row_vector(c);
    const std::vector<std::size_t>& idx = topo.component_vertices[c];
    const Vector3 cP = centroid(P, idx);
    Vector3 target_centroid = Vector3::Zero();
    for(std::size_t i = 0; i < keys.size(); ++i) {
      if(weights[i] == 0.) continue; // plays no part in the blend
      const Vector3& cK = keys[i].component_centroids[c];
      rotations[i] = kabsch_rotation(P, cP, keys[i].positions, cK, idx);
      target_centroid += weights[i] * cK;
    }
    const Matrix3 R = blend_rotations(rotations, weights);
    for(std::size_t v : idx) P.col(v) = R * (P.col(v) - cP) + target_centroid;
  }
}

/// Isolated vertices (no incident face) follow the weighted sum of their key positions.
inline void place_isolated_vertices(const Mesh_topology& topo, const std::vector<Key_frame_pose>& keys,
                                    const Placement_weights& placement, Positions& P)
{
  for(std::size_t j = 0; j < topo.isolated_vertices.size(); ++j) {
    const std::size_t v = topo.isolated_vertices[j];
    const double* weights = placement.isolated_vertices.row(j);
    Vector3 p = Vector3::Zero();
    for(std::size_t i = 0; i < keys.size(); ++i) p += weights[i] * keys[i].positions.col(v);
    P.col(v) = p;
  }
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PLACEMENT_H
