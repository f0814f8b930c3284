// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_H

/// \file Isometric_shape_interpolation.h
/// The public facade of the package: the class `CGAL::Isometric_shape_interpolation` and the
/// one-call function `CGAL::interpolate_isometrically()`.

#include <CGAL/Isometric_shape_interpolation/Isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/compute_isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Blending.h>
#include <CGAL/Isometric_shape_interpolation/internal/Coordinates.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_io_bridge.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Placement.h>
#include <CGAL/Isometric_shape_interpolation/internal/Reconstruction.h>
#include <CGAL/Isometric_shape_interpolation/internal/Validation.h>

#include <CGAL/Default.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/tags.h>
#include <CGAL/boost/graph/properties.h>
#include <Eigen/SparseCholesky>
#include <boost/graph/graph_traits.hpp>

#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {

/// \ingroup PkgIsometricShapeInterpolationRef
/// What a reconstruction reports besides the shape.
struct Isometric_shape_interpolation_report
{
  /// Number of faces whose blended edge lengths violated the triangle inequality or were not
  /// positive (it happens under extrapolation); they were clamped, never turned into NaN.
  std::size_t number_of_clamped_faces = 0;
  /// Conjugate-gradient iterations of the frame solves (0 with `Frame_solver::DIRECT`).
  std::size_t frame_solver_iterations = 0;
  /// Whether the conjugate gradients did not converge and the direct frame solve was used.
  bool used_direct_frame_solver_fallback = false;
  /// Iterations of the nonlinear polish (0 when it is off).
  std::size_t polish_iterations = 0;
  /// Sparse factorizations the polish needed (one per iteration, more when a step was rejected).
  std::size_t polish_factorizations = 0;
  /// Polish energy of the linear in-between, before the polish (0 when it is off).
  double polish_initial_energy = 0.;
  /// Polish energy after the polish (0 when it is off).
  double polish_final_energy = 0.;
};

/// \ingroup PkgIsometricShapeInterpolationRef
///
/// Isometric shape interpolation (Baek, Lim and Lee 2015) of key-frames that share the
/// connectivity of a triangle mesh: every edge gets isometry-invariant intrinsic coordinates
/// (length, dihedral angle, in-plane angle), these are blended linearly, and the shape is
/// rebuilt by two sparse linear least-squares solves, first the face frames, then the vertices.
///
/// The constructor reads the connectivity, validates it, finds the connected components and
/// their anchors and factors the vertex system once; key-frames are then added in sequence
/// (key-frame 0 is the reference against which angles are unwrapped), and every in-between
/// costs a few conjugate-gradient iterations on the frame system (with `Frame_solver::DIRECT`,
/// one numerical factorization of it) and a few back-substitutions.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph` and `VertexListGraph`
///         whose faces are triangles, e.g. `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`
/// \tparam VertexPointMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and a point as value,
///         through which `add_key_frame(Vertex_point_map)` reads key-frames.
///         Default: `boost::property_map<TriangleMesh, CGAL::vertex_point_t>::%const_type`.
/// \tparam SolverTraits a model of `IsometricInterpolationSolverTraits` (CGAL's
///         `SparseLinearAlgebraWithFactorTraits_d`).
///         Default: `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::%EigenType> >`;
///         for it and for every `CGAL::Eigen_solver_traits` of a direct Eigen solver, the symbolic
///         analysis of the frame system is done once and reused by every in-between.
/// \tparam GeomTraits a model of `Kernel` giving `Point_3`. Default: the kernel of the points of `VertexPointMap`.
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`, which runs
///         the per-face and per-edge work on TBB (link `CGAL::TBB_support`); both give identical results.
///
/// The mesh given to the constructor must outlive the object, and its connectivity must not change.
template <typename TriangleMesh,
          typename VertexPointMap = Default,
          typename SolverTraits = Default,
          typename GeomTraits = Default,
          typename ConcurrencyTag = CGAL::Sequential_tag>
class Isometric_shape_interpolation
{
public:
  /// \name Types
  /// @{

  /// The mesh type `TriangleMesh`.
  typedef TriangleMesh Triangle_mesh;
#ifdef DOXYGEN_RUNNING
  /// `VertexPointMap`, or `boost::property_map<TriangleMesh, CGAL::vertex_point_t>::%const_type`
  /// if it is `CGAL::Default`.
  typedef unspecified_type Vertex_point_map;
  /// `GeomTraits`, or the kernel of the points of `Vertex_point_map` if it is `CGAL::Default`.
  typedef unspecified_type Geom_traits;
  /// `SolverTraits`, or
  /// `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::%EigenType> >`
  /// if it is `CGAL::Default`.
  typedef unspecified_type Solver_traits;
#else
  typedef typename Default::Get<VertexPointMap,
            typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type Vertex_point_map;
  typedef typename Default::Get<GeomTraits,
            typename Kernel_traits<typename boost::property_traits<Vertex_point_map>::value_type>::Kernel>::type Geom_traits;
  typedef typename Default::Get<SolverTraits,
            CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>>::type Solver_traits;
#endif
  /// The point type of `Geom_traits`.
  typedef typename Geom_traits::Point_3 Point_3;
  /// `ConcurrencyTag`: `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
  typedef ConcurrencyTag Concurrency_tag;
  /// The options, given to the constructor.
  typedef Isometric_shape_interpolation_options Options;
  /// What every reconstruction returns besides the shape.
  typedef Isometric_shape_interpolation_report Report;
  /// The vertex descriptor of `TriangleMesh`.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// @}

  /// \name Creation
  /// @{

  /// Reads and validates the connectivity of `tm`, finds its connected components and their
  /// anchors, and factors the vertex system. The positions of `tm` are not a key-frame: add
  /// them with `add_key_frame(tm)` if they are one.
  /// \throws Isometric_shape_interpolation_error if `tm` has no face, a face that is not a
  ///         triangle, a non-manifold vertex, or `options` are invalid (e.g. anchor faces).
  explicit Isometric_shape_interpolation(const TriangleMesh& tm, const Options& options = Options())
    : m_tm(&tm), m_options(options), m_topology(new Topology())
  {
    Isometric_interpolation::internal::check_options(options);
    Isometric_interpolation::internal::build_topology(tm, *m_topology, m_vertex_order);
    Isometric_interpolation::internal::find_components(*m_topology, options.anchor_faces);
    m_reconstructor.set_up(*m_topology, options);
  }
  /// @}

  /// \name Key-frames
  /// @{

  /// Adds a key-frame given as a mesh with the connectivity of the reference mesh (same
  /// vertices and faces in the same order); its points are read through its own vertex point map.
  /// \throws Isometric_shape_interpolation_error naming the key-frame and the first differing
  ///         face, or the first non-finite vertex, or the first face of zero area.
  void add_key_frame(const TriangleMesh& key_frame)
  {
    std::vector<vertex_descriptor> key_vertices;
    if(&key_frame != m_tm) {
      Isometric_interpolation::internal::check_same_connectivity(key_frame, *m_topology, key_frame_name(number_of_key_frames()));
      key_vertices.assign(vertices(key_frame).begin(), vertices(key_frame).end());
    }
    Isometric_interpolation::internal::Positions P;
    Isometric_interpolation::internal::read_positions(&key_frame != m_tm ? key_vertices : m_vertex_order,
                             get_const_property_map(CGAL::vertex_point, key_frame), P);
    add_key_frame_positions(std::move(P));
  }

  /// Adds a key-frame given as points of the vertices of the reference mesh.
  /// \throws Isometric_shape_interpolation_error naming the first non-finite vertex or the
  ///         first face of zero area.
  void add_key_frame(Vertex_point_map vpm)
  {
    Isometric_interpolation::internal::Positions P;
    Isometric_interpolation::internal::read_positions(m_vertex_order, vpm, P);
    add_key_frame_positions(std::move(P));
  }

  /// The number of key-frames added so far.
  std::size_t number_of_key_frames() const { return m_key_coordinates.size(); }

  /// The coordinates of key-frame `i`, indexed like `edges(tm)`.
  const Isometry_invariant_coordinates& key_frame_coordinates(std::size_t i) const
  {
    CGAL_precondition(i < number_of_key_frames());
    return m_key_coordinates[i];
  }
  /// @}

  /// \name In-betweens
  /// @{

  /// The blend weights of the key-frames at time `t` along the sequence, on the time curve
  /// of the options: key-frame `i` is reproduced at `t = i`; outside `[0, K-1]` the end
  /// segment extrapolates. The weights sum to one.
  std::vector<double> time_weights(double t) const
  {
    Isometric_interpolation::internal::check_time(t);
    if(m_key_coordinates.empty()) throw Isometric_shape_interpolation_error("no key-frame has been added");
    return Isometric_interpolation::internal::time_weights(t, m_key_coordinates.size(), m_options.time_curve);
  }

  /// The in-between at time `t` (see `time_weights()`), written through `output_vpm`, a
  /// `WritablePropertyMap` on the vertices of the reference mesh.
  /// \throws Isometric_shape_interpolation_error if `t` is not finite or there is no key-frame.
  template <typename OutputVertexPointMap>
  Report interpolate(double t, OutputVertexPointMap output_vpm)
  {
    return blend(time_weights(t), output_vpm);
  }

  /// The in-between at time `t` written into the points of `output`, a mesh with the
  /// connectivity of the reference mesh (for example a copy of it).
  Report interpolate(double t, TriangleMesh& output)
  {
    return blend(time_weights(t), output);
  }

  /// The blend of the key-frames with `weights` (one per key-frame, summing to one; negative
  /// weights extrapolate), written through `output_vpm`, a `WritablePropertyMap` on the
  /// vertices of the reference mesh.
  /// \throws Isometric_shape_interpolation_error on an empty, non-finite or wrongly sized weight
  ///         vector or weights that do not sum to one.
  template <typename OutputVertexPointMap>
  Report blend(const std::vector<double>& weights, OutputVertexPointMap output_vpm)
  {
    const Report report = blend_positions(weights);
    Isometric_interpolation::internal::write_positions(m_positions, m_vertex_order, output_vpm);
    return report;
  }

  /// The blend of the key-frames with `weights` written into the points of `output`, a mesh
  /// with the connectivity of the reference mesh.
  Report blend(const std::vector<double>& weights, TriangleMesh& output)
  {
    Isometric_interpolation::internal::check_same_connectivity(output, *m_topology, "the output mesh");
    const Report report = blend_positions(weights);
    Isometric_interpolation::internal::write_positions(m_positions, vertices(output), get(CGAL::vertex_point, output));
    return report;
  }

  /// The blended coordinates of the key-frames with `weights`, as `blend()` reconstructs them.
  Isometry_invariant_coordinates blended_coordinates(const std::vector<double>& weights) const
  {
    Isometric_interpolation::internal::check_weights(weights, m_key_coordinates.size());
    Isometry_invariant_coordinates x;
    std::vector<Isometric_interpolation::internal::Local_triangle> triangles;
    Isometric_interpolation::internal::blend_coordinates(*m_topology, m_key_coordinates, weights, m_options.in_plane_angle,
                                m_min_length, x, triangles);
    return x;
  }

  /// Rebuilds a shape from coordinates `x` (for example from `blended_coordinates()` or
  /// `compute_isometry_invariant_coordinates()`), written through `output_vpm`. It is placed
  /// as key-frame 0 would be; without key-frames its anchor face gets the identity frame and
  /// its anchor vertex the origin.
  /// \throws Isometric_shape_interpolation_error if `x` does not have one finite entry per edge.
  template <typename OutputVertexPointMap>
  Report reconstruct(const Isometry_invariant_coordinates& x, OutputVertexPointMap output_vpm)
  {
    check_coordinates(x);
    std::vector<double> weights(m_key_coordinates.size(), 0.);
    if(!weights.empty()) weights[0] = 1.;
    const double min_length =
      m_key_coordinates.empty() ? Isometric_interpolation::internal::clamping_length(x.lengths) : m_min_length;
    const Report report = reconstruct_positions(x, weights, min_length);
    Isometric_interpolation::internal::write_positions(m_positions, m_vertex_order, output_vpm);
    return report;
  }
  /// @}

  /// \name Access
  /// @{

  /// The options given to the constructor.
  const Options& options() const { return m_options; }
  /// The number of connected components of the mesh (each gets its own anchor and placement).
  std::size_t number_of_connected_components() const { return m_topology->number_of_components; }
  /// The anchor face of each component, as positions in `faces(tm)`.
  const std::vector<std::size_t>& anchor_faces() const { return m_topology->component_anchor_face; }
  /// @}

private:
  typedef Isometric_interpolation::internal::Mesh_topology Topology;

  static std::string key_frame_name(std::size_t i) { return "key-frame " + std::to_string(i); }

  void add_key_frame_positions(Isometric_interpolation::internal::Positions&& P)
  {
    const std::string name = key_frame_name(number_of_key_frames());
    Isometric_interpolation::internal::check_geometry(*m_topology, P, name);
    Isometry_invariant_coordinates x;
    Isometric_interpolation::internal::compute_coordinates<ConcurrencyTag>(*m_topology, P, x);
    Isometric_interpolation::internal::Key_frame_pose pose;
    pose.positions = std::move(P);
    Isometric_interpolation::internal::compute_pose(*m_topology, pose);
    if(m_key_coordinates.empty()) m_min_length = Isometric_interpolation::internal::clamping_length(x.lengths);
    m_key_coordinates.push_back(std::move(x));
    m_key_poses.push_back(std::move(pose));
  }

  void check_coordinates(const Isometry_invariant_coordinates& x) const
  {
    const std::size_t ne = m_topology->number_of_edges();
    if(x.lengths.size() != ne || x.dihedral_angles.size() != ne || x.in_plane_angles.size() != ne) {
      std::ostringstream out;
      out << "invalid coordinates: they have " << x.lengths.size() << " entries, the mesh has " << ne << " edges";
      throw Isometric_shape_interpolation_error(out.str());
    }
    for(std::size_t k = 0; k < ne; ++k)
      if(!std::isfinite(x.lengths[k]) || !std::isfinite(x.dihedral_angles[k]) || !std::isfinite(x.in_plane_angles[k])) {
        std::ostringstream out;
        out << "invalid coordinates: edge " << k << " has a non-finite coordinate";
        throw Isometric_shape_interpolation_error(out.str());
      }
  }

  Report blend_positions(const std::vector<double>& weights)
  {
    Isometric_interpolation::internal::check_weights(weights, m_key_coordinates.size());
    Isometric_interpolation::internal::blend_coordinates(*m_topology, m_key_coordinates, weights, m_options.in_plane_angle,
                                m_min_length, m_blended, m_triangles);
    return reconstruct_positions(m_blended, weights, m_min_length);
  }

  /// Reconstruction and placement; `weights` (possibly empty: no key-frame) drive the placement.
  Report reconstruct_positions(const Isometry_invariant_coordinates& x, const std::vector<double>& weights,
                               double min_length)
  {
    const Topology& topo = *m_topology;
    if(m_key_coordinates.empty()) {
      m_anchor_frames.assign(topo.number_of_components, Isometric_interpolation::internal::Matrix3::Identity());
      m_anchor_positions.assign(topo.number_of_components, Isometric_interpolation::internal::Vector3::Zero());
    } else {
      Isometric_interpolation::internal::blend_anchors(topo, m_key_poses, weights, m_anchor_frames, m_anchor_positions);
    }
    const auto stats = m_reconstructor.reconstruct(x, min_length, m_anchor_frames, m_anchor_positions, m_positions);
    Report report;
    report.number_of_clamped_faces = stats.clamped_faces;
    report.frame_solver_iterations = stats.frame_solver_iterations;
    report.used_direct_frame_solver_fallback = stats.used_direct_fallback;
    report.polish_iterations = stats.polish.iterations;
    report.polish_factorizations = stats.polish.factorizations;
    report.polish_initial_energy = stats.polish.initial_energy;
    report.polish_final_energy = stats.polish.final_energy;
    if(!m_key_coordinates.empty()) {
      if(m_options.placement == Placement_mode::KEY_FRAME_ALIGNMENT)
        Isometric_interpolation::internal::align_to_key_frames(topo, m_key_poses, weights, m_positions);
      Isometric_interpolation::internal::place_isolated_vertices(topo, m_key_poses, weights, m_positions);
    } else {
      for(std::size_t v : topo.isolated_vertices) m_positions.col(v).setZero();
    }
    CGAL_postcondition(m_positions.allFinite());
    return report;
  }

  const TriangleMesh* m_tm;
  Options m_options;
  std::unique_ptr<Topology> m_topology; // on the heap: the reconstructor points to it, moves keep it
  std::vector<vertex_descriptor> m_vertex_order;
  std::vector<Isometry_invariant_coordinates> m_key_coordinates;
  std::vector<Isometric_interpolation::internal::Key_frame_pose> m_key_poses;
  double m_min_length = 0.;
  Isometric_interpolation::internal::Reconstructor<Solver_traits, ConcurrencyTag> m_reconstructor;
  // Per in-between work arrays.
  Isometry_invariant_coordinates m_blended;
  std::vector<Isometric_interpolation::internal::Local_triangle> m_triangles;
  std::vector<Isometric_interpolation::internal::Matrix3> m_anchor_frames;
  std::vector<Isometric_interpolation::internal::Vector3> m_anchor_positions;
  Isometric_interpolation::internal::Positions m_positions;
};

/// \ingroup PkgIsometricShapeInterpolationRef
///
/// The in-between of two key-frames in one call: `output` becomes a copy of `source` whose
/// points are the isometric interpolation of `source` (at `t = 0`) and `target` (at `t = 1`);
/// `t` outside `[0, 1]` extrapolates.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph` and `VertexListGraph`
///         that is copy-assignable and has an internal vertex point map
///
/// \throws Isometric_shape_interpolation_error on bad input (see `Isometric_shape_interpolation`)
template <typename TriangleMesh>
Isometric_shape_interpolation_report
interpolate_isometrically(const TriangleMesh& source, const TriangleMesh& target, double t, TriangleMesh& output,
                          const Isometric_shape_interpolation_options& options = Isometric_shape_interpolation_options())
{
  Isometric_shape_interpolation<TriangleMesh> interpolation(source, options);
  interpolation.add_key_frame(source);
  interpolation.add_key_frame(target);
  TriangleMesh result(source);
  const Isometric_shape_interpolation_report report = interpolation.interpolate(t, result);
  output = std::move(result); // only now: on an exception `output` stays untouched
  return report;
}

} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_H
