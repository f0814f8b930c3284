// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_BASES_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_BASES_H

// The dense linear algebra of the reduced solve (manual section isi_reduced): the principal
// components (POD) of columns given by their Gram matrix, the greedy interpolation points of a
// basis (DEIM), and non-negative least squares (the weights of the edge cubature).

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// Non-negative least squares min |G x - t|, x >= 0 (Lawson and Hanson's active set, its normal
/// equations updated column by column), stopped at `max_columns` positive entries or a relative
/// residual below `tolerance`. Returns the columns of the positive entries and sets their values.
inline std::vector<std::size_t> nonnegative_least_squares(const Eigen::MatrixXd& G, const Eigen::VectorXd& t,
                                                         std::size_t max_columns, double tolerance,
                                                         std::vector<double>& values, double& relative_residual)
{
  std::vector<std::size_t> passive;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(G.cols());
  Eigen::VectorXd residual = t;
  const double t_norm = t.norm();
  Eigen::MatrixXd normal(0, 0); // G_P^T G_P
  Eigen::VectorXd projected(0); // G_P^T t
  auto remove = [&](std::size_t i) {
    const Eigen::Index n = Eigen::Index(passive.size()), ii = Eigen::Index(i);
    Eigen::MatrixXd reduced(n - 1, n - 1);
    reduced << normal.topLeftCorner(ii, ii), normal.block(0, ii + 1, ii, n - 1 - ii),
      normal.block(ii + 1, 0, n - 1 - ii, ii), normal.bottomRightCorner(n - 1 - ii, n - 1 - ii);
    normal = reduced;
    Eigen::VectorXd p(n - 1);
    p << projected.head(ii), projected.tail(n - 1 - ii);
    projected = p;
    passive.erase(passive.begin() + std::ptrdiff_t(i));
  };
  while(passive.size() < max_columns && residual.norm() > tolerance * t_norm) {
    Eigen::VectorXd gradient = G.transpose() * residual;
    for(std::size_t j : passive) gradient(Eigen::Index(j)) = -1.;
    Eigen::Index best;
    if(gradient.maxCoeff(&best) <= 0.) break;
    const Eigen::Index n = Eigen::Index(passive.size());
    Eigen::VectorXd cross(n);
    for(Eigen::Index i = 0; i < n; ++i) cross(i) = G.col(Eigen::Index(passive[std::size_t(i)])).dot(G.col(best));
    normal.conservativeResize(n + 1, n + 1);
    normal.row(n).head(n) = cross.transpose();
    normal.col(n).head(n) = cross;
    normal(n, n) = G.col(best).squaredNorm();
    projected.conservativeResize(n + 1);
    projected(n) = G.col(best).dot(t);
    passive.push_back(std::size_t(best));
    for(;;) {
      const Eigen::VectorXd z = normal.ldlt().solve(projected);
      if(z.minCoeff() > 0.) {
        for(std::size_t i = 0; i < passive.size(); ++i) x(Eigen::Index(passive[i])) = z(Eigen::Index(i));
        break;
      }
      // Back along the segment to where the first entry reaches zero; those leave the set.
      double alpha = 1.;
      for(std::size_t i = 0; i < passive.size(); ++i) {
        const double xi = x(Eigen::Index(passive[i])), zi = z(Eigen::Index(i));
        if(zi <= 0.) alpha = (std::min)(alpha, xi / (xi - zi));
      }
      for(std::size_t i = 0; i < passive.size(); ++i) {
        double& xi = x(Eigen::Index(passive[i]));
        xi += alpha * (z(Eigen::Index(i)) - xi);
      }
      for(std::size_t i = passive.size(); i-- > 0;)
        if(!(x(Eigen::Index(passive[i])) > 1e-14)) {
          x(Eigen::Index(passive[i])) = 0.;
          remove(i);
        }
      if(passive.empty()) break;
    }
    residual = t;
    for(std::size_t j : passive) residual -= x(Eigen::Index(j)) * G.col(Eigen::Index(j));
  }
  values.clear();
  for(std::size_t j : passive) values.push_back(x(Eigen::Index(j)));
  relative_residual = t_norm > 0. ? residual.norm() / t_norm : 0.;
  return passive;
}

/// DEIM of the columns of `modes` (orthonormal): the rows where the greedy selection
/// interpolates each mode in turn, grouped by `group` consecutive rows (a face's 3 halfedges):
/// returns the groups chosen, in order, without repetition.
inline std::vector<std::size_t> deim_groups(const Eigen::MatrixXd& modes, std::size_t group)
{
  std::vector<Eigen::Index> rows;
  std::vector<std::size_t> groups;
  for(Eigen::Index j = 0; j < modes.cols(); ++j) {
    Eigen::VectorXd residual = modes.col(j);
    if(j > 0) {
      Eigen::MatrixXd picked(j, j);
      Eigen::VectorXd value(j);
      for(Eigen::Index i = 0; i < j; ++i) {
        picked.row(i) = modes.row(rows[std::size_t(i)]).head(j);
        value(i) = modes(rows[std::size_t(i)], j);
      }
      residual -= modes.leftCols(j) * picked.fullPivLu().solve(value);
    }
    Eigen::Index row;
    residual.cwiseAbs().maxCoeff(&row);
    rows.push_back(row);
    const std::size_t g = std::size_t(row) / group;
    if(std::find(groups.begin(), groups.end(), g) == groups.end()) groups.push_back(g);
  }
  return groups;
}

/// The POD of columns whose Gram matrix is `gram` (lower triangle read): the coefficients that
/// make their leading left singular vectors (columns times coefficients), those whose squared
/// singular value is above `energy` times the largest, at most `max_modes`.
inline Eigen::MatrixXd pod_coefficients(const Eigen::MatrixXd& gram, double energy, std::size_t max_modes)
{
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(gram);
  const Eigen::VectorXd& lambda = eigen.eigenvalues(); // ascending
  const Eigen::Index n = lambda.size();
  Eigen::Index kept = 0;
  while(kept < n && std::size_t(kept) < max_modes && lambda(n - 1 - kept) > energy * lambda(n - 1)) ++kept;
  Eigen::MatrixXd coefficients(n, kept);
  for(Eigen::Index j = 0; j < kept; ++j)
    coefficients.col(j) = eigen.eigenvectors().col(n - 1 - j) / std::sqrt(lambda(n - 1 - j));
  return coefficients;
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_REDUCED_BASES_H
