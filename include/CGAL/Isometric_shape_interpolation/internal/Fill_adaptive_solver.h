// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FILL_ADAPTIVE_SOLVER_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FILL_ADAPTIVE_SOLVER_H

// The factorization of the polish's Gauss-Newton systems (manual section isi_polish). These
// couple every vertex with its two-ring through 3 x 3 blocks, so their factors fill in far more
// than the frame and vertex systems: at 10k faces a factor has 3.2 million entries and costs
// 1.1e9 multiply-adds, which a supernodal factorization does with dense (BLAS-3) blocks three to
// four times faster than Eigen's simplicial LDL^T; on a few hundred faces the supernodal
// bookkeeping costs more than it saves. With the default solver traits (Eigen's simplicial
// LDL^T) and a build with CHOLMOD (CGAL_ISI_HAS_CHOLMOD), the choice is made once per pattern,
// from the work CHOLMOD's symbolic analysis predicts; other solver traits are used as given.

#include <CGAL/Isometric_shape_interpolation/internal/Sparse_solver.h>

#ifdef CGAL_ISI_HAS_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <cstdio>
#include <memory>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename SolverTraits>
struct Is_default_solver_traits : std::false_type {};
template <typename EigenSolver>
struct Is_default_solver_traits<CGAL::Eigen_solver_traits<EigenSolver>> : Is_simplicial_ldlt<EigenSolver> {};

template <typename SolverTraits>
class Fill_adaptive_solver
{
public:
  /// Predicted multiply-adds of a factorization above which CHOLMOD's supernodal factorization
  /// replaces the simplicial one. Measured on the polish systems of the benchmark cases (one
  /// thread): at 8.9e6 (800 faces) the supernodal one takes 1.1 to 2 times as long, at 1.9e7
  /// (1k faces) both are even, at 5e7 (2k faces) it is 1.7 to 2.2 times faster, at 1.1e9 (10k
  /// faces) 3 to 4.7 times.
  static constexpr double SUPERNODAL_MIN_FLOPS = 2e7;

  /// The symbolic analysis of A's pattern, and the choice of factorization it implies.
  void analyze(const Sparse_matrix& A)
  {
    if constexpr(!Is_default_solver_traits<SolverTraits>::value) {
      m_choice = "the solver traits: they are not the default, so they are used as given";
    } else {
#ifdef CGAL_ISI_HAS_CHOLMOD
      m_choice = "the solver traits";
#else
      m_choice = "the solver traits: this build has no CHOLMOD (link the CMake target "
                 "Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD for its supernodal "
                 "factorization of large polish systems)";
#endif
    }
#ifdef CGAL_ISI_HAS_CHOLMOD
    if constexpr(Is_default_solver_traits<SolverTraits>::value) {
      m_supernodal.reset(new Supernodal());
      m_supernodal->analyze(A);
      const double flops = m_supernodal->eigen_solver().cholmod().fl;
      const bool is_supernodal =
        m_supernodal->eigen_solver().info() == Eigen::Success && flops >= SUPERNODAL_MIN_FLOPS;
      char text[160];
      std::snprintf(text, sizeof(text), "%s: the symbolic analysis predicts %.2g multiply-adds per factorization (%s %.2g)",
                    is_supernodal ? "CHOLMOD's supernodal Cholesky" : "the solver traits",
                    flops, is_supernodal ? ">=" : "<", SUPERNODAL_MIN_FLOPS);
      m_choice = text;
      if(is_supernodal) return;
      m_supernodal.reset();
    }
#endif
    m_traits_solver.analyze(A);
  }

  /// Factors A, whose pattern is that of the last analyze().
  bool factor(const Sparse_matrix& A)
  {
#ifdef CGAL_ISI_HAS_CHOLMOD
    if(m_supernodal) return m_supernodal->factor(A);
#endif
    return m_traits_solver.factor(A);
  }

  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
#ifdef CGAL_ISI_HAS_CHOLMOD
    if(m_supernodal) return m_supernodal->solve(B, X);
#endif
    return m_traits_solver.solve(B, X);
  }

  /// Which factorization runs and why, for the report.
  const std::string& choice() const { return m_choice; }

private:
  Sparse_solver<SolverTraits> m_traits_solver;
#ifdef CGAL_ISI_HAS_CHOLMOD
  typedef Sparse_solver<CGAL::Eigen_solver_traits<Eigen::CholmodSupernodalLLT<Sparse_matrix>>> Supernodal;
  std::unique_ptr<Supernodal> m_supernodal; // set when it was chosen
#endif
  std::string m_choice;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_FILL_ADAPTIVE_SOLVER_H
