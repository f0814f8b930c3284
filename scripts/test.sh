#!/usr/bin/env bash
# The test command: installs missing Debian packages, builds in build/, runs every test.
# Exits non-zero on any failure. Re-running reuses the builds.
#  1. ctest over the whole build (library, tool, examples, benchmarks' quick modes, manual);
#  2. the Python module's tests with pytest, on Debian's Python, then the Blender add-on's
#     headless tests (skipped when blender is missing);
#  3. the installation into a temporary prefix and the Debian package (cpack -G DEB, lintian),
#     each used from there;
#  4. when CGAL 6 lies beside the repository (../shared/cgal-6.1.1), a second build against it
#     with CGAL_NO_DEPRECATED_CODE (build-cgal6/): the examples, the tool and its tests, the core
#     unit tests, and the tool's demo output compared with the first build's;
#  5. the unit tests under AddressSanitizer and a bounded fuzz run (scripts/sanitize_and_fuzz.sh;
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

# check_installation BUILD: what a user gets from BUILD, with no build or source tree on any
# path: `cmake --install` into a temporary prefix (the file list, the tool, the module and the
# CMake package used from there), then the Debian package (`cpack -G DEB`: its fields and
# contents, lintian without errors, the tool and the module run from its extracted files).
check_installation() {
  local build=$1 work version deb f
  work=$(mktemp -d)
  local prefix=$work/prefix docdir=share/doc/isometric-shape-interpolation
  local clean_env=(env -i PATH=/usr/bin:/bin HOME="$work" LANG=C.UTF-8)
  install_fail() { echo "installation: $*" >&2; rm -rf "$work"; exit 1; }
  version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
  # The manual is installed when built (the ctest `documentation` builds it too; this is quick).
  if [ -f "$build/doc/Doxyfile" ]; then cmake --build "$build" --target doc > /dev/null; fi
  cmake --install "$build" --prefix "$prefix" > "$work/install.log"
  for f in bin/isometric_interpolation share/man/man1/isometric_interpolation.1 "$docdir/html/index.html" \
           "$docdir/copyright" "$docdir/examples/interpolate_two_meshes.cpp" "$docdir/examples/CMakeLists.txt" \
           "$docdir/examples/isi_support/generated_key_frames.h" include/CGAL/Isometric_shape_interpolation.h \
           lib/python3/dist-packages/isometric_shape_interpolation/__init__.py \
           share/isometric-shape-interpolation/blender/isometric_shape_keys.zip \
           lib/cmake/Isometric_shape_interpolation/Isometric_shape_interpolationConfig.cmake \
           lib/cmake/Isometric_shape_interpolation/Isometric_shape_interpolationConfigVersion.cmake; do
    [ -e "$prefix/$f" ] || install_fail "cmake --install did not install $f"
  done
  ls "$prefix"/lib/python3/dist-packages/isometric_shape_interpolation/_isometric_shape_interpolation*.so > /dev/null ||
    install_fail "cmake --install did not install the compiled module"
  # Nothing installed points back: no text file names the trees, no binary has an RPATH.
  grep -rlI -e "$root" -e "$build" "$prefix" && install_fail "the installed files above name the source or build tree"
  for f in "$prefix"/bin/isometric_interpolation "$prefix"/lib/python3/dist-packages/isometric_shape_interpolation/*.so; do
    readelf -d "$f" | grep -E 'RPATH|RUNPATH' && install_fail "$f has an RPATH"
  done
  # From the prefix, in a directory of their own.
  mkdir "$work/run"
  [ "$(cd "$work/run" && "${clean_env[@]}" "$prefix/bin/isometric_interpolation" --version | cut -d' ' -f2)" = "$version" ] ||
    install_fail "the installed tool's --version is not $version"
  (cd "$work/run" && "${clean_env[@]}" "$prefix/bin/isometric_interpolation" > demo.txt) || install_fail "the installed tool's demo failed"
  [ -s "$work/run/isometric_interpolation_demo/frame_0006.off" ] || install_fail "the installed tool's demo wrote no frames"
  grep -qF "Your own key-frames: $prefix/bin/isometric_interpolation -n 7" "$work/run/demo.txt" ||
    install_fail "the installed tool's demo does not name itself: $(grep 'Your own' "$work/run/demo.txt")"
  [ "$(cd "$work/run" && "${clean_env[@]}" PYTHONPATH="$prefix/lib/python3/dist-packages" /usr/bin/python3 -c \
        'import isometric_shape_interpolation as i; print(i.__version__, i.__file__)')" = \
    "$version $prefix/lib/python3/dist-packages/isometric_shape_interpolation/__init__.py" ] ||
    install_fail "the installed module does not import from the prefix with version $version"
  # The CMake package: the installed examples' project finds it (its version too) and nothing of
  # the build tree (the ctest downstream_cmake builds and runs a project against an installation).
  cp -r "$prefix/$docdir/examples" "$work/examples"
  "${clean_env[@]}" cmake -S "$work/examples" -B "$work/examples/build" -G Ninja \
    -DCMAKE_PREFIX_PATH="$prefix" > "$work/examples.log" || { cat "$work/examples.log"; install_fail "the installed examples do not configure"; }
  grep -q "^Isometric_shape_interpolation_DIR:PATH=$prefix/lib/cmake/Isometric_shape_interpolation$" \
    "$work/examples/build/CMakeCache.txt" || install_fail "the examples found another Isometric_shape_interpolation"
  grep -lF -e "$root" -e "$build" "$work/examples/build/CMakeCache.txt" && install_fail "the examples' configuration names the build or source tree"

  # The Debian package.
  rm -f "$build"/isometric-shape-interpolation_*.deb
  (cd "$build" && cpack -G DEB > "$work/cpack.log") || { cat "$work/cpack.log"; install_fail "cpack -G DEB failed"; }
  deb=$build/isometric-shape-interpolation_${version}_$(dpkg --print-architecture).deb
  [ -f "$deb" ] || install_fail "cpack did not make $deb"
  dpkg-deb --info "$deb" > "$work/info.txt"
  for f in "Package: isometric-shape-interpolation" "Version: $version" "Section: science" "Suggests: blender" \
           "python3-numpy" "python3 (>= " "python3 (<< " "libcgal-dev" "libeigen3-dev" "libc6"; do
    grep -qF -- "$f" "$work/info.txt" || install_fail "the package's control has no '$f': $(cat "$work/info.txt")"
  done
  dpkg-deb --contents "$deb" | awk '{print $6}' > "$work/contents.txt"
  for f in usr/bin/isometric_interpolation usr/share/man/man1/isometric_interpolation.1.gz "usr/$docdir/copyright" \
           "usr/$docdir/changelog.gz" "usr/$docdir/html/index.html" "usr/$docdir/examples/interpolate_two_meshes.cpp" \
           usr/lib/python3/dist-packages/isometric_shape_interpolation/__init__.py \
           usr/share/isometric-shape-interpolation/blender/isometric_shape_keys.zip \
           usr/lib/cmake/Isometric_shape_interpolation/Isometric_shape_interpolationConfig.cmake \
           usr/include/CGAL/Isometric_shape_interpolation.h; do
    grep -qx "\./$f" "$work/contents.txt" || install_fail "the package does not contain /$f"
  done
  local lintian_status=0
  lintian --fail-on error "$deb" > "$work/lintian.txt" 2>&1 || lintian_status=$?
  grep -v '^running with root privileges' "$work/lintian.txt" || true
  [ "$lintian_status" -eq 0 ] || install_fail "lintian reports errors on $deb"
  dpkg-deb -x "$deb" "$work/root"
  mkdir "$work/run_deb"
  [ "$(cd "$work/run_deb" && "${clean_env[@]}" "$work/root/usr/bin/isometric_interpolation" --version | cut -d' ' -f2)" = "$version" ] ||
    install_fail "the package's tool does not say $version"
  (cd "$work/run_deb" && "${clean_env[@]}" "$work/root/usr/bin/isometric_interpolation" -q) &&
    [ -s "$work/run_deb/isometric_interpolation_demo/frame_0006.off" ] || install_fail "the package's tool's demo failed"
  [ "$(cd "$work/run_deb" && "${clean_env[@]}" PYTHONPATH="$work/root/usr/lib/python3/dist-packages" /usr/bin/python3 -c \
        'import isometric_shape_interpolation as i; print(i.__version__)')" = "$version" ] ||
    install_fail "the package's module does not import with version $version"
  echo "installed: $(find "$prefix" -type f | wc -l) files; $(basename "$deb"): $(wc -l < "$work/contents.txt") entries," \
       "lintian: $(grep -c '^E:' "$work/lintian.txt") errors, $(grep -c '^W:' "$work/lintian.txt") warnings"
  rm -rf "$work"
}
echo "== the installation and the Debian package (cmake --install, cpack -G DEB, lintian)"
check_installation "$root/build"

cgal6=${ISI_CGAL6_DIR:-$root/../shared/cgal-6.1.1}
if [ -f "$cgal6/CGALConfig.cmake" ]; then
  cgal6=$(cd "$cgal6" && pwd)
  echo "== against CGAL 6 ($cgal6) with CGAL_NO_DEPRECATED_CODE (build-cgal6/)"
  if [ ! -f "$root/build-cgal6/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$root/build-cgal6" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR="$cgal6" \
      -DCMAKE_CXX_FLAGS=-DCGAL_NO_DEPRECATED_CODE \
      -DISI_BUILD_BENCHMARKS=OFF -DISI_BUILD_DOC=OFF -DISI_BUILD_PYTHON=OFF
  fi
  # Every example the package has (their names from the examples' CMakeLists.txt).
  mapfile -t examples < <(sed -n 's/^isi_add_example(\([A-Za-z0-9_]*\)).*/\1/p' \
                            "$root/examples/Isometric_shape_interpolation/CMakeLists.txt")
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
