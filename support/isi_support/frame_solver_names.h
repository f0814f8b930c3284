// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_SUPPORT_FRAME_SOLVER_NAMES_H
#define ISI_SUPPORT_FRAME_SOLVER_NAMES_H

// One spelling of the frame solvers for every program: the values of the tool's --frame-solver,
// which its reports and the benchmarks' tables also print, so that a name read in one can be
// typed into the other.

#include <CGAL/Isometric_shape_interpolation/Options.h>

#include <string>
#include <utility>
#include <vector>

namespace isi_support {

/// The names and the solvers they stand for, in the order of the tool's help.
inline const std::vector<std::pair<std::string, CGAL::Isometric_interpolation::Frame_solver>>& frame_solver_choices()
{
  typedef CGAL::Isometric_interpolation::Frame_solver FS;
  static const std::vector<std::pair<std::string, FS>> choices{
    {"auto", FS::AUTOMATIC}, {"cg", FS::CONJUGATE_GRADIENT}, {"direct", FS::DIRECT}};
  return choices;
}

/// "auto", "cg" or "direct".
inline std::string frame_solver_name(CGAL::Isometric_interpolation::Frame_solver solver)
{
  for(const auto& c : frame_solver_choices())
    if(c.second == solver) return c.first;
  return "?";
}

} // namespace isi_support

#endif // ISI_SUPPORT_FRAME_SOLVER_NAMES_H
