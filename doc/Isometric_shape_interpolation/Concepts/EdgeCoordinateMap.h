// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgIsometricShapeInterpolationConcepts
\cgalConcept
\headerfile Isometric_shape_interpolation.h <CGAL/Isometric_shape_interpolation.h>

The edge property maps through which the package reads and writes the isometry-invariant
coordinates of a mesh (manual section \ref isi_coordinates), one
`CGAL::Isometric_interpolation::Edge_coordinates` per edge; the key type is the
`edge_descriptor` of the mesh.

- Written by `CGAL::Isometric_interpolation::compute_isometry_invariant_coordinates()`,
  `CGAL::Isometric_shape_interpolation::key_frame_coordinates()`,
  `CGAL::Isometric_shape_interpolation::blended_coordinates()` and
  `CGAL::Isometric_shape_interpolation::painted_coordinates()`: a model of
  <a href="https://www.boost.org/doc/libs/release/libs/property_map/doc/WritablePropertyMap.html">`WritablePropertyMap`</a>;
  every edge of `edges(tm)` gets `put()` once.
- Read by `CGAL::Isometric_shape_interpolation::reconstruct()` and
  `CGAL::Isometric_interpolation::measure_distortion()`: a model of
  <a href="https://www.boost.org/doc/libs/release/libs/property_map/doc/ReadablePropertyMap.html">`ReadablePropertyMap`</a>,
  whose `get()` returns an `Edge_coordinates` or a reference to one. The angles of border
  edges are ignored.

The other property maps of the package are %CGAL's own (vertex point maps, vertex and face
index maps: the named parameters of manual section \ref isi_named_parameters).

\cgalHasModel a property map of a `CGAL::Surface_mesh` with value type `Edge_coordinates`, e.g. `mesh.add_property_map<Mesh::Edge_index, CGAL::Isometric_interpolation::Edge_coordinates>("e:coordinates").first`
\cgalHasModel `boost::associative_property_map<std::map<edge_descriptor, Edge_coordinates>>`, for meshes without internal properties such as `CGAL::Polyhedron_3`
*/
class EdgeCoordinateMap
{
};
