# Isometric_shape_interpolation: a header-only CGAL package.
cmake_minimum_required(VERSION 3.16)
project(Isometric_shape_interpolation VERSION 0.1.0 LANGUAGES CXX)

option(ISI_BUILD_TESTS "Build the test suite" ON)
option(ISI_BUILD_EXAMPLES "Build the examples and the command-line tool" ON)
option(ISI_BUILD_DEMO "Build the command-line tool isometric_interpolation" ON)
option(ISI_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ISI_BUILD_DOC "Add the documentation target and its test when doxygen is found" ON)
option(ISI_BUILD_FUZZER "Build the libFuzzer target over the key-frame readers (needs clang)" OFF)
option(ISI_BUILD_PYTHON "Build the Python module (needs pybind11, Python 3 development files and NumPy)" ON)
option(ISI_BUILD_BLENDER "Package the Blender add-on isometric_shape_keys.zip (needs the Python module)" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  # CGAL warns on an empty or Debug build type; tests are numerically heavy.
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The installed layout (GNUInstallDirs) is known before the subdirectories add their install()
# rules. Documentation goes under the Debian package's name, which a user looks for.
set(ISI_PACKAGE_NAME isometric-shape-interpolation)
include(GNUInstallDirs)
if("$CACHE{CMAKE_INSTALL_DOCDIR}" STREQUAL "") # not chosen by the user: not the CMake project's name
  set(CMAKE_INSTALL_DOCDIR ${CMAKE_INSTALL_DATAROOTDIR}/doc/${ISI_PACKAGE_NAME})
endif()
set(ISI_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/${ISI_PACKAGE_NAME})
# Directories made by `cmake --install` do not depend on the installing user's umask.
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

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

# The optional back-ends are separate targets, so that the core never needs SuiteSparse or TBB.
# Every target has its namespaced name here too, the one the installed package exports.
if(CHOLMOD_FOUND)
  add_library(Isometric_shape_interpolation_CHOLMOD INTERFACE)
  add_library(Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD ALIAS Isometric_shape_interpolation_CHOLMOD)
  target_link_libraries(Isometric_shape_interpolation_CHOLMOD INTERFACE Isometric_shape_interpolation CHOLMOD::CHOLMOD)
  target_compile_definitions(Isometric_shape_interpolation_CHOLMOD INTERFACE CGAL_ISI_HAS_CHOLMOD)
endif()
if(TARGET CGAL::TBB_support)
  add_library(Isometric_shape_interpolation_TBB INTERFACE)
  add_library(Isometric_shape_interpolation::Isometric_shape_interpolation_TBB ALIAS Isometric_shape_interpolation_TBB)
  target_link_libraries(Isometric_shape_interpolation_TBB INTERFACE Isometric_shape_interpolation CGAL::TBB_support)
endif()

# A common set of warnings for everything this project compiles itself, in each compiler's spelling.
add_library(isi_warnings INTERFACE)
target_compile_options(isi_warnings INTERFACE
  "$<$<CXX_COMPILER_ID:GNU,Clang,AppleClang>:-Wall;-Wextra>"
  "$<$<CXX_COMPILER_ID:MSVC>:/W4>")

if(ISI_BUILD_TESTS OR ISI_BUILD_EXAMPLES OR ISI_BUILD_BENCHMARKS OR ISI_BUILD_DOC)
  enable_testing()
endif()
# What the programs below share (not the library's, not installed).
add_subdirectory(support)
if(ISI_BUILD_EXAMPLES)
  add_subdirectory(examples/Isometric_shape_interpolation)
endif()
if(ISI_BUILD_DEMO)
  add_subdirectory(demo/Isometric_shape_interpolation)
endif()
# python/CMakeLists.txt itself returns, with a message, when pybind11 or NumPy is not found.
if(ISI_BUILD_PYTHON AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(ISI_BUILD_BLENDER AND TARGET _isometric_shape_interpolation AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/blender/CMakeLists.txt)
  add_subdirectory(blender)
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

# Installation: headers and a CMake package configuration. Each target has its own export
# set: the configuration loads the optional ones only when the consumer finds their dependency.
# (The tool, its man page, the Python module, the add-on and the manual are installed by their
# own directories; the examples, the copyright and the Debian package are in cmake/Packaging.cmake.)
include(CMakePackageConfigHelpers)
set(ISI_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Isometric_shape_interpolation)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(ISI_INSTALLED_COMPONENTS "") # the optional targets installed, for the configuration
foreach(target Isometric_shape_interpolation Isometric_shape_interpolation_CHOLMOD Isometric_shape_interpolation_TBB)
  if(TARGET ${target})
    install(TARGETS ${target} EXPORT ${target}Targets)
    install(EXPORT ${target}Targets NAMESPACE Isometric_shape_interpolation:: DESTINATION ${ISI_INSTALL_CMAKEDIR})
  endif()
endforeach()
if(TARGET Isometric_shape_interpolation_CHOLMOD)
  list(APPEND ISI_INSTALLED_COMPONENTS CHOLMOD)
  # The configuration finds CHOLMOD with it (SuiteSparse has no CMake configuration on Debian).
  install(FILES cmake/FindCHOLMOD.cmake DESTINATION ${ISI_INSTALL_CMAKEDIR})
endif()
if(TARGET Isometric_shape_interpolation_TBB)
  list(APPEND ISI_INSTALLED_COMPONENTS TBB)
endif()
configure_package_config_file(cmake/Isometric_shape_interpolationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Isometric_shape_interpolationConfig.cmake
  INSTALL_DESTINATION ${ISI_INSTALL_CMAKEDIR})
# Before 1.0 a minor release may change the API (CHANGELOG.md), so only the same 0.y is compatible.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(isi_compatibility SameMinorVersion)
else()
  set(isi_compatibility SameMajorVersion)
endif()
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Isometric_shape_interpolationConfigVersion.cmake
  COMPATIBILITY ${isi_compatibility} ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Isometric_shape_interpolationConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Isometric_shape_interpolationConfigVersion.cmake
        DESTINATION ${ISI_INSTALL_CMAKEDIR})

include(cmake/Packaging.cmake)

# The installed package used from an outside project, as the README tells a user to: the test
# installs into <build>/downstream/prefix and builds test/Isometric_shape_interpolation/downstream
# against it (two compilation units).
if(ISI_BUILD_TESTS)
  string(REPLACE ";" "|" isi_prefix_path "${CMAKE_PREFIX_PATH}")
  add_test(NAME downstream_cmake
    COMMAND ${CMAKE_COMMAND}
      -DPACKAGE_BUILD_DIR=${CMAKE_BINARY_DIR}
      -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/test/Isometric_shape_interpolation/downstream
      -DWORK_DIR=${CMAKE_BINARY_DIR}/downstream
      -DCONFIG=$<CONFIG>
      "-DGENERATOR=${CMAKE_GENERATOR}"
      "-DGENERATOR_PLATFORM=${CMAKE_GENERATOR_PLATFORM}"
      "-DGENERATOR_TOOLSET=${CMAKE_GENERATOR_TOOLSET}"
      "-DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}"
      "-DCXX_COMPILER=${CMAKE_CXX_COMPILER}"
      "-DPREFIX_PATH=${isi_prefix_path}"
      -DEXE_SUFFIX=${CMAKE_EXECUTABLE_SUFFIX}
      -DEXPECT_CHOLMOD=$<TARGET_EXISTS:Isometric_shape_interpolation_CHOLMOD>
      -DEXPECT_TBB=$<TARGET_EXISTS:Isometric_shape_interpolation_TBB>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/test/Isometric_shape_interpolation/downstream/run_downstream.cmake)
  set_tests_properties(downstream_cmake PROPERTIES TIMEOUT 900 LABELS downstream)
endif()
