// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PLACEMENT_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PLACEMENT_H

// The rigid placement of an in-between (manual section isi_placement), component by component.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_weights.h>

#include <algorithm>
#include <cmath>
#include <numeric>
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

/// Scales the weight of every rotation more than 0.9 pi away from the rotation of largest
/// weight, where the weighted mean starts, linearly down to 0 at pi: the logarithm the mean
/// takes of it flips its axis at pi, so that a rotation passing through the opposite of the
/// mean's start would pull the mean one way, then the other (a jump of twice its weight times pi).
inline void fade_opposite_rotations(const std::vector<Matrix3>& rotations, std::vector<double>& weights)
{
  const std::size_t start = std::size_t(std::max_element(weights.begin(), weights.end()) - weights.begin());
  for(std::size_t i = 0; i < rotations.size(); ++i) {
    if(weights[i] == 0. || i == start) continue;
    const double angle = rotation_log(rotations[start].transpose() * rotations[i]).norm();
    weights[i] *= std::clamp((CGAL_PI - angle) / (0.1 * CGAL_PI), 0., 1.);
  }
}

/// The rigid motion P -> R (P - c_P) + target that align_to_key_frames() gives component c, from
/// the covariances H_i of its positions with the key-frames (kabsch_covariance(), about their
/// centroids; read for the keys of non-zero weight only): for a caller that has them otherwise.
inline void key_frame_alignment(const std::vector<Key_frame_pose>& keys, std::size_t c, const std::vector<double>& weights,
                                const std::vector<Matrix3>& covariances, Matrix3& R, Vector3& target_centroid)
{
  std::vector<Matrix3> rotations(keys.size(), Matrix3::Identity());
  std::vector<double> rotation_weights(weights.size(), 0.);
  target_centroid.setZero();
  for(std::size_t i = 0; i < keys.size(); ++i) {
    if(weights[i] == 0.) continue; // plays no part in the blend
    const Matrix3& H = covariances[i];
    rotations[i] = nearest_rotation(H);
    rotation_weights[i] = weights[i] * rotation_definiteness(H);
    target_centroid += weights[i] * keys[i].component_centroids[c];
  }
  fade_opposite_rotations(rotations, rotation_weights);
  const double sum = std::accumulate(rotation_weights.begin(), rotation_weights.end(), 0.);
  // Every alignment ambiguous (not seen): the blend weights as they are.
  if(std::abs(sum) > 1e-9) for(double& w : rotation_weights) w /= sum;
  else rotation_weights = weights;
  R = blend_rotations(rotations, rotation_weights);
}

/// Moves every component of P rigidly by the blend of its alignments onto the key-frames,
/// with the component's placement weights. An alignment onto a key-frame far from the shape can
/// be nearly ambiguous (two rotations fit about as well, and the best one jumps from one to the
/// other as the shape moves): its weight in the rotation blend is scaled by how definite it is
/// (`rotation_definiteness()`), 1 but near such an ambiguity, and so is the weight of an
/// alignment nearly opposite to that of largest weight (`fade_opposite_rotations()`), so that
/// the placement stays continuous in the weights (manual section isi_placement). The weights are
/// renormalized; a key-frame's own alignment is definite, so key-frames are reproduced.
inline void align_to_key_frames(const Mesh_topology& topo, const std::vector<Key_frame_pose>& keys,
                                const Placement_weights& placement, Positions& P)
{
  std::vector<Matrix3> covariances(keys.size(), Matrix3::Zero());
  for(std::size_t c = 0; c < topo.number_of_components; ++c) {
    const std::vector<double> weights = placement.components.row_vector(c);
    const std::vector<std::size_t>& idx = topo.component_vertices[c];
    const Vector3 cP = centroid(P, idx);
    for(std::size_t i = 0; i < keys.size(); ++i)
      if(weights[i] != 0.) covariances[i] = kabsch_covariance(P, cP, keys[i].positions, keys[i].component_centroids[c], idx);
    Matrix3 R;
    Vector3 target_centroid;
    key_frame_alignment(keys, c, weights, covariances, R, target_centroid);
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
