// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_KEY_FRAME_FAMILIES_H
#define ISI_BENCHMARK_KEY_FRAME_FAMILIES_H

// The generated families of key-frames of the speed ladder, also the large cases of the quality
// report: tubes of n x 2n quads (4 n^2 faces) of radius 1 and length 4 pi (quads about square).
//   tube          straight -> bent by 270 degrees: nearly isometric
//   proportioned  `isi_support::proportioned_tube()`: straight -> a pose that differs in
//                 proportions (cross-section of the first half 1.5 x 0.7, second half 1.5 times
//                 longer, waves on the skin) and is bent by 3 radians: far from isometric

#include "methods.h"

#include <isi_support/generated_key_frames.h>

#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace ISI_bench {

/// The non-empty parts of a comma-separated list.
inline std::vector<std::string> split_list(const std::string& s)
{
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string part;
  while(std::getline(in, part, ','))
    if(!part.empty()) parts.push_back(part);
  return parts;
}

/// n of the named sizes 1k 10k 100k 400k 1m (4 n^2 = 1024, 10000, 99856, 399424, 1000000 faces),
/// 0 for another name.
inline std::size_t named_size_n(const std::string& label)
{
  static const std::map<std::string, std::size_t> named = {{"1k", 16}, {"10k", 50}, {"100k", 158}, {"400k", 316}, {"1m", 500}};
  const auto it = named.find(label);
  return it == named.end() ? 0 : it->second;
}

/// The two key-frames of a family at n; throws std::invalid_argument for an unknown family.
inline Key_frames family_key_frames(const std::string& family, std::size_t n)
{
  using namespace isi_support;
  Key_frames keys;
  if(family == "tube") {
    for(double bend : {0., 1.5 * PI}) keys.push_back(to_mesh<Mesh>(bent_tube(n, 2 * n, 1., 4. * PI, bend)));
  } else if(family == "proportioned") {
    for(double morph : {0., 1.}) keys.push_back(to_mesh<Mesh>(proportioned_tube(n, 2 * n, 1., 4. * PI, 3., morph)));
  } else {
    throw std::invalid_argument("unknown family of key-frames '" + family + "' (tube, proportioned)");
  }
  return keys;
}

} // namespace ISI_bench

#endif // ISI_BENCHMARK_KEY_FRAME_FAMILIES_H
