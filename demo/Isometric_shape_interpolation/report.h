// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_REPORT_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_REPORT_H

// What a run of the tool measured, and its JSON form (`--report`). Errors are relative edge
// lengths (fractions, not percent) and dihedral angles in radians, measured against the
// blended coordinates of each shape, for the method and for vertex LERP, as
// `CGAL::Isometric_interpolation::measure_distortion()` computes them (the manual's section
// isi_usage_class); with them the quality certificate of each (section isi_usage_certificate).

#include <CGAL/Isometric_shape_interpolation.h>
#include <CGAL/Isometric_shape_interpolation/measure_distortion.h>

#include <isi_support/frame_solver_names.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ISI_tool {

/// What was measured of one shape: its errors, empty when the shape could not be measured (a
/// degenerate face, which vertex LERP produces easily; `problem` then says why), with the faces
/// on a fold among them, and the self-intersecting face pairs (empty with --no-self-intersections).
struct Measured_errors
{
  std::optional<CGAL::Isometric_interpolation::Distortion> errors;
  std::string problem;
  std::optional<std::size_t> self_intersecting_face_pairs;
};

struct Shape_record
{
  std::optional<double> time;  // the parameter along the sequence, if the shape has one
  std::vector<double> weights; // the blend weights (from the time, or given); empty for a painted blend
  std::optional<double> painted_scale; // a painted blend: the painted weights' scale from key-frame 0's
  std::string file;            // where it was written ("" if nowhere)
  // What the blend reports: clamped faces, conjugate-gradient iterations of the frame solve
  // (0: direct solve) and its fallback, the polish's iterations, factorizations (one per damping
  // attempt: its cost), its choice of factorization and energies.
  CGAL::Isometric_interpolation::Report blend;
  Measured_errors method, lerp;
  // With --reduced-check: rms and largest vertex distance to the full solve / bounding-box diagonal.
  std::optional<double> reduced_deviation_rms, reduced_deviation_max;
  double blend_seconds = 0., measure_seconds = 0., write_seconds = 0.;
};

struct Run_record
{
  std::string version;
  std::vector<std::string> key_frames;
  bool is_demo = false;
  std::size_t number_of_vertices = 0, number_of_faces = 0, number_of_edges = 0, number_of_components = 0;
  std::string curve, phi, placement, solver;
  unsigned int refinement_iterations = 0;
  std::string frame_solver;
  bool polish = false;
  unsigned int polish_iterations = 0;
  double bending_weight = 0.;
  bool self_intersections = true;
  // With --reduced: what the precomputation reported, and the domain it covers.
  std::optional<CGAL::Isometric_interpolation::Reduced_model_report> reduced_model;
  std::string reduced_domain;
  double read_seconds = 0., set_up_seconds = 0., total_seconds = 0.;
  std::vector<Shape_record> shapes;
};

namespace report_internal {

inline std::string number(double x)
{
  if(!std::isfinite(x)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.10g", x);
  return buffer;
}

inline std::string string(const std::string& s)
{
  std::string out = "\"";
  for(unsigned char c : s) {
    if(c == '"' || c == '\\') { out += '\\'; out += char(c); }
    else if(c < 0x20) { char b[8]; std::snprintf(b, sizeof(b), "\\u%04x", c); out += b; }
    else out += char(c);
  }
  return out + "\"";
}

inline std::string list(const std::vector<double>& values)
{
  std::string out = "[";
  for(std::size_t k = 0; k < values.size(); ++k) out += (k ? ", " : "") + number(values[k]);
  return out + "]";
}

inline std::string errors(const Measured_errors& m)
{
  const std::string certificate =
    ", \"flipped_faces\": " + (m.errors ? std::to_string(m.errors->number_of_flipped_faces) : std::string("null")) +
    ", \"self_intersecting_face_pairs\": " +
    (m.self_intersecting_face_pairs ? std::to_string(*m.self_intersecting_face_pairs) : std::string("null"));
  if(!m.errors)
    return "{\"edge_length\": null, \"dihedral\": null, \"problem\": " + string(m.problem) + certificate + "}";
  const CGAL::Isometric_interpolation::Distortion& e = *m.errors;
  return "{\"edge_length\": {\"mean\": " + number(e.edge_length_mean) + ", \"rms\": " + number(e.edge_length_rms) +
         ", \"max\": " + number(e.edge_length_max) + "}, \"dihedral\": {\"mean\": " + number(e.dihedral_mean) +
         ", \"max\": " + number(e.dihedral_max) + "}" + certificate + "}";
}

} // namespace report_internal

/// The JSON text of a run.
inline std::string to_json(const Run_record& run)
{
  namespace in = report_internal;
  std::ostringstream out;
  out << "{\n  \"tool\": \"isometric_interpolation\",\n  \"version\": " << in::string(run.version) << ",\n"
      << "  \"units\": {\"edge_length\": \"relative error |l - l*| / l*\", \"dihedral\": \"radians\", \"time\": \"seconds\"},\n"
      << "  \"demo\": " << (run.is_demo ? "true" : "false") << ",\n  \"key_frames\": [";
  for(std::size_t i = 0; i < run.key_frames.size(); ++i) out << (i ? ", " : "") << in::string(run.key_frames[i]);
  out << "],\n  \"mesh\": {\"vertices\": " << run.number_of_vertices << ", \"faces\": " << run.number_of_faces
      << ", \"edges\": " << run.number_of_edges << ", \"components\": " << run.number_of_components << "},\n"
      << "  \"options\": {\"curve\": " << in::string(run.curve) << ", \"phi\": " << in::string(run.phi)
      << ", \"placement\": " << in::string(run.placement) << ", \"refine\": " << run.refinement_iterations
      << ", \"solver\": " << in::string(run.solver) << ", \"frame_solver\": " << in::string(run.frame_solver)
      << ", \"polish\": " << (run.polish ? "true" : "false") << ", \"polish_iterations\": " << run.polish_iterations
      << ", \"bending_weight\": " << in::number(run.bending_weight)
      << ", \"self_intersections\": " << (run.self_intersections ? "true" : "false") << "},\n";
  if(run.reduced_model) {
    const CGAL::Isometric_interpolation::Reduced_model_report& r = *run.reduced_model;
    out << "  \"reduced_model\": {\"domain\": " << in::string(run.reduced_domain) << ", \"precompute_seconds\": "
        << in::number(r.seconds) << ", \"samples\": " << r.number_of_samples << ", \"modes\": " << r.number_of_modes
        << ", \"degrees\": [";
    for(std::size_t i = 0; i < r.degrees.size(); ++i) out << (i ? ", " : "") << r.degrees[i];
    out << "], \"estimated_max_deviation\": " << in::number(r.estimated_max_deviation)
        << ", \"reached_tolerance\": " << (r.reached_tolerance ? "true" : "false") << ", \"memory_bytes\": " << r.memory_bytes
        << ", \"uses_reduced_solve\": " << (r.uses_reduced_solve ? "true" : "false") << "},\n";
  }
  out
      << "  \"timings\": {\"read\": " << in::number(run.read_seconds) << ", \"set_up\": " << in::number(run.set_up_seconds)
      << ", \"total\": " << in::number(run.total_seconds) << "},\n  \"shapes\": [";
  for(std::size_t i = 0; i < run.shapes.size(); ++i) {
    const Shape_record& s = run.shapes[i];
    out << (i ? "," : "") << "\n    {\"index\": " << i << ", \"time\": " << (s.time ? in::number(*s.time) : "null")
        << ", \"weights\": " << (s.painted_scale ? "null" : in::list(s.weights));
    if(s.painted_scale) {
      // The weights vary over the shape: the scale of the painted weights and the weights
      // that placed each connected component.
      out << ", \"painted\": {\"scale\": " << in::number(*s.painted_scale) << ", \"placement_weights\": [";
      for(std::size_t c = 0; c < s.blend.placement_weights.size(); ++c)
        out << (c ? ", " : "") << in::list(s.blend.placement_weights[c]);
      out << "]}";
    }
    out << ", \"file\": " << (s.file.empty() ? "null" : in::string(s.file))
        << ", \"clamped_faces\": " << s.blend.number_of_clamped_faces
        << ", \"frame_solver_iterations\": " << s.blend.frame_solver_iterations
        << ", \"frame_solver_used\": "
        << in::string(isi_support::frame_solver_name(s.blend.frame_solver_used))
        << ", \"frame_solver_choice\": " << in::string(s.blend.frame_solver_choice)
        << ", \"direct_frame_solver_fallback\": " << (s.blend.used_direct_frame_solver_fallback ? "true" : "false")
        << ", \"reduced_model\": {\"used\": " << (s.blend.used_reduced_model ? "true" : "false")
        << ", \"certified\": " << (s.blend.reduced_model_is_certified ? "true" : "false")
        << ", \"estimated_deviation\": " << in::number(s.blend.reduced_model_estimated_deviation)
        << ", \"choice\": " << in::string(s.blend.reduced_model_choice) << ", \"deviation\": "
        << (s.reduced_deviation_rms ? "{\"rms\": " + in::number(*s.reduced_deviation_rms) + ", \"max\": " +
                                        in::number(*s.reduced_deviation_max) + "}"
                                    : std::string("null"))
        << "}"
        << ", \"polish\": {\"iterations\": " << s.blend.polish_iterations
        << ", \"factorizations\": " << s.blend.polish_factorizations
        << ", \"solver_choice\": " << in::string(s.blend.polish_solver_choice) << ", \"initial_energy\": "
        << in::number(s.blend.polish_initial_energy) << ", \"final_energy\": " << in::number(s.blend.polish_final_energy) << "}"
        << ",\n     \"method\": " << in::errors(s.method)
        << ",\n     \"lerp\": " << in::errors(s.lerp)
        << ",\n     \"timings\": {\"blend\": " << in::number(s.blend_seconds) << ", \"measure\": "
        << in::number(s.measure_seconds) << ", \"write\": " << in::number(s.write_seconds) << "}}";
  }
  out << "\n  ]\n}\n";
  return out.str();
}

} // namespace ISI_tool

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_REPORT_H
