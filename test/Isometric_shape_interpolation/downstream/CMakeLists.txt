# An outside project using the installed package the way its README and manual tell a user to:
# find_package() and target_link_libraries(). Configured, built and run by run_downstream.cmake
# (the ctest downstream_cmake of the package), never added to the package's own build.
cmake_minimum_required(VERSION 3.16)
project(Isometric_shape_interpolation_downstream LANGUAGES CXX)

find_package(Isometric_shape_interpolation REQUIRED)
message(STATUS "Isometric_shape_interpolation ${Isometric_shape_interpolation_VERSION} "
               "in ${Isometric_shape_interpolation_DIR} (CHOLMOD: ${Isometric_shape_interpolation_CHOLMOD_FOUND}, "
               "TBB: ${Isometric_shape_interpolation_TBB_FOUND})")

add_executable(on_surface_mesh on_surface_mesh.cpp)
target_link_libraries(on_surface_mesh PRIVATE Isometric_shape_interpolation::Isometric_shape_interpolation)
add_executable(on_polyhedron on_polyhedron.cpp)
target_link_libraries(on_polyhedron PRIVATE Isometric_shape_interpolation::Isometric_shape_interpolation)

# The optional back-ends, each when the installed package has it: CHOLMOD's solver traits for
# one program, CGAL::Parallel_tag on TBB for the other.
if(TARGET Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD)
  target_link_libraries(on_surface_mesh PRIVATE Isometric_shape_interpolation::Isometric_shape_interpolation_CHOLMOD)
endif()
if(TARGET Isometric_shape_interpolation::Isometric_shape_interpolation_TBB)
  target_link_libraries(on_polyhedron PRIVATE Isometric_shape_interpolation::Isometric_shape_interpolation_TBB)
endif()
