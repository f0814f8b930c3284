// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_SUPPORT_WRITE_MESH_H
#define ISI_SUPPORT_WRITE_MESH_H

// Mesh outputs of the programs. Seventeen significant digits, so that reading a written shape
// gives back the same doubles (a written in-between can be a key-frame or a test's reference);
// written atomically, so that a failed run leaves no half-written mesh under the final name.

#include <isi_support/atomic_file.h>
#include <isi_support/errors.h>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/IO/polygon_soup_io.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace isi_support {

/// The formats `write_mesh()` writes, by the extension of the file name.
inline const std::vector<std::string>& mesh_file_formats()
{
  static const std::vector<std::string> formats{"off", "obj", "ply", "stl"};
  return formats;
}

/// Checks, before any work, that the extension of `path` names a format of `write_mesh()`;
/// `what` names the option in the message.
/// \throws Usage_error otherwise
inline void check_mesh_file_format(const std::string& path, const std::string& what)
{
  const std::string ext = extension_of(path);
  const std::vector<std::string>& formats = mesh_file_formats();
  if(std::find(formats.begin(), formats.end(), ext) == formats.end())
    throw Usage_error(what + ": " + path + ": unknown output format '" + ext + "' (use .off, .obj, .ply or .stl)");
}

/// Writes `mesh` to `path` (.off, .obj, .ply or .stl, by the extension) atomically.
/// \tparam PolygonMesh a model of `FaceListGraph` with an internal vertex point map
/// \throws Write_error naming `path`
template <typename PolygonMesh>
void write_mesh(const std::string& path, const PolygonMesh& mesh)
{
  write_atomically(path, [&](const std::string& temporary) {
    return CGAL::IO::write_polygon_mesh(temporary, mesh, CGAL::parameters::stream_precision(17));
  });
}

/// Writes the triangles of `points` to `path` as `write_mesh(path, mesh)` does, for a program
/// that holds arrays (the Python module) rather than a mesh.
/// \throws Write_error naming `path`
inline void write_mesh(const std::string& path, const std::vector<std::array<double, 3>>& points,
                       const std::vector<std::array<std::size_t, 3>>& triangles)
{
  std::vector<CGAL::Simple_cartesian<double>::Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for(const std::array<double, 3>& p : points) cgal_points.emplace_back(p[0], p[1], p[2]);
  write_atomically(path, [&](const std::string& temporary) {
    return CGAL::IO::write_polygon_soup(temporary, cgal_points, triangles, CGAL::parameters::stream_precision(17));
  });
}

} // namespace isi_support

#endif // ISI_SUPPORT_WRITE_MESH_H
