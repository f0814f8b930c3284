# The Python module isometric_shape_interpolation (pybind11), built into
# <build>/python/isometric_shape_interpolation/ so that PYTHONPATH=<build>/python imports it,
# and installed under the interpreter's package directory. Skipped with a message when
# Python's development files, NumPy or pybind11 are missing.

# Debian's interpreter is the one with Debian's NumPy (and the one Blender embeds); a pyenv or
# virtualenv python3 earlier on PATH often has no NumPy. A user's -DPython3_EXECUTABLE wins.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
if(NOT Python3_FOUND OR NOT Python3_Development.Module_FOUND OR NOT Python3_NumPy_FOUND)
  message(STATUS "Python module: skipped (needs Python 3 development files and NumPy for ${Python3_EXECUTABLE})")
  return()
endif()
# pybind11 finds the interpreter found above rather than one of its own.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "Python module: skipped (pybind11 not found; Debian: apt-get install pybind11-dev)")
  return()
endif()
message(STATUS "Python module: for ${Python3_EXECUTABLE} (Python ${Python3_VERSION}, pybind11 ${pybind11_VERSION})")
# The compiled module runs on this minor version of Python only: the Debian package says so.
set(ISI_PYTHON_MINOR_VERSION ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR} PARENT_SCOPE)

set(isi_python_package_dir ${CMAKE_CURRENT_BINARY_DIR}/isometric_shape_interpolation)

# No link-time optimisation (pybind11's default in Release): the module is one translation unit,
# so it has nothing to gain, and its link ran 27 LTO jobs one after the other.
pybind11_add_module(_isometric_shape_interpolation MODULE NO_EXTRAS src/module.cpp)
target_link_libraries(_isometric_shape_interpolation PRIVATE Isometric_shape_interpolation isi_support isi_warnings)
if(TARGET Isometric_shape_interpolation_CHOLMOD)
  target_link_libraries(_isometric_shape_interpolation PRIVATE Isometric_shape_interpolation_CHOLMOD)
endif()
target_compile_definitions(_isometric_shape_interpolation PRIVATE ISI_VERSION="${PROJECT_VERSION}")
set_target_properties(_isometric_shape_interpolation PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${isi_python_package_dir}
  LIBRARY_OUTPUT_DIRECTORY_RELEASE ${isi_python_package_dir}
  LIBRARY_OUTPUT_DIRECTORY_DEBUG ${isi_python_package_dir}
  LIBRARY_OUTPUT_DIRECTORY_RELWITHDEBINFO ${isi_python_package_dir}
  LIBRARY_OUTPUT_DIRECTORY_MINSIZEREL ${isi_python_package_dir})

# The pure-Python files beside the extension, copied at build time so that an edit is picked up.
set(isi_python_files __init__.py __init__.pyi py.typed)
set(isi_python_copies "")
foreach(f ${isi_python_files})
  add_custom_command(OUTPUT ${isi_python_package_dir}/${f}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/isometric_shape_interpolation/${f}
                                                  ${isi_python_package_dir}/${f}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/isometric_shape_interpolation/${f})
  list(APPEND isi_python_copies ${isi_python_package_dir}/${f})
endforeach()
add_custom_target(isi_python_files ALL DEPENDS ${isi_python_copies})
add_dependencies(_isometric_shape_interpolation isi_python_files)

# Where `cmake --install` puts the package, relative to the prefix: <prefix>/lib/python3/dist-packages
# for Debian's interpreter (its deb_system scheme: on its path for the prefix /usr; for another
# prefix, put it on PYTHONPATH, or set ISI_PYTHON_INSTALL_DIR=lib/python3.X/dist-packages for
# /usr/local), the interpreter's sysconfig platlib otherwise.
if(NOT DEFINED ISI_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python3_EXECUTABLE} -c
      "import sysconfig; s = sysconfig.get_scheme_names(); print('lib/python3/dist-packages' if 'deb_system' in s else sysconfig.get_path('platlib', vars={'platbase': '.', 'base': '.'}))"
    OUTPUT_VARIABLE isi_python_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE isi_python_site_status)
  if(NOT isi_python_site_status EQUAL 0 OR isi_python_site STREQUAL "")
    set(isi_python_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
  endif()
  string(REGEX REPLACE "^\\./" "" isi_python_site "${isi_python_site}")
  set(ISI_PYTHON_INSTALL_DIR ${isi_python_site} CACHE PATH
      "Where the Python package is installed, relative to CMAKE_INSTALL_PREFIX")
endif()
install(TARGETS _isometric_shape_interpolation LIBRARY DESTINATION ${ISI_PYTHON_INSTALL_DIR}/isometric_shape_interpolation)
install(FILES ${isi_python_copies} DESTINATION ${ISI_PYTHON_INSTALL_DIR}/isometric_shape_interpolation)

# ctest runs the Python tests when pytest is there for this interpreter.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE isi_no_pytest OUTPUT_QUIET ERROR_QUIET)
if(isi_no_pytest EQUAL 0 AND (ISI_BUILD_TESTS OR ISI_BUILD_EXAMPLES))
  add_test(NAME python_tests
           COMMAND ${Python3_EXECUTABLE} -m pytest -q ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set(isi_python_test_env "ISI_PYTHON_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}")
  if(TARGET isometric_interpolation)
    list(APPEND isi_python_test_env "ISI_TOOL=$<TARGET_FILE:isometric_interpolation>")
  endif()
  set_tests_properties(python_tests PROPERTIES ENVIRONMENT "${isi_python_test_env}" TIMEOUT 600 LABELS python)
endif()
