// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_DEFORMATION_GRADIENT_INTERPOLATION_H
#define ISI_BENCHMARK_DEFORMATION_GRADIENT_INTERPOLATION_H

// Baseline: per-face deformation-gradient interpolation (Alexa, Cohen-Or and Levin 2000,
// "As-rigid-as-possible shape interpolation"; Xu, Zhang, Wang and Bao 2005, "Poisson shape
// interpolation").
//
// Set-up, per face f and key-frame i: the affine map A_i from key-frame 0's triangle to key-frame
// i's, made well defined by a fourth vertex along the normal (Sumner and Popovic 2004):
// A_i = E_i E_0^-1 with E = [p1 - p0, p2 - p0, n / sqrt|n|], n = (p1 - p0) x (p2 - p0), so that
// A_i maps the edges exactly and the normal to the normal, scaled like a length. Its polar
// decomposition A_i = R_i S_i (R_i the nearest rotation, from Eigen's JacobiSVD; S_i = R_i^T A_i
// symmetrised) is stored as log(R_i) (Eigen::AngleAxisd) and S_i.
//
// Per in-between with weights w: T_f = exp(sum_i w_i log R_i) (sum_i w_i S_i) (R_0 = S_0 = I;
// for two key-frames the exponential is the slerp of R_1, the sum the lerp of S_1; for more it
// is the log-blend around key-frame 0), then the Poisson
// least-squares solve for the positions with targets T_f applied to key-frame 0's edge vectors,
// with the one factorization made at set-up.
//
// Placement (our choice, the papers leave it open): the solve fixes the shape up to a
// translation per connected component; each component is translated so that its centroid is
// the blend sum_i w_i c_i of its key-frame centroids. The rotation comes from the blended maps.
// Rotations are blended on the shortest arc, per face and independently, as in the papers: a
// face that turns by more than pi between the key-frames turns the other way.

#include "Edge_vector_poisson_solver.h"

#include "Mesh_arrays.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ISI_bench {

class Deformation_gradient_interpolation
{
public:
  /// `topo` must outlive the object; `keys` are the key-frames' positions in its vertex order.
  Deformation_gradient_interpolation(const Mesh_arrays& topo, const std::vector<Positions>& keys)
    : m_topo(&topo), m_number_of_keys(keys.size())
  {
    if(keys.empty()) throw std::invalid_argument("deformation-gradient baseline: no key-frame");
    const std::size_t nf = topo.number_of_faces();
    m_key0_edges.resize(3 * nf);
    m_log_rotations.resize((m_number_of_keys - 1) * nf);
    m_stretches.resize((m_number_of_keys - 1) * nf);
    std::vector<Matrix3> E0_inverse(nf);
    for(std::size_t f = 0; f < nf; ++f) {
      const auto& fv = topo.face_vertices[f];
      for(int c = 0; c < 3; ++c) m_key0_edges[3 * f + c] = keys[0].col(fv[(c + 1) % 3]) - keys[0].col(fv[c]);
      E0_inverse[f] = edge_matrix(keys[0], fv).inverse();
    }
    for(std::size_t i = 1; i < m_number_of_keys; ++i)
      for(std::size_t f = 0; f < nf; ++f) {
        const Matrix3 A = edge_matrix(keys[i], topo.face_vertices[f]) * E0_inverse[f];
        const Matrix3 R = nearest_rotation(A);
        const Matrix3 S = R.transpose() * A;
        m_log_rotations[(i - 1) * nf + f] = rotation_log(R);
        m_stretches[(i - 1) * nf + f] = 0.5 * (S + S.transpose());
      }
    m_key_centroids.resize(m_number_of_keys);
    for(std::size_t i = 0; i < m_number_of_keys; ++i)
      for(std::size_t c = 0; c < topo.number_of_components(); ++c)
        m_key_centroids[i].push_back(centroid(keys[i], topo.component_vertices[c]));
    for(std::size_t v : topo.isolated_vertices) {
      m_isolated_positions.emplace_back();
      for(std::size_t i = 0; i < m_number_of_keys; ++i) m_isolated_positions.back().push_back(keys[i].col(v));
    }
    m_poisson.set_up(topo);
  }

  /// The in-between of weights `w` (one per key-frame) into P.
  void blend(const std::vector<double>& w, Positions& P)
  {
    if(w.size() != m_number_of_keys) throw std::invalid_argument("deformation-gradient baseline: wrong number of weights");
    const Mesh_arrays& topo = *m_topo;
    const std::size_t nf = topo.number_of_faces();
    m_targets.resize(3 * nf);
    for(std::size_t f = 0; f < nf; ++f) {
      Vector3 log_R = Vector3::Zero();
      Matrix3 S = w[0] * Matrix3::Identity();
      for(std::size_t i = 1; i < m_number_of_keys; ++i) {
        if(w[i] == 0.) continue;
        log_R += w[i] * m_log_rotations[(i - 1) * nf + f];
        S += w[i] * m_stretches[(i - 1) * nf + f];
      }
      const Matrix3 T = rotation_exp(log_R) * S;
      for(int c = 0; c < 3; ++c) m_targets[3 * f + c] = T * m_key0_edges[3 * f + c];
    }
    m_poisson.solve(m_targets, P);
    for(std::size_t c = 0; c < topo.number_of_components(); ++c) {
      const std::vector<std::size_t>& idx = topo.component_vertices[c];
      Vector3 target = Vector3::Zero();
      for(std::size_t i = 0; i < m_number_of_keys; ++i) target += w[i] * m_key_centroids[i][c];
      const Vector3 shift = target - centroid(P, idx);
      for(std::size_t v : idx) P.col(v) += shift;
    }
    for(std::size_t k = 0; k < topo.isolated_vertices.size(); ++k) {
      Vector3 p = Vector3::Zero();
      for(std::size_t i = 0; i < m_number_of_keys; ++i) p += w[i] * m_isolated_positions[k][i];
      P.col(topo.isolated_vertices[k]) = p;
    }
  }

  /// The Poisson solver (the benchmark times its bare back-substitution).
  Edge_vector_poisson_solver& poisson_solver() { return m_poisson; }

private:
  /// The rotation nearest to M in the Frobenius norm (its polar factor when det M > 0).
  static Matrix3 nearest_rotation(const Matrix3& M)
  {
    const Eigen::JacobiSVD<Matrix3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Matrix3 U = svd.matrixU();
    if((U * svd.matrixV().transpose()).determinant() < 0.) U.col(2) = -U.col(2);
    return U * svd.matrixV().transpose();
  }

  /// The rotation vector (axis times angle in [0, pi]) of R, and back.
  static Vector3 rotation_log(const Matrix3& R)
  {
    const Eigen::AngleAxisd aa(R);
    return aa.axis() * aa.angle();
  }
  static Matrix3 rotation_exp(const Vector3& w)
  {
    const double angle = w.norm();
    return angle > 0. ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Matrix3::Identity();
  }

  static Matrix3 edge_matrix(const Positions& P, const std::array<std::size_t, 3>& fv)
  {
    const Vector3 e1 = P.col(fv[1]) - P.col(fv[0]), e2 = P.col(fv[2]) - P.col(fv[0]);
    const Vector3 n = e1.cross(e2);
    Matrix3 E;
    E.col(0) = e1;
    E.col(1) = e2;
    E.col(2) = n / std::sqrt(n.norm());
    return E;
  }

  const Mesh_arrays* m_topo;
  std::size_t m_number_of_keys;
  std::vector<Vector3> m_key0_edges;    // 3 per face
  std::vector<Vector3> m_log_rotations; // per key-frame i >= 1, per face
  std::vector<Matrix3> m_stretches;     // per key-frame i >= 1, per face
  std::vector<std::vector<Vector3>> m_key_centroids;      // per key-frame, per component
  std::vector<std::vector<Vector3>> m_isolated_positions; // per isolated vertex, per key-frame
  Edge_vector_poisson_solver m_poisson;
  std::vector<Vector3> m_targets;
};

} // namespace ISI_bench

#endif // ISI_BENCHMARK_DEFORMATION_GRADIENT_INTERPOLATION_H
