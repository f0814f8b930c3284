#!/usr/bin/env python3
# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""Tables and plots of the benchmarks (run by run_quality.sh and run_speed.sh).

  report.py quality DIR [--fig FIGDIR]
                          reads DIR/quality.csv and DIR/frame_solvers.csv, writes
                          DIR/quality_edge_rms.png, DIR/quality_dihedral.png,
                          DIR/quality_along_t.png and DIR/quality_frame_solvers.png
  report.py speed DIR [--fig FIGDIR]
                          reads DIR/speed.json (Google Benchmark) and DIR/speed_memory.json,
                          writes DIR/speed.md and DIR/speed.png

With --fig, every plot is also written into FIGDIR at a lower resolution (the small PNGs that
README.md shows, in benchmark/Isometric_shape_interpolation/fig/). The tables need only the
standard library; the plots need matplotlib (Debian: python3-matplotlib) and are skipped,
saying so, without it.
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


FIG_DIR = None  # --fig
FIG_DPI = 72


def save(fig, plt, directory, name, dpi):
    """Writes the figure into directory (and at FIG_DPI into FIG_DIR) and closes it."""
    fig.savefig(os.path.join(directory, name), dpi=dpi)
    print("wrote", os.path.join(directory, name))
    if FIG_DIR is not None:
        os.makedirs(FIG_DIR, exist_ok=True)
        fig.savefig(os.path.join(FIG_DIR, name), dpi=FIG_DPI)
        print("wrote", os.path.join(FIG_DIR, name))
    plt.close(fig)


# ---------------------------------------------------------------- quality

def method_plots(plt, directory, rows, cases, methods, table, value):
    """The plots of the methods' rows (quality.csv)."""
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
        save(fig, plt, directory, name, 120)

    bars("edge_length_rms", 100., "rms edge-length error (%)", "quality_edge_rms.png",
         "RMS edge-length error at s = 0.5 against the blended target")
    bars("dihedral_mean", 1., "mean dihedral error (rad)", "quality_dihedral.png",
         "Mean dihedral error at s = 0.5 against the blended target")

    # One colour and one marker per method, the same in every panel (a panel that lacks some
    # methods must not hand their colours to others), and one legend for the figure. Lines that
    # coincide (ISI, ISI-CG and ISI-direct often agree to 1e-12) are told apart by their hollow
    # markers, drawn smaller for later methods so that the earlier ones show around them.
    style = method_styles(methods)
    n = len(cases)
    cols = min(4, n)
    nrows = (n + cols - 1) // cols
    spare = nrows * cols - n  # empty cells take the legend; else a row of it below the panels
    bottom = 0. if spare else 0.8
    fig, axes = plt.subplots(nrows, cols, figsize=(4 * cols, 3.2 * nrows + bottom), squeeze=False)
    drawn = []
    for k, c in enumerate(cases):
        ax = axes[k // cols][k % cols]
        for m in methods:
            pts = sorted((float(r["s"]), max(100. * value(r, "edge_length_rms"), floor))
                         for r in rows if r["case"] == c and r["method"] == m and r["status"] == "ok")
            if pts:
                colour, marker, size = style[m]
                ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", marker=marker, color=colour, label=m,
                        markersize=size, fillstyle="none", linewidth=1.2)
                if m not in drawn:
                    drawn.append(m)
        ax.set_yscale("log")
        ax.set_title(c, fontsize=10)
        ax.set_xlabel("s (fraction of the sequence)")
        ax.set_ylabel("rms edge error (%)")
        ax.set_xlim(0, 1)
        ax.grid(alpha=0.3)
    for k in range(n, nrows * cols):
        axes[k // cols][k % cols].axis("off")
    handles = [plt.Line2D([], [], color=style[m][0], marker=style[m][1], markersize=style[m][2], fillstyle="none",
                          label=m) for m in methods if m in drawn]
    if spare:
        legend_ax = axes[nrows - 1][cols - spare]
        legend_ax.legend(handles=handles, loc="center", ncol=2 if spare > 1 else 1, fontsize=9, title="method",
                         frameon=False)
        fig.tight_layout()
    else:
        fig.legend(handles=handles, loc="lower center", ncol=min(len(handles), 9), fontsize=9, frameon=False)
        fig.tight_layout(rect=(0, bottom / (3.2 * nrows + bottom), 1, 1))
    save(fig, plt, directory, "quality_along_t.png", 110)


MARKERS = ["o", "s", "^", "v", "D", "P", "X", "*", "<", ">", "h", "d"]


def method_styles(methods):
    """method -> (colour, marker, marker size): fixed by the method's place in the list."""
    return {m: ("C%d" % (i % 10), MARKERS[i % len(MARKERS)], max(3., 8. - 0.6 * i)) for i, m in enumerate(methods)}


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
    if rows:  # none with --frame-solvers-only
        method_plots(plt, directory, rows, cases, methods, table, value)

    # The frame solvers: CPU time per in-between of the default and of both forced solvers.
    solvers_name = os.path.join(directory, "frame_solvers.csv")
    if not os.path.exists(solvers_name):
        return
    solvers = [r for r in csv.DictReader(open(solvers_name)) if r["status"] == "ok"]
    if not solvers:
        return
    fig, ax = plt.subplots(figsize=(max(8, 0.7 * len(solvers) + 2), 4.8))
    width = 0.27
    for j, (key, label) in enumerate((("automatic_ms", "default (AUTOMATIC)"), ("cg_ms", "CG forced"),
                                      ("direct_ms", "direct forced"))):
        ax.bar([i + (j - 1) * width for i in range(len(solvers))], [value(r, key) for r in solvers], width,
               label=label)
    for i, r in enumerate(solvers):
        ratio = value(r, "ratio")
        ax.annotate("%.2f" % ratio, (i, value(r, "automatic_ms")), textcoords="offset points", xytext=(0, 3),
                    ha="center", fontsize=7, color="red" if ratio > 1.2 else "black")
    ax.set_yscale("log")
    ax.set_xticks(range(len(solvers)))
    ax.set_xticklabels([r["case"] for r in solvers], rotation=35, ha="right")
    ax.set_ylabel("CPU ms per in-between (median)")
    ax.set_title("Frame solvers, interleaved rounds; figure: default / min(CG, direct) (red: > 1.2)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(axis="y", which="major", alpha=0.3)
    fig.tight_layout()
    save(fig, plt, directory, "quality_frame_solvers.png", 120)


# ---------------------------------------------------------------- speed

def fmt(x, digits=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "n/a"
    return "%.*g" % (digits, x)


FAMILIES = {"tube": "bent tube (straight -> 270 degrees, nearly isometric)",
            "proportioned": "proportioned tube (other proportions, bent by 3 rad: far from isometric)"}


def speed(directory):
    data = json.load(open(os.path.join(directory, "speed.json")))
    context = data.get("context", {})
    # rung (family, faces) -> "kind/method" -> seconds per iteration: process CPU time (all
    # threads) and wall clock; solvers[rung]: the counters of the frame-solver comparison
    cpu, wall, iterations, solvers = defaultdict(dict), defaultdict(dict), defaultdict(dict), {}
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.}
    for b in data.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration" or "error_occurred" in b:
            continue
        kind, method, faces = b["name"].split("/")[:3]
        family = "tube"
        if ":" in kind:
            family, kind = kind.split(":", 1)
        rung, key = (family, int(faces)), kind + "/" + method
        unit = scale[b.get("time_unit", "ns")]
        cpu[rung][key] = b["cpu_time"] * unit
        wall[rung][key] = b["real_time"] * unit
        iterations[rung][key] = b["iterations"]
        if kind == "solvers":
            solvers[rung] = b
    memory, agreement = [], {}
    memory_name = os.path.join(directory, "speed_memory.json")
    if os.path.exists(memory_name):
        m = json.load(open(memory_name))
        memory = m.get("probes", [])
        agreement = {a["size"]: a["ISI_vs_ISI-direct_max_deviation_over_diagonal"] for a in m.get("agreement", [])}

    order = list(FAMILIES)
    rungs = sorted(cpu, key=lambda r: (order.index(r[0]) if r[0] in order else len(order), r[1]))
    families = list(OrderedDict.fromkeys(r[0] for r in rungs))
    methods = []
    for r in rungs:
        for key in cpu[r]:
            if key.startswith("inbetween/") and key[10:] not in methods:
                methods.append(key[10:])

    def ratio(times, r, a, b):
        x, y = times[r].get(a), times[r].get(b)
        return x / y if x is not None and y is not None and y > 0 else None

    def ms(r, key):
        c, w = cpu[r].get(key), wall[r].get(key)
        return "n/a" if c is None else "%s (%s)" % (fmt(1e3 * c), fmt(1e3 * w))

    def both_ratios(r, a, b):
        return "%s (%s)" % (fmt(ratio(cpu, r, a, b)), fmt(ratio(wall, r, a, b)))

    out = []
    out.append("# Speed ladder\n")
    out.append("Tubes of n x 2n quads (4 n^2 faces), r = 1, L = 4 pi: %s; t cycles through "
               "0.25, 0.5, 0.75. One run of `speed` (Google Benchmark) on host %s, %s CPUs, load average "
               "at start %s. Figures are process CPU time (all threads), wall-clock time in parentheses: "
               "on a shared machine the CPU time is the robust one. Ratios are computed from figures of this run.\n"
               % ("; ".join(FAMILIES.get(f, f) for f in families), context.get("host_name", "?"),
                  context.get("num_cpus", "?"), ", ".join("%.2f" % x for x in context.get("load_avg", [])) or "?"))
    out.append("## Time per in-between (ms)\n")
    header = ("| family | faces | " + " | ".join(methods) +
              " | 3-RHS back-substitution | ISI-direct / ISI | ISI / back-substitution |")
    out.append(header)
    out.append("|" + "---|" * (header.count("|") - 1))
    for r in rungs:
        out.append("| %s | %d | %s | %s | %s | %s |" % (
            r[0], r[1], " | ".join(ms(r, "inbetween/" + m) for m in methods), ms(r, "floor/backsub3"),
            both_ratios(r, "inbetween/ISI-direct", "inbetween/ISI"),
            both_ratios(r, "inbetween/ISI", "floor/backsub3")))
    out.append("\nIterations per figure: " + "; ".join(
        "%s %d faces: %s" % (r[0], r[1], ", ".join("%s %d" % (k, v) for k, v in iterations[r].items()))
        for r in rungs) + ".\n")

    if solvers:
        out.append("## Frame solvers: default against both forced (CPU ms per in-between)\n")
        out.append("The benchmark solvers/ISI: our method with the default frame solver (AUTOMATIC), with conjugate "
                   "gradients forced and with the direct solve forced, set up on the same key-frames, one untimed "
                   "in-between per t each, then rounds that time one in-between per t of each (t = 0.25, 0.5, 0.75; "
                   "0.5 only above 200k faces), the order rotating from round to round; medians over the rounds. "
                   "Deviation: max |p_default - p_direct| / bounding-box diagonal. Targets: ratio <= 1.2, "
                   "deviation <= 1e-7. Bold: misses its target.\n")
        out.append("| family | faces | default | CG forced | direct forced | default / min(CG, direct) | "
                   "direct / default | default chose | CG iterations of the default (mean over t) | "
                   "deviation from direct | rounds |")
        out.append("|---|---|---|---|---|---|---|---|---|---|---|")
        for r in rungs:
            b = solvers.get(r)
            if b is None:
                continue
            flag = lambda x, bad: ("**%s**" % fmt(x)) if bad else fmt(x)
            out.append("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %d |" % (
                r[0], r[1], fmt(b["automatic_ms"]), fmt(b["cg_ms"]), fmt(b["direct_ms"]),
                flag(b["ratio"], not b["ratio"] <= 1.2), fmt(b["direct_ms"] / b["automatic_ms"]),
                b.get("label", "?"), fmt(b["automatic_cg_iterations"]),
                flag(b["deviation"], not b["deviation"] <= 1e-7), int(b["rounds"])))
        out.append("")

    out.append("## Set-up (ms)\n")
    out.append("ISI: construction + add_key_frame() of both key-frames. ISI-reduced: ISI's set-up plus the "
               "reduced model's precomputation. DG: topology, polar decompositions, "
               "factorization of the Laplacian. The first in-between after set-up may do one-time "
               "work (the direct frame solve analyses the sparsity pattern there): see the probes below.\n")
    out.append("| family | faces | ISI set-up | ISI-reduced set-up | DG set-up |")
    out.append("|---|---|---|---|---|")
    for r in rungs:
        out.append("| %s | %d | %s | %s | %s |" % (r[0], r[1], ms(r, "setup/ISI"), ms(r, "setup/ISI-reduced"),
                                               ms(r, "setup/DG")))

    if memory:
        out.append("\n## Peak memory and cold times (one fresh process per size and method)\n")
        out.append("The process builds both key-frames and an output mesh, sets the method up and makes one "
                   "in-between at t = 0.5. Memory: VmHWM (peak resident set) of that process. Times: CPU (wall).\n")
        out.append("| family | faces | method | after key-frames (MB) | peak after set-up (MB) | peak (MB) | set-up (s) | first in-between (s) | CG iterations |")
        out.append("|---|---|---|---|---|---|---|---|---|")
        for p in memory:
            its = "%d%s" % (p.get("frame_solver_iterations", 0), " (fell back to direct)" if p.get("direct_fallback") else "")
            out.append("| %s | %d | %s | %s | %s | %s | %s (%s) | %s (%s) | %s |" % (
                p.get("family", "tube"), int(p["faces"]), p["method"], fmt(p["rss_after_key_frames_MB"], 4),
                fmt(p["peak_after_setup_MB"], 4), fmt(p["peak_MB"], 4), fmt(p.get("setup_cpu_s")), fmt(p["setup_s"]),
                fmt(p.get("first_inbetween_cpu_s")), fmt(p["first_inbetween_s"]), its))
        if agreement:
            out.append("\nISI vs ISI-direct at t = 0.5, max |p - q| / bounding-box diagonal: " +
                       "; ".join("%s: %s" % (k, fmt(v)) for k, v in agreement.items()) + ".\n")

    # The speed targets of the package (the default frame solve against the direct one, the cost
    # of an in-between in back-substitutions, the 1M rung), from this run.
    out.append("## Speed targets, as measured in this run (CPU, wall in parentheses)\n")
    out.append("The back-substitution is Eigen's SimplicialLDLT::solve() of the vertex Laplacian with three "
               "columns (see floor/backsub3 in README.md). Sizes: the bent tube.\n")
    out.append("| figure | measured | target |")
    out.append("|---|---|---|")
    def near(n):
        tube = [r for r in rungs if r[0] == "tube"]
        r = min(tube, key=lambda r: abs(math.log(r[1] / n))) if tube else None
        return r if r is not None and abs(math.log(r[1] / n)) < 0.2 else None
    for n, target in ((1e5, ">= 5"), (4e5, ">= 15")):
        r = near(n)
        if r is not None:
            out.append("| %d faces: ISI-direct time / ISI time | %s | %s |"
                       % (r[1], both_ratios(r, "inbetween/ISI-direct", "inbetween/ISI"), target))
    r = near(1e5)
    if r is not None and r in solvers:
        b = solvers[r]
        out.append("| %d faces: direct forced / default, interleaved (solvers/ISI) | %s | >= 20 |"
                   % (r[1], fmt(b["direct_ms"] / b["automatic_ms"])))
    if solvers:
        worst = max(solvers, key=lambda r: solvers[r]["ratio"])
        out.append("| default / min(CG, direct), worst rung (%s %d) | %s | <= 1.2 |"
                   % (worst[0], worst[1], fmt(solvers[worst]["ratio"])))
        worst = max(solvers, key=lambda r: solvers[r]["deviation"])
        out.append("| default vs direct positions / diagonal, worst rung (%s %d) | %s | <= 1e-7 |"
                   % (worst[0], worst[1], fmt(solvers[worst]["deviation"])))
    if r is not None:
        out.append("| %d faces: ISI time / 3-RHS back-substitution | %s | <= 25 |"
                   % (r[1], both_ratios(r, "inbetween/ISI", "floor/backsub3")))
    r = near(1e6)
    if r is not None:
        probe = [p for p in memory if int(p["faces"]) == r[1] and p["method"] == "ISI" and p.get("family", "tube") == "tube"]
        def seconds(key):
            c, w = cpu[r].get(key), wall[r].get(key)
            return "n/a" if c is None else "%s (%s)" % (fmt(c), fmt(w))
        out.append("| %d faces: ISI set-up (s) | %s | < 60 |" % (r[1], seconds("setup/ISI")))
        out.append("| %d faces: ISI first in-between after set-up (s, probe) | %s | |"
                   % (r[1], "%s (%s)" % (fmt(probe[0]["first_inbetween_cpu_s"]), fmt(probe[0]["first_inbetween_s"]))
                      if probe else "n/a"))
        out.append("| %d faces: ISI in-between (s) | %s | < 15 |" % (r[1], seconds("inbetween/ISI")))
        out.append("| %d faces: ISI peak memory (MB, probe) | %s | < 3072 |"
                   % (r[1], fmt(probe[0]["peak_MB"], 4) if probe else "n/a"))
    if agreement:
        out.append("| ISI vs ISI-direct positions / diagonal, probes (worst size) | %s | <= 1e-6 |" % fmt(max(agreement.values())))
    # The polish from our linear in-between against the same Levenberg-Marquardt from key-frame 0.
    polish_rungs = [r for r in rungs if "inbetween/ISI-polish" in cpu[r] and "inbetween/GN-key0" in cpu[r]]
    if polish_rungs:
        out.append("\n## Nonlinear polish, from our in-between (ISI-polish) and from key-frame 0 (GN-key0)\n")
        out.append("In-between times of this run (ms, CPU (wall)); energies and iterations from the probes at t = 0.5. "
                   "GN-key0 stops at a relative energy decrease below 1e-4 or after 100 iterations.\n")
        out.append("| family | faces | ISI in-between | ISI-polish in-between | GN-key0 in-between | ISI-polish / GN-key0 "
                   "| ISI-polish energy (iterations) | GN-key0 energy (iterations) |")
        out.append("|---|---|---|---|---|---|---|---|")
        for r in polish_rungs:
            def energy(method):
                p = [p for p in memory if int(p["faces"]) == r[1] and p["method"] == method
                     and p.get("family", "tube") == r[0]]
                return ("%s (%d)" % (fmt(p[0].get("polish_final_energy")), int(p[0].get("polish_iterations", 0)))
                        if p else "n/a")
            out.append("| %s | %d | %s | %s | %s | %s | %s | %s |" % (
                r[0], r[1], ms(r, "inbetween/ISI"), ms(r, "inbetween/ISI-polish"), ms(r, "inbetween/GN-key0"),
                both_ratios(r, "inbetween/ISI-polish", "inbetween/GN-key0"), energy("ISI-polish"), energy("GN-key0")))
    text = "\n".join(out) + "\n"
    open(os.path.join(directory, "speed.md"), "w").write(text)
    print(text)
    print("wrote", os.path.join(directory, "speed.md"))

    plt = load_pyplot()
    if plt is None:
        return
    speed_plot(plt, directory, rungs, families, cpu)


def speed_plot(plt, directory, rungs, families, cpu):
    """speed.png: one panel per question, CPU time against faces, log-log. Colour and marker
    are the series' own in every panel; the family is the line (solid: bent tube, dashed:
    proportioned tube) and the marker's fill (filled, hollow)."""
    panels = [
        ("One in-between", [("inbetween/ISI", "ISI (default)"),
                            ("inbetween/ISI-reduced", "ISI-reduced (interactive mode)"),
                            ("inbetween/ISI-direct", "ISI-direct (the paper's direct solve)"),
                            ("inbetween/DG", "DG"), ("inbetween/LERP", "LERP"),
                            ("floor/backsub3", "floor: 3-RHS back-substitution")]),
        ("Set-up (once per set of key-frames)", [("setup/ISI", "ISI set-up"),
                                                 ("setup/ISI-reduced", "ISI-reduced set-up (+ precomputation)"),
                                                 ("setup/DG", "DG set-up")]),
        ("Nonlinear polish (in-between)", [("inbetween/ISI", "ISI (default, no polish)"),
                                           ("inbetween/ISI-polish", "ISI-polish"),
                                           ("inbetween/GN-key0", "GN-key0 (Gauss-Newton from key-frame 0)")]),
    ]
    # A panel is drawn when its own series ran (the polish panel's ISI is only its reference).
    panels = [(title, [(k, l) for k, l in series if any(k in cpu[r] for r in rungs)]) for title, series in panels]
    panels = [(title, series) for title, series in panels
              if any(k != "inbetween/ISI" or title.startswith("One") for k, _ in series)]
    keys = list(OrderedDict.fromkeys(k for _, series in panels for k, _ in series))
    colour = {k: "C%d" % (i % 10) for i, k in enumerate(keys)}
    marker = {k: MARKERS[i % len(MARKERS)] for i, k in enumerate(keys)}
    lines = {"tube": "-", "proportioned": "--"}
    fig, axes = plt.subplots(1, len(panels), figsize=(6.2 * len(panels), 5.6), squeeze=False)
    for ax, (title, series) in zip(axes[0], panels):
        handles = []
        for key, label in series:
            for family in families:
                pts = [(r[1], cpu[r][key]) for r in rungs if r[0] == family and key in cpu[r]]
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], lines.get(family, ":"), marker=marker[key],
                            color=colour[key], markersize=6, fillstyle="full" if family == "tube" else "none")
            handles.append(plt.Line2D([], [], color=colour[key], marker=marker[key], markersize=6, label=label))
        if len(families) > 1:
            for family in families:
                handles.append(plt.Line2D([], [], color="0.3", linestyle=lines.get(family, ":"), marker="o",
                                          markersize=6, fillstyle="full" if family == "tube" else "none",
                                          label=FAMILY_LABELS.get(family, family)))
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("faces")
        ax.set_ylabel("CPU time (s)")
        ax.set_title(title, fontsize=11)
        ax.grid(which="both", alpha=0.3)
        ax.legend(handles=handles, fontsize=8, loc="upper left")
    fig.tight_layout()
    save(fig, plt, directory, "speed.png", 120)


FAMILY_LABELS = {"tube": "bent tube (solid, filled)", "proportioned": "proportioned tube (dashed, hollow)"}

if __name__ == "__main__":
    args = sys.argv[1:]
    if len(args) == 4 and args[2] == "--fig":
        FIG_DIR = args[3]
        args = args[:2]
    if len(args) != 2 or args[0] not in ("quality", "speed"):
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    (quality if args[0] == "quality" else speed)(args[1])
