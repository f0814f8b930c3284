// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARALLEL_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARALLEL_H

// The package's per-element loops are over indices (faces, edges, vertices, unknowns): this
// runs them through CGAL::for_each, on TBB with CGAL::Parallel_tag and sequentially with
// CGAL::Sequential_tag. Bodies write disjoint outputs, so results are identical either way;
// reductions stay sequential for the same reason.

#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <boost/range/irange.hpp>

#include <cstddef>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename ConcurrencyTag, typename Body>
void parallel_for(std::size_t n, const Body& body)
{
  CGAL::for_each<ConcurrencyTag>(boost::irange<std::size_t>(0, n), [&body](std::size_t i) {
    body(i);
    return true; // CGAL::for_each stops at a false
  });
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARALLEL_H
