// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_H

/// \file Isometric_shape_interpolation.h
/// The public facade of the package: the class `CGAL::Isometric_shape_interpolation` and the
/// one-call function `CGAL::Isometric_interpolation::interpolate_isometrically()`; it includes
/// every other public header but `Cholmod_solver_traits.h`.

#include <CGAL/Isometric_shape_interpolation/Edge_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/Errors.h>
#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/Reduced_model.h>
#include <CGAL/Isometric_shape_interpolation/Report.h>
#include <CGAL/Isometric_shape_interpolation/compute_isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/count_self_intersecting_face_pairs.h>
#include <CGAL/Isometric_shape_interpolation/measure_distortion.h>
#include <CGAL/Isometric_shape_interpolation/internal/Interpolator.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_io_bridge.h>
#include <CGAL/Isometric_shape_interpolation/internal/Mesh_topology.h>
#include <CGAL/Isometric_shape_interpolation/internal/Position_point_map.h>
#include <CGAL/Isometric_shape_interpolation/internal/Validation.h>

#include <CGAL/Default.h>
#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/tags.h>
#include <Eigen/SparseCholesky>
#include <boost/container_hash/hash.hpp>
#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {

/// \ingroup PkgIsometricShapeInterpolationClasses
///
/// Isometric shape interpolation (Baek, Lim and Lee 2015) of key-frames that share the
/// connectivity of a triangle mesh: every edge gets isometry-invariant intrinsic coordinates
/// (length, dihedral angle, in-plane angle), these are blended linearly, and the shape is
/// rebuilt by two sparse linear least-squares solves, first the face frames, then the vertices
/// (manual section \ref isi_method).
///
/// The constructor reads the connectivity, validates it, finds the connected components and
/// their anchors and factors the constant matrices once; key-frames are then added in sequence
/// (key-frame 0 is the reference against which angles are unwrapped), and every in-between
/// costs a few conjugate-gradient iterations on the frame system (with
/// `Isometric_interpolation::Frame_solver::DIRECT`, one numerical factorization of it) and a
/// few back-substitutions.
///
/// The object can be moved (returned from a function, stored in a container) but not copied: it
/// holds sparse factorizations. Build a second object on the same mesh to have two. An object
/// that was moved from may only be assigned to or destroyed (\pre of every other member function).
///
/// Errors (manual section \ref isi_errors): what the caller passes is checked and refused with
/// `Isometric_interpolation::Invalid_input`, which leaves the object as it was; a sparse
/// factorization or solve that fails on valid input throws `Isometric_interpolation::Numerical_failure`,
/// after which the object stays usable. Both derive from `Isometric_interpolation::Error`. The
/// functions below name the checks they make.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph`, `EdgeListGraph` and
///         `VertexListGraph` whose faces are triangles, e.g. `CGAL::Surface_mesh` or `CGAL::Polyhedron_3`
/// \tparam VertexPointMap a model of `ReadablePropertyMap` with
///         `boost::graph_traits<TriangleMesh>::%vertex_descriptor` as key and a point as value,
///         through which `add_key_frame(Vertex_point_map)` reads key-frames.
///         Default: `boost::property_map<TriangleMesh, CGAL::vertex_point_t>::%const_type`.
/// \tparam SolverTraits a model of `SparseLinearAlgebraWithFactorTraits_d`, the sparse solver
///         of every factorization.
///         Default: `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::%EigenType> >`.
///         Advanced: for every `CGAL::Eigen_solver_traits` of a direct Eigen solver the package
///         works on the Eigen solver itself, does the symbolic analysis of each matrix once and
///         reuses it for every numerical refactorization; for the default it also solves
///         several right-hand sides in one pass over the factor (manual section \ref isi_solver).
///         The one exception to "every factorization": with the default traits and the CMake
///         target `Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD` linked
///         (which defines `CGAL_ISI_HAS_CHOLMOD`), the nonlinear polish (`Options::polish`)
///         factors its systems with CHOLMOD's supernodal Cholesky wherever CHOLMOD's symbolic
///         analysis predicts at least 2e7 multiply-adds per factorization (from about a thousand
///         faces on), three to four times faster at 10k faces; traits other than the default
///         are used as given everywhere. `Report::polish_solver_choice` says which ran.
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`, which runs
///         the per-face and per-edge work on TBB (link `CGAL::TBB_support`); both give identical results.
///
/// Points are read as `double` through `CGAL::to_double()` of their `x()`, `y()` and `z()`, and
/// written by the constructor of the point type from three `double`s; the computation is in `double`.
///
/// The mesh given to the constructor must outlive the object, and its connectivity must not change.
template <typename TriangleMesh,
          typename VertexPointMap = Default,
          typename SolverTraits = Default,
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
  /// `SolverTraits`, or
  /// `CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::%EigenType> >`
  /// if it is `CGAL::Default`.
  typedef unspecified_type Solver_traits;
#else
  typedef typename Default::Get<VertexPointMap,
            typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::const_type>::type Vertex_point_map;
  typedef typename Default::Get<SolverTraits,
            CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>>::type Solver_traits;
#endif
  /// `ConcurrencyTag`: `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
  typedef ConcurrencyTag Concurrency_tag;
  /// The package's settings, given to the constructor.
  typedef Isometric_interpolation::Options Options;
  /// What every reconstruction returns besides the shape.
  typedef Isometric_interpolation::Report Report;
  /// The value type of the edge property maps of coordinates.
  typedef Isometric_interpolation::Edge_coordinates Edge_coordinates;
  /// The vertex descriptor of `TriangleMesh`.
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  /// The edge descriptor of `TriangleMesh`.
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  /// The face descriptor of `TriangleMesh`.
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  /// @}

  /// \name Creation
  /// @{

  /// Reads and validates the connectivity of `tm`, finds its connected components and their
  /// anchors (in each component its first face in `faces(tm)`), and does the set-up work. The
  /// positions of `tm` are not a key-frame: add them with `add_key_frame(tm)` if they are one.
  ///
  /// \tparam NamedParameters a sequence of \ref isi_named_parameters "Named Parameters"
  /// \param tm the reference mesh: the connectivity of every key-frame
  /// \param options the package's settings
  /// \param np an optional sequence of \ref isi_named_parameters "Named Parameters" among the ones listed below
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{a property map associating to each vertex of `tm` a unique index between `0` and `num_vertices(tm) - 1`}
  ///     \cgalParamType{a class model of `ReadablePropertyMap` with `vertex_descriptor` as key type and `std::size_t` as value type}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{face_index_map}
  ///     \cgalParamDescription{a property map associating to each face of `tm` a unique index between `0` and `num_faces(tm) - 1`}
  ///     \cgalParamType{a class model of `ReadablePropertyMap` with `face_descriptor` as key type and `std::size_t` as value type}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Isometric_interpolation::Numerical_failure if a factorization of the set-up fails
  /// \throws Isometric_interpolation::Invalid_input if `tm` has no face, a face that is not a
  ///         triangle, a non-manifold vertex, or `options` are invalid
  template <typename NamedParameters = parameters::Default_named_parameters>
  explicit Isometric_shape_interpolation(const TriangleMesh& tm, const Options& options = Options(),
                                         const NamedParameters& np = parameters::default_values())
    : m_tm(&tm)
  {
    set_up(tm, std::vector<face_descriptor>(), options, np);
  }

  /// The same with the anchor faces chosen: `anchor_faces` holds exactly one face of each
  /// connected component. The anchor vertex of a component is the source of
  /// `halfedge(f, tm)` of its anchor face `f`. The anchors fix the gauge of the two solves; with
  /// the default placement they do not change the result for key-frames that are isometric.
  ///
  /// \tparam FaceRange a model of `ConstRange` with `face_descriptor` as value type
  /// \throws Isometric_interpolation::Invalid_input also if `anchor_faces` does not hold one face
  ///         of each component, or holds a face that is not a face of `tm`
  template <typename FaceRange, typename NamedParameters = parameters::Default_named_parameters>
  Isometric_shape_interpolation(const TriangleMesh& tm, const FaceRange& anchor_faces, const Options& options,
                                const NamedParameters& np = parameters::default_values())
    : m_tm(&tm)
  {
    set_up(tm, std::vector<face_descriptor>(anchor_faces.begin(), anchor_faces.end()), options, np);
  }

#ifndef DOXYGEN_RUNNING
  Isometric_shape_interpolation(Isometric_shape_interpolation&&) = default;
  Isometric_shape_interpolation& operator=(Isometric_shape_interpolation&&) = default;
  Isometric_shape_interpolation(const Isometric_shape_interpolation&) = delete;
  Isometric_shape_interpolation& operator=(const Isometric_shape_interpolation&) = delete;
#endif
  /// @}

  /// \name Key-frames
  /// @{

  /// Adds a key-frame given as a mesh with the connectivity of the reference mesh (same
  /// vertices and faces in the same order); its points are read through the vertex point map
  /// of `np`.
  ///
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{a property map associating points to the vertices of `key_frame`}
  ///     \cgalParamType{a class model of `ReadablePropertyMap` with `vertex_descriptor` as key type and a point as value type}
  ///     \cgalParamDefault{`boost::get(CGAL::vertex_point, key_frame)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{vertex_index_map}
  ///     \cgalParamDescription{a property map associating to each vertex of `key_frame` a unique index between `0` and `num_vertices(key_frame) - 1`}
  ///     \cgalParamType{a class model of `ReadablePropertyMap` with `vertex_descriptor` as key type and `std::size_t` as value type}
  ///     \cgalParamDefault{an automatically indexed internal map}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  ///
  /// \throws Isometric_interpolation::Invalid_input naming the key-frame and the first
  ///         differing face, or the first non-finite vertex, or the first face of zero area.
  template <typename NamedParameters = parameters::Default_named_parameters>
  void add_key_frame(const TriangleMesh& key_frame, const NamedParameters& np = parameters::default_values())
  {
    Isometric_interpolation::internal::Positions P;
    read_shape(key_frame, np, Engine::key_frame_name(number_of_key_frames()), P);
    engine().add_key_frame(std::move(P));
  }

  /// Adds a key-frame given as points of the vertices of the reference mesh.
  /// \throws Isometric_interpolation::Invalid_input naming the first non-finite vertex or the
  ///         first face of zero area.
  void add_key_frame(Vertex_point_map vpm)
  {
    Isometric_interpolation::internal::Positions P;
    Isometric_interpolation::internal::read_positions(m_descriptors.vertices, vpm, P);
    engine().add_key_frame(std::move(P));
  }

  /// The number of key-frames added so far.
  std::size_t number_of_key_frames() const { return engine().number_of_key_frames(); }

  /// Writes the coordinates of key-frame `i` through `ecm`, a model of `WritablePropertyMap`
  /// with `edge_descriptor` as key and `Edge_coordinates` as value type, for every edge of the
  /// reference mesh.
  /// \pre `i < number_of_key_frames()`
  template <typename EdgeCoordinateMap>
  void key_frame_coordinates(std::size_t i, EdgeCoordinateMap ecm) const
  {
    CGAL_precondition(i < number_of_key_frames());
    Isometric_interpolation::internal::write_coordinates(engine().key_frame_coordinates(i), m_descriptors.edges, ecm);
  }
  /// @}

  /// \name In-betweens
  /// @{

  /// The blend weights of the key-frames at time `t` along the sequence, on the time curve
  /// of the options: key-frame `i` is reproduced at `t = i`; outside `[0, K-1]` the end
  /// segment extrapolates. The weights sum to one.
  /// \throws Isometric_interpolation::Invalid_input if `t` is not finite or there is no key-frame.
  std::vector<double> time_weights(double t) const { return engine().time_weights(t); }

  /// The in-between at time `t` (see `time_weights()`), written through `output_vpm`, a
  /// `WritablePropertyMap` on the vertices of the reference mesh.
  /// \throws Isometric_interpolation::Numerical_failure if a factorization or solve fails
  /// \throws Isometric_interpolation::Invalid_input if `t` is not finite or there is no key-frame.
  template <typename OutputVertexPointMap>
  Report interpolate(double t, OutputVertexPointMap output_vpm)
  {
    return written(engine().interpolate(t), m_descriptors.vertices, output_vpm);
  }

  /// The in-between at time `t` written into the points of `output`, a mesh with the
  /// connectivity of the reference mesh (for example a copy of it), through the vertex point
  /// map of `np` (named parameters `vertex_point_map` and `vertex_index_map` as in `add_key_frame()`).
  template <typename NamedParameters>
  Report interpolate(double t, TriangleMesh& output, const NamedParameters& np)
  {
    const auto vpm = output_point_map(output, np);
    return written(engine().interpolate(t), vertices(output), vpm);
  }

  /// The in-between at time `t` written into the points of `output`.
  Report interpolate(double t, TriangleMesh& output) { return interpolate(t, output, parameters::default_values()); }

  /// The blend of the key-frames with `weights` (one per key-frame, summing to one; negative
  /// weights extrapolate), written through `output_vpm`, a `WritablePropertyMap` on the
  /// vertices of the reference mesh.
  /// \throws Isometric_interpolation::Numerical_failure if a factorization or solve fails
  /// \throws Isometric_interpolation::Invalid_input on an empty, non-finite or wrongly sized
  ///         weight vector or weights that do not sum to one.
  template <typename OutputVertexPointMap>
  Report blend(const std::vector<double>& weights, OutputVertexPointMap output_vpm)
  {
    return written(engine().blend(weights), m_descriptors.vertices, output_vpm);
  }

  /// The blend of the key-frames with `weights` written into the points of `output`, a mesh
  /// with the connectivity of the reference mesh, through the vertex point map of `np`
  /// (named parameters `vertex_point_map` and `vertex_index_map` as in `add_key_frame()`).
  template <typename NamedParameters>
  Report blend(const std::vector<double>& weights, TriangleMesh& output, const NamedParameters& np)
  {
    const auto vpm = output_point_map(output, np);
    return written(engine().blend(weights), vertices(output), vpm);
  }

  /// The blend of the key-frames with `weights` written into the points of `output`.
  Report blend(const std::vector<double>& weights, TriangleMesh& output)
  {
    return blend(weights, output, parameters::default_values());
  }

  /// Writes the blended coordinates of the key-frames with `weights`, as `blend()` reconstructs
  /// them, through `ecm`, a `WritablePropertyMap` with `edge_descriptor` as key and
  /// `Edge_coordinates` as value type.
  /// \throws Isometric_interpolation::Invalid_input on bad weights (see `blend()`)
  template <typename EdgeCoordinateMap>
  void blended_coordinates(const std::vector<double>& weights, EdgeCoordinateMap ecm) const
  {
    Isometric_interpolation::internal::Coordinate_arrays x;
    std::vector<Isometric_interpolation::internal::Local_triangle> triangles;
    engine().blend_coordinates(weights, x, triangles);
    Isometric_interpolation::internal::write_coordinates(x, m_descriptors.edges, ecm);
  }

  /// Rebuilds a shape from the coordinates read through `ecm`, a `ReadablePropertyMap` with
  /// `edge_descriptor` as key and `Edge_coordinates` as value type (for example filled by
  /// `blended_coordinates()` or `Isometric_interpolation::compute_isometry_invariant_coordinates()`),
  /// and writes it through `output_vpm`. It is placed as key-frame 0 would be; without
  /// key-frames its anchor face gets the identity frame and its anchor vertex the origin.
  /// \throws Isometric_interpolation::Numerical_failure if a factorization or solve fails
  /// \throws Isometric_interpolation::Invalid_input if a coordinate is not finite.
  template <typename EdgeCoordinateMap, typename OutputVertexPointMap>
  Report reconstruct(EdgeCoordinateMap ecm, OutputVertexPointMap output_vpm)
  {
    Isometric_interpolation::internal::Coordinate_arrays x;
    Isometric_interpolation::internal::read_coordinates(m_descriptors.edges, ecm, x);
    return written(engine().reconstruct(x), m_descriptors.vertices, output_vpm);
  }
  /// @}

  /// \name Painted weights
  /// A blend whose weights vary over the shape (manual section \ref isi_painted): every vertex
  /// carries its own weights, one per key-frame and summing to one (negative weights
  /// extrapolate). Every edge is blended with the mean of its two endpoints' weights; each
  /// connected component is placed as a global blend with the mean of its vertices' weights,
  /// weighted by their areas in key-frame 0 (`Report::placement_weights`). Weights equal at
  /// every vertex give exactly the global `blend()` with those weights; weights that jump
  /// between neighbouring vertices give a finite shape (faces whose blended lengths violate
  /// the triangle inequality are clamped and counted in `Report::number_of_clamped_faces`).
  /// @{

  /// The painted blend of the key-frames with the vertex weights of `weights`, written through
  /// `output_vpm`, a `WritablePropertyMap` on the vertices of the reference mesh.
  /// \throws Isometric_interpolation::Numerical_failure if a factorization or solve fails
  /// \throws Isometric_interpolation::Invalid_input naming the first vertex (its position in
  ///         `vertices(tm)`) whose weights are not one finite weight per key-frame summing to one
  ///         within 1e-9, or if there is no key-frame.
  /// \tparam VertexWeightMap a model of `ReadablePropertyMap` with `vertex_descriptor` as key
  ///         type and, as value type, a model of `ConstRange` of numbers convertible to `double`
  ///         (e.g. `std::vector<double>` or `std::array<double, K>`): the weights of the
  ///         key-frames at the vertex, in the order the key-frames were added
  template <typename VertexWeightMap, typename OutputVertexPointMap>
  Report blend_painted(VertexWeightMap weights, OutputVertexPointMap output_vpm)
  {
    return written(engine().blend_painted(read_vertex_weights(weights)), m_descriptors.vertices, output_vpm);
  }

  /// The painted blend written into the points of `output`, a mesh with the connectivity of the
  /// reference mesh, through the vertex point map of `np` (named parameters `vertex_point_map`
  /// and `vertex_index_map` as in `add_key_frame()`). `weights` is read on the vertices of the
  /// reference mesh.
  /// \tparam VertexWeightMap as in the first `blend_painted()`
  template <typename VertexWeightMap, typename NamedParameters>
  Report blend_painted(VertexWeightMap weights, TriangleMesh& output, const NamedParameters& np)
  {
    const auto vpm = output_point_map(output, np);
    return written(engine().blend_painted(read_vertex_weights(weights)), vertices(output), vpm);
  }

  /// The painted blend written into the points of `output`.
  /// \tparam VertexWeightMap as in the first `blend_painted()`
  template <typename VertexWeightMap>
  Report blend_painted(VertexWeightMap weights, TriangleMesh& output)
  {
    return blend_painted(weights, output, parameters::default_values());
  }

  /// Writes the blended coordinates of the painted weights `weights`, as `blend_painted()`
  /// reconstructs them, through `ecm`, a `WritablePropertyMap` with `edge_descriptor` as key and
  /// `Edge_coordinates` as value type.
  /// \throws Isometric_interpolation::Invalid_input on bad weights (see `blend_painted()`)
  /// \tparam VertexWeightMap as in the first `blend_painted()`
  template <typename VertexWeightMap, typename EdgeCoordinateMap>
  void painted_coordinates(VertexWeightMap weights, EdgeCoordinateMap ecm) const
  {
    Isometric_interpolation::internal::Coordinate_arrays x;
    std::vector<Isometric_interpolation::internal::Local_triangle> triangles;
    Isometric_interpolation::internal::Weight_rows edge_weights;
    engine().painted_coordinates(read_vertex_weights(weights), x, triangles, edge_weights);
    Isometric_interpolation::internal::write_coordinates(x, m_descriptors.edges, ecm);
  }
  /// @}

  /// \name Interactive Mode: the Reduced Model
  /// @{

  /// Precomputes the reduced model of the in-betweens of the key-frames added so far (manual
  /// section \ref isi_reduced): full in-betweens at the nodes of a polynomial interpolation over
  /// the weights of `options.domain`, refined until the estimated deviation is below
  /// `options.tolerance` or `options.max_samples` in-betweens were computed, then compressed to
  /// a mean shape and a basis of its principal deviations. From then on, until the next
  /// `add_key_frame()` or `clear_reduced_model()`, every `blend()` and `interpolate()` whose
  /// weights (or time) the model covers within its tolerance costs a few Lagrange weights and the
  /// expansion of the positions, a matrix-vector product with the basis
  /// (`Report::used_reduced_model`); at a key-frame's own weights it gives the key-frame. The
  /// others are full solves, and `Report::reduced_model_choice` says why: weights the model does
  /// not cover, or a part of it whose estimated deviation is above the tolerance because the
  /// sample budget ran out (unless `options.accept_uncertified`). `blend_painted()` and
  /// `reconstruct()` are always full solves. The polish (`Options::polish`) is not part of the
  /// model: the samples are unpolished in-betweens, and so are the model's.
  /// \returns what it cost and the estimated accuracy
  /// \throws Isometric_interpolation::Numerical_failure if a factorization or solve of a sample fails
  /// \throws Isometric_interpolation::Invalid_input with fewer than two key-frames, a tolerance
  ///         that is not positive and finite, or fewer samples allowed than the coarsest
  ///         interpolation needs (see `Isometric_interpolation::Reduced_model_options::max_samples`).
  Isometric_interpolation::Reduced_model_report
  precompute_reduced_model(const Isometric_interpolation::Reduced_model_options& options =
                             Isometric_interpolation::Reduced_model_options())
  {
    return engine().precompute_reduced_model(options);
  }

  /// Whether a reduced model is in use.
  bool has_reduced_model() const { return engine().has_reduced_model(); }

  /// Drops the reduced model: every in-between is a full solve again.
  void clear_reduced_model() { engine().clear_reduced_model(); }
  /// @}

  /// \name Access
  /// @{

  /// The settings given to the constructor.
  const Options& options() const { return engine().options(); }
  /// The number of connected components of the mesh (each gets its own anchor and placement).
  std::size_t number_of_connected_components() const { return engine().topology().number_of_components; }
  /// The anchor face of each connected component, components numbered in the order of their
  /// first face in `faces(tm)`.
  std::vector<face_descriptor> anchor_faces() const
  {
    std::vector<face_descriptor> anchors;
    for(std::size_t f : engine().topology().component_anchor_face) anchors.push_back(m_descriptors.faces[f]);
    return anchors;
  }
  /// @}

private:
  typedef Isometric_interpolation::internal::Interpolator<Solver_traits, ConcurrencyTag> Engine;

  template <typename NamedParameters>
  void set_up(const TriangleMesh& tm, const std::vector<face_descriptor>& anchor_faces, const Options& options,
              const NamedParameters& np)
  {
    Isometric_interpolation::internal::Mesh_topology topology;
    Isometric_interpolation::internal::build_topology(tm, np, topology, m_descriptors);
    std::vector<std::size_t> anchor_positions;
    if(!anchor_faces.empty()) {
      // Positions looked up by hash (boost::hash finds the descriptors' hash_value, which
      // CGAL's meshes provide): one pass over the faces, whatever the number of components.
      std::unordered_map<face_descriptor, std::size_t, boost::hash<face_descriptor>> position;
      position.reserve(m_descriptors.faces.size());
      for(std::size_t i = 0; i < m_descriptors.faces.size(); ++i) position.emplace(m_descriptors.faces[i], i);
      for(face_descriptor f : anchor_faces) {
        const auto it = position.find(f);
        if(it == position.end())
          throw Isometric_interpolation::Invalid_input("invalid anchor faces: a given face is not a face of the mesh");
        anchor_positions.push_back(it->second);
      }
    }
    m_engine.reset(new Engine(std::move(topology), anchor_positions, options));
    if(options.count_self_intersections)
      m_vertex_columns = Isometric_interpolation::internal::Vertex_columns<vertex_descriptor>(m_descriptors.vertices);
  }

  /// The points of `shape`, in the vertex order of the reference mesh, after checking that
  /// `shape` (named `name` in errors) has its connectivity.
  template <typename NamedParameters>
  void read_shape(const TriangleMesh& shape, const NamedParameters& np, const std::string& name,
                  Isometric_interpolation::internal::Positions& P) const
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, shape));
    if(&shape == m_tm) {
      Isometric_interpolation::internal::read_positions(m_descriptors.vertices, vpm, P);
    } else {
      Isometric_interpolation::internal::check_same_connectivity(shape, np, engine().topology(), name);
      Isometric_interpolation::internal::read_positions(vertices(shape), vpm, P);
    }
  }

  /// The rows of the vertex weights read through `vwm` on the reference mesh, validated.
  template <typename VertexWeightMap>
  Isometric_interpolation::internal::Vertex_weights read_vertex_weights(VertexWeightMap vwm) const
  {
    Isometric_interpolation::internal::Vertex_weights w;
    Isometric_interpolation::internal::read_vertex_weights(m_descriptors.vertices, vwm, number_of_key_frames(), w);
    return w;
  }

  /// The point map of `np` on `output`, after checking that `output` has the reference's connectivity.
  template <typename NamedParameters>
  auto output_point_map(TriangleMesh& output, const NamedParameters& np) const
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    Isometric_interpolation::internal::check_same_connectivity(output, np, engine().topology(), "the output mesh");
    return choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, output));
  }

  /// `report` of the last reconstruction completed (self-intersections) and its positions
  /// written through `vpm` for `vertex_order`.
  template <typename VertexRange, typename OutputVertexPointMap>
  Report written(Report report, const VertexRange& vertex_order, OutputVertexPointMap vpm) const
  {
    count_self_intersections(report);
    Isometric_interpolation::internal::write_positions(engine().positions(), vertex_order, vpm);
    return report;
  }

  /// With `Options::count_self_intersections`, counts the self-intersections of the last
  /// reconstruction on the reference mesh, through a point map over the engine's positions.
  void count_self_intersections(Report& report) const
  {
    if(!options().count_self_intersections) return;
    const Isometric_interpolation::internal::Position_point_map<vertex_descriptor> vpm(engine().positions(),
                                                                                      m_vertex_columns);
    report.number_of_self_intersecting_face_pairs =
      Isometric_interpolation::count_self_intersecting_face_pairs<ConcurrencyTag>(*m_tm, parameters::vertex_point_map(vpm));
  }

  Engine& engine()
  {
    CGAL_precondition_msg(m_engine != nullptr, "the object was moved from");
    return *m_engine;
  }
  const Engine& engine() const
  {
    CGAL_precondition_msg(m_engine != nullptr, "the object was moved from");
    return *m_engine;
  }

  const TriangleMesh* m_tm;
  Isometric_interpolation::internal::Mesh_descriptors<TriangleMesh> m_descriptors;
  // The column of every vertex in the engine's positions; only with Options::count_self_intersections.
  Isometric_interpolation::internal::Vertex_columns<vertex_descriptor> m_vertex_columns;
  std::unique_ptr<Engine> m_engine; // on the heap: its parts point to each other, moves keep it
};

namespace Isometric_interpolation {

/// \ingroup PkgIsometricShapeInterpolationFunctions
///
/// Checks blend weights as `CGAL::Isometric_shape_interpolation::blend()` does, for a caller
/// that wants to refuse bad weights before it reads or computes anything.
/// \throws Invalid_input unless `weights` has one finite weight per key-frame and the weights sum to one
inline void check_blend_weights(const std::vector<double>& weights, std::size_t number_of_key_frames)
{
  internal::check_weights(weights, number_of_key_frames);
}

/// \ingroup PkgIsometricShapeInterpolationFunctions
///
/// The in-between of two key-frames in one call: `output` becomes a copy of `source` whose
/// points are the isometric interpolation of `source` (at `t = 0`) and `target` (at `t = 1`);
/// `t` outside `[0, 1]` extrapolates.
///
/// \tparam TriangleMesh a model of `FaceListGraph`, `HalfedgeListGraph`, `EdgeListGraph` and
///         `VertexListGraph` that is copy-assignable
/// \tparam NamedParameters1, NamedParameters2, NamedParameters3 sequences of \ref isi_named_parameters "Named Parameters"
/// \param source, target the key-frames, with one connectivity
/// \param t the time parameter
/// \param output the result; untouched when an exception is thrown
/// \param options the package's settings
/// \param np_source, np_target optional named parameters of `source` and `target`:
///        `vertex_point_map` and `vertex_index_map` of each, and `face_index_map` of `source`,
///        as in `CGAL::Isometric_shape_interpolation`
/// \param np_output optional named parameters of `output`: a `vertex_point_map`, a model of
///        `WritablePropertyMap` valid for `output` after it became a copy of `source`, which
///        receives the in-between too (by default only the points of `output` do)
///
/// \throws Numerical_failure if a factorization or solve fails
/// \throws Invalid_input on bad input (see `CGAL::Isometric_shape_interpolation`)
template <typename TriangleMesh,
          typename NamedParameters1 = parameters::Default_named_parameters,
          typename NamedParameters2 = parameters::Default_named_parameters,
          typename NamedParameters3 = parameters::Default_named_parameters>
Report interpolate_isometrically(const TriangleMesh& source, const TriangleMesh& target, double t, TriangleMesh& output,
                                 const Options& options = Options(),
                                 const NamedParameters1& np_source = parameters::default_values(),
                                 const NamedParameters2& np_target = parameters::default_values(),
                                 const NamedParameters3& np_output = parameters::default_values())
{
  CGAL::Isometric_shape_interpolation<TriangleMesh> interpolation(source, options, np_source);
  interpolation.add_key_frame(source, np_source);
  interpolation.add_key_frame(target, np_target);
  TriangleMesh result(source);
  const Report report = interpolation.interpolate(t, result);
  output = std::move(result); // only now: on an exception `output` stays untouched
  // A point map of `output` other than its own points gets them too (it must be valid for the copy).
  using parameters::choose_parameter;
  using parameters::get_parameter;
  internal::Positions P;
  internal::read_positions(vertices(output), get_const_property_map(CGAL::vertex_point, output), P);
  internal::write_positions(P, vertices(output), choose_parameter(get_parameter(np_output, internal_np::vertex_point),
                                                                  get_property_map(CGAL::vertex_point, output)));
  return report;
}

} // namespace Isometric_interpolation
} // namespace CGAL

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_H
