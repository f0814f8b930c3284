# isi_support: what the programs share (the command-line tool, the examples, the tests, the
# benchmarks, the fuzzer, the Python module): header-only, included as <isi_support/...>.
# The library never depends on it, and it is not installed: it is the programs' code.
add_library(isi_support INTERFACE)
target_include_directories(isi_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
# program_threads.h finds the BLAS and OpenMP runtimes with dlsym: in libc from glibc 2.34,
# in libdl before.
target_link_libraries(isi_support INTERFACE Isometric_shape_interpolation ${CMAKE_DL_LIBS})
