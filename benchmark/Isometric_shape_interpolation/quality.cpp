// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The quality report: every method of methods.h on generated key-frames with known answers and
// on the real key-frames of ../shared/data (when present), at s = 0.25, 0.5, 0.75 of the
// key-frame sequence (t = s (K - 1) for K key-frames).
//
//   quality [--quick] [--check] [--data DIR] [--out DIR] [--repeat N] [--case SUBSTRING] [--s LIST]
//           [--proportioned LIST] [--methods LIST] [--no-solver-comparison] [--frame-solvers-only]
//
// Every method is judged against the same target: the blended coordinates of our method with
// the default options (`blended_coordinates()`), measured by `measure_distortion()`.
// Writes quality.csv, frame_solvers.csv and quality.md into the output directory (default: the
// current one). --quick keeps the small cases only (ctest); --check asserts the known answers
// and exits 1 when one fails. --s 0.1,0.2,... evaluates other parameters (the summaries are at
// s = 0.5). --proportioned 10k,100k (the default; "" for none, 400k also possible) gives the
// sizes of the large non-isometric cases (key_frame_families.h), left out by --quick.
// --methods ISI,ISI-reduced,... keeps these columns only (ISI, the reference of the others, always);
// --no-solver-comparison leaves the frame-solver comparison out. With --methods the energy race
// runs only if both polish methods are listed, and the painted cases are left out.
// Every case also gets the frame-solver comparison (frame_solver_comparison.h);
// --frame-solvers-only runs that comparison alone (no method rows, energy races or painted rows:
// minutes instead of an hour when only the frame solvers changed).

#include "frame_solver_comparison.h"
#include "key_frame_families.h"
#include "methods.h"
#include "program_support.h"

#include <isi_support/generated_key_frames.h>
#include <isi_support/program_threads.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <ctime>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

#ifndef ISI_SOURCE_DIR
#define ISI_SOURCE_DIR "."
#endif

namespace {

using namespace ISI_bench;

const double NaN = std::numeric_limits<double>::quiet_NaN();
std::vector<double> SEQUENCE_PARAMETERS = {0.25, 0.5, 0.75}; // --s

struct Case
{
  std::string name, group, description;
  Key_frames keys;
  std::vector<std::string> methods; // the methods run on it; empty: all
  bool runs(const std::string& method) const
  {
    return methods.empty() || std::find(methods.begin(), methods.end(), method) != methods.end();
  }
};

struct Row
{
  std::string case_name, group, method;
  std::size_t faces = 0, vertices = 0, keys = 0;
  double s = 0., t = 0.;
  ISI::Distortion distortion;
  std::string status = "ok"; // or the reason of a failure
  Report report;             // of the timed in-between
  double time_ms = NaN, setup_ms = NaN;
  double first_ms = NaN; // the first in-between after set-up (ours also analyses the frame pattern there)
  // ISI-reduced only: rms and largest vertex distance to ISI's in-between, over the bounding-box
  // diagonal of key-frame 0.
  double deviation_rms = NaN, deviation_max = NaN;

  bool ok() const { return status == "ok"; }
};

/// The shortest CPU time of `repeat` blends (ms); `report` receives the report of the last one.
double best_blend_ms(Interpolation_method& method, const std::vector<double>& weights, Mesh& out, int repeat,
                     Report& report)
{
  double best = std::numeric_limits<double>::infinity();
  for(int r = 0; r < repeat; ++r) {
    const double t0 = cpu_seconds();
    report = method.blend(weights, out);
    best = (std::min)(best, cpu_seconds() - t0);
  }
  return 1e3 * best;
}

/// The large non-isometric cases: the proportioned tube of the speed ladder at the named sizes.
/// Only our method (the frame-solver comparison times it with both solvers forced), its
/// interactive mode, DG and LERP, and up to 10k faces the polish:
/// the direct and nonlinear columns would take minutes per in-between at 100k faces.
std::vector<Case> proportioned_cases(const std::vector<std::string>& sizes)
{
  std::vector<Case> cases;
  for(const std::string& label : sizes) {
    const std::size_t n = named_size_n(label);
    if(n == 0) throw std::invalid_argument("--proportioned: unknown size '" + label + "' (10k, 100k, 400k, ...)");
    std::vector<std::string> methods = {"ISI", "ISI-reduced", "DG", "LERP"};
    if(4 * n * n <= 10000) methods.push_back("ISI-polish");
    cases.push_back({"proportioned_" + label, "generated",
                     "tube " + std::to_string(n) + "x" + std::to_string(2 * n) +
                       " (r 1, L 4 pi), straight to a pose of other proportions bent by 3 radians (far from isometric)",
                     family_key_frames("proportioned", n), methods});
  }
  return cases;
}

std::vector<Case> generated_cases()
{
  using namespace isi_support;
  std::vector<Case> cases;
  auto add = [&](const std::string& name, const std::string& description, const std::vector<Triangle_soup>& soups) {
    Case c{name, "generated", description, {}, {}};
    for(const Triangle_soup& s : soups) c.keys.push_back(to_mesh<Mesh>(s));
    cases.push_back(std::move(c));
  };
  add("strip_roll", "flat strip 60x10 rolled by 1.8 pi (exact isometry)",
      {rolled_strip(60, 10, 6., 1., 0.), rolled_strip(60, 10, 6., 1., 1.8 * PI)});
  for(int degrees : {90, 180, 270})
    add("tube_bend_" + std::to_string(degrees),
        "open tube 24x48 (r 0.5, L 6), straight to bent by " + std::to_string(degrees) + " degrees",
        {bent_tube(24, 48, 0.5, 6., 0.), bent_tube(24, 48, 0.5, 6., degrees * PI / 180.)});
  add("twisted_bar", "closed square bar (60 segments, side 1, L 8), straight to twisted by pi",
      {twisted_bar(60, 1., 8., 0.), twisted_bar(60, 1., 8., PI)});
  {
    const Triangle_soup tube = bent_tube(24, 48, 0.5, 6., 0.5 * PI, 0., true);
    const double u = 1. / std::sqrt(3.);
    add("rigid_rotation", "closed capped tube bent by 90 degrees, rotated by 120 degrees about (1,1,1)",
        {tube, rotated(tube, u, u, u, 2. * PI / 3.)});
  }
  return cases;
}

struct Data_case
{
  std::string name, description;
  bool is_small; // kept by --quick
  std::vector<std::string> files;
};

std::vector<Case> data_cases(const std::string& data_dir, bool quick)
{
  const std::vector<Data_case> table = {
    {"finger", "finger0 -> finger1 (closed, articulated bend)", false,
     {"goast/finger/finger0.ply", "goast/finger/finger1.ply"}},
    {"cactus01", "cactus0 -> cactus1 (closed)", false, {"goast/cactus/cactus0.ply", "goast/cactus/cactus1.ply"}},
    {"cactus_seq", "cactus0 ... cactus5, 6 key-frames (t = 5 s)", false,
     {"goast/cactus/cactus0.ply", "goast/cactus/cactus1.ply", "goast/cactus/cactus2.ply",
      "goast/cactus/cactus3.ply", "goast/cactus/cactus4.ply", "goast/cactus/cactus5.ply"}},
    {"plate121_AB", "plate121 rolledA -> rolledB (rolls in two directions)", true,
     {"goast/plate/plate121_rolledA.ply", "goast/plate/plate121_rolledB.ply"}},
    {"plate4SD_AB", "plate4SD rolledA -> rolledB (the same, finer)", false,
     {"goast/plate/plate4SD_rolledA.ply", "goast/plate/plate4SD_rolledB.ply"}},
    {"leaf_seq", "leaf original, bend-0, bend-1, bend-2, 4 key-frames (t = 3 s)", false,
     {"leaf/original.obj", "leaf/bend-0.obj", "leaf/bend-1.obj", "leaf/bend-2.obj"}},
    {"faces", "neutral -> smile (open, long boundary)", false, {"goast/faces/neutral.ply", "goast/faces/smile.ply"}},
    {"rigid_cylinders", "xcylinder -> ycylinder (exact rigid rotation)", true,
     {"rigid/xcylinder.obj", "rigid/ycylinder.obj"}},
    {"monkey_saddle", "monkey_saddle_1 -> its mirror image _2 (isometric, not rigid)", true,
     {"goast/hyperbolic/monkey_saddle_1.ply", "goast/hyperbolic/monkey_saddle_2.ply"}},
  };
  std::vector<Case> cases;
  if(!file_exists(data_dir)) {
    std::cout << "skipping the real key-frames: " << data_dir << " not found (use --data DIR)\n";
    return cases;
  }
  for(const Data_case& d : table) {
    if(quick && !d.is_small) continue;
    Case c{d.name, "data", d.description, {}, {}};
    try {
      c.keys = read_key_frames(data_dir, d.files);
    } catch(const std::exception& e) {
      std::cout << "skipping case " << d.name << ": " << e.what() << "\n";
      continue;
    }
    cases.push_back(std::move(c));
  }
  return cases;
}

bool all_points_finite(const Mesh& m)
{
  for(auto v : vertices(m)) {
    const Kernel::Point_3& p = m.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) return false;
  }
  return true;
}

/// The frame-solver comparison of one case, at the parameters of the report.
struct Solver_row
{
  std::string case_name;
  std::size_t faces = 0;
  std::string status = "ok";
  Frame_solver_comparison comparison;
};

/// The rounds of the quality report: at least 3, more while they take less than a second
/// (at most 15); one on the cases where a round takes more than a minute. --quick (ctest) stops
/// after 3 rounds once they took a quarter of a second.
Round_budget solver_rounds = {3, 15, 1., 60.};
bool compares_solvers = true;    // --no-solver-comparison
bool frame_solvers_only = false; // --frame-solvers-only

std::vector<Row> evaluate(const Case& c, const std::vector<Method>& methods, int repeat, Solver_row& solvers)
{
  std::vector<Row> rows;
  // The judge: our method with the default options gives every method the same target. The
  // target coordinates are edge properties of a copy of the reference mesh, which every output
  // (a copy too) shares its edge indices with.
  CGAL::Isometric_shape_interpolation<Mesh> judge(c.keys.front());
  for(const Mesh& key : c.keys) judge.add_key_frame(key);
  const double K = double(c.keys.size());
  std::vector<std::vector<double>> weights;
  Mesh target_mesh = c.keys.front();
  std::vector<Mesh::Property_map<Mesh::Edge_index, ISI::Edge_coordinates>> targets;
  for(double s : SEQUENCE_PARAMETERS) {
    weights.push_back(judge.time_weights(s * (K - 1.)));
    targets.push_back(target_mesh
                        .add_property_map<Mesh::Edge_index, ISI::Edge_coordinates>("e:target" +
                                                                                  std::to_string(targets.size()))
                        .first);
    judge.blended_coordinates(weights.back(), targets.back());
  }
  solvers.case_name = c.name;
  solvers.faces = num_faces(c.keys.front());
  const double comparison_start = cpu_seconds();
  try {
    if(compares_solvers) solvers.comparison = compare_frame_solvers(c.keys, weights, solver_rounds);
    else solvers.status = "not run (--no-solver-comparison)";
  } catch(const std::exception& e) {
    solvers.status = std::string("failed: ") + e.what();
  }
  std::cout << "  " << c.name << " / frame solvers done (" << solvers.comparison.rounds << " rounds, "
            << (cpu_seconds() - comparison_start) << " s CPU)\n" << std::flush;
  if(frame_solvers_only) return rows;
  // ISI's in-betweens, which ISI-reduced (a later column) is compared with.
  std::vector<Positions> isi_positions(SEQUENCE_PARAMETERS.size());
  const Positions key0 = read_positions(c.keys.front());
  const double diagonal = isi_support::bounding_box_diagonal(c.keys.front());
  for(const Method& method : methods) {
    if(!c.runs(method.name)) continue;
    Row proto;
    proto.case_name = c.name;
    proto.group = c.group;
    proto.method = method.name;
    proto.faces = num_faces(c.keys.front());
    proto.vertices = num_vertices(c.keys.front());
    proto.keys = c.keys.size();
    std::unique_ptr<Interpolation_method> m;
    std::string setup_failure;
    const double start = cpu_seconds();
    try {
      m = method.set_up(c.keys);
    } catch(const std::exception& e) {
      setup_failure = std::string("set-up failed: ") + e.what();
    }
    proto.setup_ms = 1e3 * (cpu_seconds() - start);
    Mesh out = c.keys.front();
    // The first in-between is timed apart: it may do one-time work (the direct frame solve
    // analyses the sparsity pattern there); the tables report steady-state in-betweens.
    if(m) {
      try {
        const double t0 = cpu_seconds();
        m->blend(weights.front(), out);
        proto.first_ms = 1e3 * (cpu_seconds() - t0);
      } catch(const std::exception&) {
        // reported below, at the timed in-between
      }
    }
    for(std::size_t k = 0; k < SEQUENCE_PARAMETERS.size(); ++k) {
      Row row = proto;
      row.s = SEQUENCE_PARAMETERS[k];
      row.t = row.s * (K - 1.);
      if(!m) {
        row.status = setup_failure;
        rows.push_back(row);
        continue;
      }
      try {
        row.time_ms = best_blend_ms(*m, weights[k], out, repeat, row.report);
        if(!all_points_finite(out)) throw std::runtime_error("non-finite output");
      } catch(const std::exception& e) {
        row.status = std::string("failed: ") + e.what();
      }
      if(row.ok() && method.name == "ISI") isi_positions[k] = read_positions(out, get(CGAL::vertex_point, out));
      if(row.ok() && method.name == "ISI-reduced" && isi_positions[k].cols() == key0.cols()) {
        const Positions P = read_positions(out, get(CGAL::vertex_point, out));
        const Eigen::VectorXd d = (P - isi_positions[k]).colwise().norm();
        row.deviation_rms = std::sqrt(d.squaredNorm() / double(d.size())) / diagonal;
        row.deviation_max = d.maxCoeff() / diagonal;
      }
      if(row.ok()) {
        try {
          row.distortion = ISI::measure_distortion(out, targets[k]);
        } catch(const std::exception& e) {
          // A valid outcome of a method, not a failure of the benchmark: e.g. LERP collapses faces.
          row.status = std::string("degenerate output: ") + e.what();
        }
      }
      rows.push_back(row);
    }
    std::cout << "  " << c.name << " / " << method.name << " done\n" << std::flush;
  }
  return rows;
}

std::string fmt(double x, const char* format = "%.3g")
{
  if(std::isnan(x)) return "n/a";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

/// "degenerate" or "failed", for the summary tables (the full table has the message).
std::string short_status(const Row& r)
{
  return r.status.rfind("degenerate", 0) == 0 ? "degenerate" : "failed";
}

std::string csv_escape(std::string s)
{
  if(s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for(char ch : s) out += (ch == '"') ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

void write_csv(const std::vector<Row>& rows, const std::string& name)
{
  std::ofstream out(name);
  out << "case,group,faces,vertices,keys,method,s,t,edge_length_mean,edge_length_rms,edge_length_max,"
         "dihedral_mean,dihedral_max,clamped_faces,frame_solver_iterations,frame_solver_used,direct_fallback,time_ms,"
         "setup_ms,first_inbetween_ms,status\n";
  out.precision(6);
  for(const Row& r : rows) {
    const bool ok = r.ok();
    out << r.case_name << ',' << r.group << ',' << r.faces << ',' << r.vertices << ',' << r.keys << ','
        << r.method << ',' << r.s << ',' << r.t << ',' << (ok ? r.distortion.edge_length_mean : NaN) << ','
        << (ok ? r.distortion.edge_length_rms : NaN) << ',' << (ok ? r.distortion.edge_length_max : NaN) << ','
        << (ok ? r.distortion.dihedral_mean : NaN) << ',' << (ok ? r.distortion.dihedral_max : NaN) << ','
        << r.report.number_of_clamped_faces << ',' << r.report.frame_solver_iterations << ','
        << (r.method.rfind("ISI", 0) == 0 ? frame_solver_name(r.report.frame_solver_used) : "") << ','
        << (r.report.used_direct_frame_solver_fallback ? 1 : 0) << ',' << r.time_ms << ',' << r.setup_ms << ',' << r.first_ms << ',' << csv_escape(r.status) << '\n';
  }
}

const Row* find_row(const std::vector<Row>& rows, const std::string& c, const std::string& m, double s)
{
  for(const Row& r : rows)
    if(r.case_name == c && r.method == m && r.s == s) return &r;
  return nullptr;
}

/// Methods whose value (rms edge error or mean dihedral error) is clearly below ours; values
/// within 0.1 % of each other, or closer than 1e-12 (rounding), are ties.
std::string beaten_by(const std::vector<Row>& rows, const std::vector<Method>& methods, const std::string& c,
                      double s, bool dihedral)
{
  const Row* ours = find_row(rows, c, "ISI", s);
  if(ours == nullptr || !ours->ok()) return "n/a";
  auto value = [&](const Row& r) { return dihedral ? r.distortion.dihedral_mean : r.distortion.edge_length_rms; };
  std::string list;
  for(const Method& m : methods) {
    if(m.name == "ISI") continue;
    const Row* r = find_row(rows, c, m.name, s);
    if(r == nullptr || !r->ok()) continue;
    const double a = value(*ours), b = value(*r);
    if(b < a * (1. - 1e-3) && a - b > 1e-12)
      list += (list.empty() ? "" : ", ") + ("**" + m.name + "** (" + fmt(dihedral ? b : 100. * b) + ")");
  }
  return list.empty() ? "none" : list;
}

void write_markdown(const std::vector<Row>& rows, const std::vector<Case>& cases, const std::vector<Method>& methods,
                    const std::string& command, const std::string& name)
{
  std::ofstream out(name);
  out << "# Quality report\n\n"
      << "Made by `" << command << "`.\n\n"
      << "Target of every method: the blended coordinates of our method with the default options "
         "(`blended_coordinates()` of `CGAL::Isometric_shape_interpolation`, consistent in-plane angles), "
         "measured by `CGAL::Isometric_interpolation::measure_distortion()`: relative edge-length error "
         "|l - l*| / l* over all edges, dihedral error |wrap(theta - theta*)| over interior edges. "
         "For K key-frames the in-between is at t = s (K - 1).\n\n";
  out << "Methods:\n\n";
  for(const Method& m : methods) out << "- **" << m.name << "**: " << m.description << "\n";
  out << "\nCases:\n\n";
  for(const Case& c : cases)
    out << "- **" << c.name << "** (" << c.group << ", " << num_faces(c.keys.front()) << " faces, "
        << c.keys.size() << " key-frames): " << c.description << "\n";

  const double s_half = 0.5;
  auto summary = [&](const std::string& title, bool dihedral) {
    out << "\n## " << title << " at s = 0.5\n\n| case | faces |";
    for(const Method& m : methods) out << ' ' << m.name << " |";
    out << " ISI loses to |\n|---|---|";
    for(std::size_t i = 0; i <= methods.size(); ++i) out << "---|";
    out << '\n';
    for(const Case& c : cases) {
      out << "| " << c.name << " | " << num_faces(c.keys.front()) << " |";
      for(const Method& m : methods) {
        const Row* r = find_row(rows, c.name, m.name, s_half);
        out << ' '
            << (r == nullptr ? std::string("n/a") : !r->ok() ? short_status(*r)
                                         : fmt(dihedral ? r->distortion.dihedral_mean : 100. * r->distortion.edge_length_rms))
            << " |";
      }
      out << ' ' << beaten_by(rows, methods, c.name, s_half, dihedral) << " |\n";
    }
  };
  summary("RMS edge-length error (%)", false);
  summary("Mean dihedral error (rad)", true);

  out << "\n## CPU time (ms): set-up / first in-between / one in-between at s = 0.5\n\n"
         "Set-up: for ours construction + add_key_frame() of every key-frame; for DG topology, polar "
         "decompositions and the factorization. The first in-between after set-up may do one-time work (the "
         "direct frame solve analyses the sparsity pattern there). Single runs on a shared machine: read them as orders of magnitude; the speed ladder "
         "measures properly.\n\n| case | faces |";
  for(const Method& m : methods) out << ' ' << m.name << " |";
  out << "\n|---|---|";
  for(std::size_t i = 0; i < methods.size(); ++i) out << "---|";
  out << '\n';
  for(const Case& c : cases) {
    out << "| " << c.name << " | " << num_faces(c.keys.front()) << " |";
    for(const Method& m : methods) {
      const Row* r = find_row(rows, c.name, m.name, s_half);
      out << ' ' << (r == nullptr ? std::string("n/a") : fmt(r->setup_ms) + " / " + fmt(r->first_ms) + " / " + fmt(r->time_ms))
          << " |";
    }
    out << '\n';
  }

  out << "\n## All results\n\n"
         "| case | method | s | t | edge mean % | edge rms % | edge max % | dihedral mean | dihedral max | "
         "clamped | CG iterations | in-between CPU ms |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Row& r : rows) {
    out << "| " << r.case_name << " | " << r.method << " | " << r.s << " | " << fmt(r.t, "%.4g") << " | ";
    if(r.ok())
      out << fmt(100. * r.distortion.edge_length_mean) << " | " << fmt(100. * r.distortion.edge_length_rms) << " | "
          << fmt(100. * r.distortion.edge_length_max) << " | " << fmt(r.distortion.dihedral_mean) << " | "
          << fmt(r.distortion.dihedral_max) << " | " << r.report.number_of_clamped_faces << " | "
          << r.report.frame_solver_iterations
          << (r.report.used_direct_frame_solver_fallback ? " (fell back to direct)" : "") << " | " << fmt(r.time_ms)
          << " |\n";
    else
      out << r.status << " | | | | | | | |\n";
  }
}

/// The targets of the interactive mode against the full solve (manual section isi_reduced).
constexpr double REDUCED_RMS_TARGET = 1e-3, REDUCED_MAX_TARGET = 5e-3, REDUCED_EDGE_EXCESS_TARGET = 1e-3;
constexpr double REDUCED_PRECOMPUTE_TARGET = 30.; // in-betweens of ISI

/// ISI-reduced against ISI on every case and parameter: deviation, edge-length error above
/// ISI's, and the costs as multiples of ISI's in-between.
void write_reduced_markdown(const std::vector<Row>& rows, const std::vector<Case>& cases, std::ostream& out)
{
  out << "\n## The interactive mode: ISI-reduced against ISI\n\n"
         "Deviation: rms and largest vertex distance of ISI-reduced's in-between to ISI's at the same weights, over "
         "the bounding-box diagonal of key-frame 0 (targets "
      << fmt(REDUCED_RMS_TARGET) << " and " << fmt(REDUCED_MAX_TARGET)
      << "). Edge excess: ISI-reduced's rms edge-length error minus ISI's, in percentage points (target <= "
      << fmt(100. * REDUCED_EDGE_EXCESS_TARGET)
      << "). Precompute: ISI-reduced's set-up minus ISI's, in ISI in-betweens (their mean over the case's parameters; target <= "
      << fmt(REDUCED_PRECOMPUTE_TARGET) << "). Speed-up: ISI's in-between time over ISI-reduced's (CPU, best of the repeats).\n\n"
         "| case | faces | keys | s | deviation rms | deviation max | edge excess (pp) | precompute (in-betweens) | speed-up | within targets |\n"
         "|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Case& c : cases) {
    double isi_ms = 0.;
    int isi_rows = 0;
    for(const Row& r : rows)
      if(r.case_name == c.name && r.method == "ISI" && r.ok()) {
        isi_ms += r.time_ms;
        ++isi_rows;
      }
    isi_ms /= double(isi_rows);
    for(const Row& r : rows) {
      if(r.case_name != c.name || r.method != "ISI-reduced") continue;
      const Row* isi = find_row(rows, c.name, "ISI", r.s);
      if(isi == nullptr || !isi->ok() || !r.ok()) {
        out << "| " << c.name << " | " << r.faces << " | " << r.keys << " | " << r.s << " | " << r.status << " | | | | | |\n";
        continue;
      }
      const double excess = r.distortion.edge_length_rms - isi->distortion.edge_length_rms;
      const double precompute = (r.setup_ms - isi->setup_ms) / isi_ms;
      const bool ok = r.deviation_rms <= REDUCED_RMS_TARGET && r.deviation_max <= REDUCED_MAX_TARGET &&
                      excess <= REDUCED_EDGE_EXCESS_TARGET && precompute <= REDUCED_PRECOMPUTE_TARGET;
      out << "| " << c.name << " | " << r.faces << " | " << r.keys << " | " << r.s << " | " << fmt(r.deviation_rms) << " | "
          << fmt(r.deviation_max) << " | " << fmt(100. * excess, "%.2g") << " | " << fmt(precompute, "%.3g") << " | "
          << fmt(isi->time_ms / r.time_ms, "%.3g") << " | " << (ok ? "yes" : "**no**") << " |\n";
    }
  }
}

/// The target of the default frame solver: at most this much slower than the faster of the two.
constexpr double SOLVER_RATIO_TARGET = 1.2;
/// The documented accuracy of the default against the direct solve (manual section isi_frame_solve).
constexpr double SOLVER_DEVIATION_TARGET = 1e-7;

void write_solver_csv(const std::vector<Solver_row>& rows, const std::string& name)
{
  std::ofstream out(name);
  out << "case,faces,automatic_ms,cg_ms,direct_ms,ratio,automatic_used,automatic_iterations,deviation,rounds,"
         "automatic_choice,status\n";
  out.precision(6);
  for(const Solver_row& r : rows) {
    const Frame_solver_comparison& c = r.comparison;
    std::string choices;
    for(const Report& report : c.automatic_reports)
      choices += (choices.empty() ? "" : " | ") + report.frame_solver_choice;
    out << r.case_name << ',' << r.faces << ',' << c.ms[c.AUTOMATIC] << ',' << c.ms[c.CG] << ',' << c.ms[c.DIRECT]
        << ',' << c.ratio() << ',' << csv_escape(c.automatic_used()) << ',' << c.automatic_iterations() << ','
        << c.deviation << ',' << c.rounds << ',' << csv_escape(choices) << ',' << csv_escape(r.status) << '\n';
  }
}

void write_solver_markdown(const std::vector<Solver_row>& rows, std::ostream& out)
{
  out << "\n## Frame solvers: CPU time per in-between (ms), default against both forced\n\n"
         "Our method with the default options (`Frame_solver::AUTOMATIC`), with conjugate gradients forced "
         "(`CONJUGATE_GRADIENT`) and with the direct solve forced (`DIRECT`), set up on the same key-frames; "
         "each makes one untimed in-between per s, then rounds time one in-between per s of each, in an order "
         "rotating from round to round; the figures are the medians over the rounds (at least 3, more while they take "
         "less than a second, one where a round takes more than a minute). Ratio target <= "
      << SOLVER_RATIO_TARGET
      << "; deviation = max over s of max |p_default - p_direct| / bounding-box diagonal, target <= "
      << SOLVER_DEVIATION_TARGET << ". Bold: misses its target.\n\n"
         "| case | faces | default ms | CG ms | direct ms | default / min(CG, direct) | default chose | CG "
         "iterations of the default (per s) | deviation from direct | rounds |\n|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Solver_row& r : rows) {
    out << "| " << r.case_name << " | " << r.faces << " | ";
    if(r.status != "ok") {
      out << r.status << " | | | | | | | |\n";
      continue;
    }
    const Frame_solver_comparison& c = r.comparison;
    auto flagged = [](double x, bool bad) { return bad ? "**" + fmt(x) + "**" : fmt(x); };
    out << fmt(c.ms[c.AUTOMATIC]) << " | " << fmt(c.ms[c.CG]) << " | " << fmt(c.ms[c.DIRECT]) << " | "
        << flagged(c.ratio(), !(c.ratio() <= SOLVER_RATIO_TARGET)) << " | " << c.automatic_used() << " | "
        << c.automatic_iterations() << " | " << flagged(c.deviation, !(c.deviation <= SOLVER_DEVIATION_TARGET))
        << " | " << c.rounds << " |\n";
  }
}

/// How long the Levenberg-Marquardt polish (manual section isi_polish) needs, from our linear
/// in-between (ISI-polish) and from key-frame 0 (GN-key0, as the nonlinear methods run), to
/// reach the energy ISI-polish ends with.
struct Energy_race
{
  std::string case_name;
  std::size_t faces = 0;
  std::string status = "ok";
  double ours_energy = NaN, ours_ms = NaN; // one in-between of ISI-polish (linear + polish), steady state
  std::size_t ours_iterations = 0;
  bool reached = false;          // whether GN from key-frame 0 got down to ours_energy
  std::size_t key0_iterations = 0; // the iterations it needed (or all it ran)
  double key0_ms = NaN;          // the time of exactly those iterations (blend of coordinates included)
  double key0_final_energy = NaN; // after all RACE_ITERATIONS (or where it stopped)
};

constexpr unsigned int RACE_ITERATIONS = 300; // GN-key0 runs at most this many, with no stopping tolerance
constexpr std::size_t RACE_MAX_FACES = 20000;
constexpr int RACE_ROUNDS = 5; // alternating timings of ISI-polish and GN-key0

Energy_race race(const Case& c, int repeat)
{
  Energy_race r;
  r.case_name = c.name;
  r.faces = num_faces(c.keys.front());
  try {
    CGAL::Isometric_shape_interpolation<Mesh> judge(c.keys.front());
    for(const Mesh& key : c.keys) judge.add_key_frame(key);
    const std::vector<double> w = judge.time_weights(0.5 * (double(c.keys.size()) - 1.));
    Mesh out = c.keys.front();
    Options options;
    options.polish = true;
    Isometric_method ours(c.keys, options);
    Report report = ours.blend(w, out); // the first in-between is timed in the main tables
    r.ours_energy = report.polish_final_energy;
    r.ours_iterations = report.polish_iterations;
    Isometric_method key0(c.keys, key_frame_0_polish_options(RACE_ITERATIONS, 0.));
    Report all;
    const double all_ms = best_blend_ms(key0, w, out, 1, all);
    r.key0_final_energy = all.polish_final_energy;
    const std::vector<double>& history = all.polish_energies;
    std::cout << "\n  GN-key0 energy after each iteration:";
    for(double e : history) std::cout << ' ' << e;
    std::cout << "\n  ISI-polish: " << r.ours_iterations << " iterations to E = " << r.ours_energy << "\n";
    const auto hit = std::find_if(history.begin(), history.end(), [&](double e) { return e <= r.ours_energy; });
    if(all.polish_initial_energy <= r.ours_energy) { // key-frame 0 itself is as good (a rigid motion)
      r.reached = true;
      r.key0_iterations = 0;
    } else {
      r.reached = hit != history.end();
      r.key0_iterations = r.reached ? std::size_t(hit - history.begin()) + 1 : history.size();
    }
    if(!r.reached) {
      r.key0_ms = all_ms;
      r.ours_ms = best_blend_ms(ours, w, out, repeat, report);
    } else {
      // The two are timed in alternation, best of RACE_ROUNDS each: the ratio is what is
      // measured, and on a shared machine the speed drifts between runs (the cactus ratio was
      // 0.62 in one run and 0.95 in another when each side was timed once). GN-key0 is set up
      // again to stop after exactly the iterations it needs; the rounds after the first are warm.
      Isometric_method key0_to_E(c.keys,
                                 key_frame_0_polish_options(static_cast<unsigned int>(r.key0_iterations), 0.));
      r.ours_ms = r.key0_ms = std::numeric_limits<double>::infinity();
      for(int round = 0; round < (std::max)(repeat, RACE_ROUNDS); ++round) {
        r.ours_ms = (std::min)(r.ours_ms, best_blend_ms(ours, w, out, 1, report));
        r.key0_ms = (std::min)(r.key0_ms, best_blend_ms(key0_to_E, w, out, 1, report));
      }
    }
  } catch(const std::exception& e) {
    r.status = std::string("failed: ") + e.what();
  }
  return r;
}

void write_race_markdown(const std::vector<Energy_race>& races, std::ostream& out)
{
  out << "\n## Nonlinear polish: CPU time to the same energy at s = 0.5\n\n"
         "E = the energy ISI-polish ends with (default mu = 1e-3, its stopping rule). ISI-polish: one steady "
         "in-between (linear reconstruction + polish). GN-key0: the same Levenberg-Marquardt iterations started "
         "from key-frame 0, timed for exactly the iterations it needs to reach E (or all "
      << RACE_ITERATIONS
      << " it is allowed, when it does not); both include the blend of the coordinates and are timed in "
         "alternation, the best of "
      << RACE_ROUNDS << " rounds each. The last-but-one column is the figure of interest: how much "
         "of the nonlinear method's time the linear start saves (manual section isi_polish).\n\n"
         "| case | faces | E | ISI-polish iterations | ISI-polish ms | GN-key0 iterations to E | GN-key0 ms | "
         "ISI-polish / GN-key0 | GN-key0 energy after "
      << RACE_ITERATIONS << " iterations |\n|---|---|---|---|---|---|---|---|---|\n";
  for(const Energy_race& r : races) {
    out << "| " << r.case_name << " | " << r.faces << " | ";
    if(r.status != "ok") {
      out << r.status << " | | | | | | |\n";
      continue;
    }
    out << fmt(r.ours_energy, "%.4g") << " | " << r.ours_iterations << " | " << fmt(r.ours_ms) << " | "
        << (r.reached ? std::to_string(r.key0_iterations) : "not reached in " + std::to_string(r.key0_iterations))
        << " | " << fmt(r.key0_ms) << " | " << (r.reached ? fmt(r.ours_ms / r.key0_ms) : "< " + fmt(r.ours_ms / r.key0_ms))
        << " | " << fmt(r.key0_final_energy, "%.4g") << " |\n";
  }
}

// =============================================================================================
// Painted weights (manual section isi_painted): a blend whose weights vary over the shape,
// against vertex LERP with the same per-vertex weights, both judged against the painted
// targets (`painted_coordinates()`), and the cost of a painted in-between against a global one.

struct Painted_case
{
  std::string name, description;
  Key_frames keys;
  std::function<std::vector<double>(const Kernel::Point_3&)> field; // on key-frame 0's points
};

struct Painted_row
{
  std::string case_name, status = "ok";
  std::size_t faces = 0, keys = 0, clamped = 0;
  ISI::Distortion ours, lerp;
  std::string lerp_status = "ok";
  double painted_ms = NaN, global_ms = NaN; // steady state, CPU time, best of the rounds
};

/// 0 below a, 1 above b, C1-smooth in between.
double smooth_step(double a, double b, double x)
{
  const double s = (std::min)(1., (std::max)(0., (x - a) / (b - a)));
  return s * s * (3. - 2. * s);
}

std::vector<Painted_case> painted_cases()
{
  using namespace isi_support;
  std::vector<Painted_case> cases;
  auto keys_of = [](const std::vector<Triangle_soup>& soups) {
    Key_frames keys;
    for(const Triangle_soup& s : soups) keys.push_back(to_mesh<Mesh>(s));
    return keys;
  };
  cases.push_back({"painted_strip_roll", "strip 60x10, flat for x < 2, rolled (1.8 pi key-frame) for x > 4",
                   keys_of({rolled_strip(60, 10, 6., 1., 0.), rolled_strip(60, 10, 6., 1., 1.8 * PI)}),
                   [](const Kernel::Point_3& p) { const double s = smooth_step(2., 4., p.x()); return std::vector<double>{1. - s, s}; }});
  cases.push_back({"painted_tube_bend_180", "tube 24x48 (r 0.5, L 6), straight for z < 2, bent (180-degree key-frame) for z > 4",
                   keys_of({bent_tube(24, 48, 0.5, 6., 0.), bent_tube(24, 48, 0.5, 6., PI)}),
                   [](const Kernel::Point_3& p) { const double s = smooth_step(2., 4., p.z()); return std::vector<double>{1. - s, s}; }});
  // The cost at a size where the solves, not the set-up of an in-between, dominate.
  cases.push_back({"painted_tube_bend_180_large", "tube 96x192 (r 0.5, L 6), as painted_tube_bend_180",
                   keys_of({bent_tube(96, 192, 0.5, 6., 0.), bent_tube(96, 192, 0.5, 6., PI)}),
                   [](const Kernel::Point_3& p) { const double s = smooth_step(2., 4., p.z()); return std::vector<double>{1. - s, s}; }});
  cases.push_back({"painted_tube_three_regions",
                   "tube 24x48: straight for z < 1.6, bent by 90 degrees for 2.4 < z < 3.6, twisted by 90 degrees for z > 4.4",
                   keys_of({bent_tube(24, 48, 0.5, 6., 0.), bent_tube(24, 48, 0.5, 6., 0.5 * PI),
                            bent_tube(24, 48, 0.5, 6., 0., 0.5 * PI)}),
                   [](const Kernel::Point_3& p) {
                     const double a = smooth_step(1.6, 2.4, p.z()), b = smooth_step(3.6, 4.4, p.z());
                     return std::vector<double>{1. - a, a - b, b};
                   }});
  return cases;
}

Painted_row painted_row(const Painted_case& c, int repeat)
{
  Painted_row r;
  r.case_name = c.name;
  r.faces = num_faces(c.keys.front());
  r.keys = c.keys.size();
  try {
    CGAL::Isometric_shape_interpolation<Mesh> interpolation(c.keys.front());
    for(const Mesh& key : c.keys) interpolation.add_key_frame(key);
    Mesh out = c.keys.front(), lerp = c.keys.front();
    auto weights = lerp.add_property_map<Mesh::Vertex_index, std::vector<double>>("v:painted").first;
    for(Mesh::Vertex_index v : lerp.vertices()) weights[v] = c.field(lerp.point(v));
    auto target = lerp.add_property_map<Mesh::Edge_index, ISI::Edge_coordinates>("e:painted_target").first;
    interpolation.painted_coordinates(weights, target);
    // The painted and the global in-between (at the painted one's placement weights) timed in
    // alternation: the ratio is what is measured on a shared machine.
    Report painted = interpolation.blend_painted(weights, out);
    const std::vector<double> global = painted.placement_weights.front();
    r.painted_ms = r.global_ms = std::numeric_limits<double>::infinity();
    for(int round = 0; round < (std::max)(repeat, 5); ++round) {
      double t0 = cpu_seconds();
      interpolation.blend(global, out);
      r.global_ms = (std::min)(r.global_ms, 1e3 * (cpu_seconds() - t0));
      t0 = cpu_seconds();
      painted = interpolation.blend_painted(weights, out);
      r.painted_ms = (std::min)(r.painted_ms, 1e3 * (cpu_seconds() - t0));
    }
    r.clamped = painted.number_of_clamped_faces;
    r.ours = ISI::measure_distortion(out, target);
    Positions lerp_positions;
    isi_support::vertex_lerp(key_frame_positions(c.keys),
                             [&](Eigen::Index v) -> const std::vector<double>& { return weights[Mesh::Vertex_index(Mesh::size_type(v))]; },
                             lerp_positions);
    write_positions(lerp_positions, lerp);
    try {
      r.lerp = ISI::measure_distortion(lerp, target);
    } catch(const std::exception& e) {
      r.lerp_status = std::string("degenerate output: ") + e.what(); // LERP may collapse faces
    }
  } catch(const std::exception& e) {
    r.status = std::string("failed: ") + e.what();
  }
  return r;
}

void write_painted_markdown(const std::vector<Painted_case>& cases, const std::vector<Painted_row>& rows, std::ostream& out)
{
  out << "\n## Painted weights: ISI against per-vertex LERP, and the cost of a painted in-between\n\n"
         "Per-vertex weights (a smooth step between one-hot regions); each edge is blended with the mean of its "
         "endpoints' weights, the target of both methods (`painted_coordinates()`). LERP: every vertex the blend of "
         "its key-frame positions with its own weights. Edge: relative length error, rms and max; dihedral: "
         "radians, mean and max. Cost: CPU time of one steady in-between, painted and global (at the painted "
         "blend's placement weights), best of the alternated rounds.\n\n";
  for(const Painted_case& c : cases) out << "- `" << c.name << "`: " << c.description << "\n";
  out << "\n| case | faces | K | ISI edge rms | ISI edge max | ISI dihedral mean | ISI dihedral max | LERP edge rms | "
         "LERP edge max | LERP dihedral mean | LERP dihedral max | clamped faces | painted ms | global ms | "
         "painted / global |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for(const Painted_row& r : rows) {
    out << "| " << r.case_name << " | " << r.faces << " | " << r.keys << " | ";
    if(r.status != "ok") {
      out << r.status << " | | | | | | | | | | | |\n";
      continue;
    }
    out << fmt(r.ours.edge_length_rms) << " | " << fmt(r.ours.edge_length_max) << " | " << fmt(r.ours.dihedral_mean)
        << " | " << fmt(r.ours.dihedral_max) << " | ";
    if(r.lerp_status == "ok")
      out << fmt(r.lerp.edge_length_rms) << " | " << fmt(r.lerp.edge_length_max) << " | " << fmt(r.lerp.dihedral_mean)
          << " | " << fmt(r.lerp.dihedral_max) << " | ";
    else
      out << "degenerate | | | | ";
    out << r.clamped << " | " << fmt(r.painted_ms) << " | " << fmt(r.global_ms) << " | " << fmt(r.painted_ms / r.global_ms)
        << " |\n";
  }
}

/// The known answers of the generated cases (and of the rigid data case, when present).
bool check(const std::vector<Row>& rows)
{
  bool ok = true;
  auto fail = [&](const std::string& what) {
    std::cout << "CHECK FAILED: " << what << "\n";
    ok = false;
  };
  std::size_t checked = 0;
  for(const Row& r : rows) {
    const std::string where = r.case_name + " / " + r.method + " at s = " + fmt(r.s);
    const bool is_ours = r.method.rfind("ISI", 0) == 0;
    // Baselines may legitimately collapse faces (LERP does); ours must always give a valid shape.
    if(!r.ok()) {
      if(is_ours || r.status.rfind("degenerate", 0) != 0) fail(where + ": " + r.status);
      continue;
    }
    const ISI::Distortion& e = r.distortion;
    if(!std::isfinite(e.edge_length_rms) || !std::isfinite(e.edge_length_max) || !std::isfinite(e.dihedral_max))
      fail(where + ": non-finite errors");
    if(r.case_name == "strip_roll" && r.method == "ISI") {
      ++checked;
      if(!(e.edge_length_rms < 1e-3)) fail(where + ": rms edge error " + fmt(e.edge_length_rms) + " >= 1e-3 on an isometry");
    }
    if(r.case_name == "strip_roll" && r.method == "LERP") {
      ++checked;
      if(!(e.edge_length_rms > 1e-2)) fail(where + ": LERP rms edge error " + fmt(e.edge_length_rms) + " <= 1e-2 on a roll");
    }
    if(r.method == "ISI-reduced") {
      // It approximates ISI: its own targets, not ISI's known answers.
      ++checked;
      if(!(r.deviation_rms <= REDUCED_RMS_TARGET && r.deviation_max <= REDUCED_MAX_TARGET))
        fail(where + ": deviation from ISI rms " + fmt(r.deviation_rms) + ", max " + fmt(r.deviation_max) +
             " above the targets");
      continue;
    }
    if(r.case_name == "rigid_rotation" || r.case_name == "rigid_cylinders") {
      ++checked;
      if(is_ours || r.method == "DG") {
        if(!(e.edge_length_max < 1e-9 && e.dihedral_max < 1e-8))
          fail(where + ": a rigid motion is not reproduced (edge max " + fmt(e.edge_length_max) + ", dihedral max " +
               fmt(e.dihedral_max) + ")");
      } else if(r.method == "LERP" && !(e.edge_length_rms > 1e-2)) {
        fail(where + ": LERP rms edge error " + fmt(e.edge_length_rms) + " <= 1e-2 on a large rotation");
      }
    }
  }
  if(checked == 0) fail("no known-answer case was evaluated");
  std::cout << (ok ? "all checks passed (" : "checks failed (") << checked << " known-answer rows)\n";
  return ok;
}

} // namespace

int main(int argc, char* argv[])
{
  isi_support::limit_solver_threads_for_this_program();
  bool quick = false, do_check = false;
  int repeat = 1;
  std::string data_dir = std::string(ISI_SOURCE_DIR) + "/../shared/data", out_dir = ".", only;
  std::string command = "quality";
  std::string proportioned_sizes = "10k,100k";
  std::string method_list; // --methods; empty: all
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    command += " " + a;
    auto value = [&]() -> std::string {
      if(i + 1 >= argc) {
        std::cerr << "error: " << a << " needs a value\n";
        std::exit(2);
      }
      command += std::string(" ") + argv[i + 1];
      return argv[++i];
    };
    if(a == "--quick") {
      quick = true;
      solver_rounds.target_seconds = 0.25;
    }
    else if(a == "--check") do_check = true;
    else if(a == "--data") data_dir = value();
    else if(a == "--out") out_dir = value();
    else if(a == "--repeat") repeat = (std::max)(1, std::atoi(value().c_str()));
    else if(a == "--case") only = value();
    else if(a == "--proportioned") proportioned_sizes = value();
    else if(a == "--methods") method_list = value();
    else if(a == "--no-solver-comparison") compares_solvers = false;
    else if(a == "--frame-solvers-only") frame_solvers_only = true;
    else if(a == "--s") {
      SEQUENCE_PARAMETERS.clear();
      std::stringstream in(value());
      std::string part;
      while(std::getline(in, part, ',')) SEQUENCE_PARAMETERS.push_back(std::atof(part.c_str()));
      if(SEQUENCE_PARAMETERS.empty()) {
        std::cerr << "error: --s needs a comma-separated list of parameters\n";
        return 2;
      }
    }
    else {
      std::cerr << "usage: " << argv[0]
                << " [--quick] [--check] [--data DIR] [--out DIR] [--repeat N] [--case SUBSTRING] [--s LIST]"
                   " [--proportioned LIST] [--methods LIST] [--no-solver-comparison] [--frame-solvers-only]\n";
      return 2;
    }
  }
  ::mkdir(out_dir.c_str(), 0755);

  std::vector<Method> methods;
  const std::vector<std::string> wanted = split_list(method_list);
  for(const Method& m : interpolation_methods())
    if((m.use & IN_QUALITY) &&
       (wanted.empty() || m.name == "ISI" || std::find(wanted.begin(), wanted.end(), m.name) != wanted.end()))
      methods.push_back(m);

  std::vector<Case> cases = generated_cases();
  for(Case& c : data_cases(data_dir, quick)) cases.push_back(std::move(c));
  if(!quick) {
    try {
      for(Case& c : proportioned_cases(split_list(proportioned_sizes))) cases.push_back(std::move(c));
    } catch(const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 2;
    }
  }
  if(!only.empty())
    cases.erase(std::remove_if(cases.begin(), cases.end(),
                               [&](const Case& c) { return c.name.find(only) == std::string::npos; }),
                cases.end());

  std::vector<Row> rows;
  std::vector<Solver_row> solver_rows;
  for(const Case& c : cases) {
    std::cout << c.name << " (" << num_faces(c.keys.front()) << " faces, " << c.keys.size() << " key-frames)\n";
    try {
      Solver_row solvers;
      for(const Row& r : evaluate(c, methods, repeat, solvers)) rows.push_back(r);
      solver_rows.push_back(solvers);
    } catch(const std::exception& e) {
      // The judge itself failed (invalid key-frames): the case cannot be scored.
      std::cout << "  case " << c.name << " skipped: " << e.what() << "\n";
    }
  }

  auto has_method = [&](const std::string& name) {
    return std::any_of(methods.begin(), methods.end(), [&](const Method& m) { return m.name == name; });
  };
  std::vector<Energy_race> races;
  for(const Case& c : cases)
    if(!frame_solvers_only && num_faces(c.keys.front()) <= RACE_MAX_FACES && c.runs("ISI-polish") && c.runs("GN-key0") &&
       has_method("ISI-polish") && has_method("GN-key0")) {
      std::cout << "energy race " << c.name << " ..." << std::flush;
      races.push_back(race(c, repeat));
      std::cout << " " << races.back().status << "\n";
    }

  std::vector<Painted_case> painted;
  for(Painted_case& c : painted_cases())
    if(!frame_solvers_only && wanted.empty() && (only.empty() || c.name.find(only) != std::string::npos) &&
       !(quick && num_faces(c.keys.front()) > 10000))
      painted.push_back(std::move(c));
  std::vector<Painted_row> painted_rows;
  for(const Painted_case& c : painted) {
    std::cout << "painted " << c.name << " ..." << std::flush;
    painted_rows.push_back(painted_row(c, repeat));
    std::cout << " " << painted_rows.back().status << "\n";
  }

  write_csv(rows, out_dir + "/quality.csv");
  write_solver_csv(solver_rows, out_dir + "/frame_solvers.csv");
  write_markdown(rows, cases, methods, command, out_dir + "/quality.md");
  {
    std::ofstream md(out_dir + "/quality.md", std::ios::app);
    write_reduced_markdown(rows, cases, md);
    write_solver_markdown(solver_rows, md);
    write_race_markdown(races, md);
    write_painted_markdown(painted, painted_rows, md);
  }
  std::cout << "wrote " << out_dir << "/quality.csv, " << out_dir << "/frame_solvers.csv and " << out_dir
            << "/quality.md\n";
  if(do_check && !check(rows)) return 1;
  return 0;
}
