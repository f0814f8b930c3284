#!/usr/bin/env bash
# The test command: installs missing Debian packages, builds in build/, runs every test.
# Exits non-zero on any failure. Re-running reuses the builds.
#  1. ctest over the whole build (library, tool, examples, benchmarks' quick modes, manual);
#  2. the Python module's tests with pytest, on Debian's Python, then the Blender add-on's
#     headless tests (skipped when blender is missing);
#  3. when CGAL 6 lies beside the repository (../shared/cgal-6.1.1), a second build against it
#     with CGAL_NO_DEPRECATED_CODE (build-cgal6/): the examples, the tool and its tests, the core
#     unit tests, and the tool's demo output compared with the first build's;
#  4. the unit tests under AddressSanitizer and a bounded fuzz run (scripts/sanitize_and_fuzz.sh;
#     ISI_SKIP_SANITIZERS=1 skips them for a quick local run).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/install_dependencies.sh"
"$root/scripts/configure.sh"
(cd "$root/build" && ctest --output-on-failure --parallel "$(nproc)" --timeout 900)

echo "== the Python module's tests (pytest, /usr/bin/python3)"
if [ -d "$root/build/python" ]; then
  (cd "$root" && PYTHONPATH="$root/build/python" ISI_TOOL="$root/build/bin/isometric_interpolation" \
     /usr/bin/python3 -m pytest -q -p no:cacheprovider python/tests)
else
  echo "build/python not found: the module was not built (pybind11 or NumPy missing?)" >&2
  exit 1
fi

echo "== the Blender add-on's headless tests (blender/tests/run_tests.py)"
if ! command -v blender > /dev/null; then
  echo "blender not found: the add-on's tests are skipped (Debian: apt-get install blender)"
elif [ ! -f "$root/build/blender/isometric_shape_keys.zip" ]; then
  echo "build/blender/isometric_shape_keys.zip not found: the add-on was not packaged" >&2
  exit 1
else
  blender -b --factory-startup --python-exit-code 1 --python "$root/blender/tests/run_tests.py" -- \
    --zip "$root/build/blender/isometric_shape_keys.zip"
fi

cgal6=${ISI_CGAL6_DIR:-$root/../shared/cgal-6.1.1}
if [ -f "$cgal6/CGALConfig.cmake" ]; then
  cgal6=$(cd "$cgal6" && pwd)
  echo "== against CGAL 6 ($cgal6) with CGAL_NO_DEPRECATED_CODE (build-cgal6/)"
  if [ ! -f "$root/build-cgal6/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$root/build-cgal6" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR="$cgal6" \
      -DCMAKE_CXX_FLAGS=-DCGAL_NO_DEPRECATED_CODE \
      -DISI_BUILD_BENCHMARKS=OFF -DISI_BUILD_DOC=OFF -DISI_BUILD_PYTHON=OFF
  fi
  examples=(interpolate_two_meshes polyhedron_with_property_maps blend_key_frames animation_sequence
            choose_solver painted_weights)
  cmake --build "$root/build-cgal6" --parallel "$(nproc)" --target "${examples[@]}" isometric_interpolation test_core
  # The unit tests of test_core (the test executables not built here show as *_NOT_BUILT),
  # then the tool's and the examples' tests.
  (cd "$root/build-cgal6" &&
   ctest --output-on-failure --parallel "$(nproc)" --timeout 900 -L unit -E 'NOT_BUILT' &&
   ctest --output-on-failure --parallel "$(nproc)" --timeout 900 -R '^(tool_|example_)')
  # The demo's shapes from both builds, to the bit.
  out=$(mktemp -d)
  trap 'rm -rf "$out"' EXIT
  for build in build build-cgal6; do
    (cd "$out" && "$root/$build/bin/isometric_interpolation" -q -o "$build" > /dev/null)
  done
  for f in "$out"/build/frame_*.off; do cmp "$f" "$out/build-cgal6/$(basename "$f")"; done
  echo "the demo's $(ls "$out"/build/frame_*.off | wc -l) shapes are the same with CGAL 5.5 and CGAL 6"
else
  echo "== $cgal6 not found: the CGAL 6 build is skipped"
fi

if [ "${ISI_SKIP_SANITIZERS:-0}" != 1 ]; then
  "$root/scripts/sanitize_and_fuzz.sh"
fi
