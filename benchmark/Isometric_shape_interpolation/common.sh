# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Sourced by run_quality.sh and run_speed.sh: dependencies, configuration and build of one target.

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"

# Debian's python3 (matplotlib comes from the Debian package python3-matplotlib).
python=/usr/bin/python3
[ -x "$python" ] || python=python3

isi_prepare() { # isi_prepare BUILD_DIR TARGET
  local build="$1" target="$2"
  # Installs what is missing only; python3-matplotlib is for the plots, not for the library.
  if ! bash "$root/scripts/install_dependencies.sh" python3-matplotlib; then
    echo "warning: could not install the dependencies; continuing with what is there" >&2
  fi
  if [ ! -f "$build/build.ninja" ] && [ ! -f "$build/Makefile" ]; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DISI_BUILD_TESTS=OFF -DISI_BUILD_DOC=OFF
  fi
  cmake --build "$build" -j2 --target "$target"
}

# isi_parse_arguments NAME ARGUMENTS...: sets `build` (--build DIR, default <repo>/build-bench),
# `out` (--out DIR, default <build>/benchmark-results/NAME, made), `fig` (--fig DIR, for report.py)
# and `args` (the rest, in order).
isi_parse_arguments() {
  local name="$1"
  shift
  build="$root/build-bench"
  out=""
  fig=()
  args=()
  while [ $# -gt 0 ]; do
    case "$1" in
      --build) build="$2"; shift 2 ;;
      --out) out="$2"; shift 2 ;;
      --fig) fig=(--fig "$2"); shift 2 ;;
      *) args+=("$1"); shift ;;
    esac
  done
  [ -n "$out" ] || out="$build/benchmark-results/$name"
  mkdir -p "$out"
}
