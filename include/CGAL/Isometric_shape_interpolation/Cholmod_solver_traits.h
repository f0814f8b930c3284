// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_CHOLMOD_SOLVER_TRAITS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_CHOLMOD_SOLVER_TRAITS_H

/// \file Cholmod_solver_traits.h
/// Solver traits on SuiteSparse's CHOLMOD supernodal Cholesky factorization. Including this
/// header needs SuiteSparse: link the CMake target `Isometric_shape_interpolation_CHOLMOD`
/// (defined when CHOLMOD is found at configure time), which also defines `CGAL_ISI_HAS_CHOLMOD`.

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Eigen_sparse_matrix.h>

#include <Eigen/CholmodSupport>

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationSolverTraits
/// A model of `SparseLinearAlgebraWithFactorTraits_d` on CHOLMOD's supernodal \f$LL^T\f$ factorization
/// (dense BLAS-3 blocks: its speed depends on the BLAS installed, e.g. OpenBLAS). The symbolic
/// analysis is done once per matrix pattern. Pass it as the `SolverTraits` parameter of
/// `CGAL::Isometric_shape_interpolation`; the default remains `Eigen::SimplicialLDLT` (the benchmarks
/// compare both on this package's systems). While CHOLMOD works, its OpenMP threads and OpenBLAS's are
/// kept to the free cores (manual section \ref isi_polish, "Threads").
typedef CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>
  Cholmod_supernodal_solver_traits;

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_CHOLMOD_SOLVER_TRAITS_H
