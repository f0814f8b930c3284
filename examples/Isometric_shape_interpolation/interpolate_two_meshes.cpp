// Interpolates two key-frames with the default options:
//   interpolate_two_meshes SOURCE TARGET T OUTPUT
// The formats (.off, .obj, .ply) come from the file extensions. On bad input it prints an
// error and exits with status 2, writing nothing.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>
#include <CGAL/Isometric_shape_interpolation/IO/read_key_frame.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

int main(int argc, char* argv[])
{
  if(argc != 5) {
    std::cerr << "usage: " << argv[0] << " SOURCE TARGET T OUTPUT\n";
    return 2;
  }
  const std::string output_name = argv[4];
  try {
    char* end = nullptr;
    const double t = std::strtod(argv[3], &end);
    if(end == argv[3] || *end != '\0' || !std::isfinite(t)) {
      std::cerr << "error: T must be a finite number, not '" << argv[3] << "'\n";
      return 2;
    }
    Mesh source, target, output;
    CGAL::IO::read_key_frame(argv[1], source); // throws, naming the file and the problem
    CGAL::IO::read_key_frame(argv[2], target);

    const CGAL::Isometric_shape_interpolation_report report =
      CGAL::interpolate_isometrically(source, target, t, output);
    if(report.number_of_clamped_faces > 0)
      std::cerr << "warning: " << report.number_of_clamped_faces
                << " faces had lengths violating the triangle inequality and were clamped\n";

    // Write to a temporary name first so that a failed write leaves no partial file.
    // The temporary keeps the extension: CGAL picks the format from it.
    const std::size_t dot = output_name.find_last_of('.');
    const std::size_t slash = output_name.find_last_of('/');
    const bool has_extension = dot != std::string::npos && (slash == std::string::npos || dot > slash);
    const std::string temporary = has_extension
      ? output_name.substr(0, dot) + ".partial" + output_name.substr(dot)
      : output_name + ".partial";
    if(!CGAL::IO::write_polygon_mesh(temporary, output, CGAL::parameters::stream_precision(17))) {
      std::remove(temporary.c_str());
      std::cerr << "error: " << output_name << ": cannot write the output (unknown extension or unwritable path)\n";
      return 2;
    }
    if(std::rename(temporary.c_str(), output_name.c_str()) != 0) {
      std::remove(temporary.c_str());
      std::cerr << "error: " << output_name << ": cannot write the output\n";
      return 2;
    }
  } catch(const CGAL::Isometric_shape_interpolation_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
