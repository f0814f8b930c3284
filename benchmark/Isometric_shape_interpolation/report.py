#!/usr/bin/env python3
# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Tables and plots of the benchmarks (run by run_quality.sh and run_speed.sh).

  report.py quality DIR   reads DIR/quality.csv, writes DIR/quality_edge_rms.png,
                          DIR/quality_dihedral.png and DIR/quality_along_t.png
  report.py speed DIR     reads DIR/speed.json (Google Benchmark) and DIR/speed_memory.json,
                          writes DIR/speed.md and DIR/speed.png

The tables need only the standard library; the plots need matplotlib (Debian: python3-matplotlib)
and are skipped, saying so, without it.
"""

import csv
import json
import math
import os
import sys
from collections import OrderedDict, defaultdict


def load_pyplot():
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError:
        print("matplotlib is missing (Debian: apt-get install python3-matplotlib): no plots", file=sys.stderr)
        return None


# ---------------------------------------------------------------- quality

def quality(directory):
    rows = list(csv.DictReader(open(os.path.join(directory, "quality.csv"))))
    cases = list(OrderedDict.fromkeys(r["case"] for r in rows))
    methods = list(OrderedDict.fromkeys(r["method"] for r in rows))
    def value(r, key):
        try:
            v = float(r[key])
        except (TypeError, ValueError):
            return float("nan")
        return v
    table = {(r["case"], r["method"], float(r["s"])): r for r in rows}

    plt = load_pyplot()
    if plt is None:
        return
    floor = 1e-14  # exact results are drawn at this floor of the log axis

    def bars(key, scale, ylabel, name, title):
        fig, ax = plt.subplots(figsize=(max(8, 0.9 * len(cases) + 2), 4.8))
        width = 0.8 / len(methods)
        for j, m in enumerate(methods):
            xs, ys, bad = [], [], []
            for i, c in enumerate(cases):
                r = table.get((c, m, 0.5))
                x = i + (j - (len(methods) - 1) / 2) * width
                v = value(r, key) * scale if r is not None and r["status"] == "ok" else float("nan")
                if math.isnan(v):
                    bad.append(x)
                else:
                    xs.append(x)
                    ys.append(max(v, floor))
            bar = ax.bar(xs, ys, width, label=m)
            if bad:
                ax.plot(bad, [floor] * len(bad), "x", color=bar.patches[0].get_facecolor() if bar.patches else "k",
                        markersize=9, markeredgewidth=2)
        ax.set_yscale("log")
        ax.set_xticks(range(len(cases)))
        ax.set_xticklabels(cases, rotation=35, ha="right")
        ax.set_ylabel(ylabel)
        ax.set_title(title + " (x: degenerate or failed; exact results at %g)" % floor, fontsize=10)
        ax.legend(fontsize=8)
        ax.grid(axis="y", which="major", alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(directory, name), dpi=120)
        plt.close(fig)
        print("wrote", os.path.join(directory, name))

    bars("edge_length_rms", 100., "rms edge-length error (%)", "quality_edge_rms.png",
         "RMS edge-length error at s = 0.5 against the blended target")
    bars("dihedral_mean", 1., "mean dihedral error (rad)", "quality_dihedral.png",
         "Mean dihedral error at s = 0.5 against the blended target")

    n = len(cases)
    cols = min(4, n)
    nrows = (n + cols - 1) // cols
    fig, axes = plt.subplots(nrows, cols, figsize=(4 * cols, 3.2 * nrows), squeeze=False)
    for k, c in enumerate(cases):
        ax = axes[k // cols][k % cols]
        for m in methods:
            pts = sorted((float(r["s"]), max(100. * value(r, "edge_length_rms"), floor))
                         for r in rows if r["case"] == c and r["method"] == m and r["status"] == "ok")
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", label=m, markersize=4)
        ax.set_yscale("log")
        ax.set_title(c, fontsize=10)
        ax.set_xlabel("s (fraction of the sequence)")
        ax.set_ylabel("rms edge error (%)")
        ax.set_xlim(0, 1)
        ax.grid(alpha=0.3)
    for k in range(n, nrows * cols):
        axes[k // cols][k % cols].axis("off")
    axes[0][0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "quality_along_t.png"), dpi=110)
    plt.close(fig)
    print("wrote", os.path.join(directory, "quality_along_t.png"))


# ---------------------------------------------------------------- speed

def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    return "%.*g" % (digits, x)


def speed(directory):
    data = json.load(open(os.path.join(directory, "speed.json")))
    context = data.get("context", {})
    # faces -> "kind/method" -> seconds per iteration: process CPU time (all threads) and wall clock
    cpu, wall, iterations = defaultdict(dict), defaultdict(dict), defaultdict(dict)
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.}
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration" or "error_occurred" in b:
            continue
        kind, method, faces = b["name"].split("/")[:3]
        faces, key = int(faces), kind + "/" + method
        unit = scale[b.get("time_unit", "ns")]
        cpu[faces][key] = b["cpu_time"] * unit
        wall[faces][key] = b["real_time"] * unit
        iterations[faces][key] = b["iterations"]
    memory, agreement = [], {}
    memory_name = os.path.join(directory, "speed_memory.json")
    if os.path.exists(memory_name):
        m = json.load(open(memory_name))
        memory = m.get("probes", [])
        agreement = {a["size"]: a["ISI_vs_ISI-direct_max_deviation_over_diagonal"] for a in m.get("agreement", [])}

    sizes = sorted(cpu)
    methods = []
    for f in sizes:
        for key in cpu[f]:
            if key.startswith("inbetween/") and key[10:] not in methods:
                methods.append(key[10:])

    def ratio(times, f, a, b):
        x, y = times[f].get(a), times[f].get(b)
        return x / y if x is not None and y is not None and y > 0 else None

    def ms(f, key):
        c, w = cpu[f].get(key), wall[f].get(key)
        return "n/a" if c is None else "%s (%s)" % (fmt(1e3 * c), fmt(1e3 * w))

    def both_ratios(f, a, b):
        return "%s (%s)" % (fmt(ratio(cpu, f, a, b)), fmt(ratio(wall, f, a, b)))

    out = []
    out.append("# Speed ladder\n")
    out.append("Tube of n x 2n quads (4 n^2 faces), straight -> bent by 270 degrees; t cycles through "
               "0.25, 0.5, 0.75. One run of `speed` (Google Benchmark) on host %s, %s CPUs, load average "
               "at start %s. Figures are process CPU time (all threads), wall-clock time in parentheses: "
               "on a shared machine the CPU time is the robust one. Ratios are computed from figures of this run.\n"
               % (context.get("host_name", "?"), context.get("num_cpus", "?"),
                  ", ".join("%.2f" % x for x in context.get("load_avg", [])) or "?"))
    out.append("## Time per in-between (ms)\n")
    header = ("| faces | " + " | ".join(methods) +
              " | 3-RHS back-substitution | ISI-direct / ISI | ISI / back-substitution |")
    out.append(header)
    out.append("|" + "---|" * (header.count("|") - 1))
    for f in sizes:
        out.append("| %d | %s | %s | %s | %s |" % (
            f, " | ".join(ms(f, "inbetween/" + m) for m in methods), ms(f, "floor/backsub3"),
            both_ratios(f, "inbetween/ISI-direct", "inbetween/ISI"),
            both_ratios(f, "inbetween/ISI", "floor/backsub3")))
    out.append("\nIterations per figure: " + "; ".join(
        "%d faces: %s" % (f, ", ".join("%s %d" % (k, v) for k, v in iterations[f].items())) for f in sizes) + ".\n")

    out.append("## Set-up (ms)\n")
    out.append("ISI: construction + add_key_frame() of both key-frames. DG: topology, polar decompositions, "
               "factorization of the Laplacian. The first in-between after set-up may do one-time "
               "work (the direct frame solve analyses the sparsity pattern there): see the probes below.\n")
    out.append("| faces | ISI set-up | DG set-up |")
    out.append("|---|---|---|")
    for f in sizes:
        out.append("| %d | %s | %s |" % (f, ms(f, "setup/ISI"), ms(f, "setup/DG")))

    if memory:
        out.append("\n## Peak memory and cold times (one fresh process per size and method)\n")
        out.append("The process builds both key-frames and an output mesh, sets the method up and makes one "
                   "in-between at t = 0.5. Memory: VmHWM (peak resident set) of that process. Times: CPU (wall).\n")
        out.append("| faces | method | after key-frames (MB) | peak after set-up (MB) | peak (MB) | set-up (s) | first in-between (s) | CG iterations |")
        out.append("|---|---|---|---|---|---|---|---|")
        for p in memory:
            its = "%d%s" % (p.get("frame_solver_iterations", 0), " (fell back to direct)" if p.get("direct_fallback") else "")
            out.append("| %d | %s | %s | %s | %s | %s (%s) | %s (%s) | %s |" % (
                int(p["faces"]), p["method"], fmt(p["rss_after_key_frames_MB"], 4), fmt(p["peak_after_setup_MB"], 4),
                fmt(p["peak_MB"], 4), fmt(p.get("setup_cpu_s")), fmt(p["setup_s"]),
                fmt(p.get("first_inbetween_cpu_s")), fmt(p["first_inbetween_s"]), its))
        if agreement:
            out.append("\nISI vs ISI-direct at t = 0.5, max |p - q| / bounding-box diagonal: " +
                       "; ".join("%s: %s" % (k, fmt(v)) for k, v in agreement.items()) + ".\n")

    # The speed targets of the package (the default frame solve against the direct one, the cost
    # of an in-between in back-substitutions, the 1M rung), from this run.
    out.append("## Speed targets, as measured in this run (CPU, wall in parentheses)\n")
    out.append("The back-substitution is Eigen's SimplicialLDLT::solve() of the vertex Laplacian with three "
               "columns (see floor/backsub3 in README.md).\n")
    out.append("| figure | measured | target |")
    out.append("|---|---|---|")
    def near(n):
        f = min(sizes, key=lambda f: abs(math.log(f / n))) if sizes else None
        return f if f is not None and abs(math.log(f / n)) < 0.2 else None
    for n, target in ((1e5, ">= 5"), (4e5, ">= 15")):
        f = near(n)
        if f is not None:
            out.append("| %d faces: ISI-direct time / ISI time | %s | %s |"
                       % (f, both_ratios(f, "inbetween/ISI-direct", "inbetween/ISI"), target))
    f = near(1e5)
    if f is not None:
        out.append("| %d faces: ISI time / 3-RHS back-substitution | %s | <= 25 |"
                   % (f, both_ratios(f, "inbetween/ISI", "floor/backsub3")))
    f = near(1e6)
    if f is not None:
        probe = [p for p in memory if int(p["faces"]) == f and p["method"] == "ISI"]
        def seconds(key):
            c, w = cpu[f].get(key), wall[f].get(key)
            return "n/a" if c is None else "%s (%s)" % (fmt(c), fmt(w))
        out.append("| %d faces: ISI set-up (s) | %s | < 60 |" % (f, seconds("setup/ISI")))
        out.append("| %d faces: ISI first in-between after set-up (s, probe) | %s | |"
                   % (f, "%s (%s)" % (fmt(probe[0]["first_inbetween_cpu_s"]), fmt(probe[0]["first_inbetween_s"]))
                      if probe else "n/a"))
        out.append("| %d faces: ISI in-between (s) | %s | < 15 |" % (f, seconds("inbetween/ISI")))
        out.append("| %d faces: ISI peak memory (MB, probe) | %s | < 3072 |"
                   % (f, fmt(probe[0]["peak_MB"], 4) if probe else "n/a"))
    if agreement:
        out.append("| ISI vs ISI-direct positions / diagonal (worst size) | %s | <= 1e-6 |" % fmt(max(agreement.values())))
    # The polish from our linear in-between against the same Levenberg-Marquardt from key-frame 0.
    polish_sizes = [f for f in sizes if "inbetween/ISI-polish" in cpu[f] and "inbetween/GN-key0" in cpu[f]]
    if polish_sizes:
        out.append("\n## Nonlinear polish, from our in-between (ISI-polish) and from key-frame 0 (GN-key0)\n")
        out.append("In-between times of this run (ms, CPU (wall)); energies and iterations from the probes at t = 0.5. "
                   "GN-key0 stops at a relative energy decrease below 1e-4 or after 100 iterations.\n")
        out.append("| faces | ISI in-between | ISI-polish in-between | GN-key0 in-between | ISI-polish / GN-key0 "
                   "| ISI-polish energy (iterations) | GN-key0 energy (iterations) |")
        out.append("|---|---|---|---|---|---|---|")
        for f in polish_sizes:
            def energy(method):
                p = [p for p in memory if int(p["faces"]) == f and p["method"] == method]
                return ("%s (%d)" % (fmt(p[0].get("polish_final_energy")), int(p[0].get("polish_iterations", 0)))
                        if p else "n/a")
            out.append("| %d | %s | %s | %s | %s | %s | %s |" % (
                f, ms(f, "inbetween/ISI"), ms(f, "inbetween/ISI-polish"), ms(f, "inbetween/GN-key0"),
                both_ratios(f, "inbetween/ISI-polish", "inbetween/GN-key0"), energy("ISI-polish"), energy("GN-key0")))
    text = "\n".join(out) + "\n"
    open(os.path.join(directory, "speed.md"), "w").write(text)
    print(text)
    print("wrote", os.path.join(directory, "speed.md"))

    plt = load_pyplot()
    if plt is None:
        return
    fig, ax = plt.subplots(figsize=(7, 5))
    series = [("inbetween/" + m, "in-between " + m, "o-") for m in methods]
    series += [("floor/backsub3", "3-RHS back-substitution", "k--"), ("setup/ISI", "set-up ISI", "s:"),
               ("setup/DG", "set-up DG", "d:")]
    for key, label, style in series:
        pts = [(f, cpu[f][key]) for f in sizes if key in cpu[f]]
        if pts:
            ax.plot([p[0] for p in pts], [p[1] for p in pts], style, label=label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("faces")
    ax.set_ylabel("CPU time (s)")
    ax.set_title("Speed ladder (tube bent by 270 degrees)")
    ax.grid(which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "speed.png"), dpi=120)
    plt.close(fig)
    print("wrote", os.path.join(directory, "speed.png"))


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("quality", "speed"):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    (quality if sys.argv[1] == "quality" else speed)(sys.argv[2])
