# Examples of the package, each built to build/bin/ and run by ctest on data it makes or carries.
function(isi_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Isometric_shape_interpolation isi_warnings)
endfunction()

isi_add_example(interpolate_two_meshes)
