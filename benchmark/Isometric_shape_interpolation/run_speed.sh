#!/usr/bin/env bash
# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The speed ladder: builds `speed`, runs it (benchmarks + memory probes) and writes the table
# and the log-log plot.
#   run_speed.sh [--build DIR] [--out DIR] [--fig DIR] [--sizes 1k,10k,100k,400k] [any option of speed]
# Sizes of the proportioned tube are written proportioned:10k and so on.
# Default build directory <repo>/build-bench, output <build>/benchmark-results/speed:
# speed.json (Google Benchmark), speed_memory.json (probes), speed.md, speed.png. --fig DIR also
# writes a small copy of the plot there (the README's is in benchmark/Isometric_shape_interpolation/fig).
set -euo pipefail
source "$(dirname "$0")/common.sh"
build="$root/build-bench"
out=""
fig=()
sizes="${ISI_SPEED_SIZES:-1k,10k,100k,400k}"
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --fig) fig=(--fig "$2"); shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
[ -n "$out" ] || out="$build/benchmark-results/speed"
mkdir -p "$out"
isi_prepare "$build" speed
"$build/bin/speed" --isi_sizes="$sizes" --isi_memory --isi_check --isi_memory_out="$out/speed_memory.json" \
  --benchmark_out="$out/speed.json" --benchmark_out_format=json ${args[@]+"${args[@]}"}
"$python" "$here/report.py" speed "$out" ${fig[@]+"${fig[@]}"}
