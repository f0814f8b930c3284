# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Builds the manual and fails on any doxygen warning. Run by the `doc` target and by the
# `documentation` test (see CMakeLists.txt beside this file):
#   cmake -DDOXYGEN=... -DCONFIG=... -DSOURCE_DIR=... -DOUTPUT_DIR=... -DLOG=...
#         [-DMATHJAX_DIR=...] [-DPREVIEW_PNG=... -DPREVIEW_TOOL=... (-DRSVG=... | -DCHROMIUM=...)]
#         -P run_doxygen.cmake
# Doxygen resolves the relative paths of the Doxyfile against its working directory, the
# repository root.

foreach(var DOXYGEN CONFIG SOURCE_DIR OUTPUT_DIR LOG)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_doxygen.cmake: ${var} is not set")
  endif()
endforeach()

# The demo preview, when the repository does not carry it: run the tool's demo (it writes an
# SVG preview) and convert that SVG to PNG.
# It is made again when the tool is newer than the picture. Once the repository has its own
# (added after configuring), the made one goes: two files of one name would be ambiguous.
if(DEFINED PREVIEW_PNG AND EXISTS "${SOURCE_DIR}/doc/Isometric_shape_interpolation/fig/demo_preview.png")
  file(REMOVE "${PREVIEW_PNG}")
elseif(DEFINED PREVIEW_PNG AND DEFINED PREVIEW_TOOL AND "${PREVIEW_TOOL}" IS_NEWER_THAN "${PREVIEW_PNG}")
  if(NOT EXISTS "${PREVIEW_TOOL}")
    message(FATAL_ERROR "the demo preview could not be made: ${PREVIEW_TOOL} is not built (build the `doc` target or everything first)")
  endif()
  get_filename_component(preview_dir "${PREVIEW_PNG}" DIRECTORY)
  set(work "${preview_dir}/demo_run")
  file(REMOVE_RECURSE "${work}")
  file(MAKE_DIRECTORY "${work}")
  execute_process(COMMAND "${PREVIEW_TOOL}" --quiet WORKING_DIRECTORY "${work}"
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the demo preview could not be made: ${PREVIEW_TOOL} failed (${rc}): ${err}")
  endif()
  file(GLOB_RECURSE svgs "${work}/*.svg")
  list(LENGTH svgs n)
  if(NOT n EQUAL 1)
    message(FATAL_ERROR "the demo preview could not be made: expected one SVG in ${work}, found ${n}")
  endif()
  if(DEFINED RSVG)
    execute_process(COMMAND "${RSVG}" -o "${PREVIEW_PNG}" "${svgs}" RESULT_VARIABLE rc ERROR_VARIABLE err)
  elseif(DEFINED CHROMIUM)
    # The SVG's own size (integer part) gives the window size.
    file(READ "${svgs}" svg_text LIMIT 2000)
    string(REGEX MATCH "width=\"([0-9]+)" _ "${svg_text}")
    set(w "${CMAKE_MATCH_1}")
    string(REGEX MATCH "height=\"([0-9]+)" _ "${svg_text}")
    set(h "${CMAKE_MATCH_1}")
    if(NOT w OR NOT h)
      set(w 1200)
      set(h 800)
    endif()
    execute_process(COMMAND "${CHROMIUM}" --headless --no-sandbox --disable-gpu --disable-background-networking
                            --hide-scrollbars "--screenshot=${PREVIEW_PNG}" "--window-size=${w},${h}" "file://${svgs}"
                    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  else()
    message(FATAL_ERROR "the demo preview could not be made: no SVG converter (rsvg-convert or chromium)")
  endif()
  if(NOT rc EQUAL 0 OR NOT EXISTS "${PREVIEW_PNG}")
    message(FATAL_ERROR "the demo preview could not be converted to PNG (${rc}): ${err}")
  endif()
endif()

# The Python module's page, when it is there, is linked from the manual's table of contents
# (\if ISI_PYTHON); looked for here, at build time, so that adding it needs no reconfiguration.
set(run_config "${CONFIG}")
if(EXISTS "${SOURCE_DIR}/doc/Isometric_shape_interpolation/Python.txt")
  set(run_config "${CONFIG}.with_python")
  file(WRITE "${run_config}" "@INCLUDE = \"${CONFIG}\"\nENABLED_SECTIONS += ISI_PYTHON\n")
endif()

file(REMOVE "${LOG}")
execute_process(COMMAND "${DOXYGEN}" "${run_config}"
                WORKING_DIRECTORY "${SOURCE_DIR}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)

# A local MathJax (Debian's libjs-mathjax) next to the pages, so that formulas render offline.
if(DEFINED MATHJAX_DIR AND EXISTS "${MATHJAX_DIR}/MathJax.js" AND EXISTS "${OUTPUT_DIR}/html")
  if(NOT EXISTS "${OUTPUT_DIR}/html/mathjax/MathJax.js")
    file(REMOVE "${OUTPUT_DIR}/html/mathjax")
    file(CREATE_LINK "${MATHJAX_DIR}" "${OUTPUT_DIR}/html/mathjax" SYMBOLIC COPY_ON_ERROR)
  endif()
endif()

set(warnings "")
if(EXISTS "${LOG}")
  file(READ "${LOG}" warnings)
  string(STRIP "${warnings}" warnings)
endif()
if(NOT rc EQUAL 0 OR NOT warnings STREQUAL "")
  message("${out}${err}")
  if(NOT warnings STREQUAL "")
    message("doxygen warnings (${LOG}):\n${warnings}")
  endif()
  message(FATAL_ERROR "the documentation has doxygen warnings or doxygen failed (exit status ${rc})")
endif()
message(STATUS "documentation: ${OUTPUT_DIR}/html/index.html, no doxygen warning")
