// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// isometric_interpolation: the command-line tool of the package (see --help).
//
// The order of the work makes failures cheap and clean: the command line and every output
// path are checked first, then the key-frames are read and validated, and only then is
// anything computed or written; every file is written under a temporary name and renamed.

#include "command_line.h"
#include "demo.h"
#include "report.h"
#include "solvers.h"
#include "svg_preview.h"
#include "vertex_weights_file.h"

#include <isi_support/atomic_file.h>
#include <isi_support/frame_solver_names.h>
#include <isi_support/positions.h>
#include <isi_support/program_threads.h>
#include <isi_support/read_key_frame.h>
#include <isi_support/write_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>
#include <CGAL/Isometric_shape_interpolation/compute_isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/count_self_intersecting_face_pairs.h>
#include <CGAL/Isometric_shape_interpolation/measure_distortion.h>

#include <CGAL/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#if defined(_WIN32)
#include <io.h> // _isatty, _fileno
#else
#include <unistd.h> // isatty
#endif

#ifndef ISI_VERSION
#define ISI_VERSION "unknown"
#endif

namespace ISI_tool {

using isi_support::check_output_directory;
using isi_support::check_output_file;
using isi_support::extension_of;
using isi_support::join_path;
using isi_support::Key_frame_file_error;
using isi_support::Output_directory;
using isi_support::read_key_frame;
using isi_support::write_mesh;
using isi_support::write_text_atomically;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;
typedef std::chrono::steady_clock Clock;

inline double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Whether standard error is a terminal, where the progress of a sequence is shown.
inline bool is_stderr_a_terminal()
{
#if defined(_WIN32)
  return _isatty(_fileno(stderr)) != 0;
#else
  return ::isatty(STDERR_FILENO) != 0;
#endif
}

/// What to produce, decided (and checked) before anything is read or computed.
struct Plan
{
  struct Shape
  {
    std::optional<double> time;
    std::optional<std::vector<double>> weights;
    // A painted blend: the painted weights scaled by this from key-frame 0's (1: as painted).
    std::optional<double> painted_scale;
    std::string file; // "" when not written
  };
  bool is_demo = false;
  bool is_sequence = false;
  std::vector<std::string> key_frames;  // the files read (or, for the demo, written)
  std::string output_directory;         // for sequences, "" if none
  std::vector<Shape> shapes;
  std::string report, preview;
  std::string vertex_weights; // the file of painted weights, "" if none
};

/// Checks the combination of options and every output path; nothing is created yet.
inline Plan make_plan(const Arguments& a)
{
  Plan plan;
  plan.is_demo = a.key_frames.empty();
  const int modes = int(bool(a.time)) + int(bool(a.weights)) + int(bool(a.frames));
  if(modes > 1) throw Usage_error("-t, -w and -n exclude each other: give one of them");
  if(plan.is_demo && (a.time || a.weights))
    throw Usage_error("-t and -w need key-frame files (without key-frames the tool runs the demo, a sequence)");
  plan.vertex_weights = a.vertex_weights;
  const bool is_painted = !a.vertex_weights.empty();
  if(is_painted && (a.time || a.weights))
    throw Usage_error("--vertex-weights excludes -t and -w (with -n N the sequence goes from key-frame 0 to the painted blend)");
  if(is_painted && plan.is_demo) throw Usage_error("--vertex-weights needs key-frame files");
  if(!plan.is_demo && a.key_frames.size() < 2)
    throw Usage_error(a.key_frames[0] + ": one key-frame given; an interpolation needs at least two");
  if(a.reduced && is_painted) throw Usage_error("--reduced excludes --vertex-weights: the reduced model covers global blends only");
  if(a.reduced && a.options.polish) throw Usage_error("--reduced excludes the polish: the reduced model interpolates unpolished in-betweens");
  if(!(a.reduced_options.tolerance > 0.) || !std::isfinite(a.reduced_options.tolerance))
    throw Usage_error("--reduced-tolerance: the tolerance must be positive and finite");
  plan.is_sequence = plan.is_demo || a.frames;
  if(a.format && !plan.is_sequence) throw Usage_error("--format applies to -n only; for one shape the extension of -o gives the format");

  if(plan.is_demo) {
    plan.output_directory = a.output.empty() ? Demo::DIRECTORY : a.output;
    for(std::size_t i = 0; i < 2; ++i) plan.key_frames.push_back(join_path(plan.output_directory, Demo::key_frame_name(i)));
    plan.report = a.report.empty() ? join_path(plan.output_directory, "report.json") : a.report;
    plan.preview = a.preview.empty() ? join_path(plan.output_directory, "preview.svg") : a.preview;
  } else {
    plan.key_frames = a.key_frames;
    plan.output_directory = plan.is_sequence ? a.output : "";
    plan.report = a.report;
    plan.preview = a.preview;
  }
  const std::size_t K = plan.key_frames.size();

  if(plan.is_sequence) {
    const std::size_t n = a.frames ? *a.frames : Demo::FRAMES;
    const std::string ext = a.format ? *a.format : "off";
    for(std::size_t i = 0; i < n; ++i) {
      Plan::Shape s;
      const double fraction = double(i) / double(n - 1);
      if(is_painted) s.painted_scale = fraction;
      else s.time = double(K - 1) * fraction;
      if(!plan.output_directory.empty()) {
        char name[64];
        std::snprintf(name, sizeof(name), "frame_%04zu.%s", i, ext.c_str());
        s.file = join_path(plan.output_directory, name);
      }
      plan.shapes.push_back(s);
    }
    if(!plan.output_directory.empty()) check_output_directory(plan.output_directory, "-o");
  } else {
    Plan::Shape s;
    if(a.weights) {
      // The library's own check of the weights, before anything is read.
      try {
        CGAL::Isometric_interpolation::check_blend_weights(*a.weights, K);
      } catch(const CGAL::Isometric_interpolation::Invalid_input& e) {
        std::string what = e.what();
        const std::string prefix = "invalid weights: ";
        if(what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
        throw Usage_error("--weights: " + what);
      }
      s.weights = a.weights;
    } else if(is_painted) {
      s.painted_scale = 1.;
    } else {
      s.time = a.time ? *a.time : 0.5 * double(K - 1);
    }
    s.file = a.output;
    if(!s.file.empty()) {
      check_output_file(s.file, "-o");
      isi_support::check_mesh_file_format(s.file, "-o");
    }
    plan.shapes.push_back(s);
  }
  if(!plan.preview.empty() && extension_of(plan.preview) != "svg")
    throw Usage_error("--preview: " + plan.preview + ": the preview is an SVG file, its name must end in .svg");
  // The report and the preview may go into the directory of the sequence that the run makes
  // (the demo's, or the one of `-n N -o DIR`), checked above.
  const std::string directory_to_make =
    plan.output_directory.empty() || std::filesystem::exists(plan.output_directory) ? "" : plan.output_directory;
  if(!plan.report.empty() && plan.report != "-") check_output_file(plan.report, "--report", directory_to_make);
  if(!plan.preview.empty()) check_output_file(plan.preview, "--preview", directory_to_make);
  if(!plan.is_demo && plan.shapes.front().file.empty() && plan.output_directory.empty() && plan.report.empty() && plan.preview.empty())
    throw Usage_error(std::string("nothing to write: give ") + (plan.is_sequence ? "-o DIRECTORY" : "-o FILE") +
                      ", --report or --preview");
  return plan;
}

inline std::string curve_name(CGAL::Isometric_interpolation::Time_curve c) { return c == CGAL::Isometric_interpolation::Time_curve::CATMULL_ROM ? "cubic" : "linear"; }
inline std::string phi_name(CGAL::Isometric_interpolation::In_plane_angle m) { return m == CGAL::Isometric_interpolation::In_plane_angle::BLENDED ? "blended" : "consistent"; }
inline std::string placement_name(CGAL::Isometric_interpolation::Placement m) { return m == CGAL::Isometric_interpolation::Placement::ANCHOR ? "anchor" : "align"; }

/// The blended coordinates of an in-between, per edge of the reference mesh.
typedef Mesh::Property_map<Mesh::Edge_index, CGAL::Isometric_interpolation::Edge_coordinates> Target_map;

inline Measured_errors measure(const Mesh& shape, Target_map target)
{
  Measured_errors m;
  try {
    m.errors = CGAL::Isometric_interpolation::measure_distortion(shape, target);
  } catch(const CGAL::Isometric_interpolation::Invalid_input& e) {
    m.problem = e.what(); // e.g. a face of zero area: no dihedral angle to measure
  }
  return m;
}

inline std::string percent(const Measured_errors& m)
{
  if(!m.errors) return "n/a";
  std::ostringstream out;
  const double x = 100. * m.errors->edge_length_rms;
  out.precision(x < 0.1 ? 2 : 3);
  out << x << " %";
  return out.str();
}

/// The preview's warning under a shape that self-intersects ("" if it does not, or was not checked).
inline std::string self_intersection_warning(const Measured_errors& m)
{
  if(!m.self_intersecting_face_pairs || *m.self_intersecting_face_pairs == 0) return "";
  const std::size_t n = *m.self_intersecting_face_pairs;
  return "self-intersects: " + std::to_string(n) + (n == 1 ? " face pair" : " face pairs");
}

inline std::string parameter_label(const Shape_record& s)
{
  std::ostringstream out;
  out.precision(3);
  if(s.time) { out << "t = " << *s.time; return out.str(); }
  if(s.painted_scale) {
    out << "painted";
    if(*s.painted_scale != 1.) out << " s = " << *s.painted_scale;
    return out.str();
  }
  out << "w = (";
  for(std::size_t i = 0; i < s.weights.size(); ++i) out << (i ? ", " : "") << s.weights[i];
  out << ")";
  return out.str();
}

/// The columns of the preview: at most nine shapes of a sequence, evenly spaced.
inline std::vector<std::size_t> preview_selection(std::size_t number_of_shapes)
{
  const std::size_t max_columns = 9;
  std::vector<std::size_t> selection;
  if(number_of_shapes <= max_columns) {
    for(std::size_t i = 0; i < number_of_shapes; ++i) selection.push_back(i);
  } else {
    for(std::size_t c = 0; c < max_columns; ++c)
      selection.push_back(std::size_t(std::lround(double(c) * double(number_of_shapes - 1) / double(max_columns - 1))));
  }
  return selection;
}

/// The key-frame the shape is, by its parameters (both methods reproduce it), if any.
inline std::optional<std::size_t> key_frame_of(const Shape_record& s, std::size_t K)
{
  const std::optional<double>& t = s.time;
  if(t && *t >= 0. && *t <= double(K - 1) && *t == std::floor(*t)) return std::size_t(*t);
  if(s.painted_scale && *s.painted_scale == 0.) return std::size_t(0); // key-frame 0's weights everywhere
  return std::nullopt;
}

/// The preview: row one the key-frames and the in-betweens, row two vertex LERP.
inline Preview make_preview(const Plan& plan, const Mesh& reference, const std::vector<Mesh>& key_frames,
                            const Run_record& run, const std::vector<std::size_t>& selection,
                            const std::vector<isi_support::Positions>& method_points,
                            const std::vector<isi_support::Positions>& lerp_points,
                            const std::vector<std::vector<std::vector<double>>>& painted_weights)
{
  Preview preview;
  preview.title = plan.is_demo ? std::string("Isometric interpolation (blue) vs vertex LERP (orange): ") + Demo::DESCRIPTION
                               : "isometric_interpolation of " + std::to_string(key_frames.size()) + " key-frames";
  if(!plan.vertex_weights.empty())
    preview.title = "painted weights of " + std::to_string(key_frames.size()) + " key-frames, coloured by " +
                    weight_colour_legend(key_frames.size());
  for(Mesh::Face_index f : reference.faces()) {
    std::array<std::size_t, 3> t;
    int c = 0;
    for(Mesh::Vertex_index v : vertices_around_face(reference.halfedge(f), reference)) t[c++] = std::size_t(v);
    preview.triangles.push_back(t);
  }
  for(const Mesh& key_frame : key_frames) preview.view_shapes.push_back(isi_support::read_positions(key_frame));
  preview.row_titles = {"isometric", "vertex LERP"};
  preview.rows.resize(2);
  const std::size_t K = key_frames.size();
  auto key_panel = [&](std::size_t i) {
    Preview_panel p;
    p.points = isi_support::read_positions(key_frames[i]);
    p.label = "key-frame " + std::to_string(i);
    p.sublabel = plan.vertex_weights.empty() ? "t = " + std::to_string(i) : "";
    p.style = Preview_panel::KEY_FRAME;
    return p;
  };
  auto shape_panels = [&](std::size_t k) {
    const Shape_record& s = run.shapes[selection[k]];
    Preview_panel m, l;
    m.points = method_points[k];
    m.label = parameter_label(s);
    m.sublabel = "edge rms " + percent(s.method);
    m.style = Preview_panel::METHOD;
    m.warning = self_intersection_warning(s.method);
    if(!painted_weights[k].empty()) m.face_colours = weight_colours(preview.triangles, painted_weights[k]);
    l.points = lerp_points[k];
    l.label = "LERP " + parameter_label(s);
    l.sublabel = "edge rms " + percent(s.lerp);
    l.style = Preview_panel::LERP;
    l.warning = self_intersection_warning(s.lerp);
    if(const std::optional<std::size_t> key = key_frame_of(s, K)) {
      // The shape is the key-frame itself (both methods reproduce it): show it once.
      m.style = Preview_panel::KEY_FRAME;
      m.face_colours.clear();
      m.label = "key-frame " + std::to_string(*key);
      m.sublabel = parameter_label(s);
      preview.rows[0].push_back(m);
      preview.rows[1].push_back(std::nullopt);
    } else {
      preview.rows[0].push_back(m);
      preview.rows[1].push_back(l);
    }
  };
  const bool is_painted = !plan.vertex_weights.empty();
  if(plan.is_sequence) {
    for(std::size_t k = 0; k < selection.size(); ++k) shape_panels(k);
    // A painted sequence starts at key-frame 0 and ends at the painted blend: the other
    // key-frames follow, for comparison.
    for(std::size_t i = 1; is_painted && i < K; ++i) {
      preview.rows[0].push_back(key_panel(i));
      preview.rows[1].push_back(std::nullopt);
    }
  } else {
    // The key-frames in order with the in-between at its place along the sequence
    // (after them for a blend given by weights).
    const Shape_record& s = run.shapes.front();
    const double at = s.time ? *s.time : double(K);
    bool is_placed = false;
    for(std::size_t i = 0; i < K; ++i) {
      if(!is_placed && at < double(i)) { shape_panels(0); is_placed = true; }
      preview.rows[0].push_back(key_panel(i));
      preview.rows[1].push_back(std::nullopt);
    }
    if(!is_placed) shape_panels(0);
  }
  return preview;
}

/// The interpolation itself, for one choice of solver traits: one object per run, each member
/// function one step of it.
template <typename SolverTraits>
class Run
{
  typedef CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, SolverTraits> Interpolation;
  typedef Mesh::Property_map<Mesh::Vertex_index, std::vector<double>> Vertex_weight_map;

public:
  Run(const Arguments& a, const Plan& plan, const std::vector<Mesh>& key_frames,
      const std::vector<std::vector<double>>& painted_weights, Run_record& record)
    : m_a(a), m_plan(plan), m_key_frames(key_frames), m_painted_weights(painted_weights), m_record(record),
      m_shape(key_frames.front()), m_lerp(key_frames.front()), m_full_shape(key_frames.front()),
      // Edge indices are those of the reference in every copy: one map serves both shapes.
      m_target(m_shape.add_property_map<Mesh::Edge_index, CGAL::Isometric_interpolation::Edge_coordinates>(
                 "e:isi_blended_coordinates").first),
      // The weights of every vertex of the shape being made (vertex indices too are the
      // reference's); on the LERP mesh, which is never written (a writer could try to save them).
      m_vertex_weights(m_lerp.add_property_map<Mesh::Vertex_index, std::vector<double>>("v:isi_painted_weights").first)
  {
    for(const Mesh& key_frame : key_frames) m_key_positions.push_back(isi_support::read_positions(key_frame));
  }

  int operator()(Output_directory& output_directory, Clock::time_point start)
  {
    set_up();
    if(m_a.reduced) precompute_reduced_model();
    const std::vector<std::size_t> selection = preview_selection(m_plan.shapes.size());
    const bool shows_progress = m_plan.is_sequence && !m_a.is_quiet && is_stderr_a_terminal();
    output_directory.make();
    for(std::size_t k = 0; k < m_plan.shapes.size(); ++k) {
      if(shows_progress) std::cerr << "\rshape " << (k + 1) << "/" << m_plan.shapes.size() << std::flush;
      Shape_record s = make_shape(m_plan.shapes[k]);
      if(!m_plan.preview.empty() && std::find(selection.begin(), selection.end(), k) != selection.end())
        keep_for_preview(m_plan.shapes[k]);
      if(s.blend.number_of_clamped_faces > 0 && !m_a.is_quiet)
        std::cerr << (shows_progress ? "\n" : "") << "warning: " << parameter_label(s) << ": " << s.blend.number_of_clamped_faces
                  << " faces had blended lengths violating the triangle inequality and were clamped\n";
      m_record.shapes.push_back(std::move(s));
    }
    if(shows_progress) std::cerr << "\n";
    if(!m_plan.preview.empty())
      write_text_atomically(m_plan.preview,
                            render_svg(make_preview(m_plan, m_key_frames.front(), m_key_frames, m_record, selection,
                                                    m_method_points, m_lerp_points, m_preview_weights)),
                            std::cout);
    m_record.total_seconds = seconds_since(start);
    if(!m_plan.report.empty()) write_text_atomically(m_plan.report, to_json(m_record), std::cout);
    return 0;
  }

private:
  /// The interpolation of the key-frames; what the library refuses is bad input, named by its file.
  void set_up()
  {
    const Clock::time_point clock = Clock::now();
    try {
      m_interpolation.emplace(m_key_frames.front(), m_a.options);
    } catch(const CGAL::Isometric_interpolation::Invalid_input& e) {
      throw Usage_error(m_plan.key_frames[0] + ": " + e.what());
    }
    for(std::size_t i = 0; i < m_key_frames.size(); ++i) {
      try {
        m_interpolation->add_key_frame(m_key_frames[i]);
      } catch(const CGAL::Isometric_interpolation::Invalid_input& e) {
        std::string message = m_plan.key_frames[i] + ": " + e.what();
        if(i > 0 && message.find("connectivity") != std::string::npos)
          message += " (the reference mesh is the first key-frame, " + m_plan.key_frames[0] + ")";
        throw Usage_error(message);
      }
    }
    m_record.set_up_seconds = seconds_since(clock);
    m_record.number_of_components = m_interpolation->number_of_connected_components();
  }

  /// The interactive mode: the reduced model of what the run asks for (blend weights: the convex
  /// hull; times: the time curve), and with --reduced-check a second object for the full solves.
  void precompute_reduced_model()
  {
    CGAL::Isometric_interpolation::Reduced_model_options reduced_options = m_a.reduced_options;
    const bool is_hull = m_plan.shapes.front().weights.has_value();
    reduced_options.domain = is_hull ? CGAL::Isometric_interpolation::Reduced_domain::CONVEX_HULL
                                     : CGAL::Isometric_interpolation::Reduced_domain::TIME_CURVE;
    m_record.reduced_domain = is_hull ? "convex_hull" : "time_curve";
    if(!m_a.is_quiet) std::cerr << "precomputing the reduced model...\n";
    m_record.reduced_model = m_interpolation->precompute_reduced_model(reduced_options);
    if(!m_a.reduced_check) return;
    m_full.emplace(m_key_frames.front(), m_a.options);
    for(const Mesh& key_frame : m_key_frames) m_full->add_key_frame(key_frame);
    m_diagonal = isi_support::bounding_box_diagonal(m_key_frames.front());
  }

  /// The weights of every vertex for `entry`: w_v(s) = (1 - s) e_0 + s w_v for a painted blend
  /// (key-frame 0 at s = 0, the painted blend at s = 1), the global weights otherwise.
  void set_vertex_weights(const Plan::Shape& entry, Shape_record& s)
  {
    if(entry.painted_scale) {
      const double scale = *entry.painted_scale;
      std::size_t index = 0;
      for(Mesh::Vertex_index v : m_shape.vertices()) {
        std::vector<double>& w = m_vertex_weights[v];
        w = m_painted_weights[index++];
        for(double& x : w) x *= scale;
        w[0] += 1. - scale;
      }
    } else {
      s.weights = entry.weights ? *entry.weights : m_interpolation->time_weights(*entry.time);
      for(Mesh::Vertex_index v : m_shape.vertices()) m_vertex_weights[v] = s.weights;
    }
  }

  /// One shape of the plan: made, compared with the full solve (--reduced-check), measured
  /// against vertex LERP, written.
  Shape_record make_shape(const Plan::Shape& entry)
  {
    Shape_record s;
    s.time = entry.time;
    s.painted_scale = entry.painted_scale;
    set_vertex_weights(entry, s);
    Clock::time_point clock = Clock::now();
    // A time goes to interpolate(): the reduced model of a cubic time curve is indexed by time.
    s.blend = entry.painted_scale ? m_interpolation->blend_painted(m_vertex_weights, m_shape)
              : entry.time        ? m_interpolation->interpolate(*entry.time, m_shape)
                                  : m_interpolation->blend(s.weights, m_shape);
    s.blend_seconds = seconds_since(clock);
    if(s.blend.used_reduced_model && !s.blend.reduced_model_is_certified && !m_a.is_quiet)
      std::cerr << "warning: the shape at " << parameter_label(s) << " is " << s.blend.reduced_model_choice << "\n";
    if(m_full) measure_reduced_deviation(entry, s);
    clock = Clock::now();
    make_lerp();
    measure_shapes(entry, s);
    s.measure_seconds = seconds_since(clock);
    if(!entry.file.empty()) {
      clock = Clock::now();
      write_mesh(entry.file, m_shape);
      s.file = entry.file;
      s.write_seconds = seconds_since(clock);
    }
    return s;
  }

  /// How far the reduced model's shape is from the full solve's, over the bounding-box diagonal.
  void measure_reduced_deviation(const Plan::Shape& entry, Shape_record& s)
  {
    if(entry.time) m_full->interpolate(*entry.time, m_full_shape);
    else m_full->blend(s.weights, m_full_shape);
    double sum = 0., worst = 0.;
    for(Mesh::Vertex_index v : m_shape.vertices()) {
      const double d2 = CGAL::squared_distance(m_shape.point(v), m_full_shape.point(v));
      sum += d2;
      worst = (std::max)(worst, d2);
    }
    s.reduced_deviation_rms = std::sqrt(sum / double(num_vertices(m_shape))) / m_diagonal;
    s.reduced_deviation_max = std::sqrt(worst) / m_diagonal;
  }

  /// Vertex LERP with the weights of every vertex, into the LERP mesh.
  void make_lerp()
  {
    isi_support::vertex_lerp(
      m_key_positions,
      [&](Eigen::Index v) -> const std::vector<double>& { return m_vertex_weights[Mesh::Vertex_index(Mesh::size_type(v))]; },
      m_lerp_positions);
    isi_support::write_positions(m_lerp_positions, m_lerp);
  }

  /// The errors of the shape and of LERP against the blended coordinates, and their
  /// self-intersections: the blend's report for the method, the library's function for LERP.
  void measure_shapes(const Plan::Shape& entry, Shape_record& s)
  {
    if(entry.painted_scale) m_interpolation->painted_coordinates(m_vertex_weights, m_target);
    else m_interpolation->blended_coordinates(s.weights, m_target);
    s.method = measure(m_shape, m_target);
    s.lerp = measure(m_lerp, m_target);
    if(m_a.options.count_self_intersections) {
      s.method.self_intersecting_face_pairs = s.blend.number_of_self_intersecting_face_pairs;
      s.lerp.self_intersecting_face_pairs = CGAL::Isometric_interpolation::count_self_intersecting_face_pairs(m_lerp);
    }
  }

  /// The positions (and painted weights) of a shape that the preview shows.
  void keep_for_preview(const Plan::Shape& entry)
  {
    m_method_points.push_back(isi_support::read_positions(m_shape));
    m_lerp_points.push_back(m_lerp_positions);
    m_preview_weights.emplace_back();
    if(entry.painted_scale)
      for(Mesh::Vertex_index v : m_shape.vertices()) m_preview_weights.back().push_back(m_vertex_weights[v]);
  }

  const Arguments& m_a;
  const Plan& m_plan;
  const std::vector<Mesh>& m_key_frames;
  const std::vector<std::vector<double>>& m_painted_weights;
  Run_record& m_record;
  std::optional<Interpolation> m_interpolation, m_full; // m_full: --reduced-check only
  double m_diagonal = 1.;
  Mesh m_shape, m_lerp, m_full_shape;
  Target_map m_target;
  Vertex_weight_map m_vertex_weights;
  std::vector<isi_support::Positions> m_key_positions; // for vertex LERP
  isi_support::Positions m_lerp_positions;
  std::vector<isi_support::Positions> m_method_points, m_lerp_points;
  std::vector<std::vector<std::vector<double>>> m_preview_weights; // per shape of the preview, its painted weights
};

/// The worst rms edge-length error over the shapes that are not key-frames.
inline double worst_rms(const Run_record& run, bool is_lerp)
{
  double worst = 0.;
  for(const Shape_record& s : run.shapes) {
    const Measured_errors& m = is_lerp ? s.lerp : s.method;
    if(m.errors) worst = (std::max)(worst, m.errors->edge_length_rms);
  }
  return worst;
}

/// How to run this same tool again from where it was run: its bare name when the PATH finds this
/// very binary, else the path it was run by (a fresh clone's build/bin/... is on no PATH).
inline std::string invocation(const char* argv0, const std::string& program)
{
  namespace fs = std::filesystem;
  const std::string given = argv0 != nullptr ? argv0 : "";
  if(given.empty()) return program;
  std::error_code ec;
  fs::path self = "/proc/self/exe";
  if(!fs::exists(self, ec)) self = given.find('/') != std::string::npos ? fs::path(given) : fs::path();
  if(const char* path = std::getenv("PATH"); path != nullptr && !self.empty()) {
    std::istringstream dirs(path);
    std::string dir;
    while(std::getline(dirs, dir, ':')) {
      const fs::path candidate = fs::path(dir.empty() ? "." : dir) / program;
      if(!fs::is_regular_file(candidate, ec)) continue;
      // The first hit is what the shell would run; it is either this binary or another one.
      if(fs::equivalent(candidate, self, ec)) return program;
      break;
    }
  }
  if(given.find('/') == std::string::npos) return program; // found by the shell, yet not by the lookup above
  // Quoted for a shell when the path has characters a shell would split or expand.
  if(given.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789/._-+") == std::string::npos)
    return given;
  std::string quoted = "'";
  for(char c : given) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline void print_summary(const Plan& plan, const Run_record& run, const std::string& tool, std::ostream& out)
{
  const auto at = [](double x) { std::ostringstream o; o.precision(3); o << 100. * x << " %"; return o.str(); };
  if(plan.is_demo) {
    const Shape_record& middle = run.shapes[run.shapes.size() / 2];
    out << "Isometric shape interpolation demo: " << Demo::DESCRIPTION << " (" << run.number_of_faces << " faces).\n"
        << "  key-frames:  " << plan.key_frames[0] << ", " << plan.key_frames[1] << "\n"
        << "  in-betweens: " << run.shapes.front().file << " ... " << run.shapes.back().file << " (" << run.shapes.size()
        << " shapes, t = 0 ... 1)\n"
        << "  preview:     " << plan.preview << "\n"
        << "  report:      " << plan.report << "\n"
        << "Edge-length error (rms over the edges, relative to the blended lengths):\n"
        << "  at " << parameter_label(middle) << ":        isometric " << percent(middle.method) << "   vertex LERP "
        << percent(middle.lerp) << "\n"
        << "  worst in-between: isometric " << at(worst_rms(run, false)) << "   vertex LERP " << at(worst_rms(run, true)) << "\n"
        << "Your own key-frames: " << tool << " -n 7 -o DIR --preview DIR/preview.svg A.off B.off\n";
    return;
  }
  if(plan.is_sequence) {
    out << run.shapes.size() << " shapes";
    if(!plan.output_directory.empty()) out << " written to " << run.shapes.front().file << " ... " << run.shapes.back().file;
    out << "; edge-length error rms at worst " << at(worst_rms(run, false)) << " (vertex LERP " << at(worst_rms(run, true)) << ")\n";
  } else {
    const Shape_record& s = run.shapes.front();
    out << (s.file.empty() ? std::string("computed") : "wrote " + s.file) << " at " << parameter_label(s)
        << ": edge-length error rms " << percent(s.method) << " (vertex LERP " << percent(s.lerp) << ")\n";
  }
  if(run.reduced_model) {
    const CGAL::Isometric_interpolation::Reduced_model_report& r = *run.reduced_model;
    double seconds = 0., worst = -1.;
    std::size_t from_model = 0, uncertified = 0;
    for(const Shape_record& s : run.shapes) {
      seconds += s.blend_seconds;
      if(s.blend.used_reduced_model) ++from_model;
      if(s.blend.used_reduced_model && !s.blend.reduced_model_is_certified) ++uncertified;
      if(s.reduced_deviation_max) worst = (std::max)(worst, *s.reduced_deviation_max);
    }
    out << "reduced model (" << run.reduced_domain << (r.uses_reduced_solve ? ", a reduced solve" : "")
        << "): " << r.number_of_samples << " full in-betweens, " << r.number_of_modes << " modes, precomputed in " << r.seconds
        << " s, ";
    if(std::isnan(r.estimated_max_deviation)) out << "no estimate of its deviation";
    else out << "estimated deviation " << r.estimated_max_deviation;
    out << (r.reached_tolerance ? ""
                                : r.uses_reduced_solve ? " (above the tolerance, measured at full in-betweens it was not built from)"
                                                       : " (above the tolerance: the sample budget ran out)")
        << "; " << from_model << " of "
        << run.shapes.size() << " shapes from it";
    if(uncertified > 0) out << " (" << uncertified << " above its tolerance)";
    out << ", " << 1e3 * seconds / double(run.shapes.size()) << " ms per shape";
    if(worst >= 0.) out << "; largest deviation from the full solve " << worst << " of the diagonal";
    out << "\n";
  }
}

inline std::string version_text()
{
  std::string solvers;
  for(const std::string& s : available_solvers()) solvers += (solvers.empty() ? "" : ", ") + s;
  std::ostringstream out;
  out << "isometric_interpolation " << ISI_VERSION << " (CGAL " << CGAL_VERSION_STR << ", Eigen " << EIGEN_WORLD_VERSION
      << "." << EIGEN_MAJOR_VERSION << "." << EIGEN_MINOR_VERSION << "; solvers: " << solvers << ")\n";
  return out.str();
}

/// 2 for bad usage or bad input: the tool's checks, a refused key-frame file (its message starts
/// with the file name), what the library refuses; 3 for a solve that failed (the input was
/// accepted: other options may succeed); 1 for anything else (Write_error).
inline int exit_status_of(const std::exception& e)
{
  namespace ISI = CGAL::Isometric_interpolation;
  if(dynamic_cast<const Usage_error*>(&e) != nullptr || dynamic_cast<const Key_frame_file_error*>(&e) != nullptr ||
     dynamic_cast<const ISI::Invalid_input*>(&e) != nullptr)
    return 2;
  if(dynamic_cast<const ISI::Numerical_failure*>(&e) != nullptr) return 3;
  return 1;
}

inline int main_with_exit_codes(int argc, char* argv[])
{
  const Clock::time_point start = Clock::now();
  isi_support::limit_solver_threads_for_this_program();
  const std::string program = "isometric_interpolation";
  try {
    const Arguments a = parse_command_line(argc, argv);
    if(a.wants_help) { std::cout << help_text(program); return 0; }
    if(a.wants_version) { std::cout << version_text(); return 0; }
    const Plan plan = make_plan(a);
    isi_support::remove_temporaries_on_signals();

    Run_record record;
    record.version = ISI_VERSION;
    record.is_demo = plan.is_demo;
    record.key_frames = plan.key_frames;
    record.curve = curve_name(a.options.time_curve);
    record.phi = phi_name(a.options.in_plane_angle);
    record.placement = placement_name(a.options.placement);
    record.solver = a.solver;
    record.refinement_iterations = a.options.refinement_iterations;
    record.frame_solver = isi_support::frame_solver_name(a.options.frame_solver);
    record.polish = a.options.polish;
    record.polish_iterations = a.options.polish_iterations;
    record.bending_weight = a.options.bending_weight;
    record.self_intersections = a.options.count_self_intersections;

    Clock::time_point clock = Clock::now();
    Output_directory output_directory(plan.output_directory); // made when first needed
    std::vector<Mesh> key_frames(plan.key_frames.size());
    std::vector<std::vector<double>> painted_weights;
    if(plan.is_demo) {
      const std::vector<isi_support::Triangle_soup> soups = Demo::key_frames();
      output_directory.make();
      for(std::size_t i = 0; i < soups.size(); ++i) {
        key_frames[i] = isi_support::to_mesh<Mesh>(soups[i]);
        write_mesh(plan.key_frames[i], key_frames[i]);
      }
    } else {
      for(std::size_t i = 0; i < key_frames.size(); ++i) read_key_frame(plan.key_frames[i], key_frames[i]);
    }
    // Before anything is computed or written: the weights are checked against the key-frames.
    if(!plan.vertex_weights.empty())
      painted_weights = read_vertex_weights(plan.vertex_weights, num_vertices(key_frames[0]), key_frames.size());
    record.read_seconds = seconds_since(clock);
    record.number_of_vertices = num_vertices(key_frames[0]);
    record.number_of_faces = num_faces(key_frames[0]);
    record.number_of_edges = num_edges(key_frames[0]);

    const int status = with_solver(a.solver, [&](auto tag) {
      return Run<typename decltype(tag)::type>(a, plan, key_frames, painted_weights, record)(output_directory, start);
    });
    output_directory.keep();
    // The demo's summary is its main output; elsewhere stdout is kept for `--report -`.
    if(!a.is_quiet) print_summary(plan, record, invocation(argc > 0 ? argv[0] : nullptr, program), plan.is_demo && plan.report != "-" ? std::cout : std::cerr);
    return status;
  } catch(const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return exit_status_of(e);
  }
}

} // namespace ISI_tool

int main(int argc, char* argv[])
{
  return ISI_tool::main_with_exit_codes(argc, argv);
}
