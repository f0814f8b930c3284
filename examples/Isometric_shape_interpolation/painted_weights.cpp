// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// Painted weights: a different blend in every region of the shape. The key-frames are a
// straight tube and the same tube bent by 180 degrees; the weights, painted per vertex, keep
// the first third straight (key-frame 0), the last third bent (key-frame 1) and blend them
// smoothly in between, so the tube is straight near one end and bends near the other.
// Writes the key-frames, the weights in the format of the tool's --vertex-weights, and the
// painted blend.
//
//   painted_weights [OUTPUT_DIRECTORY]      (default: the current directory)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <isi_support/generated_key_frames.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Isometric_shape_interpolation<Mesh> Interpolation;
namespace ISI = CGAL::Isometric_interpolation;

int main(int argc, char* argv[])
{
  const std::string directory = argc > 1 ? std::string(argv[1]) + "/" : "";
  // A tube of radius 0.25 and length 3 along z, 12 x 48 quads, open at both ends.
  Mesh straight = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 48, 0.25, 3., 0.));
  const Mesh bent = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 48, 0.25, 3., isi_support::PI));

  Interpolation interpolation(straight);
  interpolation.add_key_frame(straight);
  interpolation.add_key_frame(bent);

  // The weights of every vertex, from its height along the straight tube: a smooth step of
  // the weight of key-frame 1 from 0 at z = 1 to 1 at z = 2.
  auto weights = straight.add_property_map<Mesh::Vertex_index, std::vector<double>>("v:weights").first;
  for(Mesh::Vertex_index v : straight.vertices()) {
    const double s = std::clamp(straight.point(v).z() - 1., 0., 1.), w1 = s * s * (3. - 2. * s);
    weights[v] = {1. - w1, w1};
  }

  Mesh shape = straight;
  const ISI::Report report = interpolation.blend_painted(weights, shape);
  auto target = shape.add_property_map<Mesh::Edge_index, ISI::Edge_coordinates>("e:target").first;
  interpolation.painted_coordinates(weights, target);
  const ISI::Distortion errors = ISI::measure_distortion(shape, target);
  std::cout << "painted blend: edge-length error rms " << 100. * errors.edge_length_rms << " %, max "
            << 100. * errors.edge_length_max << " %, dihedral error max " << errors.dihedral_max << " rad; placed with "
            << "the weights (" << report.placement_weights[0][0] << ", " << report.placement_weights[0][1] << ")\n";

  CGAL::IO::write_polygon_mesh(directory + "painted_key_frame_0.off", straight, CGAL::parameters::stream_precision(17));
  CGAL::IO::write_polygon_mesh(directory + "painted_key_frame_1.off", bent, CGAL::parameters::stream_precision(17));
  CGAL::IO::write_polygon_mesh(directory + "painted_blend.off", shape, CGAL::parameters::stream_precision(17));
  std::ofstream file(directory + "painted_weights.txt");
  file.precision(17);
  file << "# one line per vertex: the weights of key-frames 0 and 1\n";
  for(Mesh::Vertex_index v : straight.vertices()) file << weights[v][0] << " " << weights[v][1] << "\n";
  return errors.edge_length_rms < 0.01 && file ? EXIT_SUCCESS : EXIT_FAILURE;
}
