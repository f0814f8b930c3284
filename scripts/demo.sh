#!/usr/bin/env bash
# The demo: installs missing Debian packages, builds in Release in build/, and runs the
# command-line tool on its embedded key-frames. Output goes to ./isometric_interpolation_demo/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
"$root/scripts/configure.sh" --target isometric_interpolation
"$root/build/bin/isometric_interpolation" "$@"
