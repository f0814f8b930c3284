// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// Choosing the sparse solver: the third template parameter is any model of CGAL's
// SparseLinearAlgebraWithFactorTraits_d. Here CHOLMOD's supernodal Cholesky when the build
// found SuiteSparse (the CMake target Isometric_shape_interpolation_CHOLMOD links it and
// defines CGAL_ISI_HAS_CHOLMOD), otherwise Eigen's SparseLU; the result is compared with the
// one of Eigen's SimplicialLDLT.
//
//   choose_solver [OUTPUT.off]      (default: bent_tube.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Isometric_shape_interpolation.h>
#ifdef CGAL_ISI_HAS_CHOLMOD
#include <CGAL/Isometric_shape_interpolation/Cholmod_solver_traits.h>
#else
#include <Eigen/SparseLU>
#endif
#include <Eigen/SparseCholesky>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <isi_support/generated_key_frames.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef CGAL::Eigen_sparse_matrix<double>::EigenType Eigen_matrix;

#ifdef CGAL_ISI_HAS_CHOLMOD
typedef CGAL::Isometric_interpolation::Cholmod_supernodal_solver_traits Solver_traits;
const char* const solver_name = "CHOLMOD supernodal LLT";
#else
typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen_matrix, Eigen::COLAMDOrdering<int>>> Solver_traits;
const char* const solver_name = "Eigen SparseLU";
#endif
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen_matrix>> Ldlt_solver_traits;

// CGAL::Default keeps the default for the vertex point map.
typedef CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, Solver_traits> Interpolation;
typedef CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, Ldlt_solver_traits> Ldlt_interpolation;

// Builds the interpolation of two key-frames and times the in-between at t = 0.5.
template <typename Interpolation_type>
Mesh in_between(const Mesh& source, const Mesh& target, const char* name)
{
  const auto start = std::chrono::steady_clock::now();
  Interpolation_type interpolation(source);
  interpolation.add_key_frame(source);
  interpolation.add_key_frame(target);
  Mesh result = source;
  interpolation.interpolate(0.5, result);
  std::cout << name << ": " << 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()
            << " ms (set-up and one in-between)\n";
  return result;
}

int main(int argc, char* argv[])
{
  const std::string output = argc > 1 ? argv[1] : "bent_tube.off";
  // A tube of 32 x 128 quads bending by 270 degrees (8192 faces).
  const Mesh straight = isi_support::to_mesh<Mesh>(isi_support::bent_tube(32, 128, 0.3, 4., 0.));
  const Mesh bent = isi_support::to_mesh<Mesh>(isi_support::bent_tube(32, 128, 0.3, 4., 1.5 * isi_support::PI));

  const Mesh chosen = in_between<Interpolation>(straight, bent, solver_name);
  const Mesh reference = in_between<Ldlt_interpolation>(straight, bent, "Eigen SimplicialLDLT");

  // Both solve the same least-squares systems: the shapes agree to rounding.
  double difference = 0.;
  for(Mesh::Vertex_index v : chosen.vertices())
    difference = (std::max)(difference, std::sqrt(CGAL::squared_distance(chosen.point(v), reference.point(v))));
  std::cout << "largest distance between the two in-betweens: " << difference << " (the tube is 4 long)\n";

  CGAL::IO::write_polygon_mesh(output, chosen, CGAL::parameters::stream_precision(17));
  return difference < 1e-8 ? EXIT_SUCCESS : EXIT_FAILURE;
}
