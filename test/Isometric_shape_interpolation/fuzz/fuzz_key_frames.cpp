// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// libFuzzer target over the programs' key-frame readers (support/isi_support/) and the library's
// validation behind them. The first byte picks the format; the rest is the file. A file that is
// accepted becomes both key-frames of an interpolation (so the topology checks, the solves and
// the placement run on it too). The only acceptable outcomes are success,
// isi_support::Key_frame_file_error or CGAL::Isometric_interpolation::Invalid_input: any crash, sanitizer
// report, other exception or non-finite output is a finding.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include <isi_support/read_key_frame.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size < 1 || size > 64 * 1024) return 0;
  static const char* const formats[] = {"off", "obj", "ply", "stl"};
  const std::string format = formats[data[0] % 4];
  std::istringstream in(std::string(reinterpret_cast<const char*>(data) + 1, size - 1), std::ios::binary);
  Mesh mesh;
  try {
    isi_support::read_key_frame(in, format, mesh, "fuzz input");
    if(num_faces(mesh) > 5000) return 0; // keep each run fast
    CGAL::Isometric_shape_interpolation<Mesh> interpolation(mesh);
    interpolation.add_key_frame(mesh);
    interpolation.add_key_frame(mesh);
    Mesh out(mesh);
    interpolation.interpolate(0.5, out);
    for(auto v : vertices(out)) {
      const auto& p = out.point(v);
      if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) std::abort();
    }
  } catch(const isi_support::Key_frame_file_error&) {
    // a refusal of the file with a message: the expected outcome for bad input
  } catch(const CGAL::Isometric_interpolation::Invalid_input&) {
    // a refusal of the mesh by the library, with a message: expected too
  }
  return 0;
}
