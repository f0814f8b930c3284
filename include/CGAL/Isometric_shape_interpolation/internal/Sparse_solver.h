// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_SPARSE_SOLVER_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_SPARSE_SOLVER_H

// One interface over any model of SparseLinearAlgebraWithFactorTraits_d: factor a matrix whose
// sparsity pattern is fixed, refactor it when its values change, solve for several right-hand
// sides. For CGAL::Eigen_solver_traits wrapping a direct Eigen solver the symbolic analysis is
// done once and reused by every refactorization (only compute() is wrapped by CGAL).

#include <CGAL/Isometric_shape_interpolation/Options.h>

#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/Sparse>

#include <memory>
#include <string>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

typedef Eigen::SparseMatrix<double> Sparse_matrix; // column major, the type Eigen solvers take
typedef Eigen::MatrixXd Dense_matrix;
/// Several right-hand sides stored row by row: the values of one unknown are contiguous.
typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Row_matrix;

template <typename S, typename = void>
struct Has_split_factorization : std::false_type {};
template <typename S>
struct Has_split_factorization<S, std::void_t<decltype(std::declval<S&>().analyzePattern(std::declval<const Sparse_matrix&>())),
                                              decltype(std::declval<S&>().factorize(std::declval<const Sparse_matrix&>()))>>
  : std::true_type {};

template <typename S>
struct Is_simplicial_ldlt : std::false_type {};
template <typename Scalar, int Options, typename Index, int UpLo, typename Ordering>
struct Is_simplicial_ldlt<Eigen::SimplicialLDLT<Eigen::SparseMatrix<Scalar, Options, Index>, UpLo, Ordering>>
  : std::true_type {};

/// Solves (P^T L D L^T P) X = B in place for the right-hand sides stored row by row, with the
/// factors of an Eigen::SimplicialLDLT. Eigen solves one column after the other and so reads
/// the factor twice per column; here each pass reads it once for all columns, which is what
/// makes the nine right-hand sides of the frame preconditioner cheap (the solves are bound by
/// memory traffic, not arithmetic).
template <int Columns, typename Ldlt>
void ldlt_solve_rows(const Ldlt& ldlt, Row_matrix& B, Row_matrix& work)
{
  typedef Eigen::Matrix<double, 1, Columns> Row;
  typedef Eigen::Map<Row> Row_map;
  const Eigen::Index n = B.rows(), m = B.cols();
  const auto& L = ldlt.matrixL().nestedExpression(); // strictly lower, column major
  const auto* outer = L.outerIndexPtr();
  const auto* inner = L.innerIndexPtr();
  const double* value = L.valuePtr();
  const auto& D = ldlt.vectorD();
  const auto& permutation = ldlt.permutationP().indices();
  work.resize(n, m);
  auto row = [m](Row_matrix& M, Eigen::Index i) { return Row_map(M.data() + i * m, m); };
  Row y;
  if constexpr(Columns == Eigen::Dynamic) y.resize(m);
  for(Eigen::Index i = 0; i < n; ++i) row(work, permutation[i]) = row(B, i);
  for(Eigen::Index j = 0; j < n; ++j) { // L z = P b, column by column of L
    y = row(work, j);
    for(auto p = outer[j]; p < outer[j + 1]; ++p) row(work, inner[p]).noalias() -= value[p] * y;
  }
  for(Eigen::Index j = n - 1; j >= 0; --j) { // L^T y = D^-1 z, row by row of L^T
    y = row(work, j) / D[j];
    for(auto p = outer[j]; p < outer[j + 1]; ++p) y.noalias() -= value[p] * row(work, inner[p]);
    row(work, j) = y;
  }
  for(Eigen::Index i = 0; i < n; ++i) row(B, i) = row(work, permutation[i]);
}

/// Row-stored right-hand sides through a solver that only solves column-major ones: copies
/// B into `columns`, solves into `solution` and copies back.
template <typename Solver>
bool solve_rows_by_columns(Solver& solver, Row_matrix& B, Dense_matrix& columns, Dense_matrix& solution)
{
  columns = B;
  if(!solver.solve(columns, solution)) return false;
  B = solution;
  return true;
}

/// Generic path: copies the matrix into the traits' own matrix type and solves column by column,
/// using only what the concept SparseLinearAlgebraWithFactorTraits_d guarantees.
template <typename SolverTraits>
class Sparse_solver
{
public:
  /// Set-up work for matrices with the pattern of A (the concept offers none).
  void analyze(const Sparse_matrix&) {}

  bool factor(const Sparse_matrix& A)
  {
    // The square constructor: CGAL 5.5's (rows, columns) constructor of Eigen_sparse_matrix
    // reads a member before initializing it (reported by UndefinedBehaviorSanitizer).
    m_matrix.reset(new typename SolverTraits::Matrix(static_cast<std::size_t>(A.rows())));
    for(Eigen::Index c = 0; c < A.outerSize(); ++c)
      for(Sparse_matrix::InnerIterator it(A, c); it; ++it)
        m_matrix->set_coef(static_cast<std::size_t>(it.row()), static_cast<std::size_t>(it.col()), it.value(), true);
    typename SolverTraits::NT D;
    m_traits = SolverTraits(); // a fresh solver: copies of some traits share their solver
    return m_traits.factor(*m_matrix, D);
  }

  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    const std::size_t n = static_cast<std::size_t>(B.rows());
    X.resize(B.rows(), B.cols());
    typename SolverTraits::Vector b(n), x(n);
    for(Eigen::Index c = 0; c < B.cols(); ++c) {
      for(std::size_t i = 0; i < n; ++i) b[i] = B(Eigen::Index(i), c);
      if(!m_traits.linear_solver(b, x)) return false;
      for(std::size_t i = 0; i < n; ++i) X(Eigen::Index(i), c) = x[i];
    }
    return true;
  }

  /// Solves in place for the right-hand sides stored row by row.
  bool solve_rows(Row_matrix& B) { return solve_rows_by_columns(*this, B, m_columns, m_solution); }

  /// The size of the factor is not known through the concept.
  bool factor_statistics(double&, double&) const { return false; }

private:
  SolverTraits m_traits;
  Dense_matrix m_columns, m_solution;
  std::shared_ptr<typename SolverTraits::Matrix> m_matrix; // the traits may keep a pointer to it
};

/// Eigen path: the Eigen solver works on the matrix directly, all right-hand sides at once.
template <typename EigenSolver>
class Sparse_solver<CGAL::Eigen_solver_traits<EigenSolver>>
{
public:
  /// The symbolic analysis of A's pattern, which every later factor() of it reuses.
  void analyze(const Sparse_matrix& A)
  {
    if constexpr(Has_split_factorization<EigenSolver>::value) {
      m_traits.solver().analyzePattern(A);
      m_is_analyzed = true;
      m_rows = A.rows();
      m_non_zeros = A.nonZeros();
    }
  }

  bool factor(const Sparse_matrix& A)
  {
    EigenSolver& solver = m_traits.solver();
    if constexpr(Has_split_factorization<EigenSolver>::value) {
      // The pattern of A never changes for a given object, so analyse it once.
      if(!m_is_analyzed || A.rows() != m_rows || A.nonZeros() != m_non_zeros) analyze(A);
      solver.factorize(A);
    } else {
      solver.compute(A);
    }
    m_is_factored = solver.info() == Eigen::Success;
    return m_is_factored;
  }

  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    X = m_traits.solver().solve(B);
    return m_traits.solver().info() == Eigen::Success && X.allFinite();
  }

  /// Solves in place for the right-hand sides stored row by row.
  bool solve_rows(Row_matrix& B)
  {
    const EigenSolver& solver = m_traits.solver();
    if(solver.info() != Eigen::Success) return false;
    if constexpr(Is_simplicial_ldlt<EigenSolver>::value) {
      // Fixed widths for the package's own systems (vertex solve, frame preconditioner).
      if(B.cols() == 3) ldlt_solve_rows<3>(solver, B, m_work);
      else if(B.cols() == 9) ldlt_solve_rows<9>(solver, B, m_work);
      else ldlt_solve_rows<Eigen::Dynamic>(solver, B, m_work);
      return B.allFinite();
    } else {
      // Some Eigen solvers (SparseLU) only solve into column-major matrices.
      return solve_rows_by_columns(*this, B, m_columns, m_solution);
    }
  }

  /// The Eigen solver, for what only it knows (CHOLMOD's predicted work, say).
  EigenSolver& eigen_solver() { return m_traits.solver(); }

  /// For Eigen::SimplicialLDLT: the number of off-diagonal entries of L and the sum of their
  /// squares per column (the multiply-adds of the factorization, up to lower-order terms).
  bool factor_statistics(double& nonzeros, double& factor_flops) const
  {
    if constexpr(Is_simplicial_ldlt<EigenSolver>::value) {
      if(!m_is_factored) return false; // Eigen asserts on info() before any factorization
      // CGAL's traits only give the solver through a non-const member.
      const EigenSolver& solver = const_cast<CGAL::Eigen_solver_traits<EigenSolver>&>(m_traits).solver();
      const auto& L = solver.matrixL().nestedExpression();
      nonzeros = double(L.nonZeros());
      factor_flops = 0.;
      for(Eigen::Index j = 0; j < L.outerSize(); ++j) {
        const double c = double(L.outerIndexPtr()[j + 1] - L.outerIndexPtr()[j]);
        factor_flops += c * c;
      }
      return true;
    } else {
      (void)nonzeros;
      (void)factor_flops;
      return false;
    }
  }

private:
  CGAL::Eigen_solver_traits<EigenSolver> m_traits;
  Row_matrix m_work;
  Dense_matrix m_columns, m_solution;
  bool m_is_analyzed = false, m_is_factored = false;
  Eigen::Index m_rows = 0, m_non_zeros = 0;
};

inline Numerical_failure solver_error(const std::string& what)
{
  return Numerical_failure("the sparse solver failed on the " + what +
                           " (the system is singular or not positive definite, or the solver ran out of memory)");
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_SPARSE_SOLVER_H
