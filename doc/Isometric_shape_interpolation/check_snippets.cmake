# Copyright (c) 2026 The Isometric_shape_interpolation authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# Keeps the code a reader copies compilable without compiling it again: the manual shows code
# only through \snippet regions of compiled examples, and the code of README.md (```cpp
# blocks) and of the public headers' /// \code blocks must each be a verbatim copy of a
# region of an example, which the example test compiles and runs. Fails on a copy that has
# drifted and on a C++ \code block in the manual's pages (other languages, e.g. \code{.py},
# are not checked). Run by the test `documentation_snippets`:
#   cmake -DSOURCE_DIR=<repository root> -P check_snippets.cmake

cmake_minimum_required(VERSION 3.16)

if(NOT DEFINED SOURCE_DIR)
  message(FATAL_ERROR "check_snippets.cmake: SOURCE_DIR is not set")
endif()

set(examples_text "")
file(GLOB example_files "${SOURCE_DIR}/examples/Isometric_shape_interpolation/*.cpp")
foreach(f IN LISTS example_files)
  file(READ "${f}" t)
  string(APPEND examples_text "${t}\n")
endforeach()

set(failures 0)
set(checked 0)

# Appends to `out` the texts between each `open` and the next `close` in `text`.
function(isi_blocks text open close out)
  set(blocks "")
  set(n 0)
  string(LENGTH "${open}" open_length)
  while(TRUE)
    string(FIND "${text}" "${open}" begin)
    if(begin EQUAL -1)
      break()
    endif()
    math(EXPR begin "${begin} + ${open_length}")
    string(SUBSTRING "${text}" ${begin} -1 text)
    string(FIND "${text}" "${close}" end)
    if(end EQUAL -1)
      message(FATAL_ERROR "unterminated block after `${open}`")
    endif()
    string(SUBSTRING "${text}" 0 ${end} block)
    string(SUBSTRING "${text}" ${end} -1 text)
    # Blocks may hold semicolons: keep each in a variable of its own, not in a list.
    set(isi_block_${n} "${block}" PARENT_SCOPE)
    math(EXPR n "${n} + 1")
  endwhile()
  set(${out} ${n} PARENT_SCOPE)
endfunction()

# Checks that `block` (from `where`) is a region of an example. A function, not a macro: a
# macro would parse the code again as CMake text, backslashes and all.
function(isi_check block where)
  math(EXPR n "${checked} + 1")
  set(checked ${n} PARENT_SCOPE)
  string(FIND "${examples_text}" "${block}" at)
  if(at EQUAL -1)
    math(EXPR n "${failures} + 1")
    set(failures ${n} PARENT_SCOPE)
    message(SEND_ERROR "${where}: this code is no verbatim region of an example in "
                       "examples/Isometric_shape_interpolation/ (copy it from there):\n${block}")
  endif()
endfunction()

# README.md's C++ blocks.
file(READ "${SOURCE_DIR}/README.md" readme)
isi_blocks("${readme}" "```cpp\n" "```" n)
if(n GREATER 0)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    isi_check("${isi_block_${i}}" "README.md, C++ block ${i}")
  endforeach()
endif()

# The public headers' \code blocks, without their comment prefix.
file(GLOB headers "${SOURCE_DIR}/include/CGAL/Isometric_shape_interpolation.h"
                  "${SOURCE_DIR}/include/CGAL/Isometric_shape_interpolation/*.h")
foreach(h IN LISTS headers)
  file(READ "${h}" text)
  isi_blocks("${text}" "\\code\n" "\\endcode" n)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(REGEX REPLACE "\n[ \t]*/// ?" "\n" block "\n${isi_block_${i}}")
      string(REGEX REPLACE "^\n" "" block "${block}")
      string(REGEX REPLACE "\n[ \t]*///[ \t]*$" "\n" block "${block}")
      file(RELATIVE_PATH name "${SOURCE_DIR}" "${h}")
      isi_check("${block}" "${name}, \\code block ${i}")
    endforeach()
  endif()
endforeach()

# The manual shows C++ only through \snippet.
file(GLOB pages "${SOURCE_DIR}/doc/Isometric_shape_interpolation/*.txt")
foreach(p IN LISTS pages)
  file(READ "${p}" text)
  string(REGEX MATCH "\\\\code(\\{\\.cpp\\})?[ \t]*\n" cpp_block "${text}")
  if(cpp_block)
    math(EXPR failures "${failures} + 1")
    file(RELATIVE_PATH name "${SOURCE_DIR}" "${p}")
    message(SEND_ERROR "${name}: a C++ \\code block; show code with \\snippet of a compiled example")
  endif()
endforeach()

if(failures GREATER 0)
  message(FATAL_ERROR "${failures} code fragment(s) not taken from a compiled example")
endif()
message(STATUS "${checked} code fragments of README.md and of the headers are regions of compiled examples")
