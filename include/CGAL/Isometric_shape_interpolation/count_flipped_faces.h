// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COUNT_FLIPPED_FACES_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COUNT_FLIPPED_FACES_H

/// \file count_flipped_faces.h
/// The flip count of the quality certificate, for any shape.

#include <CGAL/Isometric_shape_interpolation/internal/Mesh_io_bridge.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Quality_certificate.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationRef
///
/// The number of faces of `shape` whose orientation flipped against `reference`: the normal of
/// the face in `shape` makes an angle of more than 90 degrees with the normal of the same face
/// in `reference`. Faces of zero area in either mesh are not counted. With key-frame 0 as
/// `reference` it is what `Report::number_of_flipped_faces` gives for an in-between, here for
/// any shape, e.g. the vertex interpolation of the key-frames or a key-frame (manual section
/// \ref isi_usage_certificate). The meshes are compared where they are: no alignment is done.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph`, `EdgeListGraph` and `VertexListGraph`
/// \tparam NamedParameters1, NamedParameters2 sequences of \ref bgl_namedparameters "Named Parameters"
/// \param shape the shape to check
/// \param reference a mesh with the connectivity of `shape` (same vertices and faces in the same order)
/// \param np_shape, np_reference optional named parameters of each mesh: `vertex_point_map` and
///        `vertex_index_map`, and `face_index_map` of `reference`, as in `compute_isometry_invariant_coordinates()`
///
/// \throws Invalid_input if `reference` is not a manifold triangle mesh or `shape` does not have its connectivity
template <typename TriangleMesh,
          typename NamedParameters1 = parameters::Default_named_parameters,
          typename NamedParameters2 = parameters::Default_named_parameters>
std::size_t count_flipped_faces(const TriangleMesh& shape, const TriangleMesh& reference,
                                const NamedParameters1& np_shape = parameters::default_values(),
                                const NamedParameters2& np_reference = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::Mesh_topology topo;
  internal::Mesh_descriptors<TriangleMesh> descriptors;
  internal::build_topology(reference, np_reference, topo, descriptors);
  internal::check_same_connectivity(shape, np_shape, topo, "the shape");
  internal::Positions P, R;
  internal::read_positions(vertices(shape), choose_parameter(get_parameter(np_shape, internal_np::vertex_point),
                                                             get_const_property_map(vertex_point, shape)), P);
  internal::read_positions(descriptors.vertices,
                           choose_parameter(get_parameter(np_reference, internal_np::vertex_point),
                                            get_const_property_map(vertex_point, reference)), R);
  internal::Face_normals reference_normals;
  internal::compute_face_normals(topo, R, reference_normals);
  return internal::count_flipped_faces(topo, P, reference_normals);
}

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_COUNT_FLIPPED_FACES_H
