# The command-line tool isometric_interpolation (built to build/bin/) and its tests.

# One translation unit (CGAL headers are slow to compile); every solver of --solver is an
# instantiation in it, CHOLMOD when the package found it.
add_executable(isometric_interpolation isometric_interpolation.cpp)
target_link_libraries(isometric_interpolation PRIVATE isi_support isi_warnings)
if(TARGET Isometric_shape_interpolation_CHOLMOD)
  target_link_libraries(isometric_interpolation PRIVATE Isometric_shape_interpolation_CHOLMOD)
endif()
target_compile_definitions(isometric_interpolation PRIVATE ISI_VERSION="${PROJECT_VERSION}")

# Tests. Every run writes under the build tree, in a directory of its own.
set(isi_runs ${CMAKE_CURRENT_BINARY_DIR}/runs)
set(isi_demo_key_frames ${isi_runs}/tool/demo/isometric_interpolation_demo)

# The tool's demo runs first and leaves its key-frames for the other tests (a fixture).
set(isi_tool_test ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_tool.sh)
add_test(NAME tool_demo COMMAND bash ${isi_tool_test} demo $<TARGET_FILE:isometric_interpolation> ${isi_runs}/tool)
set_tests_properties(tool_demo PROPERTIES FIXTURES_SETUP isi_demo_key_frames)
foreach(case good_input weights missing_file empty_file non_mesh_file truncated_file mismatched_connectivity
             isolated_vertex bad_option_values wrong_number_of_weights missing_output_directory
             read_only_output_directory no_partial_output report frames preview quiet_and_progress
             version_and_help solvers frame_solvers polish demo_options demo_next_step certificate
             painted_weights painted_weights_errors reduced)
  add_test(NAME tool_${case} COMMAND bash ${isi_tool_test} ${case} $<TARGET_FILE:isometric_interpolation> ${isi_runs}/tool)
  set_tests_properties(tool_${case} PROPERTIES FIXTURES_REQUIRED isi_demo_key_frames)
endforeach()

# The example interpolate_two_meshes on the demo's key-frames (when the examples are built,
# which the top-level CMakeLists.txt adds before this directory).
if(TARGET interpolate_two_meshes)
  file(MAKE_DIRECTORY ${isi_runs}/examples)
  add_test(NAME example_interpolate_two_meshes
           COMMAND interpolate_two_meshes ${isi_demo_key_frames}/key_frame_0.off ${isi_demo_key_frames}/key_frame_1.off
                   0.5 in_between.off
           WORKING_DIRECTORY ${isi_runs}/examples)
  set_tests_properties(example_interpolate_two_meshes PROPERTIES FIXTURES_REQUIRED isi_demo_key_frames)
endif()

# Installed as bin/isometric_interpolation, with its man page made from --help and --version
# (help2man: the page cannot drift from the options), plus the sections of the .h2m file.
install(TARGETS isometric_interpolation RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
find_program(ISI_HELP2MAN help2man)
if(ISI_HELP2MAN)
  set(isi_man_page ${CMAKE_CURRENT_BINARY_DIR}/isometric_interpolation.1)
  add_custom_command(OUTPUT ${isi_man_page}
    COMMAND ${ISI_HELP2MAN} --no-info --section 1 --source "Isometric_shape_interpolation ${PROJECT_VERSION}"
            --manual "User Commands" --include ${CMAKE_CURRENT_SOURCE_DIR}/isometric_interpolation.h2m
            --output ${isi_man_page} $<TARGET_FILE:isometric_interpolation>
    DEPENDS isometric_interpolation ${CMAKE_CURRENT_SOURCE_DIR}/isometric_interpolation.h2m
    COMMENT "Writing the man page isometric_interpolation.1 (help2man)"
    VERBATIM)
  add_custom_target(isometric_interpolation_man ALL DEPENDS ${isi_man_page})
  install(FILES ${isi_man_page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
  message(WARNING "help2man not found: no man page for isometric_interpolation (Debian: apt-get install help2man)")
endif()
