// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_EDGE_COORDINATES_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_EDGE_COORDINATES_H

/// \file Edge_coordinates.h
/// The isometry-invariant intrinsic coordinates of one edge.

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
///
/// The isometry-invariant intrinsic coordinates of one edge of a triangle mesh: its length
/// \f$l\f$, its signed dihedral angle \f$\theta \in (-\pi, \pi]\f$ and the in-plane angle
/// \f$\varphi \in [0, 2\pi)\f$ between the frames of its two faces (manual section
/// \ref isi_coordinates). They do not change under rigid motions of the mesh.
///
/// For edge `e` with halfedge `h = halfedge(e, tm)` (the non-border one on a border edge) from
/// vertex `i` to vertex `j`, `L` is the face of `h` and `R` the face of `opposite(h, tm)`; with
/// `e` the unit vector from `i` to `j` and `n_L`, `n_R` the face normals,
/// \f$\theta = \mathrm{atan2}(e \cdot (n_R \times n_L), n_R \cdot n_L)\f$, and \f$\varphi\f$ is
/// the rotation about `n_R` that takes the frame of `R` to the frame of `L` unfolded into the
/// plane of `R`. Border edges carry a length only: their angles are 0 and are ignored on input.
///
/// It is the value type of the edge property maps through which the package reads and writes
/// coordinates, e.g. `CGAL::Isometric_shape_interpolation::key_frame_coordinates()`.
struct Edge_coordinates
{
  /// The edge length \f$l\f$.
  double length = 0.;
  /// The signed dihedral angle \f$\theta \in (-\pi, \pi]\f$ (0 on border edges).
  double dihedral_angle = 0.;
  /// The in-plane angle \f$\varphi \in [0, 2\pi)\f$ (0 on border edges).
  double in_plane_angle = 0.;
};

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_EDGE_COORDINATES_H
