# Isometric_shape_interpolation: a header-only CGAL package.
cmake_minimum_required(VERSION 3.16)
project(Isometric_shape_interpolation VERSION 0.1.0 LANGUAGES CXX)

option(ISI_BUILD_TESTS "Build the test suite" ON)
option(ISI_BUILD_EXAMPLES "Build the examples and the command-line tool" ON)
option(ISI_BUILD_DEMO "Build the command-line tool isometric_interpolation" ON)
option(ISI_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ISI_BUILD_DOC "Add the documentation target and its test (needs doxygen)" ON)
option(ISI_BUILD_FUZZER "Build the libFuzzer target over the key-frame readers (needs clang)" OFF)
option(ISI_SANITIZER_BUILD "This build is instrumented by sanitizers: skip what cannot run under them" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # CGAL warns on an empty or Debug build type; tests are numerically heavy.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)

# Optional back-ends: the package works without them.
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
find_package(CHOLMOD QUIET)
find_package(TBB QUIET)
if(TBB_FOUND)
  include(CGAL_TBB_support)
endif()

add_library(Isometric_shape_interpolation INTERFACE)
add_library(Isometric_shape_interpolation::Isometric_shape_interpolation ALIAS Isometric_shape_interpolation)
target_include_directories(Isometric_shape_interpolation INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(Isometric_shape_interpolation INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_features(Isometric_shape_interpolation INTERFACE cxx_std_17)

# CHOLMOD support is a separate target so that the core never needs SuiteSparse.
if(CHOLMOD_FOUND)
  add_library(Isometric_shape_interpolation_CHOLMOD INTERFACE)
  target_link_libraries(Isometric_shape_interpolation_CHOLMOD INTERFACE Isometric_shape_interpolation CHOLMOD::CHOLMOD)
  target_compile_definitions(Isometric_shape_interpolation_CHOLMOD INTERFACE CGAL_ISI_HAS_CHOLMOD)
endif()
if(TARGET CGAL::TBB_support)
  add_library(Isometric_shape_interpolation_TBB INTERFACE)
  target_link_libraries(Isometric_shape_interpolation_TBB INTERFACE Isometric_shape_interpolation CGAL::TBB_support)
endif()

# A common set of warnings for everything this project compiles itself.
add_library(isi_warnings INTERFACE)
target_compile_options(isi_warnings INTERFACE -Wall -Wextra)

if(ISI_BUILD_TESTS OR ISI_BUILD_EXAMPLES OR ISI_BUILD_BENCHMARKS OR ISI_BUILD_DOC)
  enable_testing()
endif()
if(ISI_BUILD_EXAMPLES)
  add_subdirectory(examples/Isometric_shape_interpolation)
endif()
if(ISI_BUILD_DEMO)
  add_subdirectory(demo/Isometric_shape_interpolation)
endif()
if(ISI_BUILD_TESTS)
  add_subdirectory(test/Isometric_shape_interpolation)
endif()
if(ISI_BUILD_FUZZER)
  add_subdirectory(test/Isometric_shape_interpolation/fuzz)
endif()
if(ISI_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/Isometric_shape_interpolation/CMakeLists.txt)
  add_subdirectory(benchmark/Isometric_shape_interpolation)
endif()
if(ISI_BUILD_DOC AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/doc/Isometric_shape_interpolation/CMakeLists.txt)
  add_subdirectory(doc/Isometric_shape_interpolation)
endif()

# Installation: headers and a CMake package configuration.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Isometric_shape_interpolation EXPORT Isometric_shape_interpolationTargets)
install(EXPORT Isometric_shape_interpolationTargets
        NAMESPACE Isometric_shape_interpolation::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Isometric_shape_interpolation)
configure_package_config_file(cmake/Isometric_shape_interpolationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Isometric_shape_interpolationConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Isometric_shape_interpolation)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Isometric_shape_interpolationConfigVersion.cmake
  COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Isometric_shape_interpolationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Isometric_shape_interpolationConfigVersion.cmake
              cmake/FindCHOLMOD.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Isometric_shape_interpolation)
