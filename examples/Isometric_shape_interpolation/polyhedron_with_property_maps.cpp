// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// Key-frames that live outside the mesh: the connectivity is a CGAL::Polyhedron_3, and the
// positions of each key-frame are kept in a user property map (here a std::map wrapped in a
// boost::associative_property_map), as an animation system would store them. The in-between
// is written into another such map and saved through the vertex_point_map named parameter.
//
//   polyhedron_with_property_maps [OUTPUT.off]      (default: half_rolled_strip.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <boost/property_map/property_map.hpp>

#include <isi_support/generated_key_frames.h>

#include <cstdlib>
#include <iostream>
#include <map>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Polyhedron_3<Kernel> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
namespace ISI = CGAL::Isometric_interpolation;

// The user's storage of one key-frame, and the property map the interpolation reads it through.
typedef std::map<vertex_descriptor, Kernel::Point_3> Point_storage;
typedef boost::associative_property_map<Point_storage> Point_map;

// The second template parameter is the type of the maps given to add_key_frame().
typedef CGAL::Isometric_shape_interpolation<Polyhedron, Point_map> Interpolation;

// The points of a generated key-frame, vertex i of the soup for the i-th vertex of the mesh.
Point_storage store(const Polyhedron& mesh, const isi_support::Triangle_soup& soup)
{
  Point_storage points;
  std::size_t i = 0;
  for(vertex_descriptor v : vertices(mesh)) {
    const auto& p = soup.points[i++];
    points[v] = Kernel::Point_3(p[0], p[1], p[2]);
  }
  return points;
}

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "half_rolled_strip.off";

  // A strip of 40 x 8 quads: flat, and rolled into a full cylinder (an exact isometry).
  const double width = 4., height = 0.8;
  const isi_support::Triangle_soup flat_soup = isi_support::rolled_strip(40, 8, width, height, 0.);
  const isi_support::Triangle_soup rolled_soup = isi_support::rolled_strip(40, 8, width, height, 2. * isi_support::PI);

  // The mesh gives the connectivity only; its own points are not used below.
  const Polyhedron mesh = isi_support::to_mesh<Polyhedron>(flat_soup);
  Point_storage flat = store(mesh, flat_soup), rolled = store(mesh, rolled_soup);

  Interpolation interpolation(mesh);
  interpolation.add_key_frame(Point_map(flat));
  interpolation.add_key_frame(Point_map(rolled));

  // The in-between at t = 0.5, written into a map of the same kind.
  Point_storage half;
  interpolation.interpolate(0.5, Point_map(half));

  // Rolling is isometric, so the exact answer is known: the strip rolled by half a turn.
  // Compare coordinates (they ignore the rigid placement); a dynamic edge map holds them.
  Point_storage expected = store(mesh, isi_support::rolled_strip(40, 8, width, height, isi_support::PI));
  auto expected_coordinates = get(CGAL::dynamic_edge_property_t<ISI::Edge_coordinates>(), mesh);
  ISI::compute_isometry_invariant_coordinates(mesh, expected_coordinates,
                                              CGAL::parameters::vertex_point_map(Point_map(expected)));
  const ISI::Distortion errors = ISI::measure_distortion(mesh, expected_coordinates,
                                                         CGAL::parameters::vertex_point_map(Point_map(half)));
  std::cout << "in-between at t = 0.5 against the half-rolled strip: edge-length error rms "
            << 100. * errors.edge_length_rms << " %, dihedral error max " << errors.dihedral_max << " rad\n";

  // Any CGAL writer takes the map as a named parameter.
  if(!CGAL::IO::write_polygon_mesh(output, mesh,
                                   CGAL::parameters::vertex_point_map(Point_map(half)).stream_precision(17))) {
    std::cerr << "error: " << output << ": cannot write the file\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << "\n";
  return errors.edge_length_rms < 1e-3 && errors.dihedral_max < 1e-2 ? EXIT_SUCCESS : EXIT_FAILURE;
}
