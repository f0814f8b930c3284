// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_CHOLMOD_THREAD_SCOPE_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_CHOLMOD_THREAD_SCOPE_H

// No more threads than free cores while CHOLMOD works (manual section isi_polish, "Threads").
// A supernodal factorization runs on two thread pools that do not know each other: CHOLMOD's
// OpenMP parallel regions, whose thread count SuiteSparse fixes when it is compiled
// (CHOLMOD_OMP_NUM_THREADS, 4), and the BLAS's (OpenBLAS: one thread per core). Their threads
// wait for work by spinning, so with more threads than free cores they take the cores from the
// thread that has the work (on 2 cores a 10k-face polish factorization took twice as long as on
// one thread of each, longer beside another busy process). For the scope's life:
// - OpenMP's dynamic adjustment is on, so a parallel region gets at most as many threads as
//   there are free cores (and still the compiled count on a machine that has them). This is a
//   setting of the calling thread only; it is restored at the end.
// - OpenBLAS uses at most as many threads as there are free cores, by the rule OpenMP's dynamic
//   adjustment uses (cores less the load average). This setting is the process's: it is taken
//   by the first of concurrent scopes and given back by the last.
// Both libraries are looked up among those already loaded (the ones CHOLMOD brought in), so the
// package needs no OpenMP or BLAS flag or link option of its own; where a library or the lookup
// is missing, that part does nothing.

#include <algorithm>
#include <mutex>
#include <thread>

#if defined(__has_include)
#if __has_include(<dlfcn.h>)
#include <dlfcn.h>
#include <stdlib.h> // getloadavg
#define CGAL_ISI_CAN_LOOK_UP_THREAD_CONTROLS 1
#endif
#endif

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

class Cholmod_thread_scope
{
public:
  Cholmod_thread_scope()
  {
    const Controls& controls = loaded_controls();
    if(controls.omp_get_dynamic != nullptr && controls.omp_set_dynamic != nullptr && controls.omp_get_dynamic() == 0) {
      controls.omp_set_dynamic(1);
      m_restores_dynamic = true;
    }
    if(controls.openblas_get_num_threads != nullptr && controls.openblas_set_num_threads != nullptr) {
      Blas_threads& blas = blas_threads();
      std::lock_guard<std::mutex> lock(blas.mutex);
      if(blas.scopes++ == 0) {
        blas.callers = controls.openblas_get_num_threads();
        const int limit = (std::min)(blas.callers, free_cores());
        if(limit != blas.callers) controls.openblas_set_num_threads(limit);
      }
      m_holds_blas = true;
    }
  }

  ~Cholmod_thread_scope()
  {
    const Controls& controls = loaded_controls();
    if(m_restores_dynamic) controls.omp_set_dynamic(0);
    if(m_holds_blas) {
      Blas_threads& blas = blas_threads();
      std::lock_guard<std::mutex> lock(blas.mutex);
      if(--blas.scopes == 0 && controls.openblas_get_num_threads() != blas.callers)
        controls.openblas_set_num_threads(blas.callers);
    }
  }

  Cholmod_thread_scope(const Cholmod_thread_scope&) = delete;
  Cholmod_thread_scope& operator=(const Cholmod_thread_scope&) = delete;

  /// The cores not busy by the one-minute load average, at least one (OpenMP's dynamic rule).
  static int free_cores()
  {
    static const int cores = (std::max)(1, int(std::thread::hardware_concurrency())); // reads /sys: 10 us
#ifdef CGAL_ISI_CAN_LOOK_UP_THREAD_CONTROLS
    double load = 0.;
    if(getloadavg(&load, 1) == 1) return (std::max)(1, cores - int(load + 0.1));
#endif
    return cores;
  }

  /// Whether the OpenMP runtime and OpenBLAS were found in this process (so that the scope has an effect).
  static bool has_openmp() { return loaded_controls().omp_set_dynamic != nullptr; }
  static bool has_openblas() { return loaded_controls().openblas_set_num_threads != nullptr; }

private:
  struct Controls
  {
    int (*omp_get_dynamic)() = nullptr;
    void (*omp_set_dynamic)(int) = nullptr;
    int (*openblas_get_num_threads)() = nullptr;
    void (*openblas_set_num_threads)(int) = nullptr;
  };

  struct Blas_threads
  {
    std::mutex mutex;
    int scopes = 0;  // scopes alive, in all threads
    int callers = 0; // the count the first of them found
  };

  template <typename Function>
  static void look_up(Function& function, const char* name)
  {
#ifdef CGAL_ISI_CAN_LOOK_UP_THREAD_CONTROLS
    function = reinterpret_cast<Function>(dlsym(RTLD_DEFAULT, name));
#else
    (void)name;
    function = nullptr;
#endif
  }

  static const Controls& loaded_controls()
  {
    static const Controls controls = [] {
      Controls c;
      look_up(c.omp_get_dynamic, "omp_get_dynamic");
      look_up(c.omp_set_dynamic, "omp_set_dynamic");
      look_up(c.openblas_get_num_threads, "openblas_get_num_threads");
      look_up(c.openblas_set_num_threads, "openblas_set_num_threads");
      return c;
    }();
    return controls;
  }

  static Blas_threads& blas_threads()
  {
    static Blas_threads blas;
    return blas;
  }

  bool m_restores_dynamic = false;
  bool m_holds_blas = false;
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_CHOLMOD_THREAD_SCOPE_H
