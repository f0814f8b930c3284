// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_BLENDING_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_BLENDING_H

// Blending of key-frame coordinates (manual section isi_blending) and the weights of a time parameter.

#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// Blend weights of the K key-frames at time t on the given curve. Outside [0, K-1] both
/// curves extrapolate linearly from their end segment.
inline std::vector<double> time_weights(double t, std::size_t K, Time_curve curve)
{
  std::vector<double> w(K, 0.);
  if(K == 1) { w[0] = 1.; return w; }
  const double last = double(K - 1);
  // Segment [i, i+1] holding t; the end segments also hold the extrapolated times.
  const std::size_t i = (t <= 0.) ? 0 : (t >= last ? K - 2 : static_cast<std::size_t>(std::floor(t)));
  const double s = t - double(i);
  if(curve == Time_curve::PIECEWISE_LINEAR || t < 0. || t > last) {
    w[i] = 1. - s;
    w[i + 1] = s;
    return w;
  }
  // Uniform Catmull-Rom on keys i-1, i, i+1, i+2. Missing end keys are the reflections
  // 2 x_0 - x_1 and 2 x_{K-1} - x_{K-2}, which keeps the weights an affine combination.
  const double s2 = s * s, s3 = s2 * s;
  const double c[4] = {0.5 * (-s3 + 2. * s2 - s), 0.5 * (3. * s3 - 5. * s2 + 2.),
                       0.5 * (-3. * s3 + 4. * s2 + s), 0.5 * (s3 - s2)};
  auto add = [&](std::ptrdiff_t key, double weight) {
    if(key < 0) { w[0] += 2. * weight; w[1] -= weight; }
    else if(key > std::ptrdiff_t(K - 1)) { w[K - 1] += 2. * weight; w[K - 2] -= weight; }
    else w[std::size_t(key)] += weight;
  };
  for(int j = 0; j < 4; ++j) add(std::ptrdiff_t(i) - 1 + j, c[j]);
  return w;
}

/// The blended length, dihedral angle and (if `blends_phi`) in-plane angle of edge k (a border
/// edge if `is_border`: its angles are key-frame 0's) with `weights`, the angles blended as their
/// differences from key-frame 0's, wrapped; one edge of blend_coordinates(), for a caller that
/// needs only a few (its `keys` may hold those edges alone).
inline void blend_edge(const std::vector<Coordinate_arrays>& keys, std::size_t k, bool is_border, const double* weights,
                       bool blends_phi, double& length, double& theta, double& phi)
{
  const Coordinate_arrays& ref = keys[0];
  // Sums in locals (the weights could alias the output for the compiler), key by key in one
  // order for every edge: the same to the last bit whether the row is shared or the edge's own.
  double l = 0., t = ref.dihedral_angles[k], p = ref.in_plane_angles[k];
  for(std::size_t i = 0; i < keys.size(); ++i) {
    const double w = weights[i];
    if(w == 0.) continue;
    const Coordinate_arrays& key = keys[i];
    l += w * key.lengths[k];
    if(is_border) continue;
    t += w * wrap_angle(key.dihedral_angles[k] - ref.dihedral_angles[k]);
    if(blends_phi) p += w * wrap_angle(key.in_plane_angles[k] - ref.in_plane_angles[k]);
  }
  length = l;
  theta = wrap_angle(t);
  phi = wrap_angle_positive(p);
}

/// The length of edge k blended with `weights`, as blend_edge() blends it, for a caller that
/// needs the lengths alone (the layout of a few triangles).
inline double blend_length(const std::vector<Coordinate_arrays>& keys, std::size_t k, const double* weights)
{
  double l = 0.;
  for(std::size_t i = 0; i < keys.size(); ++i)
    if(weights[i] != 0.) l += weights[i] * keys[i].lengths[k];
  return l;
}

/// The local triangles of faces [first, first + count) laid out from their edges' lengths
/// blended with `weights` (a block of the faces, as the reduced solve's build asks for them).
inline void lay_out_blended_triangles(const Mesh_topology& topo, const std::vector<Coordinate_arrays>& keys,
                                      const double* weights, double min_length, std::size_t first, std::size_t count,
                                      std::vector<Local_triangle>& out)
{
  out.resize(count);
  for(std::size_t i = 0; i < count; ++i) {
    const auto& fe = topo.face_edges[first + i];
    lay_out_triangle(blend_length(keys, fe[0], weights), blend_length(keys, fe[1], weights),
                     blend_length(keys, fe[2], weights), min_length, out[i]);
  }
}

/// Blends the key-frames' coordinates with the weights of each edge: `weights_of(k)` points to
/// the K weights of edge k (which sum to one), the same row for every edge in a global blend,
/// the edge's own in a painted one (manual section isi_painted). Angles are unwrapped against
/// the reference key-frame 0. In CONSISTENT mode phi is recomputed from the blended lengths,
/// laid out into `triangles` (the number of clamped faces is returned); in BLENDED mode it is
/// blended like theta and `triangles` is filled all the same.
template <typename EdgeWeights>
std::size_t blend_coordinates(const Mesh_topology& topo, const std::vector<Coordinate_arrays>& keys,
                              EdgeWeights weights_of, In_plane_angle phi_mode, double min_length,
                              Coordinate_arrays& x, std::vector<Local_triangle>& triangles)
{
  const std::size_t ne = topo.number_of_edges();
  x.resize(ne);
  const bool blends_phi = phi_mode == In_plane_angle::BLENDED;
  for(std::size_t k = 0; k < ne; ++k)
    blend_edge(keys, k, topo.is_border_edge(k), weights_of(k), blends_phi, x.lengths[k], x.dihedral_angles[k],
               x.in_plane_angles[k]);
  const std::size_t clamped = lay_out_triangles(topo, x.lengths, min_length, triangles);
  if(phi_mode == In_plane_angle::CONSISTENT)
    consistent_in_plane_angles(topo, triangles, x.in_plane_angles);
  return clamped;
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_BLENDING_H
