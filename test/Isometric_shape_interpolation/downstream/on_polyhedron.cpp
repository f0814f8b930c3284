// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The installed package on CGAL::Polyhedron_3: sequential, and with CGAL::Parallel_tag when
// the outside project links Isometric_shape_interpolation::Isometric_shape_interpolation_TBB
// (through CGAL::TBB_support, which defines CGAL_LINKED_WITH_TBB). Exit status 0 when every
// in-between is right.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include "rigid_key_frames.h"

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Polyhedron_3<Kernel> Mesh;

int main()
{
  return downstream::exit_status([] {
    bool ok = downstream::in_between_is_rigid<CGAL::Isometric_shape_interpolation<Mesh>, Mesh>(
      "Polyhedron_3, sequential");
#ifdef CGAL_LINKED_WITH_TBB
    ok = downstream::in_between_is_rigid<
           CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, CGAL::Default, CGAL::Parallel_tag>, Mesh>(
           "Polyhedron_3, CGAL::Parallel_tag") && ok;
#endif
    return ok;
  });
}
