// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_DEMO_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_DEMO_H

// The demo the tool runs without key-frame arguments: a closed tube, like a limb, straight in
// key-frame 0 and bent by 270 degrees in key-frame 1. Vertex LERP moves every vertex on a
// straight line, so its in-betweens shrink and squash the tube; the isometric in-betweens bend
// it, keeping its lengths. The key-frames are generated in-process (nothing is downloaded).

#include <isi_support/generated_key_frames.h>

#include <string>
#include <vector>

namespace ISI_tool {

struct Demo
{
  static constexpr const char* DIRECTORY = "isometric_interpolation_demo";
  static constexpr std::size_t FRAMES = 7; // t = 0, 1/6, ..., 1: the middle one is t = 0.5
  static constexpr double BEND = 1.5 * isi_support::PI;
  static constexpr const char* DESCRIPTION = "a closed tube bending from straight to 270 degrees";

  /// The key-frames: same connectivity (16 x 40 quads and two caps: 1312 faces, small enough for the SVG).
  static std::vector<isi_support::Triangle_soup> key_frames()
  {
    const std::size_t n_around = 16, n_along = 40;
    const double radius = 0.3, length = 4.;
    return {isi_support::bent_tube(n_around, n_along, radius, length, 0., 0., true),
            isi_support::bent_tube(n_around, n_along, radius, length, BEND, 0., true)};
  }

  /// The file names the demo gives its key-frames in its directory (the tests reuse them).
  static std::string key_frame_name(std::size_t i) { return "key_frame_" + std::to_string(i) + ".off"; }
};

} // namespace ISI_tool

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_DEMO_H
