# The Blender add-on isometric_shape_keys, packaged as <build>/blender/isometric_shape_keys.zip:
# the add-on's Python files plus the compiled module, so that the zip alone installs it
# (Edit > Preferences > Add-ons > Install). The module must be built for the Python that
# Blender embeds (Debian's Blender 3.4: /usr/bin/python3, 3.11), which python/CMakeLists.txt
# picks by default.

set(isi_addon_src ${CMAKE_CURRENT_SOURCE_DIR}/isometric_shape_keys)
set(isi_addon_stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
set(isi_addon_dir ${isi_addon_stage}/isometric_shape_keys)
set(isi_addon_zip ${CMAKE_CURRENT_BINARY_DIR}/isometric_shape_keys.zip)

# Blender reads bl_info from the source text without running it, so the version has to be a
# literal there: configured from project(VERSION) rather than written twice.
configure_file(${isi_addon_src}/__init__.py.in ${CMAKE_CURRENT_BINARY_DIR}/configured/__init__.py @ONLY)

set(isi_addon_files core.py handlers.py operators.py ui.py)
set(isi_addon_inputs ${CMAKE_CURRENT_BINARY_DIR}/configured/__init__.py)
foreach(f ${isi_addon_files})
  list(APPEND isi_addon_inputs ${isi_addon_src}/${f})
endforeach()

# The module goes inside the add-on as a subpackage: a second copy of it elsewhere on Blender's
# sys.path can then not shadow the one the add-on was built and tested with.
set(isi_module_dir ${PROJECT_BINARY_DIR}/python/isometric_shape_interpolation)
add_custom_command(OUTPUT ${isi_addon_zip}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${isi_addon_stage}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${isi_addon_dir}/isometric_shape_interpolation
  COMMAND ${CMAKE_COMMAND} -E copy ${isi_addon_inputs} ${isi_addon_dir}
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE:_isometric_shape_interpolation>
          ${isi_module_dir}/__init__.py ${isi_module_dir}/__init__.pyi ${isi_module_dir}/py.typed
          ${isi_addon_dir}/isometric_shape_interpolation
  COMMAND ${CMAKE_COMMAND} -E rm -f ${isi_addon_zip}
  COMMAND ${CMAKE_COMMAND} -E chdir ${isi_addon_stage}
          ${CMAKE_COMMAND} -E tar cf ${isi_addon_zip} --format=zip isometric_shape_keys
  DEPENDS ${isi_addon_inputs} _isometric_shape_interpolation isi_python_files
          ${isi_module_dir}/__init__.py ${isi_module_dir}/__init__.pyi
  COMMENT "Packaging the Blender add-on isometric_shape_keys.zip"
  VERBATIM)
add_custom_target(isometric_shape_keys_zip ALL DEPENDS ${isi_addon_zip})
install(FILES ${isi_addon_zip} DESTINATION ${ISI_INSTALL_DATADIR}/blender)

# A build with the project's tests off still gets `ctest --test-dir <build>/blender`.
enable_testing()
find_program(BLENDER_EXECUTABLE blender)
if(BLENDER_EXECUTABLE)
  add_test(NAME blender_addon
           COMMAND ${BLENDER_EXECUTABLE} -b --factory-startup --python-exit-code 1
                   --python ${CMAKE_CURRENT_SOURCE_DIR}/tests/run_tests.py -- --zip ${isi_addon_zip})
  set_tests_properties(blender_addon PROPERTIES TIMEOUT 900 LABELS blender)
  # The panel drawn by the UI, the modal bake and Esc need a display: a virtual one.
  find_program(ISI_XVFB_RUN xvfb-run)
  if(ISI_XVFB_RUN)
    add_test(NAME blender_addon_ui
             COMMAND ${ISI_XVFB_RUN} -a -s "-screen 0 1000x1150x24"
                     ${BLENDER_EXECUTABLE} --factory-startup --enable-event-simulate
                     --python ${CMAKE_CURRENT_SOURCE_DIR}/tests/ui_smoke.py -- --zip ${isi_addon_zip})
    set_tests_properties(blender_addon_ui PROPERTIES TIMEOUT 600 LABELS blender RUN_SERIAL ON)
  endif()
  message(STATUS "Blender add-on: tests with ${BLENDER_EXECUTABLE}")
else()
  message(STATUS "Blender add-on: packaged; its tests are skipped (blender not found)")
endif()
