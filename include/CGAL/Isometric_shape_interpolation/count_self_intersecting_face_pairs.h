// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COUNT_SELF_INTERSECTING_FACE_PAIRS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COUNT_SELF_INTERSECTING_FACE_PAIRS_H

/// \file count_self_intersecting_face_pairs.h
/// The self-intersection count of the quality certificate, for any shape.

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/tags.h>
#include <CGAL/iterator.h> // Counting_output_iterator

#include <cstddef>

namespace CGAL {
namespace Isometric_interpolation {
/// \ingroup PkgIsometricShapeInterpolationFunctions
///
/// The number of pairs of faces of `tm` that intersect other than along their common edge or
/// vertex, as `CGAL::Polygon_mesh_processing::self_intersections()` reports them (a face of
/// zero area counts as a pair of the face with itself). It is what
/// `Report::number_of_self_intersecting_face_pairs` gives for an in-between with
/// `Options::count_self_intersections`, here for any shape, e.g. the vertex interpolation of
/// the key-frames (manual section \ref isi_usage_certificate). The cost is that of
/// `self_intersections()`: a box intersection of the faces, then exact triangle tests for
/// the pairs whose boxes overlap.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag` (needs TBB)
/// \tparam TriangleMesh a model of `FaceListGraph` whose faces are triangles
/// \tparam NamedParameters a sequence of \ref isi_named_parameters "Named Parameters"
/// \param tm the shape to check
/// \param np optional named parameters `vertex_point_map` and `geom_traits`, as in
///        `CGAL::Polygon_mesh_processing::self_intersections()`
template <typename ConcurrencyTag = CGAL::Sequential_tag, typename TriangleMesh,
          typename NamedParameters = parameters::Default_named_parameters>
std::size_t count_self_intersecting_face_pairs(const TriangleMesh& tm,
                                               const NamedParameters& np = parameters::default_values())
{
  std::size_t count = 0;
  Polygon_mesh_processing::self_intersections<ConcurrencyTag>(
    faces(tm), tm, CGAL::Counting_output_iterator(&count), np);
  return count;
}

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COUNT_SELF_INTERSECTING_FACE_PAIRS_H
