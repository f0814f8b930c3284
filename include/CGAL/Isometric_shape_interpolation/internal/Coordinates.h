// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_COORDINATES_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_COORDINATES_H

// Isometry-invariant intrinsic coordinates (manual section isi_coordinates) on the index arrays, and
// the quantities derived from edge lengths alone: local triangles, in-plane angles and the
// relative rotations Q_k of adjacent face frames.

#include <CGAL/Isometric_shape_interpolation/internal/Geometry.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Parallel.h>

#include <CGAL/tags.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

/// The coordinates of every edge, in the order of the edges of the topology (border edges have
/// zero angles). The public interface reads and writes them through edge property maps.
struct Coordinate_arrays
{
  std::vector<double> lengths, dihedral_angles, in_plane_angles;

  std::size_t number_of_edges() const { return lengths.size(); }
  void resize(std::size_t n)
  {
    lengths.assign(n, 0.);
    dihedral_angles.assign(n, 0.);
    in_plane_angles.assign(n, 0.);
  }
};

/// Polar angle of a vector of the local (a, b) plane.
inline double polar_angle(const Vector3& d) { return std::atan2(d.y(), d.x()); }

/// The dihedral angle at an interior edge of unit direction e between its left and right
/// faces of unit normals nL and nR: atan2 of sine and cosine, well conditioned near 0 and pi,
/// unlike acos of a dot product.
inline double dihedral_angle(const Vector3& e, const Vector3& nL, const Vector3& nR)
{
  return std::atan2(e.dot(nR.cross(nL)), nR.dot(nL));
}

/// The coordinates of the shape P (which must have finite coordinates and no degenerate face).
template <typename ConcurrencyTag = CGAL::Sequential_tag>
void compute_coordinates(const Mesh_topology& topo, const Positions& P, Coordinate_arrays& x)
{
  const std::size_t nf = topo.number_of_faces(), ne = topo.number_of_edges();
  std::vector<Matrix3> frames(nf);
  parallel_for<ConcurrencyTag>(nf, [&](std::size_t f) {
    const auto& fv = topo.face_vertices[f];
    frames[f] = triangle_frame(P.col(fv[0]), P.col(fv[1]), P.col(fv[2]));
  });
  x.resize(ne);
  parallel_for<ConcurrencyTag>(ne, [&](std::size_t k) {
    const Vector3 edge_vector = P.col(topo.edge_vertices[k][1]) - P.col(topo.edge_vertices[k][0]);
    x.lengths[k] = edge_vector.norm();
    if(topo.is_border_edge(k)) return;
    const Vector3 e = edge_vector / x.lengths[k];
    const Matrix3& L = frames[topo.edge_left[k]];
    const Matrix3& R = frames[topo.edge_right[k]];
    x.dihedral_angles[k] = dihedral_angle(e, L.col(2), R.col(2));
    const double beta_L = std::atan2(e.dot(L.col(1)), e.dot(L.col(0)));
    const double beta_R = std::atan2(e.dot(R.col(1)), e.dot(R.col(0)));
    x.in_plane_angles[k] = wrap_angle_positive(beta_R - beta_L);
  });
}

/// Lengths below this are clamped in local triangles: a millionth of the mean edge length
/// (of the reference key-frame, so that the clamping does not depend on the in-between).
inline double clamping_length(const std::vector<double>& lengths)
{
  double sum = 0.;
  for(double l : lengths) sum += l;
  return lengths.empty() ? 0. : 1e-6 * sum / double(lengths.size());
}

/// Lays out every face from the edge lengths `lengths`; returns the number of faces that had
/// to be clamped (non-positive lengths or violated triangle inequality, see lay_out_triangle).
template <typename ConcurrencyTag = CGAL::Sequential_tag>
std::size_t lay_out_triangles(const Mesh_topology& topo, const std::vector<double>& lengths,
                              double min_length, std::vector<Local_triangle>& triangles)
{
  const std::size_t nf = topo.number_of_faces();
  triangles.resize(nf);
  std::vector<unsigned char> is_clamped(nf, 0);
  parallel_for<ConcurrencyTag>(nf, [&](std::size_t f) {
    const auto& fe = topo.face_edges[f];
    is_clamped[f] = !lay_out_triangle(lengths[fe[0]], lengths[fe[1]], lengths[fe[2]], min_length, triangles[f]);
  });
  std::size_t clamped = 0;
  for(unsigned char c : is_clamped) clamped += c;
  return clamped;
}

/// Polar angles of edge k's direction e = unit(p_j - p_i) in the local frames of L and R.
inline void edge_polar_angles(const Mesh_topology& topo, const std::vector<Local_triangle>& triangles,
                              std::size_t k, double& beta_L, double& beta_R)
{
  // L holds i -> j, R holds j -> i, so e is the opposite of R's local halfedge vector.
  beta_L = polar_angle(triangles[topo.edge_left[k]].d(topo.edge_left_corner[k]));
  beta_R = polar_angle(-triangles[topo.edge_right[k]].d(topo.edge_right_corner[k]));
}

/// The in-plane angle of the interior edge k implied by the shapes of its two triangles.
inline double consistent_in_plane_angle(const Mesh_topology& topo, const std::vector<Local_triangle>& triangles,
                                        std::size_t k)
{
  double beta_L, beta_R;
  edge_polar_angles(topo, triangles, k, beta_L, beta_R);
  return wrap_angle_positive(beta_R - beta_L);
}

/// The in-plane angles phi implied by the triangles' shapes (manual section isi_coordinates: phi is a
/// function of edge lengths alone). Border edges get 0.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
void consistent_in_plane_angles(const Mesh_topology& topo, const std::vector<Local_triangle>& triangles,
                                std::vector<double>& phi)
{
  phi.assign(topo.number_of_edges(), 0.);
  parallel_for<ConcurrencyTag>(topo.number_of_edges(), [&](std::size_t k) {
    if(!topo.is_border_edge(k)) phi[k] = consistent_in_plane_angle(topo, triangles, k);
  });
}

/// Relative rotation Q_k = F_R^T F_L = Rot(e~, theta) Rot(z, phi) of the interior edge k, with
/// e~ = (cos beta_R, sin beta_R, 0) the edge direction in R's frame.
inline Matrix3 relative_rotation(const Mesh_topology& topo, const std::vector<Local_triangle>& triangles,
                                 std::size_t k, double theta, double phi)
{
  double beta_L, beta_R;
  edge_polar_angles(topo, triangles, k, beta_L, beta_R);
  const Vector3 e_R(std::cos(beta_R), std::sin(beta_R), 0.);
  return axis_rotation(e_R, theta) * axis_rotation(Vector3::UnitZ(), phi);
}

/// The relative rotation of every interior edge; border edges get the identity.
template <typename ConcurrencyTag = CGAL::Sequential_tag>
void relative_rotations(const Mesh_topology& topo, const std::vector<Local_triangle>& triangles,
                        const Coordinate_arrays& x, std::vector<Matrix3>& Q)
{
  Q.resize(topo.number_of_edges());
  parallel_for<ConcurrencyTag>(topo.number_of_edges(), [&](std::size_t k) {
    if(topo.is_border_edge(k)) Q[k].setIdentity();
    else Q[k] = relative_rotation(topo, triangles, k, x.dihedral_angles[k], x.in_plane_angles[k]);
  });
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_COORDINATES_H
