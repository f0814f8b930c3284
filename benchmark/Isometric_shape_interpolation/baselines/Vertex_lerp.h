// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_VERTEX_LERP_H
#define ISI_BENCHMARK_VERTEX_LERP_H

// Baseline: linear interpolation of the vertex positions, p = sum_i w_i p_i (the programs'
// one vertex LERP, which the tool and the tests compare with too).

#include "Mesh_arrays.h"

#include <isi_support/positions.h>

#include <stdexcept>
#include <vector>

namespace ISI_bench {

class Vertex_lerp
{
public:
  explicit Vertex_lerp(std::vector<Positions> keys) : m_keys(std::move(keys))
  {
    if(m_keys.empty()) throw std::invalid_argument("vertex LERP: no key-frame");
  }

  void blend(const std::vector<double>& w, Positions& P) const
  {
    isi_support::vertex_lerp(m_keys, w, P);
  }

private:
  std::vector<Positions> m_keys;
};

} // namespace ISI_bench

#endif // ISI_BENCHMARK_VERTEX_LERP_H
