# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The installed examples (share/doc/isometric-shape-interpolation/examples), built against the
# installed package: copy this directory somewhere writable, then
#   cmake -S . -B build -DCMAKE_BUILD_TYPE=Release    (-DCMAKE_PREFIX_PATH=<prefix> unless /usr)
#   cmake --build build --target interpolate_two_meshes
# isi_support/generated_key_frames.h beside them makes the key-frames most of them blend.
cmake_minimum_required(VERSION 3.16)
project(Isometric_shape_interpolation_examples LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
find_package(Isometric_shape_interpolation REQUIRED)

foreach(name interpolate_two_meshes polyhedron_with_property_maps blend_key_frames animation_sequence
             choose_solver painted_weights manual_snippets)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  if(TARGET Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD
     AND name MATCHES "^(choose_solver|manual_snippets)$")
    target_link_libraries(${name} PRIVATE Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD)
  else()
    target_link_libraries(${name} PRIVATE Isometric_shape_interpolation::Isometric_shape_interpolation)
  endif()
endforeach()
