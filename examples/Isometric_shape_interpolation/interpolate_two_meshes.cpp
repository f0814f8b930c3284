// Interpolates two key-frames with the default options:
//   interpolate_two_meshes SOURCE TARGET T OUTPUT
// The formats (.off, .obj, .ply, .stl) come from the file extensions. On bad input it prints an
// error and exits with status 2.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <cmath>
#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

int main(int argc, char* argv[])
{
  if(argc != 5) {
    std::cerr << "usage: " << argv[0] << " SOURCE TARGET T OUTPUT\n";
    return 2;
  }
  char* end = nullptr;
  const double t = std::strtod(argv[3], &end);
  if(end == argv[3] || *end != '\0' || !std::isfinite(t)) {
    std::cerr << "error: T must be a finite number, not '" << argv[3] << "'\n";
    return 2;
  }

  Mesh source, target, output;
  for(int i : {1, 2})
    if(!CGAL::IO::read_polygon_mesh(argv[i], i == 1 ? source : target)) {
      std::cerr << "error: " << argv[i] << ": cannot read a polygon mesh from it\n";
      return 2;
    }

  try {
    // Checks that both are triangle meshes of one connectivity, throwing a message otherwise.
    const CGAL::Isometric_interpolation::Report report =
      CGAL::Isometric_interpolation::interpolate_isometrically(source, target, t, output);
    if(report.number_of_clamped_faces > 0)
      std::cerr << "warning: " << report.number_of_clamped_faces
                << " faces had lengths violating the triangle inequality and were clamped\n";
  } catch(const CGAL::Isometric_interpolation::Invalid_input& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }

  if(!CGAL::IO::write_polygon_mesh(argv[4], output, CGAL::parameters::stream_precision(17))) {
    std::cerr << "error: " << argv[4] << ": cannot write the output (unknown extension or unwritable path)\n";
    return 2;
  }
  return 0;
}
