// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_GEOMETRY_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_GEOMETRY_H

// Small dense kernels shared by every stage: angles, face frames, local triangles, rotations.

#include <CGAL/number_type_config.h> // CGAL_PI

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
// Not `CGAL::Isometric_shape_interpolation`: that name is the public class.
namespace Isometric_interpolation {
namespace internal {

typedef Eigen::Vector3d Vector3;
typedef Eigen::Matrix3d Matrix3;
/// Positions of all vertices, one column per vertex (3 x #V).
typedef Eigen::Matrix<double, 3, Eigen::Dynamic> Positions;

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a)
{
  a = std::remainder(a, 2. * CGAL_PI); // in [-pi, pi]
  return (a <= -CGAL_PI) ? a + 2. * CGAL_PI : a;
}

/// 3x^2 - 2x^3 of x clamped to [0, 1]: a fade from 0 to 1 with zero slope at both ends.
inline double smoothstep(double x)
{
  x = (std::min)(1., (std::max)(0., x));
  return x * x * (3. - 2. * x);
}

/// Wraps an angle to [0, 2pi).
inline double wrap_angle_positive(double a)
{
  a = std::fmod(a, 2. * CGAL_PI);
  if(a < 0.) a += 2. * CGAL_PI;
  return (a >= 2. * CGAL_PI) ? 0. : a;
}

/// The frame [a b n] of the triangle p0 p1 p2 (manual section isi_coordinates). The triangle must not be
/// degenerate; callers validate key-frames before.
inline Matrix3 triangle_frame(const Vector3& p0, const Vector3& p1, const Vector3& p2)
{
  const Vector3 a = (p1 - p0).normalized();
  const Vector3 n = (p1 - p0).cross(p2 - p0).normalized();
  Matrix3 F;
  F.col(0) = a;
  F.col(1) = n.cross(a);
  F.col(2) = n;
  return F;
}

/// A triangle laid out in its own frame from its three lengths: q0 = 0, q1 = (l0, 0),
/// q2 = (x, y). `d(c)` is the local vector of its halfedge c (from corner c to corner c+1).
struct Local_triangle
{
  double l0 = 0., x = 0., y = 0.;

  Vector3 d(int c) const
  {
    switch(c) {
      case 0: return Vector3(l0, 0., 0.);
      case 1: return Vector3(x - l0, y, 0.);
      default: return Vector3(-x, -y, 0.);
    }
  }
};

/// Lays out the triangle with lengths l0 = |p1-p0|, l1 = |p2-p1|, l2 = |p0-p2|.
/// Returns false when the lengths had to be clamped: a length below `min_length`, or a
/// violated triangle inequality (then the triangle is flattened, y = 0). Never produces NaN.
inline bool lay_out_triangle(double l0, double l1, double l2, double min_length, Local_triangle& t)
{
  bool is_exact = true;
  // `!(l >= m)` also catches NaN lengths.
  if(!(l0 >= min_length)) { l0 = min_length; is_exact = false; }
  if(!(l1 >= min_length)) { l1 = min_length; is_exact = false; }
  if(!(l2 >= min_length)) { l2 = min_length; is_exact = false; }
  double x = (l0 * l0 + l2 * l2 - l1 * l1) / (2. * l0);
  double y2 = l2 * l2 - x * x;
  if(y2 < 0.) {
    // Rounding makes y2 slightly negative for flat but valid triangles; only a real violation
    // of the triangle inequality counts as a clamp.
    if(y2 < -1e-12 * l2 * l2) is_exact = false;
    x = std::clamp(x, -l2, l2);
    y2 = 0.;
  }
  t.l0 = l0;
  t.x = x;
  t.y = std::sqrt(y2);
  return is_exact;
}

/// Rotation by `angle` about the unit axis `axis`.
inline Matrix3 axis_rotation(const Vector3& axis, double angle)
{
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

/// The rotation nearest to M in the Frobenius norm, by SVD: right for every M, reflections and
/// rank-deficient matrices included. If M has rank zero the identity is returned.
inline Matrix3 nearest_rotation_by_svd(const Matrix3& M)
{
  Eigen::JacobiSVD<Matrix3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3 U = svd.matrixU();
  const Matrix3& V = svd.matrixV();
  if((U * V.transpose()).determinant() < 0.)
    U.col(2) = -U.col(2); // flip the singular vector of the smallest singular value
  Matrix3 R = U * V.transpose();
  if(!R.allFinite()) R.setIdentity();
  return R;
}

/// The rotation nearest to M in the Frobenius norm. When det M > 0 it is the orthogonal polar
/// factor of M, computed by Higham's scaled Newton iteration X <- (g X + X^-T / g) / 2, which
/// converges quadratically and costs a 3x3 cofactor matrix per step: a few times cheaper than
/// a Jacobi SVD, and the frame projection does one per face per in-between. Reflections,
/// nearly singular or non-finite M, and the (unseen) case of no convergence take the SVD.
inline Matrix3 nearest_rotation(const Matrix3& M)
{
  const double norm = M.norm();
  if(!(norm > 0.) || !std::isfinite(norm)) return nearest_rotation_by_svd(M);
  Matrix3 X = M / norm;
  // With |X| = 1 the determinant bounds the smallest singular value from below; a rotation
  // has det = 3^-1.5 = 0.19 here.
  if(!(X.determinant() > 1e-8)) return nearest_rotation_by_svd(M);
  for(int iteration = 0; iteration < 40; ++iteration) {
    Matrix3 C; // cofactors: X^-T = C / det X
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 3; ++j)
        C(i, j) = X((i + 1) % 3, (j + 1) % 3) * X((i + 2) % 3, (j + 2) % 3) -
                  X((i + 1) % 3, (j + 2) % 3) * X((i + 2) % 3, (j + 1) % 3);
    const double det = X.row(0).dot(C.row(0));
    if(!(det > 0.)) break;
    const double gamma = std::sqrt(C.norm() / (det * X.norm())); // the Frobenius-norm scaling
    const Matrix3 next = 0.5 * (gamma * X + C / (gamma * det));
    const double change = (next - X).norm();
    X = next;
    // Quadratic convergence: the error of `next` is of the order of change^2.
    if(change < 1e-9) return X;
  }
  return nearest_rotation_by_svd(M);
}

/// Logarithm of a rotation, as a rotation vector (axis * angle, angle in [0, pi]).
inline Vector3 rotation_log(const Matrix3& R)
{
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

/// Exponential of a rotation vector.
inline Matrix3 rotation_exp(const Vector3& w)
{
  const double angle = w.norm();
  if(angle < 1e-300) return Matrix3::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

/// The weighted mean of the rotations R_i (weights summing to one): the fixed point of
/// R <- R exp(sum_i w_i log(R^T R_i)), started from the rotation of largest weight. For two
/// rotations with weights (1-t, t) it is the slerp, reached in one step; a rotation of weight
/// zero plays no part. A blend around one fixed reference rotation instead would depend on that
/// reference, and jump wherever the reference is unstable (the alignment of an in-between onto
/// a key-frame of weight zero far from it). With a negative weight (extrapolation) the result
/// is that first step only: the geodesic extension for two rotations, where the iteration could
/// wrap past a half turn and leave it.
inline Matrix3 blend_rotations(const std::vector<Matrix3>& rotations, const std::vector<double>& weights)
{
  const std::size_t start = std::size_t(std::max_element(weights.begin(), weights.end()) - weights.begin());
  const bool extrapolates = *std::min_element(weights.begin(), weights.end()) < 0.;
  Matrix3 R = rotations[start];
  for(int iteration = 0; iteration < (extrapolates ? 1 : 50); ++iteration) {
    Vector3 step = Vector3::Zero();
    for(std::size_t i = 0; i < rotations.size(); ++i)
      if(weights[i] != 0.) step += weights[i] * rotation_log(R.transpose() * rotations[i]);
    R = R * rotation_exp(step);
    if(!(step.norm() > 1e-14)) break;
  }
  return R;
}

/// The cross-covariance of the points `X.col(idx)` and `Y.col(idx)` about their centroids cX
/// and cY: its nearest rotation R is the least-squares rigid alignment (Kabsch, no scale),
/// Y ~ R (X - cX) + cY.
inline Matrix3 kabsch_covariance(const Positions& X, const Vector3& cX,
                                 const Positions& Y, const Vector3& cY,
                                 const std::vector<std::size_t>& idx)
{
  Matrix3 H = Matrix3::Zero();
  for(std::size_t v : idx)
    H += (Y.col(v) - cY) * (X.col(v) - cX).transpose();
  return H;
}

/// How far the nearest rotation of H is from being ambiguous, in [0, 1]: with singular values
/// s1 >= s2 >= s3 and d the sign of det H, min(1, 2 (s2 + d s3) / (s2 + s3)). The rotation is
/// unique unless s2 + d s3 = 0, which happens only for det H < 0 (the best rotation of a
/// reflection-like covariance) with s2 = s3; there it may jump between two rotations as H moves.
/// This measure is 1 wherever det H >= 0 or s3 <= s2 / 3, goes to 0 at the ambiguity, and is
/// continuous in H (d s3 is: det H changes sign only where s3 = 0), so that a weight multiplied
/// by it fades a jumping rotation out before it jumps.
inline double rotation_definiteness(const Matrix3& H)
{
  const Eigen::JacobiSVD<Matrix3> svd(H);
  const Vector3& s = svd.singularValues(); // descending
  if(!(s[1] + s[2] > 0.)) return 0.; // rank one or zero: no unique rotation
  const double d = H.determinant() < 0. ? -1. : 1.;
  return std::clamp(2. * (s[1] + d * s[2]) / (s[1] + s[2]), 0., 1.);
}

/// The length of the diagonal of the bounding box of the points P (one column per point), the
/// length that deviations between shapes are measured against; 1 when there are no points or
/// they all coincide, so that a deviation divided by it stays finite.
inline double bounding_box_diagonal(const Eigen::Ref<const Positions>& P)
{
  if(P.cols() == 0) return 1.;
  const double d = (P.rowwise().maxCoeff() - P.rowwise().minCoeff()).norm();
  return d > 0. ? d : 1.;
}

/// Centroid of the points `X.col(idx)`.
inline Vector3 centroid(const Positions& X, const std::vector<std::size_t>& idx)
{
  Vector3 c = Vector3::Zero();
  for(std::size_t v : idx) c += X.col(v);
  return idx.empty() ? c : Vector3(c / double(idx.size()));
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_GEOMETRY_H
