// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The installed package on CGAL::Surface_mesh: the default solver traits, and CHOLMOD's when
// the outside project links Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD
// (which defines CGAL_ISI_HAS_CHOLMOD). Exit status 0 when every in-between is right.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>
#ifdef CGAL_ISI_HAS_CHOLMOD
#include <CGAL/Isometric_shape_interpolation/Cholmod_solver_traits.h>
#endif

#include "rigid_key_frames.h"

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

int main()
{
  return downstream::exit_status([] {
    bool ok = downstream::in_between_is_rigid<CGAL::Isometric_shape_interpolation<Mesh>, Mesh>(
      "Surface_mesh, default solver traits");
#ifdef CGAL_ISI_HAS_CHOLMOD
    typedef CGAL::Isometric_interpolation::Cholmod_supernodal_solver_traits Cholmod;
    ok = downstream::in_between_is_rigid<CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, Cholmod>, Mesh>(
           "Surface_mesh, CHOLMOD solver traits") && ok;
#endif
    return ok;
  });
}
