// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The interactive mode (the reduced model, `precompute_reduced_model()`) with many key-frames,
// through the public interface only.
//
//   reduced_many_keys [--quick] [--sweeps] [--large] [--uncertified] [--hull-tolerance X]
//                     [--data DIR] [--out DIR] [--case SUBSTRING]
//
// Cases: `articulated8` and `articulated16` (isi_support::articulated_tube(40, 240, 0.5, 8, pose k)
// with the poses isi_support::articulated_motion(k, 3), k = 0..K-1: 19 200 faces, K = 8 and 16),
// and, when the directory of --data (default <source>/../shared/data) exists, `cactus`
// (goast/cactus/cactus0..5.ply, K = 6) and `leaf` (leaf/original, bend-0, bend-1, bend-2, K = 4).
// For every case and both domains (Reduced_domain::TIME_CURVE and CONVEX_HULL, default options
// otherwise) one object precomputes its model and a second object, without a model, gives the
// full in-betweens; at every evaluation weight (time curve: time_weights(segment + s), s = 0.1,
// ..., 0.9; convex hull: 50 weights uniform on the simplex and the midpoints of 10 pairs of
// key-frames) both make the in-between: the full one timed once, the model object's the best of
// 5 CPU times (once when it handed over to the full solve). Deviations: rms and largest vertex
// distance between the two, over the bounding-box diagonal of key-frame 0.
//
// --hull-tolerance X: Reduced_model_options::tolerance of the convex-hull models (default: the
// library's default, as for the time curve).
//
// --uncertified: where a model did not reach its tolerance (its in-betweens are full solves),
// that domain again with Reduced_model_options::accept_uncertified, to measure the deviation of
// the model it refused; with --sweeps, also the convex-hull lines with that model.
//
// --sweeps: the continuity sweeps, with the models in place (default options: uncertified parts
// hand over to the full solve), on articulated8 at n_around 16, n_along 96 and on leaf: t from 0
// to K-1 in steps of 1e-3 through interpolate() with the time-curve model, and lines in weight
// space (the centroid to each key-frame, key-frame i to i+1, 1001 points) through blend() with
// the convex-hull model. Per sweep the largest jump ratio min(d_i / d_i-1, d_i / d_i+1) of the
// steps d_i (largest vertex distance between consecutive in-betweens), without the steps that
// touch an integer t on the time curve (where the piecewise-linear curve changes speed), and
// the hand-overs between the model and the full solve.
//
// --large: articulated8 at n_around 100, n_along 500 (100k faces), time curve and convex hull
// (articulated8_large, articulated8_large_hull): precompute, a reduced in-between (CPU, best of
// 20) against a full one, and the peak memory (VmHWM) of two fresh processes (this program again,
// with the hidden flag --isi_memory_probe=...): set-up + precompute + one reduced in-between, and
// set-up + one full in-between.
//
// --quick: the articulated cases at n_around 12, n_along 72 only (also for --sweeps and --large,
// with coarser sweeps), for ctest. --case keeps the cases, sweeps and large row whose name holds
// SUBSTRING (articulated8, articulated16, cactus, leaf; sweeps articulated8_small, leaf; large
// articulated8_large). Writes reduced_many_keys.md, reduced_many_keys.csv (every evaluation)
// and reduced_many_keys_summary.csv into --out (default: the current directory), and the
// markdown on stdout; progress goes to stderr. CPU times are of the process (all threads); the
// precomputation's cost in full in-betweens is given both as wall / wall
// (Reduced_model_report::seconds, which is wall-clock, over the mean wall time of a full
// in-between) and as CPU / CPU (the CPU time of the call over the mean CPU time of a full one).

#include "frame_solver_comparison.h"
#include "methods.h"
#include "program_support.h"

#include <isi_support/generated_key_frames.h>
#include <isi_support/positions.h>
#include <isi_support/program_threads.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <iomanip>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#ifndef ISI_SOURCE_DIR
#define ISI_SOURCE_DIR "."
#endif

namespace {

using namespace ISI_bench;
typedef CGAL::Isometric_shape_interpolation<Mesh> Interpolation;
using ISI::Reduced_domain;
using ISI::Reduced_model_options;
using ISI::Reduced_model_report;

const double NaN = std::numeric_limits<double>::quiet_NaN();
const double INF = std::numeric_limits<double>::infinity();

// The targets printed beside the results.
const double TARGET_RMS = 1e-3, TARGET_MAX = 5e-3;
const double TARGET_SPEEDUP = 40.;           // at about 20k faces
const std::size_t SPEEDUP_TARGET_FACES = 15000; // the speed-up target applies from here on
const double TARGET_LARGE_MS = 5., TARGET_LARGE_MEMORY = 2.;
double precompute_target(std::size_t K) { return K == 8 ? 100. : K == 16 ? 200. : NaN; }

double wall_seconds()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string number(double x, int digits = 3)
{
  if(std::isnan(x)) return "-";
  if(std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char b[64];
  std::snprintf(b, sizeof b, "%.*g", digits, x);
  return b;
}

std::string fixed(double x, int decimals)
{
  if(std::isnan(x)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, x);
  return b;
}

std::string csv_quoted(const std::string& s)
{
  std::string q = "\"";
  for(char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string domain_name(Reduced_domain d) { return d == Reduced_domain::TIME_CURVE ? "TIME_CURVE" : "CONVEX_HULL"; }

std::string load_average()
{
  std::ifstream in("/proc/loadavg");
  double a = NaN, b = NaN, c = NaN;
  in >> a >> b >> c;
  return number(a, 3) + " " + number(b, 3) + " " + number(c, 3);
}

std::string now_string()
{
  const std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&t));
  return b;
}

/// rms and largest vertex distance between a and b, over `diagonal`.
void deviation(const Positions& a, const Positions& b, double diagonal, double& rms, double& max)
{
  if(a.cols() != b.cols() || a.cols() == 0) {
    rms = max = INF;
    return;
  }
  const Eigen::VectorXd d = (a - b).colwise().norm().transpose();
  rms = std::sqrt(d.squaredNorm() / double(d.size())) / diagonal;
  max = d.maxCoeff() / diagonal;
}

double max_distance(const Positions& a, const Positions& b) { return (a - b).colwise().norm().maxCoeff(); }

bool all_finite(const Positions& P) { return P.allFinite(); }

// ------------------------------------------------------------------------------------------
// Cases

struct Case
{
  std::string name, description;
  Key_frames keys;
};

Key_frames articulated_keys(std::size_t n_around, std::size_t n_along, std::size_t K)
{
  Key_frames keys;
  for(std::size_t k = 0; k < K; ++k)
    keys.push_back(isi_support::to_mesh<Mesh>(
      isi_support::articulated_tube(n_around, n_along, 0.5, 8., isi_support::articulated_motion(k, 3))));
  return keys;
}

Case articulated_case(const std::string& name, std::size_t n_around, std::size_t n_along, std::size_t K)
{
  return {name,
          "articulated_tube(" + std::to_string(n_around) + ", " + std::to_string(n_along) +
            ", 0.5, 8, articulated_motion(k, 3)), k = 0.." + std::to_string(K - 1),
          articulated_keys(n_around, n_along, K)};
}

/// The real key-frames: false (and `why`) if a file is missing or cannot be read.
bool data_case(const std::string& data_dir, const std::string& name, const std::string& description,
               const std::vector<std::string>& files, Case& c, std::string& why)
{
  c = Case{name, description, {}};
  try {
    c.keys = read_key_frames(data_dir, files);
  } catch(const std::exception& e) {
    why = e.what();
    return false;
  }
  return true;
}

const std::vector<std::string> CACTUS_FILES = {"goast/cactus/cactus0.ply", "goast/cactus/cactus1.ply",
                                               "goast/cactus/cactus2.ply", "goast/cactus/cactus3.ply",
                                               "goast/cactus/cactus4.ply", "goast/cactus/cactus5.ply"};
const std::vector<std::string> LEAF_FILES = {"leaf/original.obj", "leaf/bend-0.obj", "leaf/bend-1.obj",
                                             "leaf/bend-2.obj"};

void add_key_frames(Interpolation& interpolation, const Key_frames& keys)
{
  for(const Mesh& key : keys) interpolation.add_key_frame(key);
}

// ------------------------------------------------------------------------------------------
// Evaluation weights

struct Evaluation_point
{
  std::string label; // "t=3.2", "random 17", "mid 0-5"
  std::vector<double> weights;
  double t = NaN; // the time on the time curve
};

std::vector<Evaluation_point> curve_points(const Interpolation& interpolation, std::size_t K)
{
  std::vector<Evaluation_point> points;
  for(std::size_t segment = 0; segment + 1 < K; ++segment)
    for(int i = 1; i <= 9; ++i) {
      const double t = double(segment) + 0.1 * double(i);
      points.push_back({"t=" + fixed(t, 1), interpolation.time_weights(t), t});
    }
  return points;
}

/// A uniform number in (0, 1) from 53 bits of the engine: the same on every platform.
double uniform_open(std::mt19937_64& g) { return (double(g() >> 11) + 0.5) * (1. / 9007199254740992.); }

std::vector<Evaluation_point> hull_points(std::size_t K)
{
  std::vector<Evaluation_point> points;
  std::mt19937_64 g(20260517); // fixed seed
  for(int r = 0; r < 50; ++r) {
    std::vector<double> w(K);
    double sum = 0.;
    for(double& x : w) sum += (x = -std::log(uniform_open(g)));
    for(double& x : w) x /= sum;
    points.push_back({"random " + std::to_string(r), w});
  }
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for(std::size_t i = 0; i < K; ++i)
    for(std::size_t j = i + 1; j < K; ++j) pairs.push_back({i, j});
  std::vector<std::pair<std::size_t, std::size_t>> chosen;
  if(pairs.size() <= 10) chosen = pairs;
  else
    for(std::size_t m = 0; m < 10; ++m) chosen.push_back(pairs[m * pairs.size() / 10]);
  for(const auto& p : chosen) {
    std::vector<double> w(K, 0.);
    w[p.first] = w[p.second] = 0.5;
    points.push_back({"mid " + std::to_string(p.first) + "-" + std::to_string(p.second), w});
  }
  return points;
}

// ------------------------------------------------------------------------------------------
// Per case and domain

struct Evaluation
{
  Evaluation_point point;
  double full_cpu_ms = NaN, full_wall_ms = NaN, reduced_cpu_ms = NaN;
  bool used = false, certified = false;
  std::string choice;
  double estimated = NaN; // Report::reduced_model_estimated_deviation
  double rms = NaN, max = NaN;
};

struct Summary
{
  std::string case_name, status = "ok";
  std::size_t K = 0, faces = 0, vertices = 0;
  Reduced_domain domain = Reduced_domain::TIME_CURVE;
  bool accept_uncertified = false; // --uncertified rows
  Reduced_model_report report;
  double precompute_cpu_s = NaN;
  std::vector<Evaluation> evaluations;

  std::string domain_label() const
  {
    return domain_name(domain) + (accept_uncertified ? " (accept_uncertified)" : "");
  }

  // Derived
  std::size_t served = 0, certified = 0;
  double rms_mean = NaN, rms_max = NaN, max_max = NaN;
  double full_cpu_ms = NaN, full_wall_ms = NaN;              // mean over all evaluations
  double full_cpu_ms_served = NaN, reduced_cpu_ms_served = NaN; // means over the served ones
  double speedup = NaN;
  double precompute_wall_inbetweens = NaN, precompute_cpu_inbetweens = NaN;

  void derive()
  {
    double rms_sum = 0., full_cpu = 0., full_wall = 0., full_served = 0., reduced_served = 0.;
    rms_max = max_max = 0.;
    for(const Evaluation& e : evaluations) {
      full_cpu += e.full_cpu_ms;
      full_wall += e.full_wall_ms;
      if(e.certified) ++certified;
      if(!e.used) continue;
      ++served;
      rms_sum += e.rms;
      rms_max = (std::max)(rms_max, e.rms);
      max_max = (std::max)(max_max, e.max);
      full_served += e.full_cpu_ms;
      reduced_served += e.reduced_cpu_ms;
    }
    const double n = double(evaluations.size());
    if(n > 0) {
      full_cpu_ms = full_cpu / n;
      full_wall_ms = full_wall / n;
      precompute_wall_inbetweens = report.seconds / (1e-3 * full_wall_ms);
      precompute_cpu_inbetweens = precompute_cpu_s / (1e-3 * full_cpu_ms);
    }
    if(served > 0) {
      rms_mean = rms_sum / double(served);
      full_cpu_ms_served = full_served / double(served);
      reduced_cpu_ms_served = reduced_served / double(served);
      speedup = full_cpu_ms_served / reduced_cpu_ms_served;
    } else {
      rms_max = max_max = NaN;
    }
  }

  /// The targets this row misses ("" if none, "-" if none applies).
  std::string missed_targets() const
  {
    std::vector<std::string> missed;
    if(served > 0) {
      if(!(rms_max <= TARGET_RMS)) missed.push_back("rms " + number(rms_max) + " > " + number(TARGET_RMS));
      if(!(max_max <= TARGET_MAX)) missed.push_back("max " + number(max_max) + " > " + number(TARGET_MAX));
      if(faces >= SPEEDUP_TARGET_FACES && !(speedup >= TARGET_SPEEDUP))
        missed.push_back("speed-up " + number(speedup) + " < " + number(TARGET_SPEEDUP));
    }
    const double p = precompute_target(K);
    if(!std::isnan(p) && !(precompute_wall_inbetweens <= p))
      missed.push_back("precompute " + number(precompute_wall_inbetweens) + " > " + number(p));
    if(served == 0) missed.push_back("no weight served");
    std::string s;
    for(const std::string& m : missed) s += (s.empty() ? "" : "; ") + m;
    return s.empty() ? "all met" : s;
  }
};

std::string degrees_string(const std::vector<unsigned int>& degrees)
{
  std::string s;
  for(unsigned int d : degrees) s += (s.empty() ? "" : " ") + std::to_string(d);
  return s;
}

/// The model object's in-between: the best of `repeat` CPU times when the model served it, the
/// one time of its full solve otherwise.
Report timed_model_blend(Interpolation& model, const std::vector<double>& w, Mesh& out, int repeat, double& best_ms)
{
  double t0 = cpu_seconds();
  Report report = model.blend(w, get(CGAL::vertex_point, out));
  double best = cpu_seconds() - t0;
  if(report.used_reduced_model)
    for(int r = 1; r < repeat; ++r) {
      t0 = cpu_seconds();
      report = model.blend(w, get(CGAL::vertex_point, out));
      best = (std::min)(best, cpu_seconds() - t0);
    }
  best_ms = 1e3 * best;
  return report;
}

/// Reduced_model_options::tolerance of the convex-hull models (--hull-tolerance).
double g_hull_tolerance = Reduced_model_options().tolerance;

/// The options of a model of `domain`: the library's defaults, but for the hull's tolerance.
Reduced_model_options model_options(Reduced_domain domain, bool accept_uncertified = false)
{
  Reduced_model_options options;
  options.domain = domain;
  if(domain == Reduced_domain::CONVEX_HULL) options.tolerance = g_hull_tolerance;
  options.accept_uncertified = accept_uncertified;
  return options;
}

Summary evaluate(const Case& c, Reduced_domain domain, bool accept_uncertified)
{
  Summary s;
  s.accept_uncertified = accept_uncertified;
  s.case_name = c.name;
  s.K = c.keys.size();
  s.faces = num_faces(c.keys.front());
  s.vertices = num_vertices(c.keys.front());
  s.domain = domain;
  const double diagonal = isi_support::bounding_box_diagonal(read_positions(c.keys.front()));

  Interpolation full(c.keys.front());
  add_key_frames(full, c.keys);
  Mesh out_full = c.keys.front(), out_model = c.keys.front();
  full.blend(full.time_weights(0.5), get(CGAL::vertex_point, out_full)); // untimed: one-time work

  Interpolation model(c.keys.front());
  add_key_frames(model, c.keys);
  const double t0 = cpu_seconds();
  s.report = model.precompute_reduced_model(model_options(domain, accept_uncertified));
  s.precompute_cpu_s = cpu_seconds() - t0;

  const std::vector<Evaluation_point> points =
    domain == Reduced_domain::TIME_CURVE ? curve_points(full, s.K) : hull_points(s.K);
  for(const Evaluation_point& p : points) {
    Evaluation e;
    e.point = p;
    const double c0 = cpu_seconds(), w0 = wall_seconds();
    full.blend(p.weights, get(CGAL::vertex_point, out_full));
    e.full_cpu_ms = 1e3 * (cpu_seconds() - c0);
    e.full_wall_ms = 1e3 * (wall_seconds() - w0);
    const Report r = timed_model_blend(model, p.weights, out_model, 5, e.reduced_cpu_ms);
    e.used = r.used_reduced_model;
    e.certified = r.reduced_model_is_certified;
    e.choice = r.reduced_model_choice;
    e.estimated = r.reduced_model_estimated_deviation;
    const Positions a = read_positions(out_full), b = read_positions(out_model);
    if(!all_finite(a) || !all_finite(b)) throw std::runtime_error("non-finite positions at " + p.label);
    deviation(a, b, diagonal, e.rms, e.max);
    s.evaluations.push_back(e);
  }
  s.derive();
  return s;
}

// ------------------------------------------------------------------------------------------
// Continuity sweeps

struct Hand_over
{
  std::size_t step = 0;
  bool to_model = false; // full -> model (else model -> full)
  double ratio = NaN;
  bool one_sided = false;
};

struct Sweep
{
  std::string case_name, name; // name: "t in [0, K-1]" or "centroid -> key 3", "key 2 -> key 3"
  std::size_t faces = 0, points = 0, served = 0;
  double diagonal = 1.;              // of key-frame 0
  std::vector<double> d;             // steps: largest vertex distance between consecutive in-betweens
  std::vector<char> used;            // per point
  std::vector<std::string> where;    // per point
  std::vector<int> excluded;         // per step: 0, or -1 / +1 (touches an integer t; compare with
                                     // the step before / after it, on the same segment)
  double largest = NaN;              // largest jump ratio over the steps not excluded
  std::size_t largest_step = 0;
  std::size_t above_3 = 0;           // steps not excluded more than 3 times both neighbours
  double largest_one_sided = NaN;    // over the excluded steps
  std::size_t largest_one_sided_step = 0;
  std::vector<Hand_over> hand_overs;
  double largest_hand_over = NaN;
  double seconds_cpu = NaN;

  static double ratio(double x, double y)
  {
    if(x == 0.) return 0.;
    if(y == 0.) return INF;
    return x / y;
  }

  /// min(d_i / d_i-1, d_i / d_i+1), one-sided at the ends.
  double jump(std::size_t i) const
  {
    double r = INF;
    bool any = false;
    if(i > 0) { r = (std::min)(r, ratio(d[i], d[i - 1])); any = true; }
    if(i + 1 < d.size()) { r = (std::min)(r, ratio(d[i], d[i + 1])); any = true; }
    return any ? r : 0.;
  }

  double one_sided(std::size_t i) const
  {
    if(excluded[i] < 0 && i > 0) return ratio(d[i], d[i - 1]);
    if(excluded[i] > 0 && i + 1 < d.size()) return ratio(d[i], d[i + 1]);
    return jump(i);
  }

  void derive()
  {
    points = used.size();
    served = std::size_t(std::count(used.begin(), used.end(), char(1)));
    largest = largest_one_sided = 0.;
    for(std::size_t i = 0; i < d.size(); ++i) {
      if(excluded[i] == 0) {
        const double r = jump(i);
        if(r > 3.) ++above_3;
        if(r > largest) { largest = r; largest_step = i; }
      } else {
        const double r = one_sided(i);
        if(r > largest_one_sided) { largest_one_sided = r; largest_one_sided_step = i; }
      }
    }
    if(std::none_of(excluded.begin(), excluded.end(), [](int e) { return e != 0; })) largest_one_sided = NaN;
    largest_hand_over = NaN;
    for(std::size_t i = 0; i + 1 < used.size(); ++i)
      if(used[i] != used[i + 1]) {
        Hand_over h;
        h.step = i;
        h.to_model = used[i + 1] != 0;
        h.one_sided = excluded[i] != 0;
        h.ratio = h.one_sided ? one_sided(i) : jump(i);
        hand_overs.push_back(h);
        if(std::isnan(largest_hand_over) || h.ratio > largest_hand_over) largest_hand_over = h.ratio;
      }
  }

  std::string step_where(std::size_t i) const { return where[i] + " -> " + where[i + 1]; }
};

/// The sweep of `positions_at(j)` for j = 0..n-1, stepwise (two in-betweens kept).
template <typename Make>
void run_sweep(Sweep& s, std::size_t n, Make make)
{
  const double t0 = cpu_seconds();
  Positions previous;
  for(std::size_t j = 0; j < n; ++j) {
    Positions P;
    const Report r = make(j, P);
    if(!all_finite(P)) throw std::runtime_error("non-finite positions in sweep " + s.name);
    s.used.push_back(r.used_reduced_model ? 1 : 0);
    if(j > 0) s.d.push_back(max_distance(previous, P));
    previous = std::move(P);
  }
  s.seconds_cpu = cpu_seconds() - t0;
}

std::vector<Sweep> sweeps_of(const Case& c, std::size_t time_steps_per_unit, std::size_t line_points, bool uncertified,
                             Reduced_model_report& curve_report, Reduced_model_report& hull_report)
{
  std::vector<Sweep> sweeps;
  const std::size_t K = c.keys.size();
  const double diagonal = isi_support::bounding_box_diagonal(read_positions(c.keys.front()));
  Mesh out = c.keys.front();
  // (a) the time curve, through interpolate().
  {
    Interpolation model(c.keys.front());
    add_key_frames(model, c.keys);
    curve_report = model.precompute_reduced_model(model_options(Reduced_domain::TIME_CURVE));
    Sweep s;
    s.case_name = c.name;
    s.name = "t in [0, " + std::to_string(K - 1) + "], step " + number(1. / double(time_steps_per_unit));
    s.faces = num_faces(c.keys.front());
    s.diagonal = diagonal;
    const std::size_t n = (K - 1) * time_steps_per_unit + 1;
    const int decimals = int(std::lround(std::log10(double(time_steps_per_unit))));
    for(std::size_t j = 0; j < n; ++j) s.where.push_back("t=" + fixed(double(j) / double(time_steps_per_unit), decimals));
    for(std::size_t j = 0; j + 1 < n; ++j) {
      const bool starts = j % time_steps_per_unit == 0, ends = (j + 1) % time_steps_per_unit == 0;
      s.excluded.push_back(ends ? -1 : starts ? 1 : 0);
    }
    std::cerr << "  sweep " << c.name << " " << s.name << " ..." << std::flush;
    run_sweep(s, n, [&](std::size_t j, Positions& P) {
      const Report r = model.interpolate(double(j) / double(time_steps_per_unit), get(CGAL::vertex_point, out));
      P = read_positions(out);
      return r;
    });
    s.derive();
    std::cerr << " " << number(s.seconds_cpu) << " s CPU\n";
    sweeps.push_back(std::move(s));
  }
  // (b) lines in weight space, through blend() with the convex-hull model; with `uncertified`,
  // where that model did not reach its tolerance, again with accept_uncertified.
  for(bool accept : {false, true}) {
    if(accept && !(uncertified && !hull_report.reached_tolerance)) continue;
    const std::string prefix = accept ? "accept_uncertified: " : "";
    Interpolation model(c.keys.front());
    add_key_frames(model, c.keys);
    const Reduced_model_report report = model.precompute_reduced_model(model_options(Reduced_domain::CONVEX_HULL, accept));
    if(!accept) hull_report = report;
    auto key = [&](std::size_t i) {
      std::vector<double> w(K, 0.);
      w[i] = 1.;
      return w;
    };
    struct Line { std::string name; std::vector<double> a, b; };
    std::vector<Line> lines;
    for(std::size_t i = 0; i < K; ++i) lines.push_back({"centroid -> key " + std::to_string(i), std::vector<double>(K, 1. / double(K)), key(i)});
    for(std::size_t i = 0; i + 1 < K; ++i)
      lines.push_back({"key " + std::to_string(i) + " -> key " + std::to_string(i + 1), key(i), key(i + 1)});
    std::cerr << "  sweep " << c.name << " " << prefix << "convex hull, " << lines.size() << " lines of " << line_points
              << " points ..." << std::flush;
    double cpu = 0.;
    const int decimals = int(std::lround(std::log10(double(line_points - 1))));
    for(const Line& line : lines) {
      Sweep s;
      s.case_name = c.name;
      s.name = prefix + line.name;
      s.faces = num_faces(c.keys.front());
      s.diagonal = diagonal;
      for(std::size_t j = 0; j < line_points; ++j) s.where.push_back("s=" + fixed(double(j) / double(line_points - 1), decimals));
      s.excluded.assign(line_points - 1, 0);
      run_sweep(s, line_points, [&](std::size_t j, Positions& P) {
        const double u = double(j) / double(line_points - 1);
        std::vector<double> w(K);
        double sum = 0.;
        for(std::size_t i = 0; i < K; ++i) sum += (w[i] = (1. - u) * line.a[i] + u * line.b[i]);
        for(double& x : w) x /= sum;
        const Report r = model.blend(w, get(CGAL::vertex_point, out));
        P = read_positions(out);
        return r;
      });
      s.derive();
      cpu += s.seconds_cpu;
      sweeps.push_back(std::move(s));
    }
    std::cerr << " " << number(cpu) << " s CPU\n";
  }
  return sweeps;
}

// ------------------------------------------------------------------------------------------
// The large row and its memory probes

struct Probe
{
  bool ok = false, used = false; // used: the reduced probe's in-between came from the model
  long hwm_kb = -1, rss_keys_kb = -1, maxrss_kb = -1;
  std::string output;
};

const double LARGE_T = 3.37; // the time of the large row's in-betweens (inside segment 3)

/// The weights of the large row's in-betweens: of LARGE_T, 0.37, 6.37 on the time curve; over the
/// convex hull, the first three random ones of the evaluation (hull_points()). The first is the
/// timed one.
std::vector<std::vector<double>> large_weights(const Interpolation& i, std::size_t K, Reduced_domain domain)
{
  std::vector<std::vector<double>> out;
  if(domain == Reduced_domain::TIME_CURVE) {
    for(double t : {LARGE_T, 0.37, 6.37}) out.push_back(i.time_weights(t));
  } else {
    const std::vector<Evaluation_point> points = hull_points(K);
    for(std::size_t j = 0; j < 3; ++j) out.push_back(points[j].weights);
  }
  return out;
}

/// The child side: --isi_memory_probe=MODE:n_around:n_along:K[:hull:TOLERANCE], MODE reduced or full.
int run_memory_probe(const std::string& spec)
{
  char mode[32] = {0};
  std::size_t n_around = 0, n_along = 0, K = 0;
  double hull_tolerance = 0.;
  const int fields = std::sscanf(spec.c_str(), "%31[a-z]:%zu:%zu:%zu:hull:%lf", mode, &n_around, &n_along, &K, &hull_tolerance);
  if((fields != 4 && fields != 5) || K < 2 || (std::string(mode) != "reduced" && std::string(mode) != "full")) {
    std::cerr << "error: --isi_memory_probe=reduced|full:N_AROUND:N_ALONG:K[:hull:TOLERANCE]\n";
    return 2;
  }
  const Reduced_domain domain = fields == 5 ? Reduced_domain::CONVEX_HULL : Reduced_domain::TIME_CURVE;
  if(fields == 5) g_hull_tolerance = hull_tolerance;
  const Key_frames keys = articulated_keys(n_around, n_along, K);
  const long rss_keys = status_kb("VmRSS:");
  Interpolation interpolation(keys.front());
  add_key_frames(interpolation, keys);
  Mesh out = keys.front();
  Report r;
  if(std::string(mode) == "reduced") interpolation.precompute_reduced_model(model_options(domain));
  r = interpolation.blend(large_weights(interpolation, K, domain).front(), get(CGAL::vertex_point, out));
  std::printf("probe hwm_kb=%ld rss_keys_kb=%ld used=%d finite=%d\n", status_kb("VmHWM:"), rss_keys,
              r.used_reduced_model ? 1 : 0, read_positions(out).allFinite() ? 1 : 0);
  return 0;
}

Probe spawn_memory_probe(const std::string& spec)
{
  Probe p;
  char self[4096];
  const ssize_t len = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if(len <= 0) return p;
  self[len] = '\0';
  int fd[2];
  if(::pipe(fd) != 0) return p;
  const pid_t pid = ::fork();
  if(pid < 0) return p;
  if(pid == 0) {
    ::dup2(fd[1], STDOUT_FILENO);
    ::close(fd[0]);
    ::close(fd[1]);
    const std::string a = "--isi_memory_probe=" + spec;
    ::execl(self, self, a.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  ::close(fd[1]);
  char buffer[4096];
  ssize_t n;
  while((n = ::read(fd[0], buffer, sizeof buffer)) > 0) p.output.append(buffer, std::size_t(n));
  ::close(fd[0]);
  int status = 0;
  struct rusage usage;
  if(::wait4(pid, &status, 0, &usage) == pid) p.maxrss_kb = usage.ru_maxrss;
  const std::size_t at = p.output.find("probe ");
  if(WIFEXITED(status) && WEXITSTATUS(status) == 0 && at != std::string::npos) {
    int used = 0, finite = 0;
    p.ok = std::sscanf(p.output.c_str() + at, "probe hwm_kb=%ld rss_keys_kb=%ld used=%d finite=%d", &p.hwm_kb,
                       &p.rss_keys_kb, &used, &finite) == 4 && finite == 1;
    p.used = used != 0;
  }
  return p;
}

struct Large_row
{
  std::string name, status = "ok";
  Reduced_domain domain = Reduced_domain::TIME_CURVE;
  std::size_t K = 0, faces = 0, vertices = 0;
  Reduced_model_report report;
  double precompute_cpu_s = NaN;
  std::vector<double> full_cpu_ms, full_wall_ms;
  double reduced_cpu_ms = NaN; // best of 20
  bool used = false, certified = false;
  double rms = NaN, max = NaN;
  Probe reduced_probe, full_probe;

  double mean(const std::vector<double>& x) const
  {
    double s = 0.;
    for(double v : x) s += v;
    return x.empty() ? NaN : s / double(x.size());
  }
  double memory_ratio() const
  {
    return reduced_probe.ok && full_probe.ok ? double(reduced_probe.hwm_kb) / double(full_probe.hwm_kb) : NaN;
  }
};

Large_row large_row(const std::string& name, std::size_t n_around, std::size_t n_along, std::size_t K, Reduced_domain domain)
{
  Large_row L;
  L.name = name;
  L.K = K;
  L.domain = domain;
  std::ostringstream spec_out;
  spec_out << n_around << ":" << n_along << ":" << K;
  if(domain == Reduced_domain::CONVEX_HULL) spec_out << ":hull:" << std::setprecision(17) << g_hull_tolerance;
  const std::string spec = spec_out.str();
  // The fresh processes first, while this one is small.
  std::cerr << "  memory probe reduced ..." << std::flush;
  L.reduced_probe = spawn_memory_probe("reduced:" + spec);
  std::cerr << (L.reduced_probe.ok ? " " + number(double(L.reduced_probe.hwm_kb) / 1024.) + " MB" : " FAILED") << "\n";
  std::cerr << "  memory probe full ..." << std::flush;
  L.full_probe = spawn_memory_probe("full:" + spec);
  std::cerr << (L.full_probe.ok ? " " + number(double(L.full_probe.hwm_kb) / 1024.) + " MB" : " FAILED") << "\n";

  const Key_frames keys = articulated_keys(n_around, n_along, K);
  L.faces = num_faces(keys.front());
  L.vertices = num_vertices(keys.front());
  const double diagonal = isi_support::bounding_box_diagonal(read_positions(keys.front()));
  Mesh out_full = keys.front(), out_model = keys.front();
  Positions full_positions;
  {
    Interpolation full(keys.front());
    add_key_frames(full, keys);
    full.interpolate(0.5, get(CGAL::vertex_point, out_full)); // untimed: one-time work
    const std::vector<std::vector<double>> weights = large_weights(full, K, domain);
    for(const std::vector<double>& w : weights) {
      const double c0 = cpu_seconds(), w0 = wall_seconds();
      full.blend(w, get(CGAL::vertex_point, out_full));
      L.full_cpu_ms.push_back(1e3 * (cpu_seconds() - c0));
      L.full_wall_ms.push_back(1e3 * (wall_seconds() - w0));
      if(&w == &weights.front()) full_positions = read_positions(out_full);
    }
  }
  std::cerr << "  precompute ..." << std::flush;
  Interpolation model(keys.front());
  add_key_frames(model, keys);
  const double t0 = cpu_seconds();
  L.report = model.precompute_reduced_model(model_options(domain));
  L.precompute_cpu_s = cpu_seconds() - t0;
  std::cerr << " " << number(L.report.seconds) << " s\n";
  const std::vector<double> timed = large_weights(model, K, domain).front();
  double best = INF;
  Report r;
  for(int i = 0; i < 20; ++i) {
    const double c0 = cpu_seconds();
    r = model.blend(timed, get(CGAL::vertex_point, out_model));
    best = (std::min)(best, cpu_seconds() - c0);
    if(!r.used_reduced_model) break; // a full solve: once is enough
  }
  L.reduced_cpu_ms = 1e3 * best;
  L.used = r.used_reduced_model;
  L.certified = r.reduced_model_is_certified;
  deviation(full_positions, read_positions(out_model), diagonal, L.rms, L.max);
  return L;
}

// ------------------------------------------------------------------------------------------
// Output

void write_summary_markdown(std::ostream& md, const std::vector<Summary>& rows)
{
  md << "## Per case and domain\n\n"
        "Precompute: the precomputation's cost in full in-betweens, wall / wall "
        "(`Reduced_model_report::seconds` over the mean wall time of a full in-between of the same "
        "evaluation) and, in parentheses, CPU / CPU. Served: evaluation weights whose in-between "
        "came from the model (`Report::used_reduced_model`; certified: "
        "`Report::reduced_model_is_certified`). Deviations: vertex distance of the model object's "
        "in-between to the full one at the same weights, over the bounding-box diagonal of "
        "key-frame 0, over the served weights. Full: mean CPU ms of a full in-between over all "
        "evaluation weights; reduced: mean over the served weights of the best of 5 CPU ms; "
        "speed-up: mean full CPU over mean reduced CPU, both over the served weights. Rows marked "
        "accept_uncertified (--uncertified): the domain again with "
        "`Reduced_model_options::accept_uncertified`, where the default's model did not reach its "
        "tolerance, to measure the model it refused.\n\n"
        "Targets: rms <= " << number(TARGET_RMS) << ", max <= " << number(TARGET_MAX)
     << " of the diagonal; precompute <= 100 full in-betweens for K = 8, <= 200 for K = 16 (wall / wall); "
        "speed-up >= " << number(TARGET_SPEEDUP) << " at 20k faces (rows of " << SPEEDUP_TARGET_FACES
     << " faces or more).\n\n";
  md << "| case | K | faces | domain | samples / budget | degrees | estimated max deviation | reached tolerance | "
        "modes | model MB | precompute (full in-betweens) | served | certified | rms mean | rms max | max | "
        "full ms | reduced ms | speed-up | targets |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Summary& s : rows) {
    if(s.status != "ok") {
      md << "| " << s.case_name << " | " << s.K << " | " << s.faces << " | " << s.domain_label() << " | "
         << s.status << " |||||||||||||||\n";
      continue;
    }
    const std::size_t n = s.evaluations.size();
    md << "| " << s.case_name << " | " << s.K << " | " << s.faces << " | " << s.domain_label() << " | "
       << s.report.number_of_samples << " / " << s.report.sample_budget << " | " << degrees_string(s.report.degrees)
       << " | " << number(s.report.estimated_max_deviation) << " | " << (s.report.reached_tolerance ? "yes" : "no")
       << " | " << s.report.number_of_modes << " | " << fixed(double(s.report.memory_bytes) / 1e6, 2) << " | "
       << number(s.precompute_wall_inbetweens) << " (" << number(s.precompute_cpu_inbetweens) << ") | " << s.served
       << " of " << n << " | " << s.certified << " | " << number(s.rms_mean) << " | " << number(s.rms_max) << " | "
       << number(s.max_max) << " | " << number(s.full_cpu_ms) << " | " << number(s.reduced_cpu_ms_served) << " | "
       << number(s.speedup) << " | " << s.missed_targets() << " |\n";
  }
  md << "\n";
  // The convex hull by kind of weight: the midpoints of pairs are nodes of the lattice from order 2 on.
  std::ostringstream kinds;
  for(const Summary& s : rows) {
    if(s.domain != Reduced_domain::CONVEX_HULL) continue;
    for(const std::string kind : {"random", "mid"}) {
      std::size_t n = 0, served = 0, over = 0;
      double rms_sum = 0., rms_max = 0., max_max = 0.;
      for(const Evaluation& e : s.evaluations) {
        if(e.point.label.rfind(kind, 0) != 0) continue;
        ++n;
        if(!e.used) continue;
        ++served;
        rms_sum += e.rms;
        rms_max = (std::max)(rms_max, e.rms);
        max_max = (std::max)(max_max, e.max);
        if(!(e.rms <= TARGET_RMS && e.max <= TARGET_MAX)) ++over;
      }
      if(served == 0) continue;
      kinds << "| " << s.case_name << " | " << s.domain_label() << " | "
            << (kind == std::string("mid") ? "midpoints of pairs" : "random (uniform on the simplex)") << " | " << served
            << " of " << n << " | " << number(rms_sum / double(served)) << " | " << number(rms_max) << " | "
            << number(max_max) << " | " << over << " |\n";
    }
  }
  if(!kinds.str().empty())
    md << "Convex hull, by kind of weight (served weights):\n\n"
          "| case | domain | weights | served | rms mean | rms max | max | beyond a target |\n"
          "|---|---|---|---|---|---|---|---|\n"
       << kinds.str() << "\n";
  // Why the others were full solves.
  std::ostringstream why;
  for(const Summary& s : rows) {
    std::map<std::string, std::size_t> reasons;
    for(const Evaluation& e : s.evaluations)
      if(!e.used) ++reasons[e.choice];
    for(const auto& r : reasons)
      why << "| " << s.case_name << " | " << s.domain_label() << " | " << r.second << " | " << r.first << " |\n";
  }
  if(!why.str().empty())
    md << "Evaluation weights the model handed over to the full solve (`Report::reduced_model_choice`):\n\n"
          "| case | domain | weights | reduced_model_choice |\n|---|---|---|---|\n"
       << why.str() << "\n";
}

std::string hand_over_list(const Sweep& s, std::size_t at_most)
{
  std::string list;
  for(std::size_t i = 0; i < s.hand_overs.size() && i < at_most; ++i) {
    const Hand_over& h = s.hand_overs[i];
    list += (list.empty() ? "" : "; ") + s.step_where(h.step) + (h.to_model ? " full->model " : " model->full ") +
            number(h.ratio, 4) + (h.one_sided ? " (one-sided)" : "");
  }
  if(s.hand_overs.size() > at_most) list += "; ... " + std::to_string(s.hand_overs.size() - at_most) + " more";
  return list.empty() ? "none" : list;
}

void write_sweeps_markdown(std::ostream& md, const std::vector<Sweep>& sweeps,
                           const std::vector<std::pair<std::string, std::pair<Reduced_model_report, Reduced_model_report>>>& models)
{
  md << "## Continuity sweeps\n\n"
        "With the models in place (default options: uncertified parts hand over to the full solve). "
        "Step d_i: the largest vertex distance between consecutive in-betweens; jump ratio of a step: "
        "min(d_i / d_i-1, d_i / d_i+1) (one-sided at the ends of a sweep); the largest over the sweep "
        "leaves out, on the time curve, the steps that touch an integer t (where the piecewise-linear "
        "time curve changes speed by design); for those the ratio to the step on the same side of the "
        "integer is given apart (\"one-sided at integer t\"). Target: no step more than 3 times both "
        "neighbours. Hand-overs: where `Report::used_reduced_model` changes along the sweep, with the "
        "jump ratio of that step. Sweeps marked accept_uncertified (--uncertified): the lines again "
        "with `Reduced_model_options::accept_uncertified`, where the convex-hull model did not reach "
        "its tolerance, so that the refused model itself is swept.\n\n";
  md << "Models: ";
  for(std::size_t i = 0; i < models.size(); ++i) {
    const auto& m = models[i];
    md << (i ? "; " : "") << m.first << ": time curve " << m.second.first.number_of_samples << " samples, degrees "
       << degrees_string(m.second.first.degrees) << ", estimate " << number(m.second.first.estimated_max_deviation)
       << (m.second.first.reached_tolerance ? " (certified)" : " (not reached)") << "; convex hull "
       << m.second.second.number_of_samples << " samples, degree " << degrees_string(m.second.second.degrees)
       << ", estimate " << number(m.second.second.estimated_max_deviation)
       << (m.second.second.reached_tolerance ? " (certified)" : " (not reached)");
  }
  md << ".\n\n";
  md << "| case | faces | sweep | points | served | largest d_i / diagonal | largest jump ratio | where | steps > 3x both "
        "neighbours | one-sided at integer t (largest, where) | hand-overs | largest ratio at a hand-over | CPU s |\n";
  md << "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::ostringstream details;
  for(const Sweep& s : sweeps) {
    const double dmax = s.d.empty() ? NaN : *std::max_element(s.d.begin(), s.d.end());
    md << "| " << s.case_name << " | " << s.faces << " | " << s.name << " | " << s.points << " | " << s.served << " | "
       << number(dmax / s.diagonal) << " | " << number(s.largest, 4) << " | " << (s.d.empty() ? "-" : s.step_where(s.largest_step)) << " | "
       << s.above_3 << " | "
       << (std::isnan(s.largest_one_sided) ? std::string("-")
                                           : number(s.largest_one_sided, 4) + " at " + s.step_where(s.largest_one_sided_step))
       << " | " << s.hand_overs.size() << " | " << number(s.largest_hand_over, 4) << " | " << number(s.seconds_cpu) << " |\n";
    if(!s.hand_overs.empty())
      details << "- " << s.case_name << ", " << s.name << ": " << hand_over_list(s, 12) << "\n";
  }
  md << "\n";
  if(!details.str().empty()) md << "Hand-overs (step, direction, jump ratio):\n\n" << details.str() << "\n";
}

void write_large_markdown(std::ostream& md, const Large_row& L)
{
  const bool hull = L.domain == Reduced_domain::CONVEX_HULL;
  md << "## Speed and memory at " << L.faces << " faces (" << L.name << ", K = " << L.K << ", "
     << (hull ? "convex hull, tolerance " + number(g_hull_tolerance) : std::string("time curve")) << ")\n\n";
  if(L.status != "ok") {
    md << L.status << "\n\n";
    return;
  }
  const double full_cpu = L.mean(L.full_cpu_ms), full_wall = L.mean(L.full_wall_ms);
  md << "Full in-between: mean of " << L.full_cpu_ms.size()
     << (hull ? " (the first three random weights of the convex hull's evaluation)" : " (t = " + number(LARGE_T) + ", 0.37, 6.37)")
     << "; reduced: the best of 20 CPU times at the first of them. Peak memory: VmHWM of a fresh process (this program again) that builds the key-frames and "
        "sets up, then precomputes and makes one reduced in-between, or makes one full in-between.\n\n";
  md << "| | value | target |\n|---|---|---|\n";
  md << "| faces / vertices | " << L.faces << " / " << L.vertices << " | |\n";
  md << "| samples / budget, degrees, estimate | " << L.report.number_of_samples << " / " << L.report.sample_budget
     << ", " << degrees_string(L.report.degrees) << ", " << number(L.report.estimated_max_deviation)
     << (L.report.reached_tolerance ? " (reached)" : " (not reached)") << " | |\n";
  const double pre_wall = L.report.seconds / (1e-3 * full_wall), pre_cpu = L.precompute_cpu_s / (1e-3 * full_cpu);
  md << "| precompute | " << number(L.report.seconds) << " s wall = **" << number(pre_wall)
     << "** full in-betweens (CPU: " << number(L.precompute_cpu_s) << " s = " << number(pre_cpu) << ") | <= 100 |\n";
  md << "| full in-between (CPU ms; wall) | " << number(full_cpu) << "; " << number(full_wall) << " | |\n";
  md << "| reduced in-between (CPU ms, best of 20) | **" << number(L.reduced_cpu_ms) << "**"
     << (L.used ? (L.certified ? "" : " (uncertified)") : " (not served: a full solve)") << " | <= "
     << number(TARGET_LARGE_MS) << " |\n";
  md << "| speed-up (full CPU / reduced CPU) | " << number(full_cpu / L.reduced_cpu_ms) << " | |\n";
  md << "| deviation there (rms; max, of the diagonal) | " << number(L.rms) << "; " << number(L.max)
     << " | " << number(TARGET_RMS) << "; " << number(TARGET_MAX) << " |\n";
  md << "| model memory (`memory_bytes`) | " << fixed(double(L.report.memory_bytes) / 1e6, 2) << " MB | |\n";
  auto mb = [](const Probe& p) { return p.ok ? number(double(p.hwm_kb) / 1024., 4) + " MB" : std::string("failed"); };
  md << "| peak memory: set-up + precompute + one reduced in-between | " << mb(L.reduced_probe)
     << (L.reduced_probe.ok && !L.reduced_probe.used ? " (its in-between was a full solve)" : "") << " | |\n";
  md << "| peak memory: set-up + one full in-between | " << mb(L.full_probe) << " | |\n";
  md << "| ratio | **" << number(L.memory_ratio()) << "** | <= " << number(TARGET_LARGE_MEMORY) << " |\n";
  if(L.reduced_probe.ok && L.full_probe.ok)
    md << "| (of which the key-frame meshes, VmRSS after building them) | "
       << number(double(L.full_probe.rss_keys_kb) / 1024., 4) << " MB | |\n";
  md << "\n";
}

void write_csv(const std::vector<Summary>& rows, const std::string& name)
{
  std::ofstream f(name);
  f << "case,K,faces,vertices,domain,index,label,t,weights,full_cpu_ms,full_wall_ms,model_object_cpu_ms,"
       "used_reduced_model,reduced_model_is_certified,reduced_model_estimated_deviation,rms_over_diagonal,"
       "max_over_diagonal,reduced_model_choice\n";
  for(const Summary& s : rows)
    for(std::size_t i = 0; i < s.evaluations.size(); ++i) {
      const Evaluation& e = s.evaluations[i];
      std::string w;
      for(double x : e.point.weights) w += (w.empty() ? "" : " ") + number(x, 17);
      f << s.case_name << "," << s.K << "," << s.faces << "," << s.vertices << "," << s.domain_label() << "," << i
        << "," << csv_quoted(e.point.label) << "," << number(e.point.t, 6) << "," << csv_quoted(w) << ","
        << number(e.full_cpu_ms, 6) << "," << number(e.full_wall_ms, 6) << "," << number(e.reduced_cpu_ms, 6) << ","
        << (e.used ? 1 : 0) << "," << (e.certified ? 1 : 0) << "," << number(e.estimated, 6) << "," << number(e.rms, 6)
        << "," << number(e.max, 6) << "," << csv_quoted(e.choice) << "\n";
    }
}

void write_summary_csv(const std::vector<Summary>& rows, const std::string& name)
{
  std::ofstream f(name);
  f << "case,status,K,faces,vertices,domain,samples,sample_budget,degrees,estimated_max_deviation,reached_tolerance,"
       "modes,memory_bytes,precompute_wall_s,precompute_cpu_s,precompute_full_inbetweens_wall,"
       "precompute_full_inbetweens_cpu,evaluations,served,certified,rms_mean,rms_max,max_max,full_cpu_ms,full_wall_ms,"
       "full_cpu_ms_served,reduced_cpu_ms_served,speedup,targets\n";
  for(const Summary& s : rows)
    f << s.case_name << "," << csv_quoted(s.status) << "," << s.K << "," << s.faces << "," << s.vertices << ","
      << s.domain_label() << "," << s.report.number_of_samples << "," << s.report.sample_budget << ","
      << csv_quoted(degrees_string(s.report.degrees)) << "," << number(s.report.estimated_max_deviation, 6) << ","
      << (s.report.reached_tolerance ? 1 : 0) << "," << s.report.number_of_modes << "," << s.report.memory_bytes << ","
      << number(s.report.seconds, 6) << "," << number(s.precompute_cpu_s, 6) << ","
      << number(s.precompute_wall_inbetweens, 6) << "," << number(s.precompute_cpu_inbetweens, 6) << ","
      << s.evaluations.size() << "," << s.served << "," << s.certified << "," << number(s.rms_mean, 6) << ","
      << number(s.rms_max, 6) << "," << number(s.max_max, 6) << "," << number(s.full_cpu_ms, 6) << ","
      << number(s.full_wall_ms, 6) << "," << number(s.full_cpu_ms_served, 6) << ","
      << number(s.reduced_cpu_ms_served, 6) << "," << number(s.speedup, 6) << "," << csv_quoted(s.missed_targets())
      << "\n";
}

void usage(const char* argv0)
{
  std::cerr << "usage: " << argv0
            << " [--quick] [--sweeps] [--large] [--uncertified] [--hull-tolerance X] [--data DIR] [--out DIR]"
               " [--case SUBSTRING]\n";
}

} // namespace

int main(int argc, char* argv[])
{
  isi_support::limit_solver_threads_for_this_program();
  bool quick = false, sweeps = false, large = false, uncertified = false;
  std::string data_dir = std::string(ISI_SOURCE_DIR) + "/../shared/data", out_dir = ".", only;
  std::string command = "reduced_many_keys";
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a.rfind("--isi_memory_probe=", 0) == 0) {
      try {
        return run_memory_probe(a.substr(std::strlen("--isi_memory_probe=")));
      } catch(const std::exception& e) {
        std::cerr << "probe failed: " << e.what() << "\n";
        return 1;
      }
    }
    command += " " + a;
    auto value = [&]() -> std::string {
      if(i + 1 >= argc || std::string(argv[i + 1]).empty()) {
        std::cerr << "error: " << a << " needs a value\n";
        usage(argv[0]);
        std::exit(2);
      }
      command += std::string(" ") + argv[i + 1];
      return argv[++i];
    };
    if(a == "--quick") quick = true;
    else if(a == "--sweeps") sweeps = true;
    else if(a == "--large") large = true;
    else if(a == "--uncertified") uncertified = true;
    else if(a == "--hull-tolerance") {
      g_hull_tolerance = std::atof(value().c_str());
      if(!(g_hull_tolerance > 0.)) {
        std::cerr << "error: --hull-tolerance needs a positive number\n";
        return 2;
      }
    }
    else if(a == "--data") data_dir = value();
    else if(a == "--out") out_dir = value();
    else if(a == "--case") only = value();
    else if(a == "--help" || a == "-h") {
      usage(argv[0]);
      return 0;
    } else {
      std::cerr << "error: unknown argument '" << a << "'\n";
      usage(argv[0]);
      return 2;
    }
  }
  ::mkdir(out_dir.c_str(), 0755);
  if(!file_exists(out_dir)) {
    std::cerr << "error: cannot create the output directory " << out_dir << "\n";
    return 2;
  }
  auto wanted = [&](const std::string& name) { return only.empty() || name.find(only) != std::string::npos; };

  const std::string started = now_string(), load_start = load_average();
  const double wall_start = wall_seconds();
  const std::size_t n_around = quick ? 12 : 40, n_along = quick ? 72 : 240;
  std::vector<std::string> notes;

  try {
    // The cases.
    std::vector<Summary> rows;
    std::vector<Case> cases;
    for(std::size_t K : {std::size_t(8), std::size_t(16)}) {
      const std::string name = "articulated" + std::to_string(K);
      if(wanted(name)) cases.push_back(articulated_case(name, n_around, n_along, K));
    }
    const bool has_data = file_exists(data_dir);
    Case leaf;
    bool has_leaf = false;
    if(!has_data) {
      notes.push_back("cactus, leaf: skipped: " + data_dir + " not found");
    } else if(quick) {
      notes.push_back("cactus, leaf: skipped by --quick");
    }
    if(has_data) {
      std::string why;
      has_leaf = data_case(data_dir, "leaf", "leaf original, bend-0, bend-1, bend-2", LEAF_FILES, leaf, why);
      if(!has_leaf) notes.push_back("leaf: skipped: " + why);
      if(!quick && wanted("cactus")) {
        Case c;
        if(data_case(data_dir, "cactus", "goast/cactus/cactus0..5.ply", CACTUS_FILES, c, why)) cases.push_back(std::move(c));
        else notes.push_back("cactus: skipped: " + why);
      }
      if(!quick && has_leaf && wanted("leaf")) cases.push_back(leaf);
    }
    for(const Case& c : cases)
      for(Reduced_domain domain : {Reduced_domain::TIME_CURVE, Reduced_domain::CONVEX_HULL})
        for(bool accept : {false, true}) {
          // --uncertified: the same domain again with accept_uncertified, where the default's
          // model did not reach its tolerance.
          if(accept && !(uncertified && !rows.empty() && rows.back().status == "ok" &&
                         !rows.back().report.reached_tolerance))
            continue;
          Summary s;
          s.accept_uncertified = accept;
          s.domain = domain;
          std::cerr << c.name << " (" << c.keys.size() << " key-frames, " << num_faces(c.keys.front()) << " faces) "
                    << s.domain_label() << " ..." << std::flush;
          try {
            s = evaluate(c, domain, accept);
          } catch(const ISI::Invalid_input& e) {
            s.case_name = c.name;
            s.K = c.keys.size();
            s.faces = num_faces(c.keys.front());
            s.status = std::string("refused: ") + e.what();
          }
          std::cerr << " " << s.report.number_of_samples << " samples, " << s.served << " of " << s.evaluations.size()
                    << " served\n";
          rows.push_back(std::move(s));
        }

    // The sweeps.
    std::vector<Sweep> sweep_rows;
    std::vector<std::pair<std::string, std::pair<Reduced_model_report, Reduced_model_report>>> sweep_models;
    if(sweeps) {
      std::vector<Case> sweep_cases;
      if(wanted("articulated8_small"))
        sweep_cases.push_back(articulated_case("articulated8_small", quick ? 12 : 16, quick ? 72 : 96, 8));
      if(!quick && has_leaf && wanted("leaf")) sweep_cases.push_back(leaf);
      for(const Case& c : sweep_cases) {
        Reduced_model_report curve, hull;
        for(Sweep& s : sweeps_of(c, quick ? 100 : 1000, quick ? 101 : 1001, uncertified, curve, hull)) sweep_rows.push_back(std::move(s));
        sweep_models.push_back({c.name + " (" + std::to_string(num_faces(c.keys.front())) + " faces)", {curve, hull}});
      }
    }

    // The large row.
    std::vector<Large_row> large_rows;
    if(large && wanted("articulated8_large")) {
      std::cerr << "articulated8_large ...\n";
      large_rows.push_back(large_row("articulated8_large", quick ? 12 : 100, quick ? 72 : 500, 8, Reduced_domain::TIME_CURVE));
    }
    if(large && wanted("articulated8_large_hull")) {
      std::cerr << "articulated8_large_hull ...\n";
      large_rows.push_back(
        large_row("articulated8_large_hull", quick ? 12 : 100, quick ? 72 : 500, 8, Reduced_domain::CONVEX_HULL));
    }

    // The report.
    std::ostringstream md;
    md << "# The interactive mode with many key-frames\n\n";
    md << "`" << command << "`, started " << started << ", " << number(wall_seconds() - wall_start, 4)
       << " s wall; load average (1, 5, 15 min) " << load_start << " at the start, " << load_average()
       << " at the end; " << ::sysconf(_SC_NPROCESSORS_ONLN) << " cores.\n\n";
    md << "Cases: ";
    for(std::size_t i = 0; i < cases.size(); ++i)
      md << (i ? "; " : "") << "`" << cases[i].name << "`: " << cases[i].description << " (" << cases[i].keys.size()
         << " key-frames, " << num_faces(cases[i].keys.front()) << " faces)";
    md << ".\nEvaluation weights: time curve `time_weights(segment + s)`, s = 0.1, ..., 0.9, on every segment; "
          "convex hull: 50 weights uniform on the simplex (normalised exponential draws, seed 20260517) "
          "and the midpoints of 10 pairs of key-frames (all pairs when there are fewer).\n\n";
    for(const std::string& n : notes) md << "- " << n << "\n";
    if(!notes.empty()) md << "\n";
    if(!rows.empty()) write_summary_markdown(md, rows);
    if(!sweep_rows.empty()) write_sweeps_markdown(md, sweep_rows, sweep_models);
    for(const Large_row& L : large_rows) write_large_markdown(md, L);

    const std::string md_name = out_dir + "/reduced_many_keys.md";
    std::ofstream(md_name) << md.str();
    write_csv(rows, out_dir + "/reduced_many_keys.csv");
    write_summary_csv(rows, out_dir + "/reduced_many_keys_summary.csv");
    std::cout << md.str();
    std::cerr << "wrote " << md_name << ", " << out_dir << "/reduced_many_keys.csv and " << out_dir
              << "/reduced_many_keys_summary.csv\n";
    for(const Large_row& L : large_rows)
      if(!L.reduced_probe.ok || !L.full_probe.ok) {
        std::cerr << "error: a memory probe failed\n";
        return 1;
      }
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
