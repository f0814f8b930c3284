// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_FRAME_SOLVER_COMPARISON_H
#define ISI_BENCHMARK_FRAME_SOLVER_COMPARISON_H

// The frame-solver columns of both benchmarks: the time per in-between of our method with the
// default frame solver (Frame_solver::AUTOMATIC), with conjugate gradients forced and with the
// direct solve forced, timed in interleaved rounds on the same key-frames (the machine is
// shared: a ratio of times measured minutes apart measures the other users too), which solver
// the default chose, and how far the default's positions are from the direct solve's.

#include "methods.h"

#include <isi_support/frame_solver_names.h>
#include <isi_support/positions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <ctime>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ISI_bench {

/// CPU time of the process (all threads), in seconds: on a shared machine wall-clock times
/// measure the other users as much as the method.
inline double cpu_seconds()
{
  timespec ts;
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

/// max_i |a_i - b_i| / the bounding-box diagonal of a (positions one column per vertex).
inline double relative_deviation(const Eigen::Ref<const Positions>& a, const Eigen::Ref<const Positions>& b)
{
  if(a.cols() != b.cols() || a.cols() == 0) return std::numeric_limits<double>::infinity();
  return (a - b).colwise().norm().maxCoeff() / isi_support::bounding_box_diagonal(a);
}

using isi_support::frame_solver_name;

/// When the interleaved rounds stop: at `max_rounds`, or after `min_rounds` once `target_seconds`
/// of CPU time went into them, or after one round once `max_seconds` did.
struct Round_budget
{
  int min_rounds = 3, max_rounds = 15;
  double target_seconds = 1., max_seconds = 60.;
};

struct Frame_solver_comparison
{
  static constexpr int AUTOMATIC = 0, CG = 1, DIRECT = 2;
  /// Median over the rounds of the CPU time per in-between (ms), by AUTOMATIC, CG, DIRECT.
  std::array<double, 3> ms = {{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::quiet_NaN()}};
  int rounds = 0;
  /// Per weight vector, the report of the default's in-between.
  std::vector<Report> automatic_reports;
  /// Max over the weight vectors of max |p_default - p_direct| / bounding-box diagonal of p_direct.
  double deviation = std::numeric_limits<double>::quiet_NaN();

  /// default / min(CG, direct)
  double ratio() const { return ms[AUTOMATIC] / (std::min)(ms[CG], ms[DIRECT]); }

  /// The solver the default chose: "cg", "direct", or one per weight vector ("cg, direct, cg")
  /// when it changed with the weights.
  std::string automatic_used() const
  {
    std::string all, first;
    bool same = true;
    for(const Report& r : automatic_reports) {
      const std::string name = frame_solver_name(r.frame_solver_used);
      if(all.empty()) first = name;
      same = same && name == first;
      all += (all.empty() ? "" : ", ") + name;
    }
    return same ? first : all;
  }

  /// The conjugate-gradient iterations of the default's in-betweens, "/"-separated.
  std::string automatic_iterations() const
  {
    std::string s;
    for(const Report& r : automatic_reports) s += (s.empty() ? "" : "/") + std::to_string(r.frame_solver_iterations);
    return s;
  }
};

/// The comparison on one set of key-frames at the given weight vectors. Each method is set up,
/// makes one untimed in-between per weight vector (the positions of the deviation; the first
/// one may do one-time work), then every round times one in-between per weight vector of each
/// method, the order of the methods rotating from round to round.
inline Frame_solver_comparison compare_frame_solvers(const Key_frames& keys,
                                                     const std::vector<std::vector<double>>& weights,
                                                     const Round_budget& budget = Round_budget())
{
  const ISI::Frame_solver solvers[3] = {ISI::Frame_solver::AUTOMATIC, ISI::Frame_solver::CONJUGATE_GRADIENT,
                                        ISI::Frame_solver::DIRECT};
  Frame_solver_comparison c;
  std::unique_ptr<Isometric_method> methods[3];
  Mesh out = keys.front();
  std::vector<Positions> automatic_positions;
  for(int m = 0; m < 3; ++m) {
    methods[m] = std::make_unique<Isometric_method>(keys, frame_solver_options(solvers[m]));
    for(std::size_t k = 0; k < weights.size(); ++k) {
      const Report report = methods[m]->blend(weights[k], out);
      const Positions P = read_positions(out, get(CGAL::vertex_point, out));
      if(m == Frame_solver_comparison::AUTOMATIC) {
        c.automatic_reports.push_back(report);
        automatic_positions.push_back(P);
      } else if(m == Frame_solver_comparison::DIRECT) {
        const double d = relative_deviation(P, automatic_positions[k]);
        c.deviation = k == 0 ? d : (std::max)(c.deviation, d);
      }
    }
  }
  std::vector<double> times[3];
  double spent = 0.;
  while(c.rounds < budget.max_rounds &&
        !(c.rounds >= budget.min_rounds && spent >= budget.target_seconds) &&
        !(c.rounds >= 1 && spent >= budget.max_seconds)) {
    for(int i = 0; i < 3; ++i) {
      const int m = (c.rounds + i) % 3;
      const double t0 = cpu_seconds();
      for(const std::vector<double>& w : weights) methods[m]->blend(w, out);
      const double t = cpu_seconds() - t0;
      spent += t;
      times[m].push_back(1e3 * t / double(weights.size()));
    }
    ++c.rounds;
  }
  for(int m = 0; m < 3; ++m) {
    std::vector<double>& v = times[m];
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    c.ms[m] = n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  }
  return c;
}

} // namespace ISI_bench

#endif // ISI_BENCHMARK_FRAME_SOLVER_COMPARISON_H
