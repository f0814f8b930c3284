// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_INTERPOLATOR_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_INTERPOLATOR_H

// The whole method on index arrays, independent of the mesh data structure: key-frame
// coordinates and poses, blending, reconstruction, polish and placement of every in-between,
// and its flip count against the coordinates it rebuilt; the reduced model of its in-betweens.
// The public class translates descriptors and property maps to and from these arrays.
//
// Its parts point to each other (the solvers to the topology and to the frame unknowns), so
// it is neither copied nor moved: the public class owns it through a pointer, which moves.

#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/Report.h>
#include <CGAL/Isometric_shape_interpolation/internal/Blending.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Nonlinear_polish.h>
#include <CGAL/Isometric_shape_interpolation/internal/Placement.h>
#include <CGAL/Isometric_shape_interpolation/internal/Quality_certificate.h>
#include <CGAL/Isometric_shape_interpolation/internal/Reconstruction.h>
#include <CGAL/Isometric_shape_interpolation/internal/Reduced_model.h>
#include <CGAL/Isometric_shape_interpolation/internal/Validation.h>
#include <CGAL/Isometric_shape_interpolation/internal/Vertex_weights.h>

#include <CGAL/assertions.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Isometric_interpolation {
namespace internal {

template <typename SolverTraits, typename ConcurrencyTag>
class Interpolator
{
public:
  /// Validates the options, finds the components and their anchors (`anchor_faces`: positions
  /// in the face order, one per component, or empty for the defaults) and does the set-up work
  /// that depends on connectivity only.
  Interpolator(Mesh_topology&& topology, const std::vector<std::size_t>& anchor_faces, const Options& options)
    : m_options(options), m_topology(std::move(topology))
  {
    check_options(options);
    find_components(m_topology, anchor_faces);
    m_reconstructor.set_up(m_topology, options);
    if(options.polish) m_polish.set_up(m_topology); // its pattern analysis is set-up work too
  }
  Interpolator(const Interpolator&) = delete;
  Interpolator& operator=(const Interpolator&) = delete;

  const Options& options() const { return m_options; }
  const Mesh_topology& topology() const { return m_topology; }
  std::size_t number_of_key_frames() const { return m_key_coordinates.size(); }
  const Coordinate_arrays& key_frame_coordinates(std::size_t i) const { return m_key_coordinates[i]; }
  /// The positions of the last reconstruction, one column per vertex.
  const Positions& positions() const { return m_positions; }

  static std::string key_frame_name(std::size_t i) { return "key-frame " + std::to_string(i); }

  /// Validates the key-frame P (finite, no face of zero area) and adds it.
  void add_key_frame(Positions&& P)
  {
    check_geometry(m_topology, P, key_frame_name(number_of_key_frames()));
    Coordinate_arrays x;
    compute_coordinates<ConcurrencyTag>(m_topology, P, x);
    Key_frame_pose pose;
    pose.positions = std::move(P);
    compute_pose(m_topology, pose);
    if(m_key_coordinates.empty()) {
      m_clamping_length = clamping_length(x.lengths);
      m_reference_areas = vertex_areas(m_topology, pose.positions);
    }
    m_key_coordinates.push_back(std::move(x));
    m_key_poses.push_back(std::move(pose));
    m_reduced.reset(); // it interpolates the in-betweens of the other key-frames
  }

  std::vector<double> time_weights(double t) const
  {
    check_time(t);
    if(m_key_coordinates.empty()) throw Invalid_input("no key-frame has been added");
    return internal::time_weights(t, m_key_coordinates.size(), m_options.time_curve);
  }

  /// The blended coordinates of `weights` and their local triangles; returns the number of
  /// faces whose lengths had to be clamped.
  std::size_t blend_coordinates(const std::vector<double>& weights, Coordinate_arrays& x,
                                std::vector<Local_triangle>& triangles) const
  {
    check_weights(weights, m_key_coordinates.size());
    return internal::blend_coordinates(m_topology, m_key_coordinates, [&](std::size_t) { return weights.data(); },
                                       m_options.in_plane_angle, m_clamping_length, x, triangles);
  }

  /// The blended coordinates of the painted weights `w` (validated rows, one per vertex): every
  /// edge blended with the mean of its endpoints' rows (manual section isi_painted).
  std::size_t painted_coordinates(const Vertex_weights& w, Coordinate_arrays& x, std::vector<Local_triangle>& triangles,
                                  Weight_rows& edge_w) const
  {
    CGAL_precondition(w.number_of_key_frames == m_key_coordinates.size() && w.size() == m_topology.number_of_vertices);
    edge_weights(m_topology, w, edge_w);
    return internal::blend_coordinates(m_topology, m_key_coordinates, [&](std::size_t k) { return edge_w.row(k); },
                                       m_options.in_plane_angle, m_clamping_length, x, triangles);
  }

  /// The in-between of `weights` into positions(): the reduced model's if there is one that
  /// covers them, else the full solve.
  Report blend(const std::vector<double>& weights)
  {
    check_weights(weights, m_key_coordinates.size());
    if(m_reduced) return reduced_or_full(m_reduced->cover_weights(weights), weights, "these weights");
    return full_blend(weights, std::string());
  }

  /// The in-between at time t into positions(), the reduced model's if there is one that
  /// covers t.
  Report interpolate(double t)
  {
    const std::vector<double> weights = time_weights(t);
    if(m_reduced) return reduced_or_full(m_reduced->cover_time(t, weights), weights, "this time");
    return full_blend(weights, std::string());
  }

  /// Builds the reduced model of the in-betweens of the key-frames added so far (manual section
  /// isi_reduced); blend() and interpolate() use it until the next key-frame or clear_reduced_model().
  Reduced_model_report precompute_reduced_model(const Reduced_model_options& options)
  {
    const std::size_t K = m_key_coordinates.size();
    if(K < 2) throw Invalid_input("the reduced model needs at least two key-frames, not " + std::to_string(K));
    if(!(options.tolerance > 0.) || !std::isfinite(options.tolerance)) {
      std::ostringstream out;
      out << "invalid reduced model options: tolerance must be positive and finite, not " << options.tolerance;
      throw Invalid_input(out.str());
    }
    const bool on_curve = options.domain == Reduced_domain::TIME_CURVE || K == 2;
    const std::size_t minimum = on_curve ? 3 * K - 2 : K; // the coarsest level of every piece
    Reduced_model_options budgeted = options;
    if(budgeted.max_samples == 0) budgeted.max_samples = (std::max)(std::size_t(27), 13 * (K - 1) + 1);
    if(budgeted.max_samples < minimum) {
      std::ostringstream out;
      out << "invalid reduced model options: max_samples must be at least " << minimum << " for " << K
          << " key-frames on the " << (on_curve ? "time curve" : "convex hull") << " (or 0 for the automatic budget), not "
          << options.max_samples;
      throw Invalid_input(out.str());
    }
    m_reduced.reset();
    std::unique_ptr<Reduced_model<ConcurrencyTag>> model(new Reduced_model<ConcurrencyTag>());
    const double diagonal = bounding_box_diagonal(m_key_poses.front().positions);
    // Unpolished: the polish is not part of the model.
    const auto full_in_between = [&](const std::vector<double>& w) -> const Positions& {
      full_blend(w, std::string(), Reconstruction_use::REDUCED_MODEL_SAMPLE);
      return m_positions;
    };
    // The convex hull of five or more key-frames is a reduced solve where the budget allows it
    // (for three or four, the interpolation reaches the tolerance at less cost) and the
    // in-betweens are placed onto the key-frames, as the reduced solve places them.
    const bool reduced_solve = !on_curve && K >= 5 && m_options.placement == Placement::KEY_FRAME_ALIGNMENT &&
                               budgeted.max_samples >= Reduced_model<ConcurrencyTag>::reduced_solve_cost(K);
    Reduced_model_report report = reduced_solve
      ? model->build_reduced_solve(K, budgeted, diagonal, reduced_solve_sources(full_in_between))
      : model->build(K, m_options.time_curve, budgeted, diagonal, full_in_between);
    m_reduced = std::move(model);
    report.sample_budget = budgeted.max_samples;
    return report;
  }

  bool has_reduced_model() const { return m_reduced != nullptr; }
  void clear_reduced_model() { m_reduced.reset(); }

  /// The in-between of the painted weights `w` into positions(), placed by the area-weighted
  /// mean weights of each component.
  Report blend_painted(const Vertex_weights& w)
  {
    Report report;
    report.number_of_clamped_faces = painted_coordinates(w, m_blended, m_triangles, m_edge_weights);
    painted_placement_weights(m_topology, w, m_reference_areas, m_placement);
    if(m_reduced) report.reduced_model_choice = "the full solve: the reduced model does not cover painted weights";
    reconstruct_positions(m_blended, m_placement, m_options.polish, report);
    return report;
  }

  /// The shape of the coordinates x into positions(), placed as key-frame 0 would be; without
  /// key-frames its anchor faces get the identity frame and its anchor vertices the origin.
  Report reconstruct(const Coordinate_arrays& x)
  {
    check_coordinates(x);
    std::vector<double> weights(m_key_coordinates.size(), 0.);
    if(!weights.empty()) weights[0] = 1.;
    uniform_placement_weights(m_topology, weights, m_placement);
    const double min_length = m_key_coordinates.empty() ? clamping_length(x.lengths) : m_clamping_length;
    Report report;
    report.number_of_clamped_faces = lay_out_triangles<ConcurrencyTag>(m_topology, x.lengths, min_length, m_triangles);
    reconstruct_positions(x, m_placement, m_options.polish, report);
    return report;
  }

private:
  /// What a reconstruction is for: an in-between, with its whole report, or a sample of the
  /// reduced model, of which only the positions are kept (its flip count, a pass over the faces,
  /// and its placement weights would be thrown away) and whose frame system is one of a batch
  /// (Reconstructor::Frame_solve_use).
  enum class Reconstruction_use { IN_BETWEEN, REDUCED_MODEL_SAMPLE };

  /// A full solve at `weights`, polished if the options ask for it and it is an in-between.
  Report full_blend(const std::vector<double>& weights, const std::string& note,
                    Reconstruction_use use = Reconstruction_use::IN_BETWEEN)
  {
    const bool polish = m_options.polish && use == Reconstruction_use::IN_BETWEEN;
    Report report;
    report.reduced_model_choice = note;
    report.number_of_clamped_faces = blend_coordinates(weights, m_blended, m_triangles);
    uniform_placement_weights(m_topology, weights, m_placement);
    reconstruct_positions(m_blended, m_placement, polish, report, use);
    return report;
  }

  /// The full solve's parts, in terms of blend weights, that the reduced solve is built from
  /// (canonically: the anchor frames the identity, the anchor vertices the origin).
  template <typename FullInBetween>
  Reduced_solve_sources reduced_solve_sources(const FullInBetween& full_in_between)
  {
    const Mesh_topology& topo = m_topology;
    Reduced_solve_sources sources;
    sources.topology = &topo;
    sources.frame_unknowns = &m_reconstructor.frame_unknowns();
    sources.key_frame_poses = &m_key_poses;
    sources.key_frame_coordinates = &m_key_coordinates;
    sources.in_plane_angle = m_options.in_plane_angle;
    sources.clamping_length = m_clamping_length;
    sources.key_frame_frames = [this](std::size_t i, std::vector<Matrix3>& F) {
      const Key_frame_pose& pose = m_key_poses[i];
      F.resize(m_topology.number_of_faces());
      for(std::size_t f = 0; f < F.size(); ++f) {
        const auto& fv = m_topology.face_vertices[f];
        F[f] = pose.anchor_frames[m_topology.face_component[f]].transpose() *
               triangle_frame(pose.positions.col(fv[0]), pose.positions.col(fv[1]), pose.positions.col(fv[2]));
      }
    };
    sources.frames = [this](const std::vector<double>& w, std::vector<Matrix3>& F) {
      blend_coordinates(w, m_blended, m_triangles);
      const std::size_t nc = m_topology.number_of_components;
      Report ignored;
      m_reconstructor.reconstruct(m_blended, m_triangles, std::vector<Matrix3>(nc, Matrix3::Identity()),
                                  std::vector<Vector3>(nc, Vector3::Zero()), m_positions, ignored,
                                  Reconstructor_type::Frame_solve_use::SNAPSHOT);
      F = m_reconstructor.frames();
    };
    sources.rotations = [this](const std::vector<double>& w, std::vector<Matrix3>& Q) {
      blend_coordinates(w, m_blended, m_triangles);
      relative_rotations<ConcurrencyTag>(m_topology, m_triangles, m_blended, Q);
    };
    sources.triangles = [this](const std::vector<double>& w, std::size_t first, std::size_t count,
                               std::vector<Local_triangle>& out) {
      lay_out_blended_triangles(m_topology, m_key_coordinates, w.data(), m_clamping_length, first, count, out);
    };
    sources.vertex_solve = [this](const std::vector<Vector3>& targets, Positions& P) {
      P.setZero(3, Eigen::Index(m_topology.number_of_vertices));
      m_reconstructor.vertex_system().solve_targets(
        targets, std::vector<Vector3>(m_topology.number_of_components, Vector3::Zero()), P);
    };
    sources.full_in_between = full_in_between;
    sources.release_full_solve_memory = [this] { m_reconstructor.release_direct_frame_solver(); };
    return sources;
  }

  /// Why the part of the reduced model at `coverage` is not certified, for the report (only
  /// formatted where the report says it: not on the certified in-betweens' path).
  std::string uncertified_reason(const Reduced_coverage& coverage, const char* what) const
  {
    std::ostringstream out;
    if(std::isnan(coverage.estimated_deviation)) out << "has no estimate of its deviation";
    else out << "has an estimated deviation of " << coverage.estimated_deviation;
    out << " where it covers " << what << ", above its tolerance " << m_reduced->tolerance()
        << (m_reduced->is_reduced_solve() ? " (the reduced solve's, measured at full in-betweens it was not built from)"
                                      : " (the sample budget ran out)");
    return out.str();
  }

  /// The reduced model's in-between where it covers `weights` within its tolerance (or
  /// beyond, if it was told to accept that), else the full solve, with the reason in the report.
  /// `what` names the weights in the reason ("these weights", "this time").
  Report reduced_or_full(const Reduced_coverage& coverage, const std::vector<double>& weights, const char* what)
  {
    if(!coverage.is_covered())
      return full_blend(weights, std::string("the full solve: the reduced model does not cover ") + what);
    if(!coverage.is_certified && !m_reduced->accepts_uncertified())
      return full_blend(weights, "the full solve: the reduced model " + uncertified_reason(coverage, what));
    if(coverage.full_solve_share > 0.) {
      m_reduced->evaluate(coverage, weights, m_hand_over);
      if(!m_hand_over.allFinite())
        throw Numerical_failure("the reduced model produced positions that are not finite");
      std::ostringstream note;
      note << "the full solve, blended with the reduced model's in-between (share " << 1. - coverage.full_solve_share
           << "): the weights are within " << Reduced_coverage::HAND_OVER_MARGIN
           << " outside the convex hull, where the model hands over to the full solve gradually";
      Report report = full_blend(weights, note.str());
      m_positions = coverage.full_solve_share * m_positions + (1. - coverage.full_solve_share) * m_hand_over;
      return report;
    }
    m_reduced->evaluate(coverage, weights, m_positions);
    Report report;
    report.used_reduced_model = true;
    report.reduced_model_is_certified = coverage.is_certified;
    report.reduced_model_estimated_deviation = coverage.estimated_deviation;
    report.reduced_model_choice =
      coverage.is_certified ? std::string("the reduced model")
                            : "the reduced model, uncertified (accepted by the options): it " +
                                uncertified_reason(coverage, what);
    for(std::size_t c = 0; c < m_topology.number_of_components; ++c) report.placement_weights.push_back(weights);
    if(!m_positions.allFinite())
      throw Numerical_failure("the reduced model produced positions that are not finite");
    return report;
  }

  void check_coordinates(const Coordinate_arrays& x) const
  {
    const std::size_t ne = m_topology.number_of_edges();
    for(std::size_t k = 0; k < ne; ++k)
      if(!std::isfinite(x.lengths[k]) ||
         (!m_topology.is_border_edge(k) && (!std::isfinite(x.dihedral_angles[k]) || !std::isfinite(x.in_plane_angles[k])))) {
        std::ostringstream out;
        out << "invalid coordinates: edge " << k << " has a non-finite coordinate";
        throw Invalid_input(out.str());
      }
  }

  /// Reconstruction, polish (if `polish`) and placement of x, laid out in m_triangles; `placement` (rows of
  /// no weight without key-frames) holds the weights of each component's placement. Counts the
  /// faces on a fold against x, except for a sample of the reduced model.
  void reconstruct_positions(const Coordinate_arrays& x, const Placement_weights& placement, bool polish, Report& report,
                             Reconstruction_use use = Reconstruction_use::IN_BETWEEN)
  {
    const Mesh_topology& topo = m_topology;
    const bool has_key_frames = !m_key_coordinates.empty();
    if(has_key_frames) {
      blend_anchors(topo, m_key_poses, placement, m_anchor_frames, m_anchor_positions);
    } else {
      m_anchor_frames.assign(topo.number_of_components, Matrix3::Identity());
      m_anchor_positions.assign(topo.number_of_components, Vector3::Zero());
    }
    const bool starts_from_key_frame =
      polish && m_options.polish_start == Polish_start::KEY_FRAME_0 && has_key_frames;
    if(starts_from_key_frame) m_positions = m_key_poses[0].positions;
    else
      m_reconstructor.reconstruct(x, m_triangles, m_anchor_frames, m_anchor_positions, m_positions, report,
                                  use == Reconstruction_use::REDUCED_MODEL_SAMPLE ? Reconstructor_type::Frame_solve_use::BATCH
                                                                                  : Reconstructor_type::Frame_solve_use::ONE_SOLVE);
    if(polish)
      m_polish.polish(x, m_triangles, m_options.bending_weight, m_options.polish_iterations, m_options.polish_tolerance,
                      m_positions, report);
    if(has_key_frames) {
      if(m_options.placement == Placement::KEY_FRAME_ALIGNMENT) align_to_key_frames(topo, m_key_poses, placement, m_positions);
      place_isolated_vertices(topo, m_key_poses, placement, m_positions);
    } else {
      for(std::size_t v : topo.isolated_vertices) m_positions.col(v).setZero();
    }
    // A solver traits may report success and still return values that are not finite.
    if(!m_positions.allFinite())
      throw Numerical_failure("the reconstruction produced positions that are not finite (the sparse solver "
                              "reported success on a system it did not solve)");
    if(use == Reconstruction_use::REDUCED_MODEL_SAMPLE) return;
    report.number_of_flipped_faces = count_flipped_faces<ConcurrencyTag>(topo, m_positions, x.dihedral_angles, m_flip_count);
    for(std::size_t c = 0; c < placement.components.size(); ++c)
      report.placement_weights.push_back(placement.components.row_vector(c));
  }

  const Options m_options;
  Mesh_topology m_topology;
  typedef Reconstructor<SolverTraits, ConcurrencyTag> Reconstructor_type;
  Reconstructor_type m_reconstructor;
  Nonlinear_polish<SolverTraits> m_polish; // set up only with options.polish
  std::vector<Coordinate_arrays> m_key_coordinates;
  std::vector<Key_frame_pose> m_key_poses;
  double m_clamping_length = 0.;
  std::vector<double> m_reference_areas; // of key-frame 0's vertices, for the painted placement
  // Per in-between work arrays.
  Coordinate_arrays m_blended;
  std::vector<Local_triangle> m_triangles;
  std::vector<Matrix3> m_anchor_frames;
  std::vector<Vector3> m_anchor_positions;
  Positions m_positions;
  Positions m_hand_over; // the reduced model's share of an in-between just outside the convex hull
  Weight_rows m_edge_weights;   // of a painted blend
  Placement_weights m_placement;
  Flip_count_arrays m_flip_count;
  std::unique_ptr<Reduced_model<ConcurrencyTag>> m_reduced; // of the current key-frames, if precomputed
};

} // namespace internal
} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_INTERNAL_INTERPOLATOR_H
