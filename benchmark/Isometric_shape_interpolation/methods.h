// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_METHODS_H
#define ISI_BENCHMARK_METHODS_H

// The table of interpolation methods that the quality and speed benchmarks compare. Each row is
// a name and a set-up function; the set-up does the one-time work for a set of key-frames and
// returns an object whose blend() makes one in-between. To compare a new method, add a row to
// `interpolation_methods()`: both programs pick it up.

#include "baselines/Deformation_gradient_interpolation.h"
#include "baselines/Mesh_arrays.h"
#include "baselines/Vertex_lerp.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ISI_bench {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
/// Key-frames with one connectivity; the first is the reference mesh. They must outlive every
/// method object set up on them.
typedef std::vector<Mesh> Key_frames;

namespace ISI = CGAL::Isometric_interpolation;
/// What an in-between reports besides the shape: the library's own report (a default one, all
/// zeros, for the baselines).
using ISI::Report;
using ISI::Options;

/// One method set up on one set of key-frames.
class Interpolation_method
{
public:
  virtual ~Interpolation_method() = default;
  /// The in-between of blend weights `weights` (one per key-frame, summing to one), written
  /// into the points of `out`, a copy of the reference mesh.
  virtual Report blend(const std::vector<double>& weights, Mesh& out) = 0;
};

enum Method_use { IN_QUALITY = 1, IN_SPEED = 2 };

struct Method
{
  std::string name;        // short: a column of the tables, part of benchmark names
  std::string description; // one line for the reports
  int use;                 // a combination of Method_use
  std::function<std::unique_ptr<Interpolation_method>(const Key_frames&)> set_up;
  std::size_t speed_max_faces = std::numeric_limits<std::size_t>::max(); // larger rungs of the ladder skip it
};

/// Default options but the frame solver: `Frame_solver::CONJUGATE_GRADIENT` (the
/// gauge-preconditioned conjugate gradients), `Frame_solver::DIRECT` (per in-between numerical
/// refactorization of the frame system, symbolic analysis reused: the paper's way); the default
/// `Frame_solver::AUTOMATIC` picks one of the two per in-between.
inline Options frame_solver_options(ISI::Frame_solver solver)
{
  Options options;
  options.frame_solver = solver;
  return options;
}

inline Options direct_frame_solve_options() { return frame_solver_options(ISI::Frame_solver::DIRECT); }

/// The paper-literal variant: in-plane angles blended, anchor placement, direct frame solve.
inline Options paper_literal_options()
{
  Options options = direct_frame_solve_options();
  options.in_plane_angle = ISI::In_plane_angle::BLENDED;
  options.placement = ISI::Placement::ANCHOR;
  return options;
}

/// The nonlinear polish (manual section isi_polish) started from key-frame 0 instead of the
/// linear in-between, as nonlinear shape-space methods (Froehlich and Botsch 2011; Sassen et
/// al. 2020) are usually run, with the stopping rule `iterations`, `tolerance`.
inline Options key_frame_0_polish_options(unsigned int iterations, double tolerance)
{
  Options options;
  options.polish = true;
  options.polish_start = ISI::Polish_start::KEY_FRAME_0;
  options.polish_iterations = iterations;
  options.polish_tolerance = tolerance;
  return options;
}

/// Our method through its public interface. Set-up = construction + add_key_frame() of each key.
class Isometric_method : public Interpolation_method
{
public:
  Isometric_method(const Key_frames& keys, const Options& options)
    : m_interpolation(keys.front(), options)
  {
    for(const Mesh& key : keys) m_interpolation.add_key_frame(key);
  }

  Report blend(const std::vector<double>& weights, Mesh& out) override
  {
    return m_interpolation.blend(weights, get(CGAL::vertex_point, out));
  }

private:
  CGAL::Isometric_shape_interpolation<Mesh> m_interpolation;
};

/// Our method in its interactive mode: set-up = construction + add_key_frame() of each key +
/// precompute_reduced_model() of the time curve (which covers the weights of the benchmarks:
/// points of the piecewise-linear time curve); every in-between comes from the reduced model.
class Reduced_isometric_method : public Interpolation_method
{
public:
  explicit Reduced_isometric_method(const Key_frames& keys) : m_interpolation(keys.front())
  {
    for(const Mesh& key : keys) m_interpolation.add_key_frame(key);
    m_precomputation = m_interpolation.precompute_reduced_model();
  }

  Report blend(const std::vector<double>& weights, Mesh& out) override
  {
    return m_interpolation.blend(weights, get(CGAL::vertex_point, out));
  }

  const ISI::Reduced_model_report& precomputation() const { return m_precomputation; }

private:
  CGAL::Isometric_shape_interpolation<Mesh> m_interpolation;
  ISI::Reduced_model_report m_precomputation;
};

/// The key-frames' positions, read once at set-up, in the order of `vertices()`.
inline std::vector<Positions> key_frame_positions(const Key_frames& keys)
{
  std::vector<Positions> positions;
  for(const Mesh& key : keys) positions.push_back(read_positions(key, get(CGAL::vertex_point, key)));
  return positions;
}

class Lerp_method : public Interpolation_method
{
public:
  explicit Lerp_method(const Key_frames& keys) : m_lerp(key_frame_positions(keys)) {}

  Report blend(const std::vector<double>& weights, Mesh& out) override
  {
    m_lerp.blend(weights, m_P);
    write_positions(m_P, out, get(CGAL::vertex_point, out));
    return Report();
  }

private:
  Vertex_lerp m_lerp;
  Positions m_P;
};

class Deformation_gradient_method : public Interpolation_method
{
public:
  explicit Deformation_gradient_method(const Key_frames& keys)
    : m_arrays(read_mesh_arrays(keys.front())), m_dg(m_arrays, key_frame_positions(keys))
  {}

  Report blend(const std::vector<double>& weights, Mesh& out) override
  {
    m_dg.blend(weights, m_P);
    write_positions(m_P, out, get(CGAL::vertex_point, out));
    return Report();
  }

  Deformation_gradient_interpolation& baseline() { return m_dg; }

private:
  Mesh_arrays m_arrays; // before m_dg: it refers to it
  Deformation_gradient_interpolation m_dg;
  Positions m_P;
};

/// The stopping rule of the GN-key0 rows: run towards convergence, as a nonlinear method would.
constexpr unsigned int GN_KEY0_ITERATIONS = 100;
constexpr double GN_KEY0_TOLERANCE = 1e-4;

/// The methods, in the order of the report columns.
inline std::vector<Method> interpolation_methods()
{
  std::vector<Method> methods;
  methods.push_back({"ISI", "our method, default options (frame solver AUTOMATIC)", IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Isometric_method>(k, Options());
                     }});
  // The two frame solvers the default chooses from, forced (manual section isi_frame_solve);
  // both benchmarks also time the three in interleaved rounds (frame_solver_comparison.h).
  methods.push_back({"ISI-CG", "our method, default options but conjugate gradients forced for the frame solve",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Isometric_method>(
                         k, frame_solver_options(ISI::Frame_solver::CONJUGATE_GRADIENT));
                     }});
  methods.push_back({"ISI-direct", "our method, default options but the direct frame solve (per in-between refactorization)",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Isometric_method>(k, direct_frame_solve_options());
                     }});
  methods.push_back({"ISI-reduced",
                     "our method's interactive mode: the reduced model of the time curve (precomputed at set-up)",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Reduced_isometric_method>(k);
                     }});
  methods.push_back({"ISI-paper", "our method, paper-literal: blended phi, anchor placement, direct frame solve",
                     IN_QUALITY,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Isometric_method>(k, paper_literal_options());
                     }});
  methods.push_back({"DG", "deformation-gradient interpolation (polar decomposition, slerp R, lerp S, Poisson solve)",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Deformation_gradient_method>(k);
                     }});
  methods.push_back({"LERP", "linear interpolation of vertex positions", IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Lerp_method>(k);
                     }});
  // The nonlinear polish (manual section isi_polish) started from "ISI" (default polish
  // options), and the same Levenberg-Marquardt iterations started from key-frame 0. The speed
  // ladder runs them up to 10k faces: a sparse factorization of the 3V x 3V Gauss-Newton matrix
  // per iteration does not scale like ours.
  methods.push_back({"ISI-polish", "our method, default options plus the nonlinear polish (mu = 1e-3)",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       Options options;
                       options.polish = true;
                       return std::make_unique<Isometric_method>(k, options);
                     },
                     10000});
  methods.push_back({"GN-key0",
                     "the same Levenberg-Marquardt polish started from key-frame 0, until the relative energy decrease "
                     "falls below 1e-4 or 100 iterations (how nonlinear shape-space methods are run)",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Isometric_method>(
                         k, key_frame_0_polish_options(GN_KEY0_ITERATIONS, GN_KEY0_TOLERANCE));
                     },
                     10000});
  return methods;
}

} // namespace ISI_bench

#endif // ISI_BENCHMARK_METHODS_H
