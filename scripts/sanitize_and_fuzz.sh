#!/usr/bin/env bash
# Robustness checks called by scripts/test.sh:
#  1. the library's unit tests built with AddressSanitizer (memory errors and leaks; g++), run
#     by ctest with every report fatal, in build-sanitize/;
#  2. a bounded libFuzzer run (clang, AddressSanitizer and UndefinedBehaviorSanitizer) over the
#     key-frame readers, the library's validation and a solve of every accepted input, in build-fuzz/.
# UndefinedBehaviorSanitizer is the fuzzer's alone: on the unit tests it doubled the compile time
# (test_core.cpp at -O1: 386 s of CPU with both sanitizers, 195 s with AddressSanitizer alone,
# 147 s for the plain -O3 build), more than the CI budget allows.
# FUZZ_SECONDS (default 60) bounds the fuzz run; run it longer by hand, e.g.
#   FUZZ_SECONDS=3600 scripts/sanitize_and_fuzz.sh --fuzz-only
# (--fuzz-only, as the first argument, skips part 1; otherwise the fuzzer is built in the
# background beside part 1, its output shown when part 1 is done). Builds and ctest use $(nproc) jobs; GNU nproc
# honours OMP_NUM_THREADS, so OMP_NUM_THREADS=1 makes it one job, and nice -n 10 leaves others the CPU.
# The fuzzer reads the seeds in test/Isometric_shape_interpolation/fuzz/corpus (the first byte of an
# input picks the format: 0 OFF, 1 OBJ, 2 PLY, 3 STL, modulo 4) and build-fuzz/corpus, where it keeps
# what it adds. A crash, leak, sanitizer report or timeout stops it (the script then exits with
# 77, or 70 for a timeout) and is written to build-fuzz/findings/; replay one with
#   build-fuzz/bin/fuzz_key_frames build-fuzz/findings/crash-<sha1>
# and once fixed add it to the seeds, with a regression test in test_key_frame_files.cpp.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
jobs=$(nproc)
fuzz_only=false
[ "${1:-}" = "--fuzz-only" ] && fuzz_only=true

build_fuzzer() {
  if [ ! -f build-fuzz/CMakeCache.txt ]; then
    CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DISI_BUILD_TESTS=OFF -DISI_BUILD_EXAMPLES=OFF -DISI_BUILD_BENCHMARKS=OFF -DISI_BUILD_DOC=OFF \
      -DISI_BUILD_FUZZER=ON
  fi
  cmake --build build-fuzz --parallel "$jobs" --target fuzz_key_frames
}

fuzz_build_pid=
fuzz_build_log=
if ! $fuzz_only; then
  # The fuzzer is one translation unit: built beside the sanitizer build, it keeps every core
  # busy instead of leaving all but one idle afterwards (2 cores: about 80 s less).
  fuzz_build_log=$(mktemp)
  build_fuzzer > "$fuzz_build_log" 2>&1 &
  fuzz_build_pid=$!
  trap '[ -n "$fuzz_build_pid" ] && kill "$fuzz_build_pid" 2>/dev/null; rm -f "$fuzz_build_log"' EXIT
  echo "== unit tests under AddressSanitizer (build-sanitize/)"
  if [ ! -f build-sanitize/CMakeCache.txt ]; then
    # -O1, assertions on, no debug information: the sanitizers need no more, and CGAL compiles faster.
    cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1" \
      -DCMAKE_CXX_FLAGS="-fsanitize=address -fno-omit-frame-pointer" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address" \
      -DISI_BUILD_BENCHMARKS=OFF -DISI_BUILD_DOC=OFF
  fi
  # Only the library's GoogleTest executables (label "unit") and the example they run: the rest
  # adds build time and no coverage the sanitizers need (the key-frame readers are the fuzzer's,
  # below; the real-data tests only when the data is there).
  targets=(test_core test_bad_input test_numerics interpolate_two_meshes)
  data_dir=${ISI_DATA_DIR:-$root/../shared/data}
  if [ -d "$data_dir" ]; then
    targets+=(test_real_data)
  else
    echo "   $data_dir not found: the real-data tests are not built under the sanitizers"
  fi
  cmake --build build-sanitize --parallel "$jobs" --target "${targets[@]}"
  (cd build-sanitize &&
   ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
   ctest -L unit --output-on-failure --parallel "$jobs" --timeout 1500)
fi

echo "== bounded libFuzzer run over the key-frame readers (build-fuzz/)"
if [ -n "$fuzz_build_pid" ]; then
  fuzz_build_status=0
  wait "$fuzz_build_pid" || fuzz_build_status=$?
  fuzz_build_pid=
  cat "$fuzz_build_log"
  if [ "$fuzz_build_status" != 0 ]; then
    echo "the fuzzer's build failed (exit $fuzz_build_status)" >&2
    exit "$fuzz_build_status"
  fi
else
  build_fuzzer
fi
corpus=build-fuzz/corpus
mkdir -p "$corpus" build-fuzz/findings
seconds=${FUZZ_SECONDS:-60}
# New inputs go to build-fuzz/corpus; the seeds in the source tree stay untouched.
build-fuzz/bin/fuzz_key_frames -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
  -artifact_prefix=build-fuzz/findings/ -print_final_stats=1 \
  "$corpus" test/Isometric_shape_interpolation/fuzz/corpus
