// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_QUALITY_CERTIFICATE_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_QUALITY_CERTIFICATE_H

// The flip count of the quality certificate (manual section isi_usage_certificate) on the
// index arrays: the faces on a fold, where the shape bends at an interior edge by more than
// 90 degrees away from the edge's target dihedral angle. The engine counts it for every
// reconstruction against the coordinates it rebuilt, measure_distortion() for any shape.

#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Parallel.h>

#include <CGAL/tags.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// Whether the dihedral angle `angle` of an edge is more than 90 degrees from `target`, in
/// either direction (angles modulo 2 pi). False when either is not finite.
inline bool is_folded(double angle, double target) { return std::abs(wrap_angle(angle - target)) > 0.5 * CGAL_PI; }

/// The number of faces with a folded interior edge (is_folded() of its dihedral angle in
/// `dihedral_angles` against `target_dihedral_angles`, both indexed by edge). O(faces).
/// `is_flipped` is a work array, kept by a caller that counts often.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
std::size_t count_flipped_faces(const Mesh_topology& topo, const std::vector<double>& dihedral_angles,
                                const std::vector<double>& target_dihedral_angles, std::vector<unsigned char>& is_flipped)
{
  const std::size_t nf = topo.number_of_faces();
  is_flipped.assign(nf, 0);
  parallel_for<ConcurrencyTag>(nf, [&](std::size_t f) {
    for(std::size_t k : topo.face_edges[f])
      if(!topo.is_border_edge(k) && is_folded(dihedral_angles[k], target_dihedral_angles[k])) is_flipped[f] = 1;
  });
  std::size_t flipped = 0;
  for(unsigned char c : is_flipped) flipped += c;
  return flipped;
}

template <typename ConcurrencyTag = CGAL::Sequential_tag>
std::size_t count_flipped_faces(const Mesh_topology& topo, const std::vector<double>& dihedral_angles,
                                const std::vector<double>& target_dihedral_angles)
{
  std::vector<unsigned char> is_flipped;
  return count_flipped_faces<ConcurrencyTag>(topo, dihedral_angles, target_dihedral_angles, is_flipped);
}

/// The work arrays of the flip count of a shape: the engine counts for every in-between, and
/// keeps them so that an in-between allocates nothing here.
struct Flip_count_arrays
{
  std::vector<Vector3> normals;          // per face
  std::vector<double> dihedral_angles;   // per edge
  std::vector<unsigned char> is_flipped; // per face
};

/// The same for the shape P, whose dihedral angles it computes. A face of zero area has no
/// normal; its edges are not counted as folded.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
std::size_t count_flipped_faces(const Mesh_topology& topo, const Positions& P,
                                const std::vector<double>& target_dihedral_angles, Flip_count_arrays& work)
{
  const std::size_t nf = topo.number_of_faces(), ne = topo.number_of_edges();
  std::vector<Vector3>& normals = work.normals;
  normals.resize(nf);
  parallel_for<ConcurrencyTag>(nf, [&](std::size_t f) {
    const auto& fv = topo.face_vertices[f];
    normals[f] = (P.col(fv[1]) - P.col(fv[0])).cross(P.col(fv[2]) - P.col(fv[0])).normalized();
  });
  std::vector<double>& dihedral_angles = work.dihedral_angles;
  dihedral_angles.assign(ne, 0.);
  parallel_for<ConcurrencyTag>(ne, [&](std::size_t k) {
    if(topo.is_border_edge(k)) return;
    const Vector3 e = (P.col(topo.edge_vertices[k][1]) - P.col(topo.edge_vertices[k][0])).normalized();
    const Vector3& nL = normals[topo.edge_left[k]];
    const Vector3& nR = normals[topo.edge_right[k]];
    dihedral_angles[k] = (nL.squaredNorm() > 0. && nR.squaredNorm() > 0.)
                           ? dihedral_angle(e, nL, nR)
                           : target_dihedral_angles[k]; // no orientation: not folded
  });
  return count_flipped_faces<ConcurrencyTag>(topo, dihedral_angles, target_dihedral_angles, work.is_flipped);
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_QUALITY_CERTIFICATE_H
