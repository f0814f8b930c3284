# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# What `cmake --install` adds besides the subdirectories' targets (the examples' sources, the
# copyright), and the Debian package: `cpack -G DEB` in the build tree makes
# isometric-shape-interpolation_<version>_<arch>.deb, everything under /usr. Included by the
# top-level CMakeLists.txt after every subdirectory, so that the Python version is known.
#
# lintian (Debian 12's 2.116) reports neither an error nor a warning on the .deb. What it still
# says with -I (informational tags), left on purpose:
#   hardening-no-bindnow, hardening-no-fortify-functions: the binaries are built with the
#     project's own flags (CMAKE_BUILD_TYPE Release), not with dpkg-buildflags' hardening;
#   binary-has-unneeded-section .comment: CPack strips with plain `strip`, dh_strip would also
#     drop the .comment section.

# The examples' sources, with the one support header five of them include for their generated
# key-frames and a CMakeLists.txt that builds them against the installed package.
file(GLOB isi_example_sources ${PROJECT_SOURCE_DIR}/examples/Isometric_shape_interpolation/*.cpp)
install(FILES ${isi_example_sources} DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(FILES ${PROJECT_SOURCE_DIR}/examples/Isometric_shape_interpolation/installed/CMakeLists.txt
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples)
install(FILES ${PROJECT_SOURCE_DIR}/support/isi_support/generated_key_frames.h
        DESTINATION ${CMAKE_INSTALL_DOCDIR}/examples/isi_support)

# The Debian package's identity, also in the copyright file and the changelog. The maintainer
# is the identity the repository's commits carry; a distributor sets their own.
set(ISI_PACKAGE_MAINTAINER "Isometric_shape_interpolation maintainers <maintainers@users.noreply.isometricshape.example>"
    CACHE STRING "Maintainer field of the Debian package: Name <email>")
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/copyright.in ${PROJECT_BINARY_DIR}/debian/copyright @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/debian/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR})
# SOURCE_DATE_EPOCH, when set, makes the date reproducible.
string(TIMESTAMP ISI_CHANGELOG_DATE "%a, %d %b %Y %H:%M:%S +0000" UTC)
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/changelog.in ${PROJECT_BINARY_DIR}/debian/changelog @ONLY)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME ${ISI_PACKAGE_NAME})
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "The Isometric_shape_interpolation authors")
set(CPACK_PACKAGE_CONTACT "${ISI_PACKAGE_MAINTAINER}")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
# The first line is the synopsis; CPack indents the rest as the extended description.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "isometric shape interpolation of triangle meshes (CGAL package)
In-betweens of two or more key-frame triangle meshes with one connectivity
that keep the surface's edge lengths and follow its bending, where blending
vertex positions collapses bent limbs (Baek, Lim and Lee, Isometric shape
interpolation, Computers & Graphics 46, 2015).
This package contains the header-only C++17 library in CGAL's style with its
CMake package configuration, the command-line tool isometric_interpolation,
the Python 3 module isometric_shape_interpolation, the Blender add-on
isometric_shape_keys (a zip to install from Blender's preferences), the HTML
manual and the examples.")
# The headers need CGAL, Eigen, Boost, GMP and MPFR to compile against; the tool's and the
# module's shared libraries come from dpkg-shlibdeps; the module is built for one Python.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(isi_depends "libcgal-dev, libeigen3-dev, libboost-dev, libgmp-dev, libmpfr-dev")
if(DEFINED ISI_PYTHON_MINOR_VERSION)
  string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" _ "${ISI_PYTHON_MINOR_VERSION}")
  math(EXPR isi_python_next "${CMAKE_MATCH_2} + 1")
  string(APPEND isi_depends ", python3-numpy, python3 (>= ${ISI_PYTHON_MINOR_VERSION}), "
                            "python3 (<< ${CMAKE_MATCH_1}.${isi_python_next})")
endif()
if(ISI_MATHJAX_DIR)
  # The manual's formulas: html/mathjax links to Debian's MathJax.
  string(APPEND isi_depends ", libjs-mathjax")
endif()
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${isi_depends}")
# Blender for the add-on; SuiteSparse and TBB for the optional CMake targets (the package's
# _CHOLMOD and _TBB components).
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "blender, libsuitesparse-dev, libtbb-dev")

# After CPack has installed into its staging directory: what Debian wants there and a generic
# installation does not (compressed man page and changelog, a relative link to MathJax, the
# doc-base registration of the manual), and the check that the manual was built.
find_program(ISI_GZIP gzip)
set(ISI_PACKAGE_DOCDIR ${CMAKE_INSTALL_DOCDIR})
set(ISI_PACKAGE_MANDIR ${CMAKE_INSTALL_MANDIR})
set(ISI_PACKAGE_CHANGELOG ${PROJECT_BINARY_DIR}/debian/changelog)
set(ISI_PACKAGE_NEEDS_MANUAL OFF)
if(TARGET doc)
  set(ISI_PACKAGE_NEEDS_MANUAL ON)
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/debian/pre_build.cmake.in ${PROJECT_BINARY_DIR}/debian/pre_build.cmake @ONLY)
set(CPACK_PRE_BUILD_SCRIPTS ${PROJECT_BINARY_DIR}/debian/pre_build.cmake)

include(CPack)
