// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_CHOLMOD_SOLVER_TRAITS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_CHOLMOD_SOLVER_TRAITS_H

/// \file Cholmod_solver_traits.h
/// Solver traits on SuiteSparse's CHOLMOD supernodal Cholesky factorization. Including this
/// header needs SuiteSparse: link the CMake target
/// `Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD` (it exists when CHOLMOD
/// was found both where the package was configured and by your project), which also defines
/// `CGAL_ISI_HAS_CHOLMOD`.

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>

#include <Eigen/CholmodSupport>

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationSolverTraits
/// A model of `SparseLinearAlgebraWithFactorTraits_d` on CHOLMOD's supernodal \f$LL^T\f$ factorization
/// (dense BLAS-3 blocks: its speed depends on the BLAS installed, e.g. OpenBLAS). The symbolic
/// analysis is done once per matrix pattern. Pass it as the `SolverTraits` parameter of
/// `CGAL::Isometric_shape_interpolation`. It factors faster than the default
/// `Eigen::SimplicialLDLT` but solves slower, and linear in-betweens are mostly solves: a full
/// in-between of a tube took 11.6 to 12.5 ms with these traits against 3.6 to 3.7 ms with the
/// default, which is why the default stays. Only the nonlinear polish gains (its factorizations
/// fill in a lot), and it already factors with CHOLMOD where that pays, with the default traits
/// (manual section \ref isi_solver). The package leaves CHOLMOD's OpenMP threads and the BLAS's
/// to the program, which on a machine of few cores should limit them (manual section
/// \ref isi_polish, "Threads").
typedef CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>
  Cholmod_supernodal_solver_traits;

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_CHOLMOD_SOLVER_TRAITS_H
