// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_SUPPORT_PROGRAM_THREADS_H
#define ISI_SUPPORT_PROGRAM_THREADS_H

// Why a program does this and the library does not: CHOLMOD as Debian builds it starts its
// OpenMP threads (four, compiled in) and calls an OpenBLAS that starts one thread per core, so
// on a machine of few cores the two pools spin against each other (a 10k-face polish took about
// twice as long on two cores). How many threads a process runs is the process's decision: a
// program may make it for itself, once, at the start of main; a library that changed these
// process-wide settings would change them under its caller's other work, which it cannot see.
// The runtimes are looked up with dlsym, so that a program without them (no CHOLMOD in the
// build, or another BLAS) needs no link flag and nothing happens.

#include <cstdlib>

#if !defined(_WIN32)
#include <dlfcn.h>
#endif

namespace isi_support {

/// For a program's `main`, before any solve: OpenBLAS to one thread and OpenMP's dynamic
/// adjustment on (so that CHOLMOD's OpenMP team shrinks to the free cores), each only when the
/// runtime is in the process and the user did not choose for it in the environment
/// (OPENBLAS_NUM_THREADS or OMP_NUM_THREADS for OpenBLAS, OMP_DYNAMIC or OMP_NUM_THREADS for OpenMP).
inline void limit_solver_threads_for_this_program()
{
#if !defined(_WIN32)
  const auto is_set = [](const char* name) { return std::getenv(name) != nullptr; };
  if(!is_set("OPENBLAS_NUM_THREADS") && !is_set("OMP_NUM_THREADS"))
    if(void* f = ::dlsym(RTLD_DEFAULT, "openblas_set_num_threads")) reinterpret_cast<void (*)(int)>(f)(1);
  if(!is_set("OMP_DYNAMIC") && !is_set("OMP_NUM_THREADS"))
    if(void* f = ::dlsym(RTLD_DEFAULT, "omp_set_dynamic")) reinterpret_cast<void (*)(int)>(f)(1);
#endif
}

} // namespace isi_support

#endif // ISI_SUPPORT_PROGRAM_THREADS_H
