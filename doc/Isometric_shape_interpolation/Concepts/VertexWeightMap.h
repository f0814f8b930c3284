// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgIsometricShapeInterpolationConcepts
\cgalConcept
\headerfile Isometric_shape_interpolation.h <CGAL/Isometric_shape_interpolation.h>

The painted weights of `CGAL::Isometric_shape_interpolation::blend_painted()` and
`CGAL::Isometric_shape_interpolation::painted_coordinates()` (manual section \ref isi_painted):
a model of <a href="https://www.boost.org/doc/libs/release/libs/property_map/doc/ReadablePropertyMap.html">`ReadablePropertyMap`</a>
whose key type is the `vertex_descriptor` of the mesh and whose value type is a range of
\f$K\f$ numbers, \f$K\f$ the number of key-frames: the weight of each key-frame at the vertex,
in the order the key-frames were added.

Requirements, for every vertex `v` of the reference mesh:
- `get(map, v)` can be iterated over with a range-based `for` (it has `begin()` and `end()`,
  or is an array), and its elements convert to `double` by `static_cast<double>`;
- it has exactly \f$K\f$ elements, all finite, summing to one within \f$10^{-9}\f$ (negative
  weights extrapolate). Otherwise the function throws
  `CGAL::Isometric_interpolation::Invalid_input` naming the first such vertex, by its position
  in `vertices(tm)`.

The weights are read once per call, in the order of `vertices(tm)` of the reference mesh.

\cgalHasModel a property map of a `CGAL::Surface_mesh` with value type `std::vector<double>`, e.g. `mesh.add_property_map<Mesh::Vertex_index, std::vector<double>>("v:weights").first` (example `painted_weights.cpp`)
\cgalHasModel a property map with value type `std::array<double, K>` for a number of key-frames known at compile time
\cgalHasModel `boost::associative_property_map<std::map<vertex_descriptor, std::vector<double>>>`, for meshes without internal properties such as `CGAL::Polyhedron_3`
*/
class VertexWeightMap
{
};
