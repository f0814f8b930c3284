#!/usr/bin/env bash
# Installs the Debian packages the build and the tests need, only those missing.
# Safe to re-run. Needs root (apt-get) when something is missing.
set -euo pipefail
packages=(cmake ninja-build g++ libcgal-dev libeigen3-dev libboost-dev libgmp-dev libmpfr-dev
          libgtest-dev libbenchmark-dev libsuitesparse-dev libopenblas-dev libtbb-dev doxygen libjs-mathjax clang libclang-rt-14-dev
          pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib xvfb xauth blender
          help2man lintian "$@")
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing missing Debian packages: ${missing[*]}" >&2
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq "${missing[@]}"
fi
