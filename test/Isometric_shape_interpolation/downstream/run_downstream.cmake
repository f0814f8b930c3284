# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The ctest downstream_cmake: the package as a user gets it. Installs the package from its
# build tree into a fresh prefix, then configures, builds and runs the outside project beside
# this file with that prefix on CMAKE_PREFIX_PATH, with the commands the README gives:
#   cmake --install <build> --prefix <prefix>           (and --config <CONFIG>, Release by default)
#   cmake -S <project> -B <project build> -DCMAKE_BUILD_TYPE=<CONFIG> -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build <project build>
# Run by the package's CMakeLists.txt as
#   cmake -DPACKAGE_BUILD_DIR=... -DPROJECT_DIR=... -DWORK_DIR=... [-DCONFIG=...]
#         [-DGENERATOR=... -DGENERATOR_PLATFORM=... -DGENERATOR_TOOLSET=... -DMAKE_PROGRAM=...]
#         [-DCXX_COMPILER=...] [-DPREFIX_PATH=a|b] [-DEXE_SUFFIX=.exe]
#         [-DEXPECT_CHOLMOD=ON] [-DEXPECT_TBB=ON] -P run_downstream.cmake
# GENERATOR to CXX_COMPILER: the settings of the package's build, which the outside project
# gets too (as -G and CMAKE_<setting>); PREFIX_PATH: its CMAKE_PREFIX_PATH, | for ;.
# EXPECT_CHOLMOD / EXPECT_TBB: the package's build has that back-end, so the installed package
# must give the outside project its target, and the program using it must report on it.
# Everything is written under WORK_DIR, which is emptied first; nothing is downloaded.

foreach(var PACKAGE_BUILD_DIR PROJECT_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_downstream.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()
set(prefix "${WORK_DIR}/prefix")
set(project_build "${WORK_DIR}/build")

# Runs a command, echoing it; stops the test when it fails.
function(run)
  string(REPLACE ";" " " line "${ARGN}")
  message(STATUS "downstream: ${line}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "downstream: failed (${result}): ${line}")
  endif()
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# 1. Install.
run(${CMAKE_COMMAND} --install "${PACKAGE_BUILD_DIR}" --prefix "${prefix}" --config ${CONFIG})

# 2. Configure the outside project: the prefix first, then wherever the package's own build
# was told to look for its dependencies, with the package's generator and compiler.
set(prefix_path "${prefix}")
if(PREFIX_PATH)
  string(REPLACE "|" ";" outer "${PREFIX_PATH}")
  list(APPEND prefix_path ${outer})
endif()
string(REPLACE ";" "\\;" prefix_path "${prefix_path}") # one argument
set(configure ${CMAKE_COMMAND} -S "${PROJECT_DIR}" -B "${project_build}" "-DCMAKE_PREFIX_PATH=${prefix_path}"
              -DCMAKE_BUILD_TYPE=${CONFIG})
if(GENERATOR)
  list(APPEND configure -G "${GENERATOR}")
endif()
foreach(setting GENERATOR_PLATFORM GENERATOR_TOOLSET MAKE_PROGRAM CXX_COMPILER)
  if(${setting})
    list(APPEND configure "-DCMAKE_${setting}=${${setting}}")
  endif()
endforeach()
run(${configure})

# The package must come from the prefix, not from an installation elsewhere.
file(STRINGS "${project_build}/CMakeCache.txt" found_dir REGEX "^Isometric_shape_interpolation_DIR:")
string(REGEX REPLACE "^[^=]*=" "" found_dir "${found_dir}")
file(REAL_PATH "${prefix}" real_prefix)
file(REAL_PATH "${found_dir}" real_found_dir)
string(FIND "${real_found_dir}/" "${real_prefix}/" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "downstream: the outside project found the package in ${found_dir}, not under ${prefix}")
endif()

# 3. Build: two programs, one compilation unit each.
run(${CMAKE_COMMAND} --build "${project_build}" --config ${CONFIG} --parallel 2)

# 4. Run them; each prints one line per in-between it checks, ending in ": ok".
# expected_<program>: the lines that must be there (as regular expressions).
set(rest "[^\n]*: ok\r?\n")
set(expected_on_surface_mesh "Surface_mesh, default solver traits: ${rest}")
set(expected_on_polyhedron "Polyhedron_3, sequential: ${rest}")
if(EXPECT_CHOLMOD)
  list(APPEND expected_on_surface_mesh "Surface_mesh, CHOLMOD solver traits: ${rest}")
endif()
if(EXPECT_TBB)
  list(APPEND expected_on_polyhedron "Polyhedron_3, CGAL::Parallel_tag: ${rest}")
endif()
foreach(program on_surface_mesh on_polyhedron)
  set(executable "${project_build}/${program}${EXE_SUFFIX}")
  if(NOT EXISTS "${executable}")
    set(executable "${project_build}/${CONFIG}/${program}${EXE_SUFFIX}") # multi-configuration generators
  endif()
  message(STATUS "downstream: ${executable}")
  execute_process(COMMAND "${executable}" RESULT_VARIABLE result OUTPUT_VARIABLE output ERROR_VARIABLE output)
  message("${output}")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "downstream: ${program} failed (${result})")
  endif()
  foreach(line IN LISTS expected_${program})
    if(NOT output MATCHES "${line}")
      string(REPLACE "${rest}" "... ok" line "${line}")
      message(FATAL_ERROR "downstream: ${program} did not report \"${line}\" (is the optional target missing "
                          "from the installed package?)")
    endif()
  endforeach()
endforeach()
message(STATUS "downstream: the installed package works from an outside project")
