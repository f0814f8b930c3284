// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_ERRORS_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_ERRORS_H

/// \file Errors.h
/// The exceptions of the package (manual section \ref isi_errors): one base, one type for what
/// the caller passed, one for a computation that failed on valid input.

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// The base of every exception the package throws, so that a caller can catch them all in
/// one place. `what()` names the problem and where it is.
class Error : public std::runtime_error
{
public:
  /// Creates the exception; `what()` returns `message`.
  explicit Error(const std::string& message)
    : std::runtime_error(message)
  {}
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// What the caller passed is not valid: a mesh that is not a manifold triangle mesh,
/// key-frames that do not match, non-finite or degenerate geometry, bad weights, coordinates
/// or options. `what()` names the problem and where it is (which face, vertex, key-frame or
/// weight). Nothing was changed: the object that threw is as it was before the call.
class Invalid_input : public Error
{
public:
  /// Creates the exception; `what()` returns `message`.
  explicit Invalid_input(const std::string& message)
    : Error(message)
  {}
};

/// \ingroup PkgIsometricShapeInterpolationOptionsReports
/// A computation failed on input that passed validation: a sparse factorization or solve of
/// the solver traits reported a failure (a singular or indefinite matrix, a solver that ran
/// out of memory) or produced values that are not finite. It is not the caller's bad input;
/// the object that threw stays usable (the next call starts from its set-up state).
class Numerical_failure : public Error
{
public:
  /// Creates the exception; `what()` returns `message`.
  explicit Numerical_failure(const std::string& message)
    : Error(message)
  {}
};

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_ERRORS_H
