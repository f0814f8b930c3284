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
#include "baselines/Vertex_lerp.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_io_bridge.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>

#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Nonlinear_polish.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ISI_bench {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
/// Key-frames with one connectivity; the first is the reference mesh. They must outlive every
/// method object set up on them.
typedef std::vector<Mesh> Key_frames;

/// What an in-between reports besides the shape (zeros for methods without such figures).
struct Blend_info
{
  std::size_t clamped_faces = 0;           // faces whose blended lengths had to be clamped
  std::size_t frame_solver_iterations = 0; // ours with the conjugate-gradient frame solver
  bool used_direct_fallback = false;       // ours: the conjugate gradient did not converge
  // The nonlinear polish (ISI-polish, GN-key0).
  std::size_t polish_iterations = 0;
  double polish_initial_energy = 0., polish_final_energy = 0.;
  std::vector<double> polish_energy_after_iteration; // GN-key0 only
};

/// One method set up on one set of key-frames.
class Interpolation_method
{
public:
  virtual ~Interpolation_method() = default;
  /// The in-between of blend weights `weights` (one per key-frame, summing to one), written
  /// into the points of `out`, a copy of the reference mesh.
  virtual Blend_info blend(const std::vector<double>& weights, Mesh& out) = 0;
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

/// Options of our method with the direct frame solve (per in-between numerical refactorization
/// of the frame system, symbolic analysis reused), the paper's way; the default is the
/// gauge-preconditioned conjugate gradient.
inline CGAL::Isometric_shape_interpolation_options direct_frame_solve_options()
{
  CGAL::Isometric_shape_interpolation_options options;
  options.frame_solver = CGAL::Frame_solver::DIRECT;
  return options;
}

/// The paper-literal variant: in-plane angles blended, anchor placement, direct frame solve.
inline CGAL::Isometric_shape_interpolation_options paper_literal_options()
{
  CGAL::Isometric_shape_interpolation_options options = direct_frame_solve_options();
  options.in_plane_angle = CGAL::In_plane_angle_mode::BLENDED;
  options.placement = CGAL::Placement_mode::ANCHOR;
  return options;
}

/// Our method through its public interface. Set-up = construction + add_key_frame() of each key.
class Isometric_method : public Interpolation_method
{
public:
  Isometric_method(const Key_frames& keys, const CGAL::Isometric_shape_interpolation_options& options)
    : m_interpolation(keys.front(), options)
  {
    for(const Mesh& key : keys) m_interpolation.add_key_frame(key);
  }

  Blend_info blend(const std::vector<double>& weights, Mesh& out) override
  {
    const CGAL::Isometric_shape_interpolation_report report = m_interpolation.blend(weights, get(CGAL::vertex_point, out));
    Blend_info info;
    info.clamped_faces = report.number_of_clamped_faces;
    info.frame_solver_iterations = report.frame_solver_iterations;
    info.used_direct_fallback = report.used_direct_frame_solver_fallback;
    info.polish_iterations = report.polish_iterations;
    info.polish_initial_energy = report.polish_initial_energy;
    info.polish_final_energy = report.polish_final_energy;
    return info;
  }

private:
  CGAL::Isometric_shape_interpolation<Mesh> m_interpolation;
};

/// What the baselines need of the key-frames: index arrays and positions (read once, at set-up).
struct Key_frame_arrays
{
  CGAL::Isometric_interpolation::internal::Mesh_topology topology;
  std::vector<vertex_descriptor> vertex_order;
  std::vector<Positions> positions;

  explicit Key_frame_arrays(const Key_frames& keys)
  {
    namespace internal = CGAL::Isometric_interpolation::internal;
    internal::build_topology(keys.front(), topology, vertex_order);
    internal::find_components(topology, {});
    positions.resize(keys.size());
    for(std::size_t i = 0; i < keys.size(); ++i)
      internal::read_positions(vertices(keys[i]), get(CGAL::vertex_point, keys[i]), positions[i]);
  }

  void write(const Positions& P, Mesh& out) const
  {
    CGAL::Isometric_interpolation::internal::write_positions(P, vertex_order, get(CGAL::vertex_point, out));
  }
};

class Lerp_method : public Interpolation_method
{
public:
  explicit Lerp_method(const Key_frames& keys)
    : m_vertex_order(vertices(keys.front()).begin(), vertices(keys.front()).end()), m_lerp(read_keys(keys))
  {}

  Blend_info blend(const std::vector<double>& weights, Mesh& out) override
  {
    m_lerp.blend(weights, m_P);
    CGAL::Isometric_interpolation::internal::write_positions(m_P, m_vertex_order, get(CGAL::vertex_point, out));
    return Blend_info();
  }

private:
  static std::vector<Positions> read_keys(const Key_frames& keys)
  {
    std::vector<Positions> positions(keys.size());
    for(std::size_t i = 0; i < keys.size(); ++i)
      CGAL::Isometric_interpolation::internal::read_positions(vertices(keys[i]), get(CGAL::vertex_point, keys[i]),
                                                              positions[i]);
    return positions;
  }

  std::vector<vertex_descriptor> m_vertex_order;
  Vertex_lerp m_lerp;
  Positions m_P;
};

class Deformation_gradient_method : public Interpolation_method
{
public:
  explicit Deformation_gradient_method(const Key_frames& keys)
    : m_arrays(keys), m_dg(m_arrays.topology, m_arrays.positions)
  {}

  Blend_info blend(const std::vector<double>& weights, Mesh& out) override
  {
    m_dg.blend(weights, m_P);
    m_arrays.write(m_P, out);
    return Blend_info();
  }

  Deformation_gradient_interpolation& baseline() { return m_dg; }

private:
  Key_frame_arrays m_arrays; // before m_dg: it refers to the topology
  Deformation_gradient_interpolation m_dg;
  Positions m_P;
};

/// The nonlinear polish alone, started from key-frame 0 instead of our linear in-between: how
/// the nonlinear shape-space methods (Froehlich and Botsch 2011; Sassen et al. 2020) are usually
/// run. The same energy, weights (default mu), damping and solver as ISI-polish, towards the
/// same blended coordinates; set-up = ours plus the polish's pattern analysis.
class Polish_from_key_frame_method : public Interpolation_method
{
public:
  Polish_from_key_frame_method(const Key_frames& keys, unsigned int maximum_iterations, double tolerance)
    : maximum_iterations(maximum_iterations), tolerance(tolerance), m_interpolation(keys.front()), m_arrays(keys)
  {
    for(const Mesh& key : keys) m_interpolation.add_key_frame(key);
    m_clamping_length = CGAL::Isometric_interpolation::internal::clamping_length(m_interpolation.key_frame_coordinates(0).lengths);
    m_polish.set_up(m_arrays.topology);
  }

  Blend_info blend(const std::vector<double>& weights, Mesh& out) override
  {
    namespace internal = CGAL::Isometric_interpolation::internal;
    const CGAL::Isometry_invariant_coordinates x = m_interpolation.blended_coordinates(weights);
    Blend_info info;
    info.clamped_faces = internal::lay_out_triangles(m_arrays.topology, x.lengths, m_clamping_length, m_triangles);
    m_P = m_arrays.positions.front();
    const internal::Polish_statistics stats =
      m_polish.polish(x, m_triangles, CGAL::Isometric_shape_interpolation_options().bending_weight, maximum_iterations,
                      tolerance, m_P);
    m_arrays.write(m_P, out);
    info.polish_iterations = stats.iterations;
    info.polish_initial_energy = stats.initial_energy;
    info.polish_final_energy = stats.final_energy;
    info.polish_energy_after_iteration = stats.energy_after_iteration;
    return info;
  }

  /// The stopping rule of the next blend() calls.
  unsigned int maximum_iterations;
  double tolerance;

private:
  CGAL::Isometric_shape_interpolation<Mesh> m_interpolation; // for the blended coordinates
  Key_frame_arrays m_arrays;
  double m_clamping_length = 0.;
  CGAL::Isometric_interpolation::internal::Nonlinear_polish<CGAL::Isometric_shape_interpolation<Mesh>::Solver_traits> m_polish;
  std::vector<CGAL::Isometric_interpolation::internal::Local_triangle> m_triangles;
  Positions m_P;
};

/// The stopping rule of the GN-key0 rows: run towards convergence, as a nonlinear method would.
constexpr unsigned int GN_KEY0_ITERATIONS = 100;
constexpr double GN_KEY0_TOLERANCE = 1e-4;

/// The methods, in the order of the report columns.
inline std::vector<Method> interpolation_methods()
{
  std::vector<Method> methods;
  methods.push_back({"ISI", "our method, default options (conjugate-gradient frame solve)", IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Isometric_method>(k, CGAL::Isometric_shape_interpolation_options());
                     }});
  // The ratio of its in-between time to that of "ISI" is a target of issue 7.
  methods.push_back({"ISI-direct", "our method, default options but the direct frame solve (per in-between refactorization)",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Isometric_method>(k, direct_frame_solve_options());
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
  // Issue 6: the nonlinear polish started from "ISI" (default polish options), and the same
  // Gauss-Newton started from key-frame 0. The speed ladder runs them up to 10k faces: a sparse
  // factorization of the 3V x 3V Gauss-Newton matrix per iteration does not scale like ours.
  methods.push_back({"ISI-polish", "our method, default options plus the nonlinear polish (mu = 1e-3)",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       CGAL::Isometric_shape_interpolation_options options;
                       options.polish = true;
                       return std::make_unique<Isometric_method>(k, options);
                     },
                     10000});
  methods.push_back({"GN-key0",
                     "the same Levenberg-Marquardt polish started from key-frame 0, until the relative energy decrease "
                     "falls below 1e-4 or 100 iterations (how nonlinear shape-space methods are run)",
                     IN_QUALITY | IN_SPEED,
                     [](const Key_frames& k) -> std::unique_ptr<Interpolation_method> {
                       return std::make_unique<Polish_from_key_frame_method>(k, GN_KEY0_ITERATIONS, GN_KEY0_TOLERANCE);
                     },
                     10000});
  return methods;
}

} // namespace ISI_bench

#endif // ISI_BENCHMARK_METHODS_H
