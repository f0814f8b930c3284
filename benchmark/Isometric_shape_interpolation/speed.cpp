// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The speed ladder (Google Benchmark): a tube of n x 2n quads (4 n^2 faces) bent from straight
// to 270 degrees, at about 1k, 10k, 100k, 400k (and 1M) faces; and the same sizes of the
// proportioned tube, far from isometric (key_frame_families.h), named "proportioned:SIZE".
// Per size:
//   setup/<method>      the one-time work for two key-frames (construction + add_key_frame for ours)
//   inbetween/<method>  one in-between, t cycling through 0.25, 0.5, 0.75
//   floor/backsub3      one back-substitution of the factored vertex Laplacian with three
//                       right-hand sides: Eigen's SimplicialLDLT::solve() on a matrix of three
//                       columns (the DG baseline's own solve, baselines/Edge_vector_poisson_solver.h),
//                       what a global linear method built on Eigen pays per in-between at least
//   solvers/ISI         the frame-solver comparison (frame_solver_comparison.h): our method with
//                       the default (AUTOMATIC), CG forced and direct forced, timed in
//                       interleaved rounds at t = 0.25, 0.5, 0.75 (t = 0.5 only above 200k
//                       faces); the medians, their ratio, the solver the default chose and its
//                       deviation from the direct solve are counters (one benchmark iteration)
// The benchmarks of the proportioned tube are named "proportioned:<kind>/<method>/<faces>".
// Google Benchmark reports wall-clock and process CPU time (all threads). On a shared machine
// the CPU time is the robust figure; compare figures of one run only.
//
//   speed [--isi_sizes=1k,10k,100k,400k] [--isi_methods=ISI,DG,...] [--isi_memory]
//         [--isi_memory_out=FILE] [--isi_check] [--isi_rounds=5,15,5,60] [Google Benchmark flags]
//
// --isi_sizes (or the environment variable ISI_SPEED_SIZES): labels 1k 10k 100k 400k 1m, or face
// counts, of the bent tube; "proportioned:100k" and the like for the proportioned tube. --isi_memory first runs, per size and method, a fresh process (this program with
// --isi_probe) that builds the key-frames, sets up, makes one in-between at t = 0.5 and reports
// its peak memory (VmHWM) and times; it also compares the positions of ISI and ISI-direct.
// --isi_rounds=MIN,MAX,TARGET_S,MAX_S: the rounds of the frame-solver comparison (at least MIN,
// at most MAX, more than MIN only while they took less than TARGET_S seconds of CPU, one only
// once a round took MAX_S). --isi_check exits 1 if a probe failed, gave non-finite positions, or ISI and ISI-direct differ
// by more than 1e-6 of the bounding-box diagonal.

#include "frame_solver_comparison.h"
#include "key_frame_families.h"
#include "methods.h"
#include "program_support.h"

#include <isi_support/program_threads.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ctime>
#include <limits>

#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

using namespace ISI_bench;

struct Size
{
  std::string family; // of key_frame_families.h
  std::string label;
  std::size_t n; // n x 2n quads around x along

  std::size_t faces() const { return 4 * n * n; }
  /// As given to --isi_sizes: "100k" for the bent tube, "proportioned:100k".
  std::string id() const { return family == "tube" ? label : family + ":" + label; }
  /// The prefix of the benchmark names: "" for the bent tube, "proportioned:".
  std::string prefix() const { return family == "tube" ? std::string() : family + ":"; }
};

Size parse_size(const std::string& s)
{
  std::string lower = s;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  std::string family = "tube";
  const std::size_t colon = lower.find(':');
  if(colon != std::string::npos) {
    family = lower.substr(0, colon);
    lower = lower.substr(colon + 1);
  }
  if(family != "tube" && family != "proportioned") {
    std::cerr << "error: unknown family '" << family << "' in size '" << s << "' (tube, proportioned)\n";
    std::exit(2);
  }
  if(const std::size_t n = named_size_n(lower)) return {family, lower, n};
  char* end = nullptr;
  const double faces = std::strtod(lower.c_str(), &end);
  if(end == lower.c_str() || *end != '\0' || !(faces >= 16.)) {
    std::cerr << "error: invalid size '" << s << "' (use 1k, 10k, 100k, 400k, 1m or a face count >= 16, "
                 "optionally after proportioned:)\n";
    std::exit(2);
  }
  return {family, lower, std::size_t(std::lround(std::sqrt(faces / 4.)))};
}

/// The two key-frames of a size (key_frame_families.h).
Key_frames make_key_frames(const Size& size) { return family_key_frames(size.family, size.n); }

std::vector<double> weights_at(double t) { return {1. - t, t}; }

const Method& find_method(const std::vector<Method>& methods, const std::string& name)
{
  for(const Method& m : methods)
    if(m.name == name) return m;
  std::cerr << "error: unknown method '" << name << "'\n";
  std::exit(2);
}

// The key-frames of the current size and one set-up method object, kept across the repeated
// calls Google Benchmark makes of a benchmark function, and across the benchmarks of a size
// (they run in registration order): the ladder must not pay a 400k set-up more than needed.
struct Cache
{
  std::string size_label;
  std::unique_ptr<Key_frames> keys;
  std::string method_key;
  std::unique_ptr<Interpolation_method> method;
  std::unique_ptr<Mesh> out;

  const Key_frames& key_frames(const Size& size)
  {
    if(size_label != size.id() || !keys) {
      release_method();
      keys.reset(); // free the previous size first
      keys = std::make_unique<Key_frames>(make_key_frames(size));
      size_label = size.id();
    }
    return *keys;
  }

  void release_method()
  {
    method.reset();
    out.reset();
    method_key.clear();
  }

  Interpolation_method& set_up(const Size& size, const Method& m)
  {
    const Key_frames& k = key_frames(size);
    const std::string key = m.name + "/" + size.id();
    if(method_key != key || !method) {
      method.reset();
      method = m.set_up(k);
      method_key = key;
      out = std::make_unique<Mesh>(k.front());
      // Untimed: the first in-between may do one-time work (the direct frame solve analyses the
      // sparsity pattern there); the probes time it apart.
      method->blend(weights_at(0.5), *out);
    }
    return *method;
  }
};

Cache cache;

void set_counters(benchmark::State& state, const Size& size)
{
  state.counters["faces"] = double(size.faces());
  state.counters["vertices"] = double(num_vertices(cache.key_frames(size).front()));
}

/// The rounds of the frame-solver comparison: at least 5, more while they take less than five
/// seconds (at most 15); one where a round takes more than a minute (--isi_rounds).
Round_budget speed_rounds = {5, 15, 5., 60.};

void register_solver_comparison(const Size& size)
{
  benchmark::RegisterBenchmark(
    (size.prefix() + "solvers/ISI/" + std::to_string(size.faces())).c_str(), [size](benchmark::State& state) {
      cache.release_method(); // three of ours at once: free the cached method first
      const Key_frames& keys = cache.key_frames(size);
      std::vector<std::vector<double>> weights = {weights_at(0.25), weights_at(0.5), weights_at(0.75)};
      if(size.faces() > 200000) weights = {weights_at(0.5)};
      Frame_solver_comparison c;
      for(auto _ : state) c = compare_frame_solvers(keys, weights, speed_rounds);
      state.counters["automatic_ms"] = c.ms[c.AUTOMATIC];
      state.counters["cg_ms"] = c.ms[c.CG];
      state.counters["direct_ms"] = c.ms[c.DIRECT];
      state.counters["ratio"] = c.ratio();
      state.counters["deviation"] = c.deviation;
      state.counters["rounds"] = double(c.rounds);
      double iterations = 0.;
      for(const Report& r : c.automatic_reports) iterations += double(r.frame_solver_iterations);
      state.counters["automatic_cg_iterations"] = iterations / double(c.automatic_reports.size());
      state.SetLabel(c.automatic_used());
      set_counters(state, size);
    })->Iterations(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
}

void register_benchmarks(const std::vector<Size>& sizes, const std::vector<Method>& methods)
{
  for(const Size& size : sizes) {
    const std::string suffix = "/" + std::to_string(size.faces());
    register_solver_comparison(size);
    for(const Method& m : methods) {
      // Set-up of LERP is a copy; ISI-direct's = ISI's; ISI-reduced's is ISI's + the precomputation.
      if(m.name != "ISI" && m.name != "DG" && m.name != "ISI-reduced") continue;
      benchmark::RegisterBenchmark((size.prefix() + "setup/" + m.name + suffix).c_str(), [size, m](benchmark::State& state) {
        const Key_frames& keys = cache.key_frames(size);
        std::unique_ptr<Interpolation_method> object;
        for(auto _ : state) {
          object = m.set_up(keys);
          benchmark::DoNotOptimize(object.get());
          state.PauseTiming();
          object.reset();
          state.ResumeTiming();
        }
        set_counters(state, size);
      })->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
    }
    for(const Method& m : methods) {
      if(size.faces() > m.speed_max_faces) continue;
      benchmark::RegisterBenchmark((size.prefix() + "inbetween/" + m.name + suffix).c_str(), [size, m](benchmark::State& state) {
        Interpolation_method& object = cache.set_up(size, m);
        const std::vector<double> w[3] = {weights_at(0.25), weights_at(0.5), weights_at(0.75)};
        std::size_t i = 0;
        double polish_iterations = 0., polish_factorizations = 0., polish_energy = 0.;
        bool is_supernodal = false;
        for(auto _ : state) {
          const Report report = object.blend(w[i++ % 3], *cache.out);
          benchmark::ClobberMemory();
          polish_iterations += double(report.polish_iterations);
          polish_factorizations += double(report.polish_factorizations);
          polish_energy += report.polish_final_energy;
          is_supernodal = report.polish_solver_choice.find("supernodal") != std::string::npos;
        }
        set_counters(state, size);
        if(polish_iterations > 0.) { // per in-between, over t = 0.25, 0.5, 0.75 in turn
          const double n = double(i);
          state.counters["polish_iterations"] = polish_iterations / n;
          state.counters["polish_factorizations"] = polish_factorizations / n;
          state.counters["polish_energy"] = polish_energy / n;
          state.counters["polish_supernodal"] = is_supernodal ? 1. : 0.;
        }
        if(const auto* reduced = dynamic_cast<const Reduced_isometric_method*>(&object)) {
          state.counters["samples"] = double(reduced->precomputation().number_of_samples);
          state.counters["modes"] = double(reduced->precomputation().number_of_modes);
          state.counters["precompute_s"] = reduced->precomputation().seconds;
          state.counters["estimated_deviation"] = reduced->precomputation().estimated_max_deviation;
        }
      })->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
      if(m.name == "ISI") {
        // Right after ISI: the quality certificate's self-intersection check of its in-between
        // (Options::count_self_intersections; the tool's default), against the in-between's time.
        benchmark::RegisterBenchmark((size.prefix() + "certificate/self_intersections" + suffix).c_str(), [size, m](benchmark::State& state) {
          cache.set_up(size, m).blend(weights_at(0.5), *cache.out);
          std::size_t pairs = 0;
          for(auto _ : state) {
            pairs = CGAL::Isometric_interpolation::count_self_intersecting_face_pairs(*cache.out);
            benchmark::DoNotOptimize(pairs);
          }
          state.counters["face_pairs"] = double(pairs);
          set_counters(state, size);
        })->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
      }
      if(m.name == "ISI-reduced") {
        // Right after ISI-reduced: the physical floor of its in-between, reading the basis
        // (streaming as many bytes as the model holds) and writing the output points.
        benchmark::RegisterBenchmark((size.prefix() + "floor/read_basis" + suffix).c_str(), [size, m](benchmark::State& state) {
          auto& reduced = dynamic_cast<Reduced_isometric_method&>(cache.set_up(size, m));
          const Eigen::VectorXf bytes = Eigen::VectorXf::Ones(Eigen::Index(reduced.precomputation().memory_bytes / sizeof(float)));
          for(auto _ : state) {
            const float sum = bytes.sum(); // vectorized: the memory traffic is the cost
            benchmark::DoNotOptimize(sum);
          }
          state.counters["basis_MB"] = double(reduced.precomputation().memory_bytes) / 1e6;
          set_counters(state, size);
        })->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
        benchmark::RegisterBenchmark((size.prefix() + "floor/write_points" + suffix).c_str(), [size, m](benchmark::State& state) {
          cache.set_up(size, m);
          const Positions P = read_positions(cache.key_frames(size).front(), get(CGAL::vertex_point, cache.key_frames(size).front()));
          for(auto _ : state) {
            write_positions(P, *cache.out, get(CGAL::vertex_point, *cache.out));
            benchmark::ClobberMemory();
          }
          set_counters(state, size);
        })->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
      }
      if(m.name == "DG") {
        // Right after DG: its cached object holds the factored Laplacian.
        benchmark::RegisterBenchmark((size.prefix() + "floor/backsub3" + suffix).c_str(), [size, m](benchmark::State& state) {
          auto& dg = dynamic_cast<Deformation_gradient_method&>(cache.set_up(size, m));
          Edge_vector_poisson_solver& solver = dg.baseline().poisson_solver();
          // The cost of a back-substitution does not depend on the values of the right-hand side.
          const Eigen::MatrixXd B = Eigen::MatrixXd::Random(solver.size(), 3);
          Eigen::MatrixXd X;
          for(auto _ : state) {
            solver.back_substitute(B, X);
            benchmark::DoNotOptimize(X.data());
          }
          set_counters(state, size);
        })->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
      }
    }
  }
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The child side of --isi_memory: one method at one size in a fresh process.
int run_probe(const std::string& spec, const std::string& positions_file, const std::vector<Method>& methods)
{
  const std::size_t colon = spec.rfind(':');
  if(colon == std::string::npos) return 2;
  const Size size = parse_size(spec.substr(0, colon));
  const Method& m = find_method(methods, spec.substr(colon + 1));
  const Key_frames keys = make_key_frames(size);
  Mesh out = keys.front();
  const long rss_mesh = status_kb("VmRSS:");
  auto start = std::chrono::steady_clock::now();
  double cpu_start = cpu_seconds();
  std::unique_ptr<Interpolation_method> object = m.set_up(keys);
  const double setup_s = seconds_since(start), setup_cpu_s = cpu_seconds() - cpu_start;
  const long hwm_setup = status_kb("VmHWM:");
  start = std::chrono::steady_clock::now();
  cpu_start = cpu_seconds();
  const Report report = object->blend(weights_at(0.5), out);
  const double inbetween_s = seconds_since(start), inbetween_cpu_s = cpu_seconds() - cpu_start;
  const long hwm = status_kb("VmHWM:");
  bool finite = true;
  if(!positions_file.empty()) {
    std::ofstream f(positions_file, std::ios::binary);
    for(auto v : vertices(out)) {
      const double p[3] = {out.point(v).x(), out.point(v).y(), out.point(v).z()};
      finite = finite && std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
      f.write(reinterpret_cast<const char*>(p), sizeof p);
    }
  }
  std::printf("probe faces=%zu vertices=%zu rss_mesh_kb=%ld hwm_setup_kb=%ld hwm_kb=%ld setup_s=%.6g inbetween_s=%.6g "
              "setup_cpu_s=%.6g inbetween_cpu_s=%.6g frame_iterations=%zu fallback=%d finite=%d polish_iterations=%zu "
              "polish_energy=%.9g\n",
              std::size_t(num_faces(keys.front())), std::size_t(num_vertices(keys.front())), rss_mesh, hwm_setup, hwm,
              setup_s, inbetween_s, setup_cpu_s, inbetween_cpu_s, report.frame_solver_iterations,
              report.used_direct_frame_solver_fallback ? 1 : 0, finite ? 1 : 0, report.polish_iterations,
              report.polish_final_energy);
  return 0;
}

struct Probe_result
{
  std::string size_label, method;
  bool ok = false;
  std::map<std::string, double> values; // the key=value pairs of the probe line
  long maxrss_kb = -1;                  // of the child, from wait4
};

Probe_result spawn_probe(const std::string& self, const Size& size, const std::string& method,
                         const std::string& positions_file)
{
  Probe_result r;
  r.size_label = size.id();
  r.method = method;
  int fd[2];
  if(::pipe(fd) != 0) return r;
  const pid_t pid = ::fork();
  if(pid < 0) return r;
  if(pid == 0) {
    ::dup2(fd[1], STDOUT_FILENO);
    ::close(fd[0]);
    ::close(fd[1]);
    const std::string a1 = "--isi_probe=" + size.id() + ":" + method, a2 = "--isi_positions=" + positions_file;
    ::execl(self.c_str(), self.c_str(), a1.c_str(), a2.c_str(), static_cast<char*>(nullptr));
    std::_Exit(127);
  }
  ::close(fd[1]);
  std::string output;
  char buffer[4096];
  ssize_t n;
  while((n = ::read(fd[0], buffer, sizeof buffer)) > 0) output.append(buffer, std::size_t(n));
  ::close(fd[0]);
  int status = 0;
  struct rusage usage;
  if(::wait4(pid, &status, 0, &usage) == pid) r.maxrss_kb = usage.ru_maxrss;
  const std::size_t p = output.find("probe ");
  if(WIFEXITED(status) && WEXITSTATUS(status) == 0 && p != std::string::npos) {
    std::stringstream in(output.substr(p + 6));
    std::string kv;
    while(in >> kv) {
      const std::size_t eq = kv.find('=');
      if(eq != std::string::npos) r.values[kv.substr(0, eq)] = std::atof(kv.c_str() + eq + 1);
    }
    r.ok = r.values.count("hwm_kb") > 0;
  } else {
    std::cerr << "probe " << size.id() << ":" << method << " failed (status " << status << "): " << output << "\n";
  }
  return r;
}

std::vector<double> read_positions_file(const std::string& name)
{
  std::ifstream f(name, std::ios::binary);
  std::vector<double> x;
  double v;
  while(f.read(reinterpret_cast<char*>(&v), sizeof v)) x.push_back(v);
  return x;
}

/// max |p_ISI - p_ISI-direct| / bounding-box diagonal of p_ISI, on the probes' flat arrays.
double relative_deviation(const std::vector<double>& a, const std::vector<double>& b)
{
  if(a.size() != b.size() || a.empty() || a.size() % 3 != 0) return std::numeric_limits<double>::infinity();
  const Eigen::Index n = Eigen::Index(a.size() / 3);
  return ISI_bench::relative_deviation(Eigen::Map<const Positions>(a.data(), 3, n), Eigen::Map<const Positions>(b.data(), 3, n));
}

/// --isi_memory: the probes of every size and method; writes a JSON file. Returns false if a
/// check failed.
bool run_probes(const std::vector<Size>& sizes, const std::vector<Method>& methods, const std::string& json_name)
{
  char self[4096];
  const ssize_t len = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if(len <= 0) { std::cerr << "error: cannot find /proc/self/exe\n"; return false; }
  self[len] = '\0';
  char dir_template[] = "/tmp/isi_speed_XXXXXX";
  const char* dir = ::mkdtemp(dir_template);
  if(dir == nullptr) { std::cerr << "error: cannot create a temporary directory\n"; return false; }

  bool ok = true;
  std::ofstream json(json_name);
  json << "{\n  \"probes\": [\n";
  std::ostringstream agreement_json;
  bool first = true, first_agreement = true;
  for(const Size& size : sizes) {
    std::map<std::string, std::string> files;
    for(const Method& m : methods) {
      if(size.faces() > m.speed_max_faces) continue;
      const std::string file = std::string(dir) + "/" + size.family + "_" + size.label + "_" + m.name + ".bin";
      std::cout << "probe " << size.id() << " " << m.name << " ..." << std::flush;
      const Probe_result r = spawn_probe(self, size, m.name, file);
      if(!r.ok) { ok = false; std::cout << " FAILED\n"; continue; }
      files[m.name] = file;
      auto v = [&](const char* k) { return r.values.count(k) ? r.values.at(k) : -1.; };
      std::cout << " peak " << v("hwm_kb") / 1024. << " MB, set-up " << v("setup_s") << " s (CPU "
                << v("setup_cpu_s") << " s), first in-between " << v("inbetween_s") << " s (CPU "
                << v("inbetween_cpu_s") << " s)\n";
      if(v("finite") != 1.) { ok = false; std::cout << "CHECK FAILED: " << m.name << " at " << size.id() << ": non-finite positions\n"; }
      json << (first ? "" : ",\n") << "    {\"size\": \"" << size.id() << "\", \"family\": \"" << size.family
           << "\", \"method\": \"" << m.name
           << "\", \"faces\": " << v("faces") << ", \"vertices\": " << v("vertices")
           << ", \"rss_after_key_frames_MB\": " << v("rss_mesh_kb") / 1024. << ", \"peak_after_setup_MB\": "
           << v("hwm_setup_kb") / 1024. << ", \"peak_MB\": " << v("hwm_kb") / 1024.
           << ", \"maxrss_MB\": " << double(r.maxrss_kb) / 1024. << ", \"setup_s\": " << v("setup_s")
           << ", \"first_inbetween_s\": " << v("inbetween_s") << ", \"setup_cpu_s\": " << v("setup_cpu_s")
           << ", \"first_inbetween_cpu_s\": " << v("inbetween_cpu_s")
           << ", \"frame_solver_iterations\": " << v("frame_iterations") << ", \"direct_fallback\": " << v("fallback")
           << ", \"polish_iterations\": " << v("polish_iterations") << ", \"polish_final_energy\": " << v("polish_energy")
           << "}";
      first = false;
    }
    if(files.count("ISI") && files.count("ISI-direct")) {
      const double dev = relative_deviation(read_positions_file(files["ISI"]), read_positions_file(files["ISI-direct"]));
      std::cout << "ISI vs ISI-direct at " << size.id() << ": max deviation " << dev << " x diagonal\n";
      if(!(dev <= 1e-6)) { ok = false; std::cout << "CHECK FAILED: ISI and ISI-direct differ by more than 1e-6 x diagonal\n"; }
      agreement_json << (first_agreement ? "" : ",\n") << "    {\"size\": \"" << size.id()
                     << "\", \"ISI_vs_ISI-direct_max_deviation_over_diagonal\": " << dev << "}";
      first_agreement = false;
    }
    for(const auto& f : files) std::remove(f.second.c_str());
  }
  json << "\n  ],\n  \"agreement\": [\n" << agreement_json.str() << "\n  ]\n}\n";
  ::rmdir(dir);
  std::cout << "wrote " << json_name << "\n";
  return ok;
}

} // namespace

int main(int argc, char* argv[])
{
  isi_support::limit_solver_threads_for_this_program();
  std::string sizes_spec = std::getenv("ISI_SPEED_SIZES") ? std::getenv("ISI_SPEED_SIZES") : "1k,10k,100k,400k";
  std::string methods_spec, memory_out = "speed_memory.json", probe, positions_file;
  bool memory = false, do_check = false;
  // Our flags first; the rest goes to Google Benchmark.
  std::vector<char*> rest = {argv[0]};
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* flag) { return a.substr(std::strlen(flag)); };
    if(a.rfind("--isi_sizes=", 0) == 0) sizes_spec = value("--isi_sizes=");
    else if(a.rfind("--isi_methods=", 0) == 0) methods_spec = value("--isi_methods=");
    else if(a == "--isi_memory") memory = true;
    else if(a.rfind("--isi_memory_out=", 0) == 0) memory_out = value("--isi_memory_out=");
    else if(a == "--isi_check") do_check = true;
    else if(a.rfind("--isi_rounds=", 0) == 0) {
      Round_budget& b = speed_rounds;
      if(std::sscanf(value("--isi_rounds=").c_str(), "%d,%d,%lf,%lf", &b.min_rounds, &b.max_rounds, &b.target_seconds,
                     &b.max_seconds) != 4) {
        std::cerr << "error: --isi_rounds=MIN,MAX,TARGET_S,MAX_S\n";
        return 2;
      }
    }
    else if(a.rfind("--isi_probe=", 0) == 0) probe = value("--isi_probe=");
    else if(a.rfind("--isi_positions=", 0) == 0) positions_file = value("--isi_positions=");
    else rest.push_back(argv[i]);
  }

  std::vector<Method> methods;
  for(const Method& m : interpolation_methods())
    if(m.use & IN_SPEED) methods.push_back(m);
  if(!probe.empty()) {
    try {
      return run_probe(probe, positions_file, methods);
    } catch(const std::exception& e) {
      std::cerr << "probe failed: " << e.what() << "\n";
      return 1;
    }
  }
  if(!methods_spec.empty()) {
    std::vector<Method> chosen;
    for(const std::string& name : split_list(methods_spec)) chosen.push_back(find_method(methods, name));
    methods = chosen;
  }
  std::vector<Size> sizes;
  for(const std::string& s : split_list(sizes_spec)) sizes.push_back(parse_size(s));

  int bargc = int(rest.size());
  benchmark::Initialize(&bargc, rest.data());
  if(benchmark::ReportUnrecognizedArguments(bargc, rest.data())) return 2;

  bool ok = true;
  // Before the benchmarks: the probes are fresh processes, but this one should stay small
  // while they run.
  if(memory) ok = run_probes(sizes, methods, memory_out);
  register_benchmarks(sizes, methods);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if(do_check && !ok) {
    std::cout << "checks failed\n";
    return 1;
  }
  return 0;
}
