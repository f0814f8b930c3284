// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_SUPPORT_ERRORS_H
#define ISI_SUPPORT_ERRORS_H

// The programs' own failures, apart from the library's (CGAL::Isometric_interpolation::Error):
// a program tells the user's mistakes (bad usage, status 2 in the tool) from the system's
// (a write that failed after every check passed, status 1).

#include <stdexcept>

namespace isi_support {

/// Bad usage or bad input found by a program: what() says what to change.
struct Usage_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// A failure while writing an output that passed the checks (disk full, removed directory).
struct Write_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

} // namespace isi_support

#endif // ISI_SUPPORT_ERRORS_H
