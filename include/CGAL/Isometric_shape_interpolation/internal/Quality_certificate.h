// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_QUALITY_CERTIFICATE_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_QUALITY_CERTIFICATE_H

// The flip count of the quality certificate (manual section isi_usage_certificate) on the
// index arrays: faces whose normal turned by more than 90 degrees from a reference normal.
// The engine counts it for every reconstruction, `count_flipped_faces()` for any shape.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Parallel.h>

#include <CGAL/tags.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// One normal per face, one column per face, not normalised: (p1 - p0) x (p2 - p0).
typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Face_normals;

inline Vector3 face_normal(const Mesh_topology& topo, const Positions& P, std::size_t f)
{
  const auto& fv = topo.face_vertices[f];
  return (P.col(fv[1]) - P.col(fv[0])).cross(P.col(fv[2]) - P.col(fv[0]));
}

template <typename ConcurrencyTag = CGAL::Sequential_tag>
void compute_face_normals(const Mesh_topology& topo, const Positions& P, Face_normals& N)
{
  N.resize(3, Eigen::Index(topo.number_of_faces()));
  parallel_for<ConcurrencyTag>(topo.number_of_faces(),
                               [&](std::size_t f) { N.col(Eigen::Index(f)) = face_normal(topo, P, f); });
}

/// The number of faces of P whose normal makes an angle of more than 90 degrees with the
/// face's column of `reference` (a negative dot product). A face of zero area, in P or in the
/// reference, has no orientation and is not counted. O(faces).
template <typename ConcurrencyTag = CGAL::Sequential_tag>
std::size_t count_flipped_faces(const Mesh_topology& topo, const Positions& P, const Face_normals& reference)
{
  const std::size_t nf = topo.number_of_faces();
  std::vector<unsigned char> is_flipped(nf, 0);
  parallel_for<ConcurrencyTag>(nf, [&](std::size_t f) {
    is_flipped[f] = face_normal(topo, P, f).dot(reference.col(Eigen::Index(f))) < 0.;
  });
  std::size_t flipped = 0;
  for(unsigned char c : is_flipped) flipped += c;
  return flipped;
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_QUALITY_CERTIFICATE_H
