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

template <typename S, typename = void>
struct Has_split_factorization : std::false_type {};
template <typename S>
struct Has_split_factorization<S, std::void_t<decltype(std::declval<S&>().analyzePattern(std::declval<const Sparse_matrix&>())),
                                              decltype(std::declval<S&>().factorize(std::declval<const Sparse_matrix&>()))>>
  : std::true_type {};

/// Generic path: copies the matrix into the traits' own matrix type and solves column by column,
/// using only what the concept SparseLinearAlgebraWithFactorTraits_d guarantees.
template <typename SolverTraits>
class Sparse_solver
{
public:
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

private:
  SolverTraits m_traits;
  std::shared_ptr<typename SolverTraits::Matrix> m_matrix; // the traits may keep a pointer to it
};

/// Eigen path: the Eigen solver works on the matrix directly, all right-hand sides at once.
template <typename EigenSolver>
class Sparse_solver<CGAL::Eigen_solver_traits<EigenSolver>>
{
public:
  bool factor(const Sparse_matrix& A)
  {
    EigenSolver& solver = m_traits.solver();
    if constexpr(Has_split_factorization<EigenSolver>::value) {
      // The pattern of A never changes for a given object, so analyse it once.
      if(!m_is_analyzed || A.rows() != m_rows || A.nonZeros() != m_non_zeros) {
        solver.analyzePattern(A);
        m_is_analyzed = true;
        m_rows = A.rows();
        m_non_zeros = A.nonZeros();
      }
      solver.factorize(A);
    } else {
      solver.compute(A);
    }
    return solver.info() == Eigen::Success;
  }

  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    X = m_traits.solver().solve(B);
    return m_traits.solver().info() == Eigen::Success && X.allFinite();
  }

private:
  CGAL::Eigen_solver_traits<EigenSolver> m_traits;
  bool m_is_analyzed = false;
  Eigen::Index m_rows = 0, m_non_zeros = 0;
};

inline Isometric_shape_interpolation_error solver_error(const std::string& what)
{
  return Isometric_shape_interpolation_error("the sparse solver failed on the " + what +
                                             " (the system is singular or not positive definite)");
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_SPARSE_SOLVER_H
