// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_SOLVERS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_SOLVERS_H

// `--solver NAME`: the solver traits is a template parameter of the interpolation class, so
// the choice at run time is a choice among instantiations, one per name of
// `available_solvers()` (command_line.h).

#include "command_line.h"

#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#ifdef CGAL_ISI_HAS_CHOLMOD
#include <CGAL/Isometric_shape_interpolation/Cholmod_solver_traits.h>
#endif

#include <string>

namespace ISI_tool {

typedef CGAL::Eigen_sparse_matrix<double>::EigenType Eigen_matrix;

template <typename T>
struct Solver_tag
{
  typedef T type;
};

/// Calls `f(Solver_tag<SolverTraits>())` with the traits named `name` and returns its result.
/// \throws Usage_error if this build does not have `name`
template <typename Function>
auto with_solver(const std::string& name, Function&& f)
{
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen_matrix>> Ldlt;
  typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen_matrix, Eigen::COLAMDOrdering<int>>> Sparse_lu;
  if(name == "ldlt") return f(Solver_tag<Ldlt>());
  if(name == "sparselu") return f(Solver_tag<Sparse_lu>());
#ifdef CGAL_ISI_HAS_CHOLMOD
  if(name == "cholmod") return f(Solver_tag<CGAL::Isometric_interpolation::Cholmod_supernodal_solver_traits>());
#endif
  throw Usage_error("--solver: '" + name + "' is not in this build");
}

} // namespace ISI_tool

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_SOLVERS_H
