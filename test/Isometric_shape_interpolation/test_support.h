// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

#ifndef CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TEST_SUPPORT_H
#define CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TEST_SUPPORT_H

// Measurements shared by the test executables: positions of a mesh, distances between shapes
// (plain and up to a rigid motion), vertex LERP, temporary files, the messages of refusals.
// The procedural key-frames come from the programs' support library (support/isi_support/).
//
// The rigid alignment here is written independently of the library's placement code on
// purpose: a test oracle that shared the code under test could not catch its bugs.

#include <isi_support/generated_key_frames.h>
#include <isi_support/positions.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Isometric_shape_interpolation.h>
#include <CGAL/Isometric_shape_interpolation/measure_distortion.h>

#include <boost/property_map/property_map.hpp>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace ISI_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
using isi_support::Positions; // one column per vertex
typedef CGAL::Isometric_shape_interpolation<Mesh> Interpolation;
namespace ISI = CGAL::Isometric_interpolation;
typedef ISI::Options Options;
typedef ISI::Report Report;

using isi_support::PI;
using isi_support::Triangle_soup;

/// Positions of the vertices of `tm`, in `vertices(tm)` order.
template <typename TriangleMesh>
Positions positions(const TriangleMesh& tm)
{
  return isi_support::read_positions(tm);
}

/// Positions of the points of a soup.
inline Positions positions(const Triangle_soup& s)
{
  Positions P(3, Eigen::Index(s.points.size()));
  for(std::size_t i = 0; i < s.points.size(); ++i)
    P.col(Eigen::Index(i)) = Eigen::Vector3d(s.points[i][0], s.points[i][1], s.points[i][2]);
  return P;
}

/// A rotation drawn uniformly (a normalised Gaussian quaternion).
inline Eigen::Matrix3d random_rotation(std::mt19937& rng)
{
  std::normal_distribution<double> normal;
  Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
  return q.normalized().toRotationMatrix();
}

/// P moved rigidly: x -> R x + t.
inline Positions moved(const Positions& P, const Eigen::Matrix3d& R, const Eigen::Vector3d& t)
{
  return (R * P).colwise() + t;
}

/// A copy of `tm` whose vertex i (in `vertices(tm)` order) is moved to column i of P.
template <typename TriangleMesh>
TriangleMesh with_positions(const TriangleMesh& tm, const Positions& P)
{
  TriangleMesh result(tm);
  isi_support::write_positions(P, result);
  return result;
}

inline double bbox_diagonal(const Positions& P) { return isi_support::bounding_box_diagonal(P); }

inline double max_distance(const Positions& A, const Positions& B)
{
  EXPECT_EQ(A.cols(), B.cols());
  return (A - B).colwise().norm().maxCoeff();
}

inline bool all_finite(const Positions& P) { return P.allFinite(); }

/// All vertex indices 0..n-1.
inline std::vector<std::size_t> all_indices(Eigen::Index n)
{
  std::vector<std::size_t> idx(static_cast<std::size_t>(n));
  for(std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  return idx;
}

/// The rotation R and translation c minimizing sum |R (A_i - cA) + cB - B_i|^2 (Kabsch, no scale).
struct Rigid_motion
{
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d cA = Eigen::Vector3d::Zero(), cB = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return R * (p - cA) + cB; }
};

inline Rigid_motion best_rigid_motion(const Positions& A, const Positions& B, const std::vector<std::size_t>& idx)
{
  Rigid_motion m;
  m.cA = isi_support::centroid(A, idx);
  m.cB = isi_support::centroid(B, idx);
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for(std::size_t i : idx) H += (B.col(Eigen::Index(i)) - m.cB) * (A.col(Eigen::Index(i)) - m.cA).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  if((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.) D(2, 2) = -1.;
  m.R = svd.matrixU() * D * svd.matrixV().transpose();
  return m;
}

/// The largest vertex distance between B and A moved rigidly onto B (vertices `idx` only).
inline double rigid_distance(const Positions& A, const Positions& B, const std::vector<std::size_t>& idx)
{
  const Rigid_motion m = best_rigid_motion(A, B, idx);
  double d = 0.;
  for(std::size_t i : idx) d = (std::max)(d, (m(A.col(Eigen::Index(i))) - B.col(Eigen::Index(i))).norm());
  return d;
}

inline double rigid_distance(const Positions& A, const Positions& B)
{
  return rigid_distance(A, B, all_indices(A.cols()));
}

/// Vertex LERP of two key-frames, the baseline every test compares with.
inline Positions lerp(const Positions& A, const Positions& B, double t)
{
  Positions P;
  isi_support::vertex_lerp({A, B}, {1. - t, t}, P);
  return P;
}

/// The coordinates of every edge of a mesh in `edges(tm)` order, as the tests compare them. The
/// package gives them through edge property maps; the functions below convert.
struct Coordinates
{
  std::vector<double> lengths, dihedral_angles, in_plane_angles;
  std::vector<bool> is_border;
  std::size_t number_of_edges() const { return lengths.size(); }
};

/// An edge property map of the package's type, backed by a map the caller keeps.
template <typename TriangleMesh>
using Edge_coordinate_storage = std::map<typename boost::graph_traits<TriangleMesh>::edge_descriptor, ISI::Edge_coordinates>;

template <typename TriangleMesh>
boost::associative_property_map<Edge_coordinate_storage<TriangleMesh>> edge_map(Edge_coordinate_storage<TriangleMesh>& storage)
{
  return boost::associative_property_map<Edge_coordinate_storage<TriangleMesh>>(storage);
}

/// The arrays of the coordinates in `storage`, in `edges(tm)` order.
template <typename TriangleMesh>
Coordinates to_arrays(const TriangleMesh& tm, const Edge_coordinate_storage<TriangleMesh>& storage)
{
  Coordinates x;
  for(auto e : edges(tm)) {
    const ISI::Edge_coordinates& c = storage.at(e);
    x.lengths.push_back(c.length);
    x.dihedral_angles.push_back(c.dihedral_angle);
    x.in_plane_angles.push_back(c.in_plane_angle);
    x.is_border.push_back(is_border(e, tm));
  }
  return x;
}

/// The map of the arrays x, given in `edges(tm)` order.
template <typename TriangleMesh>
Edge_coordinate_storage<TriangleMesh> to_storage(const TriangleMesh& tm, const Coordinates& x)
{
  Edge_coordinate_storage<TriangleMesh> storage;
  std::size_t k = 0;
  for(auto e : edges(tm)) {
    ISI::Edge_coordinates& c = storage[e];
    c.length = x.lengths.at(k);
    c.dihedral_angle = x.dihedral_angles.at(k);
    c.in_plane_angle = x.in_plane_angles.at(k);
    ++k;
  }
  return storage;
}

template <typename TriangleMesh>
Coordinates coordinates_of(const TriangleMesh& tm)
{
  Edge_coordinate_storage<TriangleMesh> storage;
  ISI::compute_isometry_invariant_coordinates(tm, edge_map<TriangleMesh>(storage));
  return to_arrays(tm, storage);
}

/// Key-frame i's coordinates; `reference` is the mesh the interpolation was built on.
template <typename Interpolation_type, typename TriangleMesh>
Coordinates key_frame_coordinates(const Interpolation_type& interpolation, const TriangleMesh& reference, std::size_t i)
{
  Edge_coordinate_storage<TriangleMesh> storage;
  interpolation.key_frame_coordinates(i, edge_map<TriangleMesh>(storage));
  return to_arrays(reference, storage);
}

template <typename Interpolation_type, typename TriangleMesh>
Coordinates blended_coordinates(const Interpolation_type& interpolation, const TriangleMesh& reference,
                                const std::vector<double>& weights)
{
  Edge_coordinate_storage<TriangleMesh> storage;
  interpolation.blended_coordinates(weights, edge_map<TriangleMesh>(storage));
  return to_arrays(reference, storage);
}

/// The shape of coordinates x through `interpolation.reconstruct()`, into `output_vpm`.
template <typename Interpolation_type, typename TriangleMesh, typename OutputVertexPointMap>
Report reconstruct(Interpolation_type& interpolation, const TriangleMesh& reference, const Coordinates& x,
                   OutputVertexPointMap output_vpm)
{
  Edge_coordinate_storage<TriangleMesh> storage = to_storage(reference, x);
  return interpolation.reconstruct(edge_map<TriangleMesh>(storage), output_vpm);
}

/// The distortion of `shape` against the coordinates x (in `edges(shape)` order).
template <typename TriangleMesh>
ISI::Distortion distortion(const TriangleMesh& shape, const Coordinates& x)
{
  Edge_coordinate_storage<TriangleMesh> storage = to_storage(shape, x);
  return ISI::measure_distortion(shape, edge_map<TriangleMesh>(storage));
}

/// The largest relative difference of the edge lengths of two coordinate sets.
inline double max_relative_length_difference(const Coordinates& x, const Coordinates& y)
{
  EXPECT_EQ(x.number_of_edges(), y.number_of_edges());
  double d = 0.;
  for(std::size_t k = 0; k < x.number_of_edges(); ++k)
    d = (std::max)(d, std::abs(x.lengths[k] - y.lengths[k]) / y.lengths[k]);
  return d;
}

/// |a - b| for angles, modulo 2 pi.
inline double angle_distance(double a, double b)
{
  const double d = std::remainder(a - b, 2. * PI);
  return std::abs(d);
}

/// The soup of two soups side by side (two connected components).
inline Triangle_soup concatenated(const Triangle_soup& a, const Triangle_soup& b)
{
  Triangle_soup s = a;
  const std::size_t offset = a.points.size();
  s.points.insert(s.points.end(), b.points.begin(), b.points.end());
  for(auto t : b.triangles) s.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return s;
}

/// Translates every point of a soup.
inline Triangle_soup translated(Triangle_soup s, double dx, double dy, double dz)
{
  for(auto& p : s.points) { p[0] += dx; p[1] += dy; p[2] += dz; }
  return s;
}

/// Prints a measured figure so that it shows in the ctest log, and records it in the XML output.
inline void report_figure(const std::string& name, double value)
{
  std::ostringstream out;
  out.precision(4);
  out << value;
  std::cout << "[ ISI figure ] " << name << " = " << out.str() << std::endl;
  ::testing::Test::RecordProperty(name, out.str());
}

/// A fresh temporary directory, removed with its content at the end of the scope.
class Temporary_directory
{
public:
  Temporary_directory()
  {
    std::string pattern = (std::filesystem::temp_directory_path() / "isi_test_XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if(mkdtemp(buffer.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory");
    m_path = buffer.data();
  }
  ~Temporary_directory()
  {
    std::error_code ec;
    std::filesystem::remove_all(m_path, ec);
  }
  Temporary_directory(const Temporary_directory&) = delete;
  Temporary_directory& operator=(const Temporary_directory&) = delete;

  std::string file(const std::string& name) const { return (m_path / name).string(); }
  const std::filesystem::path& path() const { return m_path; }

private:
  std::filesystem::path m_path;
};

inline void write_text(const std::string& fname, const std::string& text)
{
  std::ofstream out(fname);
  out << text;
  ASSERT_TRUE(out.good()) << "cannot write " << fname;
}

/// The small rolled strip of the bad-input tests (28 vertices, 36 faces), as a soup and a mesh.
inline Triangle_soup strip() { return isi_support::rolled_strip(6, 3, 3., 1., 0.5); }
inline Mesh strip_mesh() { return isi_support::to_mesh<Mesh>(strip()); }

/// The message of the exception of type `Error` that `f` throws, also printed so that the log
/// shows what a user would read; fails the test if `f` throws nothing or another type.
template <typename Error, typename F>
std::string message_of(F f)
{
  try {
    f();
  } catch(const Error& e) {
    std::cout << "[ message ] " << e.what() << std::endl;
    return e.what();
  } catch(const std::exception& e) {
    ADD_FAILURE() << "threw another exception: " << e.what();
    return std::string();
  }
  ADD_FAILURE() << "threw nothing";
  return std::string();
}

} // namespace ISI_test

#endif // CGAL_ISOMETRIC_SHAPE_INTERPOLATION_TEST_SUPPORT_H
