// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// An animation through three key-frames written to files, with one interpolation object: the
// connectivity is analysed and the constant matrices factored once, in the constructor; every
// frame then costs a few conjugate-gradient iterations and back-substitutions.
// The time curve is Catmull-Rom, smooth through the middle key-frame.
//
//   animation_sequence [OUTPUT_DIRECTORY [NUMBER_OF_FRAMES]]   (default: animation/ and 25)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <isi_support/generated_key_frames.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Isometric_shape_interpolation<Mesh> Interpolation;

int main(int argc, char* argv[])
{
  const std::string directory = argc > 1 ? argv[1] : "animation";
  const int number_of_frames = argc > 2 ? std::atoi(argv[2]) : 25;
  if(number_of_frames < 2) {
    std::cerr << "error: the number of frames must be at least 2\n";
    return EXIT_FAILURE;
  }
  std::filesystem::create_directories(directory);

  // A flat sheet that rolls into a half-pipe, then into a closed cylinder.
  auto sheet = [](double roll) { return isi_support::to_mesh<Mesh>(isi_support::rolled_strip(48, 12, 6., 1.5, roll)); };
  const Mesh key_frames[] = {sheet(0.), sheet(isi_support::PI), sheet(2. * isi_support::PI)};

  CGAL::Isometric_interpolation::Options options;
  options.time_curve = CGAL::Isometric_interpolation::Time_curve::CATMULL_ROM;
  Interpolation interpolation(key_frames[0], options);
  for(const Mesh& key_frame : key_frames) interpolation.add_key_frame(key_frame);

  Mesh frame = key_frames[0]; // reused: every frame has the connectivity of the key-frames
  const auto start = std::chrono::steady_clock::now();
  double error_at_middle_key = 0.;
  for(int i = 0; i < number_of_frames; ++i) {
    const double t = 2. * double(i) / double(number_of_frames - 1); // t in [0, K-1] = [0, 2]
    interpolation.interpolate(t, frame);
    char name[32];
    std::snprintf(name, sizeof(name), "/frame_%03d.off", i);
    if(!CGAL::IO::write_polygon_mesh(directory + name, frame, CGAL::parameters::stream_precision(17))) {
      std::cerr << "error: " << directory + name << ": cannot write the file\n";
      return EXIT_FAILURE;
    }
    if(t == 1.) { // the curve passes through the key-frames: the middle one is reproduced
      for(Mesh::Vertex_index v : frame.vertices())
        error_at_middle_key = (std::max)(error_at_middle_key, std::sqrt(CGAL::squared_distance(frame.point(v), key_frames[1].point(v))));
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "wrote " << number_of_frames << " frames of " << num_faces(frame) << " faces to " << directory << "/ in "
            << seconds << " s (" << 1e3 * seconds / number_of_frames << " ms per frame, writing included)\n";
  if(number_of_frames % 2 == 1)
    std::cout << "largest distance to key-frame 1 at t = 1: " << error_at_middle_key << "\n";
  return error_at_middle_key < 1e-8 ? EXIT_SUCCESS : EXIT_FAILURE;
}
