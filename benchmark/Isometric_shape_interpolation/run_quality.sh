#!/usr/bin/env bash
# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The quality report: builds `quality`, runs it and makes the plots.
#   run_quality.sh [--build DIR] [--out DIR] [--fig DIR] [any option of quality: --data DIR --quick --repeat N
#                  --case NAME --proportioned LIST]
# Default build directory <repo>/build-bench, output <build>/benchmark-results/quality:
# quality.md, quality.csv, frame_solvers.csv, quality_edge_rms.png, quality_dihedral.png,
# quality_along_t.png, quality_frame_solvers.png. --fig DIR also writes small copies of the plots
# there (the README's are in benchmark/Isometric_shape_interpolation/fig).
set -euo pipefail
source "$(dirname "$0")/common.sh"
isi_parse_arguments quality "$@"
isi_prepare "$build" quality
"$build/bin/quality" --out "$out" ${args[@]+"${args[@]}"}
"$python" "$here/report.py" quality "$out" ${fig[@]+"${fig[@]}"}
