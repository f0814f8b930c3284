//! [readme]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Isometric_shape_interpolation.h>

typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

void in_betweens(const Mesh& pose_0, const Mesh& pose_1, const Mesh& pose_2)
{
  CGAL::Isometric_shape_interpolation<Mesh> interpolation(pose_0); // validates, factors once
  interpolation.add_key_frame(pose_0);
  interpolation.add_key_frame(pose_1);
  interpolation.add_key_frame(pose_2);
  Mesh shape = pose_0;
  interpolation.interpolate(1.5, shape);              // halfway between poses 1 and 2
  interpolation.blend({0.2, 0.5, 0.3}, shape);        // example-based modelling
}
//! [readme]

// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The code fragments of the manual, of README.md and of the headers' examples, each compiled
// and run here on key-frames made in memory, so that what a reader copies builds and works.
// The fragments are the regions between the `//! [tag]` markers: the manual shows them with
// doxygen's \snippet, and the test `documentation_snippets` checks that README.md's code and
// the headers' \code blocks are verbatim copies of regions of this file. The license comment
// stands below the first region because README.md's block starts with its includes.

#ifdef CGAL_ISI_HAS_CHOLMOD // the target Isometric_shape_interpolation_CHOLMOD defines it
#include <CGAL/Isometric_shape_interpolation/Cholmod_solver_traits.h>
#endif

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel::Point_3 Point_3;
namespace ISI = CGAL::Isometric_interpolation;

// A flat strip of nx x ny quads (two triangles each), rolled about the y axis into an arc of
// `angle` radians: every rolled strip is isometric to the flat one, so every in-between of
// these key-frames has an exact answer.
Mesh rolled_strip(int nx, int ny, double angle)
{
  Mesh mesh;
  const double length = 2., width = 0.5;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= ny; ++j)
    for(int i = 0; i <= nx; ++i) {
      const double s = length * i / nx, y = width * j / ny;
      if(angle == 0.)
        v.push_back(mesh.add_vertex(Point_3(s, y, 0.)));
      else {
        const double r = length / angle;
        v.push_back(mesh.add_vertex(Point_3(r * std::sin(s / r), y, r * (1. - std::cos(s / r)))));
      }
    }
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i) {
      const Mesh::Vertex_index a = v[j * (nx + 1) + i], b = v[j * (nx + 1) + i + 1],
                               c = v[(j + 1) * (nx + 1) + i + 1], d = v[(j + 1) * (nx + 1) + i];
      mesh.add_face(a, b, c);
      mesh.add_face(a, c, d);
    }
  return mesh;
}

void one_call(const Mesh& source, const Mesh& target)
{
  Mesh output;
//! [one_call]
CGAL::Isometric_interpolation::interpolate_isometrically(source, target, 0.5, output);
//! [one_call]
}

void animation(const std::vector<Mesh>& key_frames)
{
//! [class]
typedef CGAL::Surface_mesh<Point_3> Mesh;
CGAL::Isometric_shape_interpolation<Mesh> interpolation(key_frames[0]); // connectivity
for(const Mesh& key : key_frames)
  interpolation.add_key_frame(key);               // key-frame 0 is the reference

Mesh in_between = key_frames[0];                  // any mesh with this connectivity
for(int frame = 0; frame <= 100; ++frame) {
  const double t = (key_frames.size() - 1) * frame / 100.;
  interpolation.interpolate(t, in_between);       // along the sequence, t in [0, K-1]
  // ... write in_between
}
interpolation.blend({0.2, 0.5, 0.3}, in_between); // three key-frames: any weights summing to one
//! [class]
}

double coordinates(Mesh& mesh, CGAL::Isometric_shape_interpolation<Mesh>& interpolation)
{
  Mesh shape = mesh;
//! [coordinates]
namespace ISI = CGAL::Isometric_interpolation;
auto target = mesh.add_property_map<Mesh::Edge_index, ISI::Edge_coordinates>("e:target").first;
interpolation.blended_coordinates({0.5, 0.5}, target);
interpolation.blend({0.5, 0.5}, shape);
ISI::Distortion distortion = ISI::measure_distortion(shape, target); // edge_length_rms, dihedral_max, ...
//! [coordinates]
  return distortion.edge_length_rms;
}

std::size_t certificate(const std::vector<Mesh>& key_frames)
{
  Mesh in_between = key_frames[0], lerp_shape = key_frames[0];
  for(Mesh::Vertex_index v : lerp_shape.vertices())
    lerp_shape.point(v) = CGAL::midpoint(key_frames[0].point(v), key_frames[1].point(v));
  auto target = in_between.add_property_map<Mesh::Edge_index, ISI::Edge_coordinates>("e:target").first;
//! [certificate]
namespace ISI = CGAL::Isometric_interpolation;
ISI::Options options;
options.count_self_intersections = true;
CGAL::Isometric_shape_interpolation<Mesh> interpolation(key_frames[0], options);
// ... add the key-frames
//! [certificate]
  interpolation.add_key_frame(key_frames[0]);
  interpolation.add_key_frame(key_frames[1]);
//! [certificate_use]
ISI::Report report = interpolation.interpolate(0.5, in_between);
if(report.number_of_self_intersecting_face_pairs > 0) { /* look at it */ }
interpolation.blended_coordinates({0.5, 0.5}, target); // an edge property map of ISI::Edge_coordinates
std::size_t lerp_flips = ISI::measure_distortion(lerp_shape, target).number_of_flipped_faces;
std::size_t lerp_pairs = ISI::count_self_intersecting_face_pairs(lerp_shape);
//! [certificate_use]
  return report.number_of_flipped_faces + lerp_flips + lerp_pairs;
}

void anchors(const Mesh& mesh)
{
  const Mesh::Face_index torso_face = *(mesh.faces().begin() + mesh.number_of_faces() / 2);
//! [anchors]
namespace ISI = CGAL::Isometric_interpolation;
ISI::Options options;
options.placement = ISI::Placement::ANCHOR;
options.refinement_iterations = 2;
const std::vector<Mesh::Face_index> anchors = {torso_face};
CGAL::Isometric_shape_interpolation<Mesh> interpolation(mesh, anchors, options);
//! [anchors]
}

void options_header()
{
//! [options_header]
CGAL::Isometric_interpolation::Options options;
options.placement = CGAL::Isometric_interpolation::Placement::ANCHOR;
options.refinement_iterations = 4;
//! [options_header]
  CGAL_assertion(options.refinement_iterations == 4);
}

bool reduced(const Mesh& pose_0, const Mesh& pose_1)
{
  Mesh shape = pose_0;
//! [reduced]
CGAL::Isometric_shape_interpolation<Mesh> interpolation(pose_0);
interpolation.add_key_frame(pose_0);
interpolation.add_key_frame(pose_1);
const CGAL::Isometric_interpolation::Reduced_model_report r = interpolation.precompute_reduced_model();
// r.number_of_samples full in-betweens were computed; r.estimated_max_deviation says how close
// the model's in-betweens are to them (a fraction of the bounding-box diagonal).
for(double t = 0; t <= 1; t += 1. / 240) {
  const CGAL::Isometric_interpolation::Report report = interpolation.interpolate(t, shape);
  // report.used_reduced_model: true here; the full solve runs where the model does not cover
  // the weights, and report.reduced_model_choice says why.
}
//! [reduced]
  return interpolation.interpolate(0.3, shape).used_reduced_model && r.number_of_samples > 0;
}

#ifdef CGAL_ISI_HAS_CHOLMOD
void cholmod(const Mesh& mesh)
{
//! [cholmod]
CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, CGAL::Isometric_interpolation::Cholmod_supernodal_solver_traits>
  interpolation(mesh);
//! [cholmod]
  interpolation.add_key_frame(mesh);
}
#endif

void named_parameters(Mesh& mesh, const Mesh& pose)
{
  // The positions of a pose stored as a property of `mesh`, as an animation system keeps them.
  auto pose_map = mesh.add_property_map<Mesh::Vertex_index, Point_3>("v:pose").first;
  for(Mesh::Vertex_index v : mesh.vertices()) pose_map[v] = pose.point(v);
  auto coordinates = mesh.add_property_map<Mesh::Edge_index, ISI::Edge_coordinates>("e:coordinates").first;
//! [named_parameters]
CGAL::Isometric_interpolation::compute_isometry_invariant_coordinates(
  mesh, coordinates, CGAL::parameters::vertex_point_map(pose_map));
//! [named_parameters]
}

// Returns an exit status as a command-line program would: 2 for the caller's bad input, 1 for
// a failure on valid input.
int errors(const Mesh& mesh, const Mesh& other)
{
  Mesh shape = mesh;
  const std::vector<double> weights = {0.5, 0.6}; // they do not sum to one
//! [errors]
try {
  CGAL::Isometric_shape_interpolation<Mesh> interpolation(mesh);
  interpolation.add_key_frame(mesh);
  interpolation.add_key_frame(other);
  interpolation.blend(weights, shape);
} catch(const CGAL::Isometric_interpolation::Invalid_input& e) {
  std::cerr << "bad input: " << e.what() << std::endl;      // the caller's to fix
  return 2;
} catch(const CGAL::Isometric_interpolation::Numerical_failure& e) {
  std::cerr << "solver failure: " << e.what() << std::endl; // valid input: e.g. other solver traits
  return 1;
}
//! [errors]
  return 0;
}

int main()
{
  std::vector<Mesh> key_frames = {rolled_strip(16, 4, 0.), rolled_strip(16, 4, 1.5), rolled_strip(16, 4, 3.)};
  try {
    in_betweens(key_frames[0], key_frames[1], key_frames[2]);
    one_call(key_frames[0], key_frames[1]);
    animation(key_frames);

    Mesh mesh = key_frames[0];
    CGAL::Isometric_shape_interpolation<Mesh> two(mesh);
    two.add_key_frame(key_frames[0]);
    two.add_key_frame(key_frames[1]);
    const double error = coordinates(mesh, two);

    const std::size_t flips_and_pairs = certificate(key_frames);
    anchors(key_frames[0]);
    options_header();
    const bool all_reduced = reduced(key_frames[0], key_frames[1]);
#ifdef CGAL_ISI_HAS_CHOLMOD
    cholmod(key_frames[0]);
#endif
    named_parameters(mesh, key_frames[2]);
    const bool refused = errors(key_frames[0], key_frames[1]) == 2;

    std::cout << "rms edge-length error of the blend " << error << ", folds and self-intersections "
              << flips_and_pairs << ", every in-between from the reduced model: " << std::boolalpha << all_reduced
              << std::endl;
    // The strips are isometric, so the in-between is exact; a fold of a rolled strip's LERP
    // blend would be a regression of the certificate.
    if(!(error < 1e-8) || !all_reduced || !refused) return EXIT_FAILURE;
  } catch(const ISI::Error& e) {
    std::cerr << "error: " << e.what() << std::endl;
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
