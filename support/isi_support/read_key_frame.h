// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef ISI_SUPPORT_READ_KEY_FRAME_H
#define ISI_SUPPORT_READ_KEY_FRAME_H

// The strict key-frame readers of the programs (the command-line tool, the tests, the
// benchmarks, the fuzzer, the Python module): a key-frame file is read with every
// check a key-frame needs, so that a bad file is refused with a message naming the file and the
// problem instead of being half-read, "repaired", or crashing CGAL's reader. What they guard
// against in CGAL 5.5's readers, with the fuzz seeds and tests that show it:
// demo/Isometric_shape_interpolation/READER_NOTES.md.

#include <CGAL/IO/PLY.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <istream>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace isi_support {

/// A key-frame file that is refused: what() starts with the file name and names the problem.
struct Key_frame_file_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

namespace file_internal {

inline Key_frame_file_error file_error(const std::string& fname, const std::string& what)
{
  return Key_frame_file_error(fname + ": " + what);
}

/// Checks a triangle soup for what a key-frame mesh needs: indices in range, no repeated
/// corner, every undirected edge in at most two faces, consistent orientation (an edge
/// shared by two faces is used in opposite directions), manifold vertices.
inline void check_triangle_soup(const std::string& fname, std::size_t number_of_points,
                                const std::vector<std::vector<std::size_t>>& polygons)
{
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    const auto& p = polygons[f];
    if(p.size() != 3) {
      std::ostringstream out;
      out << "face " << f << " has " << p.size()
          << " vertices; only triangle meshes are supported (triangulate it first, e.g. with "
             "CGAL::Polygon_mesh_processing::triangulate_faces())";
      throw file_error(fname, out.str());
    }
    for(std::size_t v : p)
      if(v >= number_of_points) {
        std::ostringstream out;
        out << "face " << f << " refers to vertex ";
        // A negative index of the file (PLY int lists) arrives here converted to std::size_t.
        if(v > (std::numeric_limits<std::size_t>::max)() / 2)
          out << "-" << (std::numeric_limits<std::size_t>::max)() - v + 1 << " (a negative index)";
        else
          out << v;
        out << " but the file has " << number_of_points << " vertices";
        throw file_error(fname, out.str());
      }
    if(p[0] == p[1] || p[1] == p[2] || p[2] == p[0]) {
      std::ostringstream out;
      out << "face " << f << " uses vertex " << (p[0] == p[1] || p[0] == p[2] ? p[0] : p[1]) << " twice";
      throw file_error(fname, out.str());
    }
  }
  // Directed edges, sorted: a repeated directed edge means two faces disagree on orientation
  // (or more than two faces share an edge).
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, std::size_t>> halfedges;
  halfedges.reserve(3 * polygons.size());
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(int c = 0; c < 3; ++c)
      halfedges.push_back({{polygons[f][c], polygons[f][(c + 1) % 3]}, f});
  std::sort(halfedges.begin(), halfedges.end());
  for(std::size_t i = 1; i < halfedges.size(); ++i)
    if(halfedges[i].first == halfedges[i - 1].first) {
      std::ostringstream out;
      out << "faces " << halfedges[i - 1].second << " and " << halfedges[i].second << " use the edge "
          << halfedges[i].first.first << "-" << halfedges[i].first.second
          << " in the same direction: the mesh is inconsistently oriented or the edge is non-manifold";
      throw file_error(fname, out.str());
    }
  std::map<std::pair<std::size_t, std::size_t>, int> undirected;
  for(const auto& h : halfedges) {
    const auto key = std::minmax(h.first.first, h.first.second);
    if(++undirected[key] > 2) {
      std::ostringstream out;
      out << "the edge " << key.first << "-" << key.second << " is shared by more than two faces (non-manifold edge)";
      throw file_error(fname, out.str());
    }
  }
  // Manifold vertices: the faces around a vertex must form one fan, i.e. the edges opposite
  // to the vertex in its faces (its link) must be connected.
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> link(number_of_points);
  for(const auto& p : polygons)
    for(int c = 0; c < 3; ++c) link[p[c]].push_back({p[(c + 1) % 3], p[(c + 2) % 3]});
  std::map<std::size_t, std::size_t> parent;
  for(std::size_t v = 0; v < number_of_points; ++v) {
    if(link[v].size() < 2) continue;
    parent.clear();
    auto find = [&](std::size_t a) {
      if(!parent.count(a)) parent[a] = a;
      while(parent[a] != a) a = parent[a] = parent[parent[a]];
      return a;
    };
    for(const auto& e : link[v]) parent[find(e.first)] = find(e.second);
    const std::size_t root = find(link[v][0].first);
    for(const auto& e : link[v])
      if(find(e.first) != root) {
        std::ostringstream out;
        out << "vertex " << v << " is non-manifold (its faces form more than one fan)";
        throw file_error(fname, out.str());
      }
  }
}

} // namespace file_internal

namespace file_internal {

/// Parses a number that is the whole of `token` (strtod syntax); false otherwise.
inline bool parse_number(const std::string& token, double& value)
{
  if(token.empty()) return false;
  char* end = nullptr;
  value = std::strtod(token.c_str(), &end);
  return end != token.c_str() && *end == '\0';
}

/// Reads an ASCII OFF file strictly: "[ST][C][N]OFF", the counts, one vertex per line (x y z
/// first), one face per line (n i_1 ... i_n first); comments from '#'. CGAL's OFF scanner reads
/// indices as floating-point numbers and casts them to size_t, undefined for negative or huge
/// values, and reserves the declared counts: this reader checks everything before storing it.
template <typename Point_3>
void read_off_soup(const std::string& data, const std::string& name, std::vector<Point_3>& points,
                   std::vector<std::vector<std::size_t>>& polygons)
{
  std::istringstream in(data);
  std::string line;
  std::size_t line_number = 0;
  auto next_line = [&]() -> bool {
    while(std::getline(in, line)) {
      ++line_number;
      const std::size_t hash = line.find('#');
      if(hash != std::string::npos) line.erase(hash);
      if(line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  auto error_at = [&](const std::string& what) {
    std::ostringstream out;
    out << "line " << line_number << ": " << what;
    return file_error(name, out.str());
  };
  auto parse_index = [](const std::string& word, std::size_t bound, std::size_t& value) {
    if(word.empty() || word.size() > 18 || word.find_first_not_of("0123456789") != std::string::npos) return false;
    value = std::stoull(word);
    return value < bound;
  };
  if(!next_line()) throw file_error(name, "the file is empty");
  std::istringstream words(line);
  std::string keyword;
  words >> keyword;
  const std::size_t off = keyword.rfind("OFF");
  if(off == std::string::npos || off + 3 != keyword.size() ||
     keyword.substr(0, off).find_first_not_of("STCN") != std::string::npos)
    throw error_at("not an OFF file (it must start with OFF, COFF, NOFF or STOFF, not '" + keyword + "')");
  std::string word;
  if(words >> word && word == "BINARY") throw error_at("binary OFF is not supported; write the key-frame as ASCII OFF");
  std::vector<std::string> counts;
  if(!word.empty()) counts.push_back(word);
  while(counts.size() < 2) {
    std::string w;
    if(!(words >> w)) {
      if(!next_line()) throw error_at("missing vertex and face counts");
      words.clear();
      words.str(line);
      continue;
    }
    counts.push_back(w);
  }
  const std::size_t limit = (std::numeric_limits<std::size_t>::max)();
  std::size_t nv = 0, nf = 0;
  if(!parse_index(counts[0], limit, nv) || !parse_index(counts[1], limit, nf))
    throw error_at("the vertex and face counts must be non-negative integers, not '" + counts[0] + " " + counts[1] + "'");
  // An ASCII vertex "x y z" needs at least 6 bytes and a face "3 i j k" 8.
  if(6. * double(nv) + 8. * double(nf) > double(data.size())) {
    std::ostringstream out;
    out << "the header declares " << nv << " vertices and " << nf << " faces but the file has only "
        << data.size() << " bytes (truncated or forged header)";
    throw file_error(name, out.str());
  }
  std::vector<Point_3> read_points;
  std::vector<std::vector<std::size_t>> read_polygons;
  read_points.reserve(nv);
  read_polygons.reserve(nf);
  for(std::size_t v = 0; v < nv; ++v) {
    if(!next_line())
      throw file_error(name, "the file ends after " + std::to_string(v) + " of its " + std::to_string(nv) +
                               " vertices (truncated)");
    std::istringstream coordinates(line);
    double c[3];
    for(double& x : c) {
      std::string token;
      if(!(coordinates >> token) || !parse_number(token, x))
        throw error_at("vertex " + std::to_string(v) + " does not have three numeric coordinates");
    }
    read_points.emplace_back(c[0], c[1], c[2]);
  }
  for(std::size_t f = 0; f < nf; ++f) {
    if(!next_line())
      throw file_error(name, "the file ends after " + std::to_string(f) + " of its " + std::to_string(nf) +
                               " faces (truncated)");
    std::istringstream face(line);
    std::string token;
    std::size_t n = 0;
    if(!(face >> token) || !parse_index(token, 1000, n))
      throw error_at("face " + std::to_string(f) + " does not start with its number of vertices");
    std::vector<std::size_t> polygon(n);
    for(std::size_t c = 0; c < n; ++c) {
      if(!(face >> token)) {
        std::ostringstream out;
        out << "face " << f << " declares " << n << " vertices but lists only " << c << " (truncated file?)";
        throw error_at(out.str());
      }
      if(!parse_index(token, nv, polygon[c])) {
        std::ostringstream out;
        out << "face " << f << " refers to vertex '" << token << "' but the file has " << nv << " vertices";
        throw error_at(out.str());
      }
    }
    read_polygons.push_back(std::move(polygon));
  }
  // More data than declared: an understated face count, which would drop faces without a word.
  if(next_line())
    throw error_at("the file goes on after the " + std::to_string(nf) + " faces its header declares (a wrong face count?)");
  points.swap(read_points);
  polygons.swap(read_polygons);
}

/// Reads an OBJ file strictly: "v x y z [w | r g b]", and "f" with corners "i", "i/t", "i//n" or
/// "i/t/n", indices 1-based or negative (counting back from the last vertex read); texture
/// coordinates, normals, groups, materials, points, lines and the free-form statements are
/// skipped (the vertices of points and lines are kept, as isolated vertices). CGAL's OBJ reader
/// silently drops what follows a malformed corner ("f 1 2 3 junk", "f 1 2 3.7"), loses the
/// corners of a tab-separated face and reads the index 0 as a relative one: this reader refuses
/// every malformed line, naming it, instead.
template <typename Point_3>
void read_obj_soup(const std::string& data, const std::string& name, std::vector<Point_3>& points,
                   std::vector<std::vector<std::size_t>>& polygons)
{
  static const char* const skipped[] = {
    "vt", "vn", "vp", "g", "o", "s", "mg", "usemtl", "mtllib", "usemap", "maplib", "p", "l", "curv", "curv2", "surf",
    "cstype", "deg", "bmat", "step", "parm", "trim", "hole", "scrv", "sp", "end", "con", "bevel", "c_interp",
    "d_interp", "lod", "shadow_obj", "trace_obj", "ctech", "stech", "call", "csh", "res", "bsp", "bzp", "cdc", "cdp"};
  std::istringstream in(data);
  std::string line;
  std::size_t line_number = 0;
  auto error_at = [&](std::size_t at, const std::string& what) {
    std::ostringstream out;
    out << "line " << at << ": " << what;
    return file_error(name, out.str());
  };
  auto is_index = [](const std::string& word) { // 1-based or negative, at most 18 digits
    const std::size_t sign = !word.empty() && word[0] == '-' ? 1 : 0;
    return word.size() > sign && word.size() - sign <= 18 && word.find_first_not_of("0123456789", sign) == std::string::npos;
  };
  std::vector<Point_3> read_points;
  std::vector<std::vector<std::size_t>> read_polygons;
  std::vector<std::size_t> face_lines;
  while(std::getline(in, line)) {
    ++line_number;
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos) line.erase(hash);
    std::istringstream words(line);
    std::string keyword, token;
    if(!(words >> keyword)) continue;
    if(keyword == "v") {
      std::vector<double> c;
      while(words >> token) {
        double x;
        if(!parse_number(token, x))
          throw error_at(line_number, "vertex " + std::to_string(read_points.size()) + ": '" + token + "' is not a number");
        c.push_back(x);
      }
      if(c.size() < 3 || c.size() == 5 || c.size() > 7)
        throw error_at(line_number, "vertex " + std::to_string(read_points.size()) + " has " + std::to_string(c.size()) +
                                      " numbers; it needs x y z, optionally followed by w, by a colour r g b or by both");
      read_points.emplace_back(c[0], c[1], c[2]);
    } else if(keyword == "f") {
      const std::string face = "face " + std::to_string(read_polygons.size());
      std::vector<std::size_t> polygon;
      while(words >> token) {
        // Only the vertex index (before the first '/') is used; the texture and normal indices
        // must still be indices, the texture one empty only in i//n.
        std::vector<std::string> parts(1);
        for(char ch : token) {
          if(ch == '/') parts.emplace_back();
          else parts.back() += ch;
        }
        const bool is_corner = parts.size() <= 3 && is_index(parts[0]) &&
                               (parts.size() == 1 || is_index(parts[1]) || (parts.size() == 3 && parts[1].empty())) &&
                               (parts.size() < 3 || is_index(parts[2]));
        if(!is_corner)
          throw error_at(line_number, face + ": '" + token + "' is not a vertex index (i, i/t, i//n or i/t/n)");
        const std::string& index = parts[0];
        const bool is_negative = index[0] == '-';
        const std::string digits = is_negative ? index.substr(1) : index;
        const std::size_t value = std::stoull(digits);
        if(value == 0)
          throw error_at(line_number, face + " uses the index 0: OBJ indices start at 1 (negative ones count back "
                                             "from the last vertex read)");
        if(is_negative) {
          if(value > read_points.size()) {
            std::ostringstream out;
            out << face << ": the relative index " << index << " counts back past the first vertex (" << read_points.size()
                << " vertices read so far)";
            throw error_at(line_number, out.str());
          }
          polygon.push_back(read_points.size() - value);
        } else {
          polygon.push_back(value - 1); // checked against the number of vertices once all are read
        }
      }
      read_polygons.push_back(std::move(polygon));
      face_lines.push_back(line_number);
    } else if(std::find_if(std::begin(skipped), std::end(skipped), [&](const char* k) { return keyword == k; }) ==
              std::end(skipped)) {
      throw error_at(line_number, "'" + keyword + "' is not an OBJ statement (this is not an OBJ file, or a damaged one)");
    }
  }
  for(std::size_t f = 0; f < read_polygons.size(); ++f)
    for(std::size_t v : read_polygons[f])
      if(v >= read_points.size()) {
        std::ostringstream out;
        out << "face " << f << " refers to vertex " << v + 1 << " (1-based) but the file has " << read_points.size()
            << " vertices";
        throw error_at(face_lines[f], out.str());
      }
  points.swap(read_points);
  polygons.swap(read_polygons);
}

/// Reads an STL file, ASCII or binary, strictly. The file is binary when its size is that of the
/// triangles its header declares (84 + 50 n bytes), whatever its first word (binary headers
/// often start with "solid" too); otherwise it must be ASCII STL. Corners with identical
/// coordinates become one vertex, numbered in the order of first appearance, as in CGAL's reader;
/// unlike it, this reader names the facet of a malformed, truncated or non-finite entry, and
/// never reads a binary file past its real size.
template <typename Point_3>
void read_stl_soup(const std::string& data, const std::string& name, std::vector<Point_3>& points,
                   std::vector<std::vector<std::size_t>>& polygons)
{
  std::vector<Point_3> read_points;
  std::vector<std::vector<std::size_t>> read_polygons;
  std::map<std::array<double, 3>, std::size_t> index_of;
  auto corner = [&](std::size_t facet, std::size_t c, double x, double y, double z, const std::string& where) {
    if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      std::ostringstream out;
      out << where << "facet " << facet << ", corner " << c << " has a non-finite coordinate";
      throw file_error(name, out.str());
    }
    const auto inserted = index_of.emplace(std::array<double, 3>{x, y, z}, read_points.size());
    if(inserted.second) read_points.emplace_back(x, y, z);
    return inserted.first->second;
  };
  auto byte = [&](std::size_t i) { return std::uint32_t(static_cast<unsigned char>(data[i])); };
  auto uint32_at = [&](std::size_t i) { return byte(i) | byte(i + 1) << 8 | byte(i + 2) << 16 | byte(i + 3) << 24; };
  auto float_at = [&](std::size_t i) {
    const std::uint32_t bits = uint32_at(i);
    float x;
    std::memcpy(&x, &bits, sizeof x);
    return double(x);
  };
  const std::size_t first = data.find_first_not_of(" \t\r\n");
  const bool says_solid = first != std::string::npos && data.compare(first, 5, "solid") == 0;
  std::string binary_note; // why a file that starts with "solid" is not binary STL either
  if(data.size() >= 84) {
    const std::uint32_t n = uint32_at(80);
    // Text there would declare at least 0x09090909 triangles (7.5 GB): no ASCII file is taken for binary.
    const std::uint64_t binary_size = 84 + 50 * std::uint64_t(n);
    if(binary_size == data.size()) {
      for(std::size_t f = 0; f < n; ++f) {
        std::vector<std::size_t> triangle(3);
        const std::size_t at = 84 + 50 * f + 12; // after the normal
        for(std::size_t c = 0; c < 3; ++c)
          triangle[c] = corner(f, c, float_at(at + 12 * c), float_at(at + 12 * c + 4), float_at(at + 12 * c + 8), "");
        read_polygons.push_back(std::move(triangle));
      }
      points.swap(read_points);
      polygons.swap(read_polygons);
      return;
    }
    if(!says_solid) {
      std::ostringstream out;
      out << "not an STL file: it does not start with 'solid' (ASCII STL), and as binary STL its header declares " << n
          << " triangles, " << binary_size << " bytes, but the file has " << data.size()
          << " bytes (truncated or not STL)";
      throw file_error(name, out.str());
    }
    // Binary STL headers often start with "solid" too; text has no NUL byte, binary STL rarely none.
    if(data.find('\0') != std::string::npos) {
      std::ostringstream out;
      out << "; the file has NUL bytes, so it may be binary STL, but then its header declares " << n << " triangles, "
          << binary_size << " bytes, and the file has " << data.size() << " bytes (truncated or not STL)";
      binary_note = out.str();
    }
  } else if(!says_solid) {
    throw file_error(name, "not an STL file: it neither starts with 'solid' (ASCII STL) nor has the 84-byte header of "
                           "binary STL");
  }

  // ASCII: solid NAME (facet normal x y z outer loop (vertex x y z)+ endloop endfacet)* endsolid NAME
  std::istringstream in(data);
  std::istringstream words;
  std::string line, token;
  std::size_t line_number = 0, facet = 0;
  auto next = [&]() -> bool {
    while(!(words >> token)) {
      if(!std::getline(in, line)) return false;
      ++line_number;
      words.clear();
      words.str(line);
    }
    return true;
  };
  auto skip_rest_of_line = [&]() {
    words.clear();
    words.str(std::string());
  };
  auto at = [&]() { return "line " + std::to_string(line_number) + ": "; };
  auto expect = [&](const char* keyword) {
    if(!next())
      throw file_error(name, at() + "the file ends inside facet " + std::to_string(facet) + " (truncated)");
    if(token != keyword)
      throw file_error(name, at() + "facet " + std::to_string(facet) + ": expected '" + keyword + "', found '" + token + "'");
  };
  auto number = [&]() {
    if(!next())
      throw file_error(name, at() + "the file ends inside facet " + std::to_string(facet) + " (truncated)");
    double x;
    if(!parse_number(token, x))
      throw file_error(name, at() + "facet " + std::to_string(facet) + ": '" + token + "' is not a number");
    return x;
  };
  try {
    while(next()) {
      if(token != "solid") throw file_error(name, at() + "expected 'solid', found '" + token + "'");
      skip_rest_of_line(); // the name of the solid
      for(;;) {
        if(!next()) throw file_error(name, at() + "the file ends before 'endsolid' (truncated)");
        if(token == "endsolid") {
          skip_rest_of_line();
          break;
        }
        if(token != "facet")
          throw file_error(name, at() + "expected 'facet' or 'endsolid' after facet " + std::to_string(facet) + ", found '" +
                                   token + "'");
        expect("normal");
        for(int i = 0; i < 3; ++i) number(); // the normal is not used
        expect("outer");
        expect("loop");
        std::vector<std::size_t> polygon;
        for(;;) {
          if(!next())
            throw file_error(name, at() + "the file ends inside facet " + std::to_string(facet) + " (truncated)");
          if(token == "endloop") break;
          if(token != "vertex")
            throw file_error(name, at() + "facet " + std::to_string(facet) + ": expected 'vertex' or 'endloop', found '" +
                                     token + "'");
          const double x = number(), y = number(), z = number();
          polygon.push_back(corner(facet, polygon.size(), x, y, z, at()));
        }
        expect("endfacet");
        read_polygons.push_back(std::move(polygon));
        ++facet;
      }
    }
  } catch(const Key_frame_file_error& e) {
    if(binary_note.empty()) throw;
    throw Key_frame_file_error(e.what() + binary_note);
  }
  points.swap(read_points);
  polygons.swap(read_polygons);
}

/// The size in bytes of a PLY scalar type that CGAL's reader knows; 0 for any other name.
inline std::size_t ply_type_size(const std::string& t)
{
  if(t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if(t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if(t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32") return 4;
  if(t == "double" || t == "float64") return 8;
  return 0;
}

inline bool ply_is_floating(const std::string& t)
{
  return t == "float" || t == "double" || t == "float32" || t == "float64";
}

inline bool ply_is_integer(const std::string& t) { return ply_type_size(t) != 0 && !ply_is_floating(t); }

inline bool ply_is_signed(const std::string& t)
{
  return t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
}

/// Whether the ASCII PLY word `w` is one whole value of the type `type` as std::istream reads
/// it (CGAL's reader uses operator>>): decimal digits, a sign, for floating point a point and
/// an exponent; and in the range of the type, where operator>> would fail or the reader wrap.
inline bool ply_is_value(const std::string& w, const std::string& type)
{
  const std::size_t n = w.size();
  std::size_t k = n > 0 && (w[0] == '+' || w[0] == '-') ? 1 : 0;
  auto digits = [&]() {
    const std::size_t begin = k;
    while(k < n && w[k] >= '0' && w[k] <= '9') ++k;
    return k - begin;
  };
  if(ply_is_floating(type)) {
    std::size_t mantissa = digits();
    if(k < n && w[k] == '.') {
      ++k;
      mantissa += digits();
    }
    if(mantissa == 0) return false;
    if(k < n && (w[k] == 'e' || w[k] == 'E')) {
      ++k;
      if(k < n && (w[k] == '+' || w[k] == '-')) ++k;
      if(digits() == 0) return false;
    }
    if(k != n) return false;
    // operator>> fails on a value that overflows its type
    return type == "float" || type == "float32" ? std::isfinite(std::strtof(w.c_str(), nullptr))
                                                : std::isfinite(std::strtod(w.c_str(), nullptr));
  }
  if(w[0] == '-' && !ply_is_signed(type)) return false;
  const std::size_t length = digits();
  if(length == 0 || length > 10 || k != n) return false;
  const long long value = std::stoll(w), bits = 8 * (long long)(ply_type_size(type));
  return ply_is_signed(type) ? value >= -(1LL << (bits - 1)) && value < (1LL << (bits - 1)) : value < (1LL << bits);
}

struct Ply_property
{
  std::string name, type;
  std::string count_type; // empty for a scalar
  bool is_list() const { return !count_type.empty(); }
};

struct Ply_element
{
  std::string name;
  double count = 0.;
  std::vector<Ply_property> properties;

  /// The first property called `n`, as CGAL's reader looks it up; null if there is none.
  const Ply_property* find(const std::string& n) const
  {
    for(const Ply_property& p : properties)
      if(p.name == n) return &p;
    return nullptr;
  }
};

/// What the header of a PLY file declares, as CGAL's reader understands it.
struct Ply_header
{
  bool is_binary = false, is_big_endian = false;
  std::vector<Ply_element> elements;
  std::size_t body = 0; // where the data start
};

inline Key_frame_file_error malformed_ply(const std::string& name, const std::string& what)
{
  return file_error(name, "malformed PLY header: " + what);
}

/// The format line, the second one: the reader takes it as such, whatever it says, and ignores later ones.
inline void read_ply_format(const std::string& line, const std::string& name, Ply_header& h)
{
  std::string word, kind, version;
  std::istringstream words(line);
  if(!(words >> word >> kind >> version) || word != "format")
    throw malformed_ply(name, "the second line is not 'format ascii|binary_little_endian|binary_big_endian <version>'");
  if(kind == "binary_little_endian") h.is_binary = true;
  else if(kind == "binary_big_endian") h.is_binary = h.is_big_endian = true;
  else if(kind != "ascii") throw malformed_ply(name, "unknown format '" + kind + "'");
}

inline Ply_element read_ply_element(std::istringstream& words, const std::string& name)
{
  Ply_element e;
  std::string count;
  if(!(words >> e.name >> count)) throw malformed_ply(name, "an element line without a name and a count");
  // Only digits: the reader takes the digits a count starts with (1 for "1e3", 0 for "0.5").
  if(count.find_first_not_of("0123456789") != std::string::npos)
    throw malformed_ply(name, "the element '" + e.name + "' has the count " + count + ", not a non-negative integer");
  e.count = std::strtod(count.c_str(), nullptr);
  return e;
}

inline Ply_property read_ply_property(std::istringstream& words, const std::string& line, const Ply_element& element,
                                      const std::string& name)
{
  Ply_property p;
  words >> p.type;
  if(p.type == "list") words >> p.count_type >> p.type;
  if(!(words >> p.name)) throw malformed_ply(name, "a property line without a type and a name ('" + line + "')");
  const std::string what = "the property '" + p.name + "' of the element '" + element.name + "'";
  if(p.is_list() && !ply_is_integer(p.count_type))
    throw malformed_ply(name, what + " is a list with the count type '" + p.count_type + "'; it must be an integer type");
  if(ply_type_size(p.type) == 0) throw malformed_ply(name, what + " has the unknown type '" + p.type + "'");
  return p;
}

/// The header up to end_header: the format, the elements and their properties.
inline Ply_header read_ply_header(const std::string& data, const std::string& name)
{
  Ply_header h;
  std::istringstream header(data);
  std::string line, word;
  if(!std::getline(header, line) || !(std::istringstream(line) >> word) || word != "ply")
    throw malformed_ply(name, "it does not start with 'ply'");
  read_ply_format(std::getline(header, line) ? line : std::string(), name, h);
  bool has_end = false;
  while(std::getline(header, line)) {
    std::istringstream words(line);
    word.clear();
    words >> word;
    if(word == "end_header") {
      has_end = true;
      break;
    }
    if(word == "format") throw malformed_ply(name, "a second format line");
    if(word == "element") h.elements.push_back(read_ply_element(words, name));
    else if(word == "property") {
      if(h.elements.empty()) throw malformed_ply(name, "a property before any element");
      h.elements.back().properties.push_back(read_ply_property(words, line, h.elements.back(), name));
    }
  }
  if(!has_end) throw malformed_ply(name, "no end_header line");
  const std::streamoff body = header.tellg();
  h.body = body < 0 ? data.size() : std::size_t(body);
  return h;
}

inline void check_ply_vertex_element(const Ply_element& e, const std::string& name)
{
  for(const std::string c : {"x", "y", "z"}) {
    const auto n = std::count_if(e.properties.begin(), e.properties.end(), [&](const Ply_property& p) { return p.name == c; });
    if(n != 1)
      throw malformed_ply(name, "the " + e.name + " element must have the properties x, y and z once each (it has " +
                                  std::to_string(n) + " called " + c + ")");
    const Ply_property& p = *e.find(c);
    if(p.is_list() || !ply_is_floating(p.type))
      throw malformed_ply(name, "vertex coordinate " + c + " must be float or double, not " + (p.is_list() ? "a list" : p.type));
  }
}

inline void check_ply_face_element(const Ply_element& e, const std::string& name)
{
  auto is_index_list = [&](const char* n) {
    const Ply_property* p = e.find(n);
    return p && p->is_list() && (p->type == "int" || p->type == "int32" || p->type == "uint" || p->type == "uint32");
  };
  if(is_index_list("vertex_indices") || is_index_list("vertex_index")) return;
  const Ply_property* p = e.find("vertex_indices") ? e.find("vertex_indices") : e.find("vertex_index");
  if(!p) throw malformed_ply(name, "the " + e.name + " element has no 'vertex_indices' list");
  throw malformed_ply(name, "the face list '" + p->name + "' must be a list of int or uint, not " +
                              (p->is_list() ? "of " + p->type : "a " + p->type));
}

/// Once the reader finds colours of type uchar it reads all three as uchar.
inline void check_ply_colours(const Ply_element& e, const std::string& name)
{
  auto is_uchar = [&](const char* n) {
    const Ply_property* p = e.find(n);
    return p && !p->is_list() && (p->type == "uchar" || p->type == "uint8");
  };
  if(!((is_uchar("red") || is_uchar("r")) && (is_uchar("green") || is_uchar("g")) && (is_uchar("blue") || is_uchar("b"))))
    return;
  const bool is_long = is_uchar("red"); // then the reader reads red, green and blue, else r, g and b
  for(const char* c : {is_long ? "red" : "r", is_long ? "green" : "g", is_long ? "blue" : "b"})
    if(e.find(c) && !is_uchar(c))
      throw malformed_ply(name, std::string("the colour '") + c + "' of the " + e.name + " element must be uchar like the others");
}

inline void check_ply_halfedge_element(const Ply_element& e, const std::string& name)
{
  for(const Ply_property& p : e.properties)
    if((p.name == "source" || p.name == "target") && (p.is_list() || (p.type != "uint" && p.type != "uint32")))
      throw malformed_ply(name, "the property '" + p.name + "' of the halfedge element must be uint, not " +
                                  (p.is_list() ? "a list" : p.type));
}

/// The reader reads every element called vertex or vertices as points, face or faces as
/// polygons, halfedge as halfedges (CGAL/IO/PLY.h), each with the property types it expects.
inline void check_ply_property_types(const Ply_header& h, const std::string& name)
{
  bool has_vertices = false, has_faces = false;
  for(const Ply_element& e : h.elements) {
    const bool is_vertex = e.name == "vertex" || e.name == "vertices";
    const bool is_face = e.name == "face" || e.name == "faces";
    if(is_vertex) check_ply_vertex_element(e, name);
    if(is_face) check_ply_face_element(e, name);
    if(is_vertex || is_face) check_ply_colours(e, name);
    if(e.name == "halfedge") check_ply_halfedge_element(e, name);
    has_vertices = has_vertices || is_vertex;
    has_faces = has_faces || is_face;
  }
  if(!has_vertices) throw malformed_ply(name, "no vertex element");
  if(!has_faces) throw malformed_ply(name, "no face element with a 'vertex_indices' list");
}

/// What the header declares, for messages: "1000000000000 vertex and 1 face".
inline std::string ply_declared_elements(const Ply_header& h)
{
  std::ostringstream declared;
  declared.precision(15);
  for(const Ply_element& e : h.elements) declared << (declared.tellp() > 0 ? " and " : "") << e.count << " " << e.name;
  return declared.str();
}

/// Every element or list entry needs at least one byte: declared counts beyond the file's size are refused.
inline void check_ply_declared_size(const Ply_header& h, const std::string& data, const std::string& name)
{
  double needed = 0.;
  for(const Ply_element& e : h.elements) needed += e.count * double((std::max)(e.properties.size(), std::size_t(1)));
  if(needed > double(data.size())) {
    std::ostringstream out;
    out.precision(15);
    out << "the header declares " << ply_declared_elements(h) << " elements, at least " << needed
        << " bytes, but the file has only " << data.size() << " bytes (truncated or forged header)";
    throw file_error(name, out.str());
  }
}

/// The data of a PLY file, as the reader goes through it: packed values (binary) or
/// whitespace-separated words (ASCII), every one checked. The reader must not fail on any:
/// after a failure in one face element it goes on with the next (CGAL/IO/PLY.h ignores what
/// read_PLY_faces returns), reading the count of a list from uninitialised memory and resizing
/// the list to it.
class Ply_data_check
{
public:
  Ply_data_check(const Ply_header& h, const std::string& data, const std::string& name)
    : m_header(h), m_data(data), m_name(name), m_at(h.body)
  {}

  /// Goes through the declared elements; returns where they end.
  std::size_t operator()()
  {
    for(const Ply_element& e : m_header.elements) {
      if(e.properties.empty()) continue;
      const std::size_t items = std::size_t(e.count); // at most the file size, checked before
      for(std::size_t i = 0; i < items; ++i)
        for(const Ply_property& p : e.properties) check_value(e, i, items, p);
    }
    return m_at;
  }

private:
  struct Place
  {
    const Ply_element& e;
    std::size_t i, items;
    const Ply_property& p;
  };

  Key_frame_file_error unreadable(const Place& w, const std::string& what) const
  {
    std::ostringstream out;
    out << "not a readable ply mesh: " << w.e.name << " " << w.i << " of " << w.items << ", property '" << w.p.name
        << "': " << what;
    return file_error(m_name, out.str());
  }

  Key_frame_file_error cut(const Place& w) const { return unreadable(w, "the file ends there (truncated)"); }

  bool next_word()
  {
    while(m_at < m_data.size() && std::isspace(static_cast<unsigned char>(m_data[m_at]))) ++m_at;
    if(m_at == m_data.size()) return false;
    const std::size_t begin = m_at;
    while(m_at < m_data.size() && !std::isspace(static_cast<unsigned char>(m_data[m_at]))) ++m_at;
    m_token.assign(m_data, begin, m_at - begin);
    return true;
  }

  bool read_word(const Place& w, const std::string& type)
  {
    if(!next_word()) return false;
    if(!ply_is_value(m_token, type)) throw unreadable(w, "'" + m_token + "' is not a value of type " + type);
    return true;
  }

  void check_value(const Ply_element& e, std::size_t i, std::size_t items, const Ply_property& p)
  {
    const Place w{e, i, items, p};
    if(p.is_list()) {
      if(m_header.is_binary) check_binary_list(w);
      else check_ascii_list(w);
      return;
    }
    const std::size_t value_size = ply_type_size(p.type);
    if(m_header.is_binary ? m_data.size() - m_at < value_size : !read_word(w, p.type)) throw cut(w);
    if(m_header.is_binary) m_at += value_size;
  }

  void check_binary_list(const Place& w)
  {
    const std::size_t count_size = ply_type_size(w.p.count_type), value_size = ply_type_size(w.p.type);
    if(m_data.size() - m_at < count_size) throw cut(w);
    std::uint64_t bits = 0;
    for(std::size_t b = 0; b < count_size; ++b)
      bits = bits << 8 | static_cast<unsigned char>(m_data[m_at + (m_header.is_big_endian ? b : count_size - 1 - b)]);
    m_at += count_size;
    const bool is_negative = ply_is_signed(w.p.count_type) && (bits >> (8 * count_size - 1)) != 0;
    const std::int64_t count = is_negative ? -std::int64_t((std::uint64_t(1) << (8 * count_size)) - bits) : std::int64_t(bits);
    if(count < 0) throw unreadable(w, "the list has the count " + std::to_string(count) + " (a forged or damaged file)");
    if(std::uint64_t(count) * value_size > m_data.size() - m_at) {
      std::ostringstream out;
      out << "the list declares " << count << " entries, " << std::uint64_t(count) * value_size << " bytes, but only "
          << m_data.size() - m_at << " bytes remain (truncated file or forged count)";
      throw unreadable(w, out.str());
    }
    m_at += std::size_t(count) * value_size;
  }

  void check_ascii_list(const Place& w)
  {
    if(!next_word()) throw cut(w);
    if(m_token.find_first_not_of("0123456789") != std::string::npos || !ply_is_value(m_token, w.p.count_type))
      throw unreadable(w, "the list has the count '" + m_token + "', not an integer from 0 to the most its type " +
                            w.p.count_type + " holds");
    const std::int64_t count = std::stoll(m_token);
    for(std::int64_t k = 0; k < count; ++k)
      if(!read_word(w, w.p.type))
        throw unreadable(w, "the list declares " + std::to_string(count) + " entries but the file ends after " +
                              std::to_string(k) + " of them (truncated file or forged count)");
  }

  const Ply_header& m_header;
  const std::string& m_data;
  const std::string& m_name;
  std::size_t m_at;
  std::string m_token;
};

/// More data than declared: an understated count, which would drop faces without a word.
inline void check_ply_nothing_after(const Ply_header& h, const std::string& data, std::size_t end, const std::string& name)
{
  const std::size_t rest = data.find_first_not_of(" \t\r\n\f\v", end);
  if(rest == std::string::npos) return;
  std::ostringstream out;
  out << "the file goes on for " << data.size() - rest << " bytes after the " << ply_declared_elements(h)
      << " elements its header declares (a wrong element count?)";
  throw file_error(name, out.str());
}

/// Checks a PLY file for what CGAL's PLY reader (5.5) assumes without checking, so that a bad
/// file is refused with a message instead of crashing, exhausting memory or being misread:
///  - the header: only the types the reader knows (it silently skips a property of another type,
///    then reads its bytes as the next property), integer list counts, coordinates x, y and z once
///    each and float or double, face lists of int or uint indices (it reads no others), halfedge
///    source and target of type uint, all colours uchar once one is (it dereferences a null
///    pointer on any other type of these);
///  - the declared counts against the size of the file (it reserves or loops over them);
///  - every list count in the data, within its type and the bytes that remain: the reader resizes
///    a list to its count before reading it, so a count of -1 throws std::length_error and one of
///    4000000000 asks for 16 GB;
///  - every other value: present, and in ASCII a whole value of its type (see `ply_is_value()`).
inline void check_ply(const std::string& data, const std::string& name)
{
  const Ply_header h = read_ply_header(data, name);
  check_ply_property_types(h, name);
  check_ply_declared_size(h, data, name);
  const std::size_t end = Ply_data_check(h, data, name)();
  check_ply_nothing_after(h, data, end, name);
}

/// Checks the soup read from `name` and builds `tm` from it; `tm` changes only on success.
template <typename TriangleMesh, typename Point_3>
void build_key_frame(const std::string& name, const std::vector<Point_3>& points,
                     const std::vector<std::vector<std::size_t>>& polygons, TriangleMesh& tm)
{
  if(polygons.empty()) throw file_error(name, "the file has no faces");
  for(std::size_t v = 0; v < points.size(); ++v) {
    const auto& p = points[v];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z()))) {
      std::ostringstream out;
      out << "vertex " << v << " has a non-finite coordinate";
      throw file_error(name, out.str());
    }
  }
  check_triangle_soup(name, points.size(), polygons);
  TriangleMesh result;
  // Every point becomes a vertex, in file order, also a point in no face (an isolated vertex,
  // which the interpolation carries through as the blend of its key-frame positions): vertex i
  // of the mesh is vertex i of the file, so the key-frames, the outputs and the user's other
  // data about the vertices keep one numbering.
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, result);
  if(std::size_t(num_vertices(result)) != points.size())
    throw file_error(name, "internal error: the mesh built has " + std::to_string(num_vertices(result)) +
                             " vertices, the file " + std::to_string(points.size()));
  tm = std::move(result);
}

template <typename TriangleMesh>
using Point_of = typename boost::property_traits<
  typename boost::property_map<TriangleMesh, CGAL::vertex_point_t>::type>::value_type;

} // namespace file_internal

/// Reads a key-frame mesh in the format `format` (`"off"`, `"obj"`, `"ply"` or `"stl"`) from the
/// stream `in` into `tm`, with the checks of `read_key_frame(const std::string&, TriangleMesh&)`;
/// `name` names the stream in messages. Binary PLY and STL need a stream opened in binary mode.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \throws Key_frame_file_error whose message starts with `name`
template <typename TriangleMesh>
void read_key_frame(std::istream& in, const std::string& format, TriangleMesh& tm,
                    const std::string& name = "input stream")
{
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(data.empty()) throw file_internal::file_error(name, "the file is empty");
  if(format == "ply") file_internal::check_ply(data, name); // before CGAL's reader, which trusts the file
  std::istringstream soup_in(data, std::ios::binary);
  std::vector<file_internal::Point_of<TriangleMesh>> points;
  std::vector<std::vector<std::size_t>> polygons;
  const auto np = CGAL::parameters::verbose(false);
  bool is_read = false;
  if(format == "off") {
    file_internal::read_off_soup(data, name, points, polygons); // throws with the line on bad input
    is_read = true;
  }
  else if(format == "obj") {
    file_internal::read_obj_soup(data, name, points, polygons);
    is_read = true;
  }
  else if(format == "ply") {
    // CGAL's PLY reader looks the coordinates up by the point type's number type: a mesh with
    // float coordinates (Simple_cartesian<float>) met a file of doubles with a null property
    // (an assertion, or a crash under NDEBUG). Doubles hold every PLY coordinate type.
    std::vector<CGAL::Simple_cartesian<double>::Point_3> ply_points;
    is_read = CGAL::IO::read_PLY(soup_in, ply_points, polygons, np);
    points.reserve(ply_points.size());
    for(const auto& p : ply_points) points.emplace_back(p.x(), p.y(), p.z());
  }
  else if(format == "stl") {
    file_internal::read_stl_soup(data, name, points, polygons);
    is_read = true;
  }
  else throw file_internal::file_error(name, "unknown mesh format '" + format + "' (off, obj, ply or stl)");
  if(!is_read)
    throw file_internal::file_error(name, "not a readable " + format + " mesh (a value is missing or malformed: a truncated "
                                     "file, or data that do not match the header)");
  file_internal::build_key_frame(name, points, polygons, tm);
}

/// Reads a key-frame mesh from `fname` (`.off`, `.obj`, `.ply`, `.stl`: the format from the
/// extension) into `tm`. Unlike `CGAL::IO::read_polygon_mesh()` it never repairs: a file that
/// does not parse, has no face, a non-finite coordinate, a face that is not a triangle, an
/// out-of-range index, an inconsistently oriented face pair, a non-manifold edge or vertex is
/// refused. Vertices in no face are kept: the vertices of `tm` are those of the file, in its
/// order. On an exception `tm` is left unchanged.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \throws Key_frame_file_error whose message starts with `fname` and names the problem
template <typename TriangleMesh>
void read_key_frame(const std::string& fname, TriangleMesh& tm)
{
  {
    std::ifstream probe(fname);
    if(!probe) throw file_internal::file_error(fname, "cannot open the file");
    if(probe.peek() == std::ifstream::traits_type::eof()) throw file_internal::file_error(fname, "the file is empty");
  }
  // Read whole, so that the declared counts can be checked against the real size first.
  std::ifstream file(fname, std::ios::binary);
  std::ostringstream content;
  content << file.rdbuf();
  const std::size_t dot = fname.find_last_of('.');
  std::string format = dot == std::string::npos ? std::string() : fname.substr(dot + 1);
  for(char& c : format) c = char(std::tolower(static_cast<unsigned char>(c)));
  std::istringstream in(content.str(), std::ios::binary);
  read_key_frame(in, format, tm, fname);
}

} // namespace isi_support

#endif // ISI_SUPPORT_READ_KEY_FRAME_H
