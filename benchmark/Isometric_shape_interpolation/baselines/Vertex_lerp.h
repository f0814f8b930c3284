// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_BENCHMARK_VERTEX_LERP_H
#define ISI_BENCHMARK_VERTEX_LERP_H

// Baseline: linear interpolation of the vertex positions, p = sum_i w_i p_i.

#include "Mesh_arrays.h"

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
    if(w.size() != m_keys.size()) throw std::invalid_argument("vertex LERP: wrong number of weights");
    P = w[0] * m_keys[0];
    for(std::size_t i = 1; i < m_keys.size(); ++i)
      if(w[i] != 0.) P += w[i] * m_keys[i];
  }

private:
  std::vector<Positions> m_keys;
};

} // namespace ISI_bench

#endif // ISI_BENCHMARK_VERTEX_LERP_H
