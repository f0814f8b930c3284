// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARALLEL_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARALLEL_H

// Per-element loops that run on TBB with CGAL::Parallel_tag when CGAL is linked with TBB, and
// sequentially otherwise. Bodies write disjoint outputs, so results are identical either way;
// reductions stay sequential for the same reason.

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename ConcurrencyTag, typename Body>
void parallel_for(std::size_t n, const Body& body)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    if(n >= 1024) {
      tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512),
                        [&](const tbb::blocked_range<std::size_t>& r) {
                          for(std::size_t i = r.begin(); i != r.end(); ++i) body(i);
                        });
      return;
    }
  }
#else
  static_assert(!std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value,
                "CGAL::Parallel_tag needs TBB: link CGAL::TBB_support");
#endif
  for(std::size_t i = 0; i < n; ++i) body(i);
}

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_PARALLEL_H
