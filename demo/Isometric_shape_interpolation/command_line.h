// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_COMMAND_LINE_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_COMMAND_LINE_H

// The command line of `isometric_interpolation`: one table of options (name, value, help,
// what it sets), from which both the parser and the help text are made, so that a new
// option is one line of the table.

#include <isi_support/errors.h>
#include <isi_support/frame_solver_names.h>
#include <isi_support/write_mesh.h>

#include <CGAL/Isometric_shape_interpolation/Options.h>
#include <CGAL/Isometric_shape_interpolation/Reduced_model.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ISI_tool {

/// Bad usage or bad input: the tool prints "error: " + what() and exits with status 2.
using isi_support::Usage_error;

/// The names `--solver` accepts in this build (the instantiations `solvers.h` dispatches to).
inline std::vector<std::string> available_solvers()
{
  std::vector<std::string> names{"ldlt", "sparselu"};
#ifdef CGAL_ISI_HAS_CHOLMOD
  names.push_back("cholmod");
#endif
  return names;
}

/// The library's options as the tool sets them before the command line: its report counts
/// self-intersections unless --no-self-intersections.
inline CGAL::Isometric_interpolation::Options tool_options()
{
  CGAL::Isometric_interpolation::Options options;
  options.count_self_intersections = true;
  return options;
}

/// Everything the command line says.
struct Arguments
{
  std::vector<std::string> key_frames;
  std::optional<double> time;
  std::optional<std::vector<double>> weights;
  std::optional<std::size_t> frames;
  std::string vertex_weights;         // empty: none given
  std::string output;                 // empty: none given
  std::optional<std::string> format;  // extension of the frames written with -n
  std::string report;                 // empty: none; "-": standard output
  std::string preview;                // empty: none
  std::string solver = "ldlt";
  CGAL::Isometric_interpolation::Options options = tool_options();
  bool reduced = false;       // --reduced: the shapes from the reduced model
  bool reduced_check = false; // --reduced-check: and each compared with the full solve
  // --reduced-tolerance and --reduced-uncertified: the reduced model's tolerance, and whether it
  // is used where it could not reach it.
  CGAL::Isometric_interpolation::Reduced_model_options reduced_options;
  bool is_quiet = false;
  bool wants_help = false;
  bool wants_version = false;
};

namespace command_line_internal {

inline double parse_number(const std::string& option, const std::string& value)
{
  const char* begin = value.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(begin, &end);
  if(end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(x))
    throw Usage_error(option + ": '" + value + "' is not a finite number");
  return x;
}

inline std::size_t parse_count(const std::string& option, const std::string& value, std::size_t minimum)
{
  const char* begin = value.c_str();
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(begin, &end, 10);
  if(end == begin || *end != '\0' || errno == ERANGE || n < static_cast<long long>(minimum)) {
    std::ostringstream out;
    out << option << ": '" << value << "' is not an integer >= " << minimum;
    throw Usage_error(out.str());
  }
  return static_cast<std::size_t>(n);
}

inline std::vector<double> parse_list(const std::string& option, const std::string& value)
{
  std::vector<double> list;
  std::size_t begin = 0;
  while(true) {
    const std::size_t comma = value.find(',', begin);
    list.push_back(parse_number(option, value.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin)));
    if(comma == std::string::npos) break;
    begin = comma + 1;
  }
  return list;
}

/// One of `choices` (name, value) by name; the message lists them all.
template <typename T>
T parse_choice(const std::string& option, const std::string& value, const std::vector<std::pair<std::string, T>>& choices)
{
  std::string names;
  for(const auto& c : choices) {
    if(c.first == value) return c.second;
    names += (names.empty() ? "" : ", ") + c.first;
  }
  throw Usage_error(option + ": '" + value + "' is not one of " + names);
}

inline std::string parse_solver(const std::string& option, const std::string& value)
{
  std::vector<std::pair<std::string, std::string>> choices;
  for(const std::string& name : available_solvers()) choices.push_back({name, name});
  return parse_choice(option, value, choices);
}

} // namespace command_line_internal

/// One option of the table.
struct Option_spec
{
  const char* short_name; // "-t", or nullptr
  const char* long_name;  // "--time"
  const char* value_name; // "T", or nullptr for a flag
  const char* help;
  std::function<void(Arguments&, const std::string& option, const std::string& value)> apply;
};

/// The options, in the order of the help text: the library's options (`--curve` to
/// `--bending-weight`, the manual's section isi_options) and the tool's own.
inline const std::vector<Option_spec>& option_table()
{
  namespace in = command_line_internal;
  typedef CGAL::Isometric_interpolation::Time_curve TC;
  typedef CGAL::Isometric_interpolation::In_plane_angle PM;
  typedef CGAL::Isometric_interpolation::Placement PL;
  static const std::vector<Option_spec> table = {
    {"-t", "--time", "T", "one in-between at T along the key-frame sequence (default 0.5 for two key-frames, "
                          "the middle of the sequence otherwise); T outside [0, K-1] extrapolates",
     [](Arguments& a, const std::string& o, const std::string& v) { a.time = in::parse_number(o, v); }},
    {"-w", "--weights", "W0,W1,...", "one in-between with these blend weights, one per key-frame, summing to 1 "
                                     "(negative weights extrapolate)",
     [](Arguments& a, const std::string& o, const std::string& v) { a.weights = in::parse_list(o, v); }},
    {nullptr, "--vertex-weights", "FILE", "painted weights: one line per vertex, in the key-frames' vertex order, "
                                          "with one weight per key-frame, summing to 1 ('#' starts a comment); "
                                          "one shape, the painted blend, or with -n N the sequence from key-frame 0 "
                                          "to it (the weights scaled from key-frame 0's)",
     [](Arguments& a, const std::string&, const std::string& v) { a.vertex_weights = v; }},
    {"-n", "--frames", "N", "N shapes evenly spaced over [0, K-1], both ends included (N >= 2)",
     [](Arguments& a, const std::string& o, const std::string& v) { a.frames = in::parse_count(o, v, 2); }},
    {"-o", "--output", "PATH", "a file for one shape (format from the extension: .off .obj .ply .stl); "
                               "a directory for -n (frame_0000.off, frame_0001.off, ...)",
     [](Arguments& a, const std::string&, const std::string& v) { a.output = v; }},
    {nullptr, "--format", "EXT", "the format of the files written with -n: off (default), obj, ply or stl",
     [](Arguments& a, const std::string& o, const std::string& v) {
       std::vector<std::pair<std::string, std::string>> choices;
       for(const std::string& f : isi_support::mesh_file_formats()) choices.push_back({f, f});
       a.format = in::parse_choice(o, v, choices);
     }},
    {nullptr, "--curve", "linear|cubic", "time curve through the key-frames (default linear; cubic: Catmull-Rom)",
     [](Arguments& a, const std::string& o, const std::string& v) {
       a.options.time_curve = in::parse_choice<TC>(o, v, {{"linear", TC::PIECEWISE_LINEAR}, {"cubic", TC::CATMULL_ROM}});
     }},
    {nullptr, "--phi", "consistent|blended", "in-plane angles recomputed from the blended lengths (default) "
                                             "or blended like the dihedral angles (the paper's)",
     [](Arguments& a, const std::string& o, const std::string& v) {
       a.options.in_plane_angle = in::parse_choice<PM>(o, v, {{"consistent", PM::CONSISTENT}, {"blended", PM::BLENDED}});
     }},
    {nullptr, "--placement", "align|anchor", "rigid placement: blend of the alignments to the key-frames (default) "
                                             "or blended anchor frame (the paper's)",
     [](Arguments& a, const std::string& o, const std::string& v) {
       a.options.placement = in::parse_choice<PL>(o, v, {{"align", PL::KEY_FRAME_ALIGNMENT}, {"anchor", PL::ANCHOR}});
     }},
    {nullptr, "--refine", "N", "linear refinement iterations after the first reconstruction (default 0)",
     [](Arguments& a, const std::string& o, const std::string& v) {
       a.options.refinement_iterations = static_cast<unsigned int>(in::parse_count(o, v, 0));
     }},
    {nullptr, "--frame-solver", "auto|cg|direct", "frame solve: the cheaper of the two for each in-between (default), "
                                                  "conjugate gradients with a constant factorization, or a "
                                                  "factorization per in-between (the paper's)",
     [](Arguments& a, const std::string& o, const std::string& v) {
       typedef CGAL::Isometric_interpolation::Frame_solver FS;
       a.options.frame_solver =
         in::parse_choice<FS>(o, v, isi_support::frame_solver_choices());
     }},
    {nullptr, "--polish", nullptr, "polish each in-between by nonlinear least squares (lengths and bending)",
     [](Arguments& a, const std::string&, const std::string&) { a.options.polish = true; }},
    {nullptr, "--polish-iterations", "N", "maximum polish iterations (default 10; implies --polish)",
     [](Arguments& a, const std::string& o, const std::string& v) {
       a.options.polish = true;
       a.options.polish_iterations = static_cast<unsigned int>(in::parse_count(o, v, 1));
     }},
    {nullptr, "--bending-weight", "MU", "weight of bending against lengths in the polish (default 1e-3; implies --polish)",
     [](Arguments& a, const std::string& o, const std::string& v) {
       a.options.polish = true;
       a.options.bending_weight = in::parse_number(o, v);
       if(!(a.options.bending_weight >= 0.)) throw Usage_error(o + ": MU must be non-negative, not '" + v + "'");
     }},
    {nullptr, "--solver", "NAME", "sparse solver; this build has: ldlt (default), sparselu"
#ifdef CGAL_ISI_HAS_CHOLMOD
                                  ", cholmod"
#endif
     , [](Arguments& a, const std::string& o, const std::string& v) { a.solver = in::parse_solver(o, v); }},
    {nullptr, "--report", "FILE|-", "JSON report: per shape its parameter or weights, edge-length and dihedral "
                                    "errors against the blended coordinates, flipped faces and self-intersecting "
                                    "face pairs, the same for vertex LERP, the polish's iterations, "
                                    "factorizations and energies, timings",
     [](Arguments& a, const std::string&, const std::string& v) { a.report = v; }},
    {nullptr, "--no-self-intersections", nullptr, "do not look for self-intersections (faster on large meshes; "
                                                  "the report then gives null for them)",
     [](Arguments& a, const std::string&, const std::string&) { a.options.count_self_intersections = false; }},
    {nullptr, "--reduced", nullptr, "interactive mode: precompute the reduced model of the in-betweens (of the time "
                                    "curve for -n and -t, of the convex hull of the key-frames for -w) and make every "
                                    "shape from it; the report gives the precomputation and every shape's time",
     [](Arguments& a, const std::string&, const std::string&) { a.reduced = true; }},
    {nullptr, "--reduced-check", nullptr, "with --reduced (which it implies): also make every shape by the full solve "
                                          "and report its deviation (rms and largest vertex distance over the "
                                          "bounding-box diagonal of key-frame 0)",
     [](Arguments& a, const std::string&, const std::string&) { a.reduced = a.reduced_check = true; }},
    {nullptr, "--reduced-tolerance", "TOL", "with --reduced (which it implies): the largest vertex deviation from the "
                                            "full solve, over the bounding-box diagonal, that the precomputation aims at "
                                            "(default 1e-3); where it cannot reach it (the sample budget ran out), "
                                            "the shapes are full solves",
     [](Arguments& a, const std::string& o, const std::string& v) {
       a.reduced = true;
       a.reduced_options.tolerance = in::parse_number(o, v);
     }},
    {nullptr, "--reduced-uncertified", nullptr, "with --reduced (which it implies): make also the shapes from the reduced "
                                                "model where it is above its tolerance, each with a warning on stderr",
     [](Arguments& a, const std::string&, const std::string&) { a.reduced = a.reduced_options.accept_uncertified = true; }},
    {nullptr, "--preview", "FILE.svg", "a picture of the key-frames, the shapes produced and their vertex LERP",
     [](Arguments& a, const std::string&, const std::string& v) { a.preview = v; }},
    {"-q", "--quiet", nullptr, "no progress and no summary on stderr (errors are still printed)",
     [](Arguments& a, const std::string&, const std::string&) { a.is_quiet = true; }},
    {"-h", "--help", nullptr, "this help",
     [](Arguments& a, const std::string&, const std::string&) { a.wants_help = true; }},
    {nullptr, "--version", nullptr, "the version",
     [](Arguments& a, const std::string&, const std::string&) { a.wants_version = true; }},
  };
  return table;
}

/// Parses argv: options anywhere (`-t 0.5`, `--time 0.5`, `--time=0.5`), "--" ends them,
/// everything else is a key-frame file.
/// \throws Usage_error on an unknown option, a missing or bad value
inline Arguments parse_command_line(int argc, const char* const argv[])
{
  Arguments a;
  bool are_options_over = false;
  for(int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if(are_options_over || arg.size() < 2 || arg[0] != '-') { a.key_frames.push_back(arg); continue; }
    if(arg == "--") { are_options_over = true; continue; }
    const std::size_t equal = arg.rfind("--", 0) == 0 ? arg.find('=') : std::string::npos;
    const std::string name = arg.substr(0, equal);
    const Option_spec* spec = nullptr;
    for(const Option_spec& s : option_table())
      if(name == s.long_name || (s.short_name != nullptr && name == s.short_name)) spec = &s;
    if(spec == nullptr) throw Usage_error("unknown option '" + arg + "' (see --help)");
    std::string value;
    if(spec->value_name != nullptr) {
      if(equal != std::string::npos) value = arg.substr(equal + 1);
      else if(i + 1 < argc) value = argv[++i];
      else throw Usage_error(name + " needs a value " + spec->value_name);
    } else if(equal != std::string::npos) {
      throw Usage_error(name + " takes no value");
    }
    spec->apply(a, name, value);
  }
  return a;
}

/// The help text, made from the table.
inline std::string help_text(const std::string& program)
{
  std::ostringstream out;
  out << "usage: " << program << " [OPTIONS] KEY_FRAME_0 KEY_FRAME_1 [KEY_FRAME_2 ...]\n"
      << "       " << program << " [OPTIONS]            (no key-frame: the demo)\n\n"
      << "Isometric shape interpolation (Baek, Lim and Lee 2015) of key-frame meshes that share their\n"
      << "connectivity (.off .obj .ply .stl). Without -t, -w or -n: one in-between at the default time.\n"
      << "Without key-frames: the demo, a tube bending by 270 degrees, written to ./isometric_interpolation_demo/.\n\n"
      << "options:\n";
  for(const Option_spec& s : option_table()) {
    std::string head = "  ";
    head += s.short_name != nullptr ? std::string(s.short_name) + ", " : "    ";
    head += s.long_name;
    if(s.value_name != nullptr) head += std::string(" ") + s.value_name;
    out << head;
    // Wrap the help at about 100 columns, aligned after the option column.
    const std::size_t column = 32;
    std::size_t at = head.size();
    if(at + 1 >= column) { out << "\n"; at = 0; }
    out << std::string(column - at, ' ');
    std::istringstream words(s.help);
    std::string word;
    std::size_t width = column;
    bool is_first = true;
    while(words >> word) {
      if(!is_first && width + 1 + word.size() > 104) { out << "\n" << std::string(column, ' '); width = column; is_first = true; }
      out << (is_first ? "" : " ") << word;
      width += (is_first ? 0 : 1) + word.size();
      is_first = false;
    }
    out << "\n";
  }
  out << "\nexit status: 0 on success, 2 on bad usage or bad input (the message starts with 'error:'),\n"
      << "3 when a solve failed numerically, 1 on any other failure. Files are written under a temporary\n"
      << "name, then renamed.\n"
      << "threads: OpenBLAS runs one thread and OpenMP adjusts its teams, unless OPENBLAS_NUM_THREADS,\n"
      << "OMP_NUM_THREADS or OMP_DYNAMIC is set in the environment.\n";
  return out.str();
}

} // namespace ISI_tool

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_COMMAND_LINE_H
