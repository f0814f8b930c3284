// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_PROGRAM_SUPPORT_H
#define ISI_BENCHMARK_PROGRAM_SUPPORT_H

// What the benchmark programs share beyond the methods and the key-frame families: files,
// the real key-frames of a data directory, and the process's memory figures.

#include "methods.h"

#include <isi_support/read_key_frame.h>

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>

namespace ISI_bench {

inline bool file_exists(const std::string& name)
{
  struct stat st;
  return ::stat(name.c_str(), &st) == 0;
}

/// The key-frames `files` of `data_dir`, in order; throws std::runtime_error naming the file that
/// is missing or does not read.
inline Key_frames read_key_frames(const std::string& data_dir, const std::vector<std::string>& files)
{
  Key_frames keys;
  for(const std::string& f : files) {
    const std::string path = data_dir + "/" + f;
    if(!file_exists(path)) throw std::runtime_error(path + " not found");
    Mesh m;
    isi_support::read_key_frame(path, m);
    keys.push_back(std::move(m));
  }
  return keys;
}

/// A field of /proc/self/status in kB ("VmHWM:" the peak resident memory, "VmRSS:" the current),
/// or -1 where there is none.
inline long status_kb(const char* field)
{
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::size_t n = std::strlen(field);
  while(std::getline(in, line))
    if(line.compare(0, n, field) == 0) return std::atol(line.c_str() + n);
  return -1;
}

} // namespace ISI_bench

#endif // ISI_BENCHMARK_PROGRAM_SUPPORT_H
