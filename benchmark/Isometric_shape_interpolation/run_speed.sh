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
isi_parse_arguments speed "$@"
sizes="${ISI_SPEED_SIZES:-1k,10k,100k,400k}"
rest=()
for ((i = 0; i < ${#args[@]}; ++i)); do
  if [ "${args[$i]}" = --sizes ]; then sizes="${args[$((i + 1))]}"; i=$((i + 1)); else rest+=("${args[$i]}"); fi
done
isi_prepare "$build" speed
"$build/bin/speed" --isi_sizes="$sizes" --isi_memory --isi_check --isi_memory_out="$out/speed_memory.json" \
  --benchmark_out="$out/speed.json" --benchmark_out_format=json ${rest[@]+"${rest[@]}"}
"$python" "$here/report.py" speed "$out" ${fig[@]+"${fig[@]}"}
