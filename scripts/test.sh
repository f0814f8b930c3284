#!/usr/bin/env bash
# The test command: installs missing Debian packages, builds in build/, runs every test.
# Exits non-zero on any failure. Re-running reuses the build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
"$root/scripts/configure.sh"
cd "$root/build"
ctest --output-on-failure --parallel "$(nproc)" --timeout 900
