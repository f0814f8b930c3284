// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// Example-based modelling: new shapes as weighted blends of several key-frames. The key-frames
// are poses of a capped tube (a finger): straight, bent by 90 degrees, twisted by 90 degrees.
// Weights summing to one mix the poses; weights outside [0, 1] extrapolate them.
//
//   blend_key_frames [OUTPUT_DIRECTORY]      (default: the current directory)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <isi_support/generated_key_frames.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Isometric_shape_interpolation<Mesh> Interpolation;
namespace ISI = CGAL::Isometric_interpolation;

// The finger in a pose: 12 x 32 quads, radius 0.25, length 3, closed at both ends.
Mesh finger(double bend, double twist)
{
  return isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 32, 0.25, 3., bend, twist, true));
}

int main(int argc, char* argv[])
{
  const std::string directory = argc > 1 ? std::string(argv[1]) + "/" : "";
  const double quarter = 0.5 * isi_support::PI;
  const Mesh straight = finger(0., 0.), bent = finger(quarter, 0.), twisted = finger(0., quarter);

  Interpolation interpolation(straight);
  interpolation.add_key_frame(straight); // key-frame 0, the reference for the angles
  interpolation.add_key_frame(bent);
  interpolation.add_key_frame(twisted);

  struct Blend
  {
    std::string name;
    std::vector<double> weights; // one per key-frame, summing to one
  };
  const std::vector<Blend> blends = {
    {"half_bent_half_twisted", {0., 0.5, 0.5}},
    {"a_bit_of_everything", {0.2, 0.5, 0.3}},
    {"bent_135_degrees", {-0.5, 1.5, 0.}}, // extrapolation: beyond the bent key-frame
    {"twisted_back", {1.5, 0., -0.5}}      // extrapolation: twisted the other way
  };

  bool is_ok = true;
  Mesh shape = straight; // receives every blend (same connectivity)
  // The blended coordinates of each blend, per edge, to measure the shape against.
  auto target = shape.add_property_map<Mesh::Edge_index, ISI::Edge_coordinates>("e:target").first;
  for(const Blend& blend : blends) {
    const ISI::Report report = interpolation.blend(blend.weights, shape);
    // How well the shape realises the blended edge lengths and dihedral angles.
    interpolation.blended_coordinates(blend.weights, target);
    const ISI::Distortion errors = ISI::measure_distortion(shape, target);
    std::cout << blend.name << ": edge-length error rms " << 100. * errors.edge_length_rms << " %, max "
              << 100. * errors.edge_length_max << " %; " << report.number_of_clamped_faces << " clamped faces\n";
    is_ok = is_ok && errors.edge_length_rms < 0.01;
    CGAL::IO::write_polygon_mesh(directory + blend.name + ".off", shape, CGAL::parameters::stream_precision(17));
  }

  // The extrapolated bend against the real 135-degree pose of the generator: the edge lengths
  // and dihedral angles of the tube's skin vary nearly linearly with the bend, so extrapolating
  // the coordinates lands close to it (compared without the rigid placement).
  interpolation.blend({-0.5, 1.5, 0.}, shape);
  ISI::compute_isometry_invariant_coordinates(finger(1.5 * quarter, 0.), target); // same edges
  const ISI::Distortion to_truth = ISI::measure_distortion(shape, target);
  std::cout << "bent_135_degrees against the generated 135-degree pose: edge-length error rms "
            << 100. * to_truth.edge_length_rms << " %, dihedral error max " << to_truth.dihedral_max << " rad\n";
  is_ok = is_ok && to_truth.edge_length_rms < 0.01 && to_truth.dihedral_max < 0.05;
  return is_ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
