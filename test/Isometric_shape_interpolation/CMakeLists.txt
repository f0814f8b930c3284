# Tests: a few GoogleTest executables (CGAL headers are heavy: keep them few, build them in parallel).
find_package(GTest REQUIRED)
include(GoogleTest)
