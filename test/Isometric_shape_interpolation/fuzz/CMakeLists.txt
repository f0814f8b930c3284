# The libFuzzer target (clang only). Run by scripts/sanitize_and_fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ISI_BUILD_FUZZER needs clang (configure with CXX=clang++)")
endif()
add_executable(fuzz_key_frames fuzz_key_frames.cpp)
target_link_libraries(fuzz_key_frames PRIVATE isi_support)
target_compile_options(fuzz_key_frames PRIVATE -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
target_link_options(fuzz_key_frames PRIVATE -fsanitize=fuzzer,address,undefined)
