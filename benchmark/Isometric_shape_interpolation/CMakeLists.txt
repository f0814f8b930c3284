# Benchmarks: `quality` (the methods against the blended target coordinates),
# `speed` (the speed ladder, Google Benchmark) and `reduced_many_keys` (the interactive mode with
# many key-frames). Run the first two with run_quality.sh and run_speed.sh; ctest runs a quick
# mode of all three so that they cannot rot. See README.md.

function(isi_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE isi_support isi_warnings)
  # Measure what a user building with the optional back-ends would get.
  if(TARGET Isometric_shape_interpolation_CHOLMOD)
    target_link_libraries(${name} PRIVATE Isometric_shape_interpolation_CHOLMOD)
  endif()
  if(TARGET Isometric_shape_interpolation_TBB)
    target_link_libraries(${name} PRIVATE Isometric_shape_interpolation_TBB)
  endif()
endfunction()

isi_add_benchmark(quality)
# The real key-frames are looked up in <source>/../shared/data unless --data is given.
target_compile_definitions(quality PRIVATE ISI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME benchmark_quality_quick
         COMMAND quality --quick --check --out ${CMAKE_CURRENT_BINARY_DIR}/quality-quick)
set_tests_properties(benchmark_quality_quick PROPERTIES TIMEOUT 600 LABELS benchmark)

isi_add_benchmark(reduced_many_keys)
# The real key-frames are looked up in <source>/../shared/data unless --data is given.
target_compile_definitions(reduced_many_keys PRIVATE ISI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME benchmark_reduced_many_keys_quick
         COMMAND reduced_many_keys --quick --sweeps --large --out ${CMAKE_CURRENT_BINARY_DIR}/reduced-many-keys-quick)
set_tests_properties(benchmark_reduced_many_keys_quick PROPERTIES TIMEOUT 300 LABELS benchmark)

find_package(benchmark QUIET) # Debian: libbenchmark-dev
if(benchmark_FOUND)
  isi_add_benchmark(speed)
  target_link_libraries(speed PRIVATE benchmark::benchmark)
  add_test(NAME benchmark_speed_quick
           COMMAND speed --isi_sizes=1k --isi_memory --isi_check
                   --isi_memory_out=${CMAKE_CURRENT_BINARY_DIR}/speed-quick-memory.json
                   --benchmark_min_time=0.01)
  set_tests_properties(benchmark_speed_quick PROPERTIES TIMEOUT 120 LABELS benchmark)
else()
  message(STATUS "Google Benchmark not found (Debian: libbenchmark-dev): the speed benchmark is not built")
endif()

# A study of a reduced solve for the convex hull of many key-frames (not part of the library):
# its quick mode checks, on a small mesh, that it stays within the interactive mode's targets.
isi_add_benchmark(reduced_solve_study)
target_compile_definitions(reduced_solve_study PRIVATE ISI_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME benchmark_reduced_solve_study_quick COMMAND reduced_solve_study --quick)
set_tests_properties(benchmark_reduced_solve_study_quick PROPERTIES TIMEOUT 300 LABELS benchmark)
