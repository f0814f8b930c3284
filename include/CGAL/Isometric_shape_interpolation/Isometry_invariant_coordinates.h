// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_ISOMETRY_INVARIANT_COORDINATES_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_ISOMETRY_INVARIANT_COORDINATES_H

#include <cstddef>
#include <vector>

namespace CGAL {

/// \ingroup PkgIsometricShapeInterpolationRef
///
/// The isometry-invariant intrinsic coordinates of a triangle mesh: per edge its length
/// \f$l\f$, its signed dihedral angle \f$\theta \in (-\pi, \pi]\f$ and the in-plane angle
/// \f$\varphi \in [0, 2\pi)\f$ between the frames of its two faces.
///
/// Entry `k` of each array belongs to the `k`-th edge of `edges(tm)`. For edge `k` with
/// halfedge `h` (the non-border one on a boundary edge) from vertex `i` to vertex `j`, `L` is
/// the face of `h` and `R` the face of `opposite(h)`; with `e` the unit vector from `i` to `j`
/// and `n_L`, `n_R` the face normals, \f$\theta = \mathrm{atan2}(e \cdot (n_R \times n_L), n_R \cdot n_L)\f$
/// and \f$\varphi\f$ is the rotation about `n_R` that takes the frame of `R` to the frame of `L`
/// unfolded into the plane of `R`. Border edges carry a length only (their angles are 0).
/// The coordinates do not change under rigid motions of the mesh.
struct Isometry_invariant_coordinates
{
  /// Edge lengths \f$l_k\f$.
  std::vector<double> lengths;
  /// Signed dihedral angles \f$\theta_k \in (-\pi, \pi]\f$ (0 on border edges).
  std::vector<double> dihedral_angles;
  /// In-plane angles \f$\varphi_k \in [0, 2\pi)\f$ (0 on border edges).
  std::vector<double> in_plane_angles;
  /// Whether edge `k` is a border edge (it has a single incident face).
  std::vector<bool> is_border;

  /// The number of edges.
  std::size_t number_of_edges() const { return lengths.size(); }
};

} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_ISOMETRY_INVARIANT_COORDINATES_H
