// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_SVG_PREVIEW_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_SVG_PREVIEW_H

// A small, dependency-free SVG picture of several shapes with one connectivity, in a grid of
// labelled panels (a red line under a shape that self-intersects; the faces of a painted
// blend coloured by its weights): orthographic projection
// along one view direction for all panels, chosen from key-frame 0's principal axes, flat
// shading with a Lambert light, faces drawn back to front (painter's algorithm). Back faces
// are culled on closed meshes and drawn darker on open ones (their inside is visible).

#include <isi_support/positions.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ISI_tool {

struct Preview_panel
{
  enum Style { KEY_FRAME, METHOD, LERP };
  isi_support::Positions points; // one column per vertex
  std::string label;    // first line under the shape, e.g. "t = 0.50"
  std::string sublabel; // second line, e.g. "edge rms 0.9 %"
  std::string warning;  // third line in red, e.g. "self-intersects: 12 face pairs"; "" for none
  Style style = METHOD;
  std::vector<std::array<double, 3>> face_colours; // per triangle, instead of the style's colour; empty: none
};

struct Preview
{
  std::string title;
  std::vector<std::array<std::size_t, 3>> triangles;      // shared by all panels
  std::vector<std::string> row_titles;                    // one per row
  std::vector<std::vector<std::optional<Preview_panel>>> rows; // the grid; empty cells allowed
  /// The shapes that choose the view (the key-frames, key-frame 0 first, so that every preview
  /// of the same key-frames has the same view): the first gives the axes, all of them settle
  /// the axes the first leaves undecided. Empty: the panels.
  std::vector<isi_support::Positions> view_shapes;
  double panel_size = 170.;
};

namespace svg_preview_internal {

typedef Eigen::Vector3d Vector3;

inline Vector3 to_vector(const std::array<double, 3>& p) { return Vector3(p[0], p[1], p[2]); }

/// The scatter of the points about their centroid (a covariance matrix without the division).
inline Eigen::Matrix3d scatter(const isi_support::Positions& points)
{
  const isi_support::Positions d = points.colwise() - isi_support::centroid(points);
  return d * d.transpose();
}

/// `v` or `-v`: the one whose first clearly non-zero coordinate in the order `axes` is positive.
inline Vector3 signed_towards(const Vector3& v, const std::array<int, 3>& axes)
{
  for(int a : axes)
    if(std::abs(v[a]) > 1e-3) return v[a] < 0. ? Vector3(-v) : v;
  return v;
}

/// The view: screen right, screen up and the direction towards the viewer, fixed for every
/// panel. From the principal axes of the first view shape (key-frame 0): the viewer looks
/// along the axis of least extent, so that limbs and bends spread in the picture. Of the two
/// other axes the one nearer to +y is up, +y being the usual up axis of mesh files, when +y is
/// in the picture (more than 60 degrees from the view direction); otherwise the second largest
/// axis is up. Up points towards +y (+z, then +x, where it is perpendicular to +y), right
/// towards +x (+z, then +y), unless that puts the viewer behind an open surface. Two axes of nearly equal extent (a straight tube's cross-section)
/// are settled by the scatter of all view shapes in their plane: the least extent of the whole
/// motion is the view direction. Then the view is turned a little to show depth.
inline std::array<Vector3, 3> view_basis(const Preview& preview)
{
  std::vector<const isi_support::Positions*> shapes;
  for(const auto& shape : preview.view_shapes)
    if(shape.cols() > 0) shapes.push_back(&shape);
  if(shapes.empty())
    for(const auto& row : preview.rows)
      for(const auto& panel : row)
        if(panel && panel->points.cols() > 0) shapes.push_back(&panel->points);
  if(shapes.empty()) return {Vector3::UnitX(), Vector3::UnitY(), Vector3::UnitZ()};
  Eigen::Matrix3d all = Eigen::Matrix3d::Zero();
  for(const auto* shape : shapes) all += scatter(*shape);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> first(scatter(*shapes.front()));
  Eigen::Matrix3d axes = first.eigenvectors(); // columns by increasing extent
  const Vector3 extents = first.eigenvalues();
  for(int i = 0; i < 2; ++i) {
    if(extents[i + 1] - extents[i] > 0.1 * extents[i + 1]) continue;
    Eigen::Matrix<double, 3, 2> plane;
    plane << axes.col(i), axes.col(i + 1);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> settled(plane.transpose() * all * plane);
    const Eigen::Matrix<double, 3, 2> turned = plane * settled.eigenvectors();
    axes.col(i) = turned.col(0);
    axes.col(i + 1) = turned.col(1);
  }
  const Vector3 view = axes.col(0);
  Vector3 up = axes.col(1), right = axes.col(2);
  if(std::abs(view.y()) < 0.5 && std::abs(right.y()) > std::abs(up.y())) std::swap(up, right);
  up = signed_towards(up, {1, 2, 0});
  right = signed_towards(right, {0, 2, 1});
  // An open surface (a face scan, a leaf) is seen from the side its faces look to, where its
  // normals, summed with their areas, point clearly (on closed surfaces they cancel).
  Vector3 area_vector = Vector3::Zero();
  double area = 0.;
  for(const auto& t : preview.triangles) {
    const auto& p = *shapes.front();
    if((std::max)({t[0], t[1], t[2]}) >= std::size_t(p.cols())) continue;
    const Vector3 n = (p.col(Eigen::Index(t[1])) - p.col(Eigen::Index(t[0])))
                        .cross(p.col(Eigen::Index(t[2])) - p.col(Eigen::Index(t[0])));
    area_vector += n;
    area += n.norm();
  }
  if(area_vector.dot(right.cross(up)) < -0.1 * area) right = -right;
  const Vector3 towards_viewer = right.cross(up);
  // A three-quarter view: the viewer moves 20 degrees to the right about the up axis, then 15
  // degrees up about the right axis, looking down on the shape (a positive angle about the
  // right axis would move the viewer below it).
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(-0.26, right) * Eigen::AngleAxisd(0.35, up)).toRotationMatrix();
  return {turn * right, turn * up, turn * towards_viewer};
}

inline std::string color(const Vector3& rgb)
{
  char buffer[8];
  std::snprintf(buffer, sizeof(buffer), "#%02x%02x%02x", int(std::lround(std::clamp(rgb[0], 0., 1.) * 255)),
                int(std::lround(std::clamp(rgb[1], 0., 1.) * 255)), int(std::lround(std::clamp(rgb[2], 0., 1.) * 255)));
  return buffer;
}

inline Vector3 base_color(Preview_panel::Style style)
{
  switch(style) {
  case Preview_panel::KEY_FRAME: return Vector3(0.62, 0.66, 0.72);
  case Preview_panel::METHOD: return Vector3(0.30, 0.52, 0.82);
  default: return Vector3(0.88, 0.45, 0.30);
  }
}

inline std::string escape(const std::string& s)
{
  std::string out;
  for(char c : s) {
    if(c == '<') out += "&lt;";
    else if(c == '>') out += "&gt;";
    else if(c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

/// Whether every edge has two faces (then back faces are hidden and can be culled).
inline bool is_closed(const std::vector<std::array<std::size_t, 3>>& triangles)
{
  std::vector<std::pair<std::size_t, std::size_t>> half;
  for(const auto& t : triangles)
    for(int c = 0; c < 3; ++c) half.push_back({t[c], t[(c + 1) % 3]});
  std::sort(half.begin(), half.end());
  for(const auto& h : half)
    if(!std::binary_search(half.begin(), half.end(), std::make_pair(h.second, h.first))) return false;
  return !triangles.empty();
}

/// The colour of key-frame i in the pictures of painted weights: blue (the method's colour),
/// red, green, gold, then again.
inline Vector3 key_frame_colour(std::size_t i)
{
  static const Vector3 palette[4] = {Vector3(0.30, 0.52, 0.82), Vector3(0.85, 0.25, 0.30), Vector3(0.30, 0.68, 0.38),
                                     Vector3(0.93, 0.68, 0.18)};
  return palette[i % 4];
}

} // namespace svg_preview_internal

/// The colours of the faces of a shape painted by `weights` (one row of K per vertex), from the
/// mean row of each face's vertices: for two key-frames the mix of the colours of key-frames 0
/// and 1 by the weight of key-frame 1 (clamped to [0, 1] where it extrapolates); for more, the
/// colour of the key-frame of largest weight.
inline std::vector<std::array<double, 3>> weight_colours(const std::vector<std::array<std::size_t, 3>>& triangles,
                                                         const std::vector<std::vector<double>>& weights)
{
  namespace in = svg_preview_internal;
  std::vector<std::array<double, 3>> colours;
  for(const auto& t : triangles) {
    const std::size_t K = weights[t[0]].size();
    std::vector<double> mean(K, 0.);
    for(std::size_t v : t)
      for(std::size_t i = 0; i < K; ++i) mean[i] += weights[v][i] / 3.;
    in::Vector3 c;
    if(K == 2) {
      const double s = std::clamp(mean[1], 0., 1.);
      c = (1. - s) * in::key_frame_colour(0) + s * in::key_frame_colour(1);
    } else {
      c = in::key_frame_colour(std::size_t(std::max_element(mean.begin(), mean.end()) - mean.begin()));
    }
    colours.push_back({c[0], c[1], c[2]});
  }
  return colours;
}

/// The legend of `weight_colours()` for K key-frames, in words.
inline std::string weight_colour_legend(std::size_t K)
{
  if(K == 2) return "the weight of key-frame 1 (blue 0, red 1)";
  static const char* const names[4] = {"blue", "red", "green", "gold"};
  std::string legend = "the key-frame of largest weight (";
  for(std::size_t i = 0; i < K; ++i) legend += (i ? ", " : "") + std::string(names[i % 4]) + " " + std::to_string(i);
  return legend + ")";
}

/// The SVG text of the preview.
inline std::string render_svg(const Preview& preview)
{
  namespace in = svg_preview_internal;
  typedef in::Vector3 Vector3;
  const std::array<Vector3, 3> view = in::view_basis(preview);
  // The light comes from the upper left, behind the viewer (in view coordinates).
  const Vector3 light = Vector3(-0.45, 0.6, 0.85).normalized();
  const bool is_closed = in::is_closed(preview.triangles);

  // One scale for every panel, so that sizes compare: the largest projected extent fits.
  double extent = 0.;
  for(const auto& row : preview.rows)
    for(const auto& panel : row) {
      if(!panel || panel->points.cols() == 0) continue;
      Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
      for(Eigen::Index i = 0; i < panel->points.cols(); ++i) {
        const Vector3 p = panel->points.col(i);
        const Eigen::Vector2d q(p.dot(view[0]), p.dot(view[1]));
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      extent = (std::max)({extent, hi[0] - lo[0], hi[1] - lo[1]});
    }
  bool has_warnings = false;
  for(const auto& row : preview.rows)
    for(const auto& panel : row) has_warnings = has_warnings || (panel && !panel->warning.empty());
  const double size = preview.panel_size, margin_left = 70., margin_top = 44., label_height = has_warnings ? 48. : 34.;
  const double scale = extent > 0. ? 0.86 * size / extent : 1.;
  std::size_t columns = 0;
  for(const auto& row : preview.rows) columns = (std::max)(columns, row.size());
  const double width = margin_left + double(columns) * size + 10.;
  const double height = margin_top + double(preview.rows.size()) * (size + label_height) + 6.;

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" viewBox=\"0 0 " << width << " " << height << "\" font-family=\"Helvetica, Arial, sans-serif\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n"
      << "<text x=\"" << margin_left << "\" y=\"26\" font-size=\"16\" fill=\"#222\">" << in::escape(preview.title) << "</text>\n";
  char buffer[96];
  for(std::size_t r = 0; r < preview.rows.size(); ++r) {
    const double top = margin_top + double(r) * (size + label_height);
    if(r < preview.row_titles.size())
      svg << "<text transform=\"translate(" << 0.45 * margin_left << "," << top + 0.5 * size
          << ") rotate(-90)\" text-anchor=\"middle\" font-size=\"14\" fill=\"#333\">" << in::escape(preview.row_titles[r]) << "</text>\n";
    for(std::size_t c = 0; c < preview.rows[r].size(); ++c) {
      const auto& panel = preview.rows[r][c];
      if(!panel || panel->points.cols() == 0) continue;
      const double left = margin_left + double(c) * size;
      // Project, centre the panel on its bounding box.
      std::vector<Vector3> q(std::size_t(panel->points.cols()));
      Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
      for(std::size_t i = 0; i < q.size(); ++i) {
        const Vector3 p = panel->points.col(Eigen::Index(i));
        q[i] = Vector3(p.dot(view[0]), p.dot(view[1]), p.dot(view[2]));
        lo = lo.cwiseMin(q[i].head<2>());
        hi = hi.cwiseMax(q[i].head<2>());
      }
      const Eigen::Vector2d centre = 0.5 * (lo + hi);
      // Faces far to near; culled back faces of closed meshes never enter the list.
      std::vector<std::pair<double, std::size_t>> order;
      std::vector<Vector3> normals(preview.triangles.size());
      for(std::size_t f = 0; f < preview.triangles.size(); ++f) {
        const auto& t = preview.triangles[f];
        const Vector3 n = (q[t[1]] - q[t[0]]).cross(q[t[2]] - q[t[0]]);
        if(!(n.norm() > 0.) || (is_closed && n[2] <= 0.)) continue;
        normals[f] = n.normalized();
        order.push_back({q[t[0]][2] + q[t[1]][2] + q[t[2]][2], f});
      }
      std::sort(order.begin(), order.end());
      const bool has_face_colours = panel->face_colours.size() == preview.triangles.size();
      svg << "<g transform=\"translate(" << left + 0.5 * size << "," << top + 0.5 * size << ")\" stroke-width=\"0.35\" stroke-linejoin=\"round\">\n";
      for(const auto& entry : order) {
        const auto& t = preview.triangles[entry.second];
        Vector3 n = normals[entry.second];
        const bool is_back = n[2] < 0.;
        if(is_back) n = -n;
        const double lambert = (std::max)(0., n.dot(light));
        const Vector3 base = has_face_colours ? in::to_vector(panel->face_colours[entry.second]) : in::base_color(panel->style);
        const Vector3 shade = base * ((is_back ? 0.55 : 1.) * (0.28 + 0.72 * lambert));
        const std::string fill = in::color(shade);
        svg << "<polygon points=\"";
        for(int k = 0; k < 3; ++k) {
          const Vector3& p = q[t[k]];
          std::snprintf(buffer, sizeof(buffer), "%s%.1f,%.1f", k ? " " : "", scale * (p[0] - centre[0]), -scale * (p[1] - centre[1]));
          svg << buffer;
        }
        svg << "\" fill=\"" << fill << "\" stroke=\"" << fill << "\"/>\n";
      }
      svg << "</g>\n";
      svg << "<text x=\"" << left + 0.5 * size << "\" y=\"" << top + size + 12. << "\" text-anchor=\"middle\" font-size=\"12\" fill=\"#222\">"
          << in::escape(panel->label) << "</text>\n";
      if(!panel->sublabel.empty())
        svg << "<text x=\"" << left + 0.5 * size << "\" y=\"" << top + size + 27. << "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555\">"
            << in::escape(panel->sublabel) << "</text>\n";
      if(!panel->warning.empty())
        svg << "<text x=\"" << left + 0.5 * size << "\" y=\"" << top + size + 41. << "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#c00000\">"
            << in::escape(panel->warning) << "</text>\n";
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

} // namespace ISI_tool

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TOOL_SVG_PREVIEW_H
