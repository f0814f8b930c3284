# Tests: a few GoogleTest executables (CGAL headers are heavy: keep them few, build them in parallel).
find_package(GTest REQUIRED)
include(GoogleTest)

# The real key-frames live beside the repository, never in it; the tests skip when absent.
set(ISI_TEST_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Directory of the shared key-frame data read by test_real_data (skipped when absent)")

# isi_add_test(name [sources...]): sources default to name.cpp.
function(isi_add_test name)
  set(sources ${ARGN})
  if(NOT sources)
    set(sources ${name}.cpp)
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE Isometric_shape_interpolation isi_support isi_warnings GTest::gmock GTest::gtest_main)
  # One TU per executable at -O2: the numerics need optimisation, the CGAL headers dominate compile time.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS unit)
endfunction()

isi_add_test(test_core)
# The second solver traits: CHOLMOD when it was found.
if(TARGET Isometric_shape_interpolation_CHOLMOD)
  target_link_libraries(test_core PRIVATE Isometric_shape_interpolation_CHOLMOD)
endif()

# The library's refusals.
isi_add_test(test_bad_input)
# The example program is tested through its built file, found by a generator expression.
if(TARGET interpolate_two_meshes)
  target_compile_definitions(test_bad_input PRIVATE "ISI_INTERPOLATE_TWO_MESHES=\"$<TARGET_FILE:interpolate_two_meshes>\"")
  add_dependencies(test_bad_input interpolate_two_meshes)
endif()

# The programs' key-frame readers (support/isi_support/read_key_frame.h), apart from the
# library's tests: the sanitizer build leaves them to the fuzzer, which runs
# them under AddressSanitizer and UndefinedBehaviorSanitizer.
isi_add_test(test_key_frame_files)

isi_add_test(test_real_data)
target_compile_definitions(test_real_data PRIVATE "ISI_DATA_DIR=\"${ISI_TEST_DATA_DIR}\"")

# The interchangeable numerical paths (CG/direct, sequential/TBB, Eigen/CHOLMOD), the polish,
# and the property tests over random meshes: one executable, two translation units.
isi_add_test(test_numerics test_solvers.cpp test_properties.cpp)
if(TARGET Isometric_shape_interpolation_CHOLMOD)
  target_link_libraries(test_numerics PRIVATE Isometric_shape_interpolation_CHOLMOD)
endif()
if(TARGET Isometric_shape_interpolation_TBB)
  target_link_libraries(test_numerics PRIVATE Isometric_shape_interpolation_TBB)
endif()
