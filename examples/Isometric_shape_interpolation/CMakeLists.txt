# Examples of the package, each built to build/bin/ and run by ctest on data it makes or carries
# (interpolate_two_meshes runs on the key-frames of the tool's demo: its test is in
# demo/Isometric_shape_interpolation/CMakeLists.txt).
# The generated key-frames of most of them come from the programs' support library.
function(isi_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Isometric_shape_interpolation isi_support isi_warnings)
endfunction()

isi_add_example(interpolate_two_meshes)
isi_add_example(polyhedron_with_property_maps)
isi_add_example(blend_key_frames)
isi_add_example(animation_sequence)
isi_add_example(choose_solver)
isi_add_example(painted_weights)
if(TARGET Isometric_shape_interpolation_CHOLMOD)
  target_link_libraries(choose_solver PRIVATE Isometric_shape_interpolation_CHOLMOD)
endif()

# Tests. Every run writes under the build tree, in a directory of its own.
set(isi_runs ${CMAKE_CURRENT_BINARY_DIR}/runs)
file(MAKE_DIRECTORY ${isi_runs}/examples)

add_test(NAME example_polyhedron_with_property_maps COMMAND polyhedron_with_property_maps
         WORKING_DIRECTORY ${isi_runs}/examples)
add_test(NAME example_blend_key_frames COMMAND blend_key_frames WORKING_DIRECTORY ${isi_runs}/examples)
add_test(NAME example_animation_sequence COMMAND animation_sequence animation 25 WORKING_DIRECTORY ${isi_runs}/examples)
add_test(NAME example_choose_solver COMMAND choose_solver WORKING_DIRECTORY ${isi_runs}/examples)
add_test(NAME example_painted_weights COMMAND painted_weights WORKING_DIRECTORY ${isi_runs}/examples)

# The code fragments of the manual (its \snippet regions), of README.md and of the headers'
# \code blocks, in one translation unit; the test `documentation_snippets`
# (doc/Isometric_shape_interpolation/CMakeLists.txt) checks that the README's and the headers'
# copies have not drifted from it.
isi_add_example(manual_snippets)
if(TARGET Isometric_shape_interpolation_CHOLMOD)
  target_link_libraries(manual_snippets PRIVATE Isometric_shape_interpolation_CHOLMOD)
endif()
add_test(NAME example_manual_snippets COMMAND manual_snippets WORKING_DIRECTORY ${isi_runs}/examples)
