#!/usr/bin/env bash
# The test command: installs missing Debian packages, builds in build/, runs every test.
# Exits non-zero on any failure. Re-running reuses the build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
"$root/scripts/configure.sh"
(cd "$root/build" && ctest --output-on-failure --parallel "$(nproc)" --timeout 900)
# Sanitizers and a bounded fuzz run (ISI_SKIP_SANITIZERS=1 skips them for a quick local run).
if [ "${ISI_SKIP_SANITIZERS:-0}" != 1 ]; then
  "$root/scripts/sanitize_and_fuzz.sh"
fi
