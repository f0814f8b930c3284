// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

/*!
\class IsometricInterpolationSolverTraits IsometricInterpolationSolverTraits.h <CGAL/Isometric_shape_interpolation.h>
\ingroup PkgIsometricShapeInterpolationConcepts
\cgalConcept

The concept `IsometricInterpolationSolverTraits` describes the sparse linear solver that
`CGAL::Isometric_shape_interpolation` uses for its least-squares systems. It is %CGAL's
`SparseLinearAlgebraWithFactorTraits_d` (package Solver_interface): a solver that factors a
matrix once and then solves for as many right-hand sides as needed.

<b>What is factored.</b> Every matrix given to `factor()` is sparse, square, symmetric and
positive definite once the anchors are eliminated (one anchor face and one anchor vertex per
connected component make it so):
- the vertex system, a graph Laplacian of the mesh (section \ref isi_vertex_solve of the user
  manual). It depends on the connectivity only and is factored once, in the constructor of
  `CGAL::Isometric_shape_interpolation`; every in-between then costs three back-substitutions;
- with `CGAL::Frame_solver::DIRECT`, the \f$3F \times 3F\f$ frame system (a connection
  Laplacian, \f$F\f$ the number of faces, section \ref isi_frame_solve). Its sparsity pattern is
  fixed by the connectivity, but its values change with every in-between: it is refactored for
  every in-between, with three right-hand sides;
- with `CGAL::Frame_solver::CONJUGATE_GRADIENT`, the scalar Laplacian of the dual graph (one
  row per face), the preconditioner of the conjugate gradients. It is factored once and solved
  with nine right-hand sides per iteration; with refinement iterations
  (`CGAL::Isometric_shape_interpolation_options::refinement_iterations`), the same Laplacian with
  a shifted diagonal is factored once more;
- with the nonlinear polish (`CGAL::Isometric_shape_interpolation_options::polish`), the damped
  Gauss-Newton matrix \f$J^{\mathsf T} J + \lambda\, \mathrm{diag}(J^{\mathsf T} J)\f$ of size
  \f$3V \times 3V\f$ (\f$V\f$ vertices), factored at every polish iteration with one right-hand
  side.

A direct (factorizing) solver is therefore the right model: an \f$LDL^T\f$ or \f$LL^T\f$
Cholesky factorization.

<b>How the traits are used.</b> Through the generic interface below, the package copies each
matrix into a `Matrix` with `set_coef()`, calls `factor()`, and solves one right-hand side at a
time with `linear_solver()`. It keeps the `Matrix` alive as long as its factorization is used
(some models keep a pointer to it) and uses a fresh, default-constructed traits object for
every new factorization (copies of some models share one solver).

\cgalAdvancedBegin
<b>The Eigen fast path.</b> For `CGAL::Eigen_solver_traits<EigenSolver>` the generic interface
is bypassed: the Eigen solver is handed the `Eigen::SparseMatrix<double>` directly, and all
right-hand sides of a system are solved in one call. If `EigenSolver` has `analyzePattern()` and
`factorize()` (every direct sparse solver of Eigen does: `Eigen::SimplicialLDLT`,
`Eigen::SimplicialLLT`, `Eigen::SparseLU`, `Eigen::CholmodSupernodalLLT`, ...), the symbolic
analysis (fill-reducing ordering and elimination tree) of a matrix whose pattern does not change
is done once and reused: a refactorization of the frame system for a new in-between is then
numerical only. `CGAL::Eigen_solver_traits` itself only wraps `compute()`, which would redo the
symbolic analysis every time. Other Eigen solvers (without the split) call `compute()`.
\cgalAdvancedEnd

\cgalRefines{SparseLinearAlgebraWithFactorTraits_d}

\cgalHasModelsBegin
\cgalHasModels{CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >}
\cgalHasModelsBare{(the default of `CGAL::Isometric_shape_interpolation`)}
\cgalHasModels{CGAL::Eigen_solver_traits<Eigen::SimplicialLLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >}
\cgalHasModelsBare{`CGAL::Cholmod_supernodal_solver_traits`, that is
`CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<CGAL::Eigen_sparse_matrix<double>::EigenType> >`
(SuiteSparse's CHOLMOD; link the CMake target `Isometric_shape_interpolation_CHOLMOD`)}
\cgalHasModelsEnd

A concept has no header of its own: the include line above names the header of
`CGAL::Isometric_shape_interpolation`, the class that uses it.

\sa `CGAL::Isometric_shape_interpolation`
\sa `CGAL::Frame_solver`
*/
class IsometricInterpolationSolverTraits
{
public:
  /// \name Types
  /// @{

  /// The number type of the matrices and vectors; `double` in all models above.
  typedef unspecified_type NT;

  /// A sparse matrix: constructible as `Matrix(rows, columns)` (both of type `std::size_t`),
  /// with `set_coef(i, j, value, true)` to set the entry at row `i` and column `j` when it is
  /// known to be new.
  typedef unspecified_type Matrix;

  /// A dense vector: constructible as `Vector(n)`, with read and write access through
  /// `operator[](std::size_t)`.
  typedef unspecified_type Vector;

  /// @}

  /// \name Creation
  /// @{

  /// Default constructor. Traits objects are also copy-assigned.
  IsometricInterpolationSolverTraits();

  /// @}

  /// \name Operations
  /// @{

  /// Factors the matrix `A`, a symmetric positive definite matrix in all uses by this package,
  /// for later calls of `linear_solver()`. `D` is a scaling factor that the package ignores.
  /// The package keeps `A` alive as long as its factorization is in use.
  /// \returns `true` on success; on `false` the package throws
  ///          `CGAL::Isometric_shape_interpolation_error` (the system is singular or not
  ///          positive definite).
  bool factor(const Matrix& A, NT& D);

  /// Solves \f$A X = B\f$ with the matrix `A` of the last call of `factor()`.
  /// \returns `true` on success.
  bool linear_solver(const Vector& B, Vector& X);

  /// @}
};
