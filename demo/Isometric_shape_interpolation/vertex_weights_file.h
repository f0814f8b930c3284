// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_VERTEX_WEIGHTS_FILE_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_VERTEX_WEIGHTS_FILE_H

// The painted weights of `--vertex-weights FILE` (the manual's section isi_painted): one line
// per vertex, in the key-frames' vertex order, with one number per key-frame, separated by
// spaces or tabs; '#' starts a comment to the end of its line, and lines with nothing else
// are skipped. Every problem is reported with the file and the line it is on.

#include "command_line.h"

#include <CGAL/Isometric_shape_interpolation.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ISI_tool {

/// The weights of the vertices, one row of K per vertex.
/// \throws Usage_error naming the file and the line of the first problem
inline std::vector<std::vector<double>> read_vertex_weights(const std::string& file, std::size_t number_of_vertices,
                                                            std::size_t K)
{
  std::ifstream in(file);
  if(!in) throw Usage_error("--vertex-weights: " + file + ": cannot open the file");
  std::vector<std::vector<double>> rows;
  std::string line;
  std::size_t line_number = 0;
  while(std::getline(in, line)) {
    ++line_number;
    const std::string where = file + ":" + std::to_string(line_number) + ": ";
    std::istringstream words(line.substr(0, line.find('#')));
    std::vector<double> row;
    std::string word;
    while(words >> word) {
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if(end == word.c_str() || *end != '\0') throw Usage_error(where + "'" + word + "' is not a number");
      row.push_back(x); // an overflow is an infinity, refused below as not finite
    }
    if(row.empty()) continue;
    if(rows.size() == number_of_vertices) {
      std::ostringstream out;
      out << where << "more weight lines than the " << number_of_vertices << " vertices of the key-frames";
      throw Usage_error(out.str());
    }
    // The library's own check of a weight row: K finite weights summing to one within 1e-9.
    try {
      CGAL::Isometric_interpolation::check_blend_weights(row, K);
    } catch(const CGAL::Isometric_interpolation::Invalid_input& e) {
      std::string what = e.what();
      const std::string prefix = "invalid weights: ";
      if(what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
      throw Usage_error(where + "vertex " + std::to_string(rows.size()) + ": " + what);
    }
    rows.push_back(std::move(row));
  }
  if(in.bad()) throw Usage_error("--vertex-weights: " + file + ": read error");
  if(rows.size() != number_of_vertices) {
    std::ostringstream out;
    out << file << ":" << line_number << ": " << rows.size() << " weight lines for the " << number_of_vertices
        << " vertices of the key-frames (one line per vertex, in their order)";
    throw Usage_error(out.str());
  }
  return rows;
}

} // namespace ISI_tool

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_VERTEX_WEIGHTS_FILE_H
