// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later

/*!
\ingroup PkgIsometricShapeInterpolationConcepts
\cgalConcept
\headerfile Isometric_shape_interpolation.h <CGAL/Isometric_shape_interpolation.h>

The concept of the `SolverTraits` parameter of `CGAL::Isometric_shape_interpolation`: %CGAL's
concept <a href="https://doc.cgal.org/latest/Solver_interface/classSparseLinearAlgebraWithFactorTraits__d.html">`SparseLinearAlgebraWithFactorTraits_d`</a>
of the package <em>%CGAL and Solvers</em>, which %CGAL documents. This page lists what the
package uses of it (manual section \ref isi_solver).

Every matrix the package factors is square, symmetric positive definite and real: the vertex
Laplacian, the dual-graph Laplacian, the frame matrix (with `Frame_solver::DIRECT`) and the
damped Gauss-Newton matrix of the polish. For each, the package fills a `Matrix` of the traits
with `set_coef()`, calls `factor()` once on a traits object created for that matrix (default
constructed: copies of some traits share their solver), then `linear_solver()` once per
right-hand side. A `false` from `factor()` or `linear_solver()` throws
`CGAL::Isometric_interpolation::Numerical_failure` (manual section \ref isi_errors).

For `CGAL::Eigen_solver_traits` of a direct Eigen solver the package bypasses this interface
and talks to the Eigen solver: it analyses the pattern once when the solver separates
`analyzePattern()` from `factorize()`, and solves all right-hand sides in one call (manual
section \ref isi_solver, "the Eigen fast path"). Any other model goes through the interface
below.

\cgalHasModel `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >`, the default
\cgalHasModel `CGAL::Isometric_interpolation::Cholmod_supernodal_solver_traits` (header `Cholmod_solver_traits.h`; needs SuiteSparse)
\cgalHasModel `CGAL::Eigen_solver_traits<Eigen::SparseLU<CGAL::Eigen_sparse_matrix<double>::EigenType> >` and other Eigen direct solvers
*/
class SparseLinearAlgebraWithFactorTraits_d
{
public:
  /// \name Types
  /// @{

  /// The number type of the matrices and vectors; the package passes `double`s.
  typedef unspecified_type NT;

  /// A square sparse matrix, a model of %CGAL's `SparseLinearAlgebraTraits_d::Matrix`: the
  /// package uses its constructor from a dimension `Matrix(std::size_t n)` and
  /// `set_coef(i, j, value, true)`, once for every stored entry of the matrix.
  typedef unspecified_type Matrix;

  /// A dense vector, a model of %CGAL's `SparseLinearAlgebraTraits_d::Vector`: the package
  /// uses its constructor from a dimension `Vector(std::size_t n)` and `operator[]`.
  typedef unspecified_type Vector;

  /// @}

  /// \name Operations
  /// @{

  /// Default constructor: a solver that has factored nothing yet.
  SparseLinearAlgebraWithFactorTraits_d();

  /// Factors `A` and returns whether it succeeded. `D` is a scaling factor of %CGAL's concept;
  /// the package ignores it. The traits may keep a pointer to `A`: the package keeps `A` alive
  /// as long as the traits object.
  bool factor(const Matrix& A, NT& D);

  /// Solves \f$A X = B\f$ with the last factored `A` and returns whether it succeeded.
  bool linear_solver(const Vector& B, Vector& X);

  /// @}
};
