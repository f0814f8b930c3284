// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The key-frame files of the command-line tool: isi_support::read_key_frame
// (demo/Isometric_shape_interpolation/read_key_frame.h) on small files written here. Every
// refused file throws isi_support::Key_frame_file_error with a message that starts with the file
// name and names the problem, and leaves the mesh unchanged; what a good file holds is read
// whole, isolated vertices included. The executable test_key_frame_files; test_bad_input.cpp
// lists every bad input and its tests. What the readers guard against in
// CGAL 5.5's own readers, with the fuzz seeds (fuzz/corpus) and the tests here that show it:
// demo/Isometric_shape_interpolation/READER_NOTES.md.

#include "test_support.h"

#include <isi_support/read_key_frame.h>
#include <isi_support/write_mesh.h>

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gmock/gmock.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <limits>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace ISI_test;
using ::testing::AllOf;
using ::testing::HasSubstr;
using ::testing::StartsWith;

namespace {

/// The message of the Key_frame_file_error that `f` throws (see message_of()).
template <typename F>
std::string error_message(F f)
{
  return message_of<isi_support::Key_frame_file_error>(f);
}

} // namespace

// =============================================================================================
// Files: the checks of a key-frame on small files written here

namespace {

/// The message read_key_frame throws on the file `fname`, which must start with the file name
/// and leave the mesh unchanged.
std::string refusal_of(const std::string& fname)
{
  Mesh tm = isi_support::to_mesh<Mesh>(strip());
  const std::size_t before = num_vertices(tm);
  const std::string m = error_message([&] { isi_support::read_key_frame(fname, tm); });
  EXPECT_THAT(m, StartsWith(fname)) << "the message must start with the file name";
  EXPECT_EQ(num_vertices(tm), before) << "a refused file must leave the mesh unchanged";
  return m;
}

/// Writes `text` to a file of the temporary directory and returns the message read_key_frame throws.
std::string read_error(const Temporary_directory& dir, const std::string& name, const std::string& text)
{
  const std::string fname = dir.file(name);
  write_text(fname, text);
  return refusal_of(fname);
}

/// What a file that is not a mesh of its format is refused with (the reader names the format's problem).
::testing::Matcher<std::string> not_a_mesh()
{
  return ::testing::AnyOf(HasSubstr("not a readable"), HasSubstr("not an OFF file"), HasSubstr("malformed"));
}

} // namespace

TEST(Bad_file, Non_triangle_face_and_bad_index)
{
  Temporary_directory dir;
  EXPECT_THAT(read_error(dir, "quad.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n2 0 0\n3 0 4 1\n4 0 1 2 3\n"),
              AllOf(HasSubstr("face 1"), HasSubstr("4 vertices")));
  // An index past the vertex list: the message names the face, the index and the vertex count.
  EXPECT_THAT(read_error(dir, "index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("7"), HasSubstr("3 vertices")));
  EXPECT_THAT(read_error(dir, "repeated.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("twice")));
}

TEST(Bad_file, Non_finite_coordinate)
{
  Temporary_directory dir;
  EXPECT_THAT(read_error(dir, "nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
              AllOf(HasSubstr("vertex 1"), HasSubstr("non-finite")));
  // CGAL's OBJ parser refuses "inf" itself; either refusal is fine, a silent read is not.
  EXPECT_THAT(read_error(dir, "inf.obj", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n"),
              ::testing::AnyOf(AllOf(HasSubstr("vertex 1"), HasSubstr("non-finite")), not_a_mesh()));
}

TEST(Bad_file, Missing_empty_not_a_mesh_no_faces)
{
  Temporary_directory dir;
  const std::string missing = dir.file("does_not_exist.off");
  Mesh tm;
  EXPECT_THAT(error_message([&] { isi_support::read_key_frame(missing, tm); }),
              AllOf(StartsWith(missing), HasSubstr("cannot open")));
  EXPECT_THAT(read_error(dir, "empty.off", ""), HasSubstr("empty"));
  EXPECT_THAT(read_error(dir, "garbage.off", "this is not a mesh\n"), not_a_mesh());
  EXPECT_THAT(read_error(dir, "garbage.ply", "hello\n"), not_a_mesh());
  // A face of an OBJ file referring to a vertex the file does not have.
  EXPECT_THAT(read_error(dir, "dangling.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"), ::testing::AnyOf(HasSubstr("face 0"), not_a_mesh()));
  EXPECT_THAT(read_error(dir, "points.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"), HasSubstr("no faces"));
}

TEST(Good_file, Read_key_frame_reads_a_valid_file)
{
  Temporary_directory dir;
  const Mesh k0 = strip_mesh();
  const std::string fname = dir.file("strip.off");
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(fname, k0, CGAL::parameters::stream_precision(17)));
  Mesh tm;
  isi_support::read_key_frame(fname, tm);
  EXPECT_EQ(num_vertices(tm), num_vertices(k0));
  EXPECT_EQ(num_faces(tm), num_faces(k0));
  EXPECT_EQ(max_distance(positions(tm), positions(k0)), 0.);
}

// What the programs write, they read back: the same doubles in every format, from a mesh and
// from arrays (the Python module's way), and no temporary left behind.
TEST(Good_file, Write_mesh_round_trips_in_every_format)
{
  Temporary_directory dir;
  const Triangle_soup soup = strip();
  const Mesh k0 = strip_mesh();
  for(const std::string& format : isi_support::mesh_file_formats()) {
    const std::string from_mesh = dir.file("mesh." + format), from_arrays = dir.file("arrays." + format);
    isi_support::write_mesh(from_mesh, k0);
    isi_support::write_mesh(from_arrays, soup.points, soup.triangles);
    for(const std::string& fname : {from_mesh, from_arrays}) {
      Mesh tm;
      ASSERT_NO_THROW(isi_support::read_key_frame(fname, tm)) << fname;
      EXPECT_EQ(num_faces(tm), num_faces(k0)) << fname;
      // STL has no vertex list: its reader merges the corners, in another order.
      if(format != "stl") {
        EXPECT_EQ(max_distance(positions(tm), positions(k0)), 0.) << fname;
      }
    }
  }
  std::size_t files = 0;
  for(const auto& entry : std::filesystem::directory_iterator(dir.path())) files += entry.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 2 * isi_support::mesh_file_formats().size());
  EXPECT_THROW(isi_support::check_mesh_file_format(dir.file("shape.xyz"), "-o"), isi_support::Usage_error);
}

TEST(Bad_file, Inconsistent_orientation_non_manifold_edge_and_vertex)
{
  Temporary_directory dir;
  // Faces 0 and 1 both use the edge 0 -> 1.
  EXPECT_THAT(read_error(dir, "flipped.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n3 0 1 2\n3 0 1 3\n"),
              AllOf(HasSubstr("faces 0 and 1"), HasSubstr("inconsistently oriented")));
  // Three faces on the edge 0-1 (orientations as consistent as they can be).
  EXPECT_THAT(read_error(dir, "fin.off",
                         "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 1 0 4\n"),
              AllOf(HasSubstr("edge"), HasSubstr("non-manifold")));
  // Two triangles touching at vertex 0 only (a bow tie).
  EXPECT_THAT(read_error(dir, "bowtie.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n"),
              AllOf(HasSubstr("vertex 0"), HasSubstr("non-manifold")));
}

// =============================================================================================
// Files: truncated, forged and hostile

namespace {

/// The soup as ASCII OFF text (17 digits), with `comment` as a comment line after the counts.
std::string off_text(const Triangle_soup& s, const std::string& comment = "")
{
  std::ostringstream out;
  out.precision(17);
  out << "OFF\n" << s.points.size() << " " << s.triangles.size() << " 0\n";
  if(!comment.empty()) out << "# " << comment << "\n";
  for(const auto& p : s.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& t : s.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return out.str();
}

std::string ply_header(std::size_t nv, std::size_t nf, const std::string& format = "ascii")
{
  return "ply\nformat " + format + " 1.0\nelement vertex " + std::to_string(nv) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " + std::to_string(nf) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
}

const std::string TRIANGLE = "0 0 0\n1 0 0\n0 1 0\n"; // three vertices, one per line

/// The first `n` lines of `text`.
std::string first_lines(const std::string& text, std::size_t n)
{
  std::size_t end = 0;
  for(std::size_t i = 0; i < n; ++i) end = text.find('\n', end) + 1;
  return text.substr(0, end);
}

std::string file_content(const std::string& fname)
{
  std::ifstream in(fname, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void write_bytes(const std::string& fname, const std::string& bytes)
{
  std::ofstream out(fname, std::ios::binary);
  out << bytes;
  ASSERT_TRUE(out.good()) << "cannot write " << fname;
}

/// The bytes of `tm` written by CGAL to a file named `name` (its format from the extension).
std::string written_by_cgal(const Temporary_directory& dir, const std::string& name, const Mesh& tm, bool binary)
{
  const std::string fname = dir.file("cgal_" + name);
  EXPECT_TRUE(CGAL::IO::write_polygon_mesh(fname, tm, CGAL::parameters::use_binary_mode(binary).stream_precision(17)));
  const std::string bytes = file_content(fname);
  std::filesystem::remove(fname);
  return bytes;
}

/// Writes `bytes` to the file `name` and returns the mesh read_key_frame reads from it.
Mesh read_good(const Temporary_directory& dir, const std::string& name, const std::string& bytes)
{
  const std::string fname = dir.file(name);
  write_bytes(fname, bytes);
  Mesh tm;
  try {
    isi_support::read_key_frame(fname, tm);
  } catch(const std::exception& e) {
    ADD_FAILURE() << name << " refused: " << e.what();
  }
  return tm;
}

/// read_error() for bytes written in binary mode.
std::string read_bytes_error(const Temporary_directory& dir, const std::string& name, const std::string& bytes)
{
  const std::string fname = dir.file(name);
  write_bytes(fname, bytes);
  return refusal_of(fname);
}

/// The vertex indices of every face, in face order.
std::vector<std::vector<std::size_t>> face_lists(const Mesh& tm)
{
  std::vector<std::vector<std::size_t>> lists;
  for(Mesh::Face_index f : tm.faces()) {
    lists.emplace_back();
    for(Mesh::Vertex_index v : vertices_around_face(tm.halfedge(f), tm)) lists.back().push_back(std::size_t(v));
  }
  return lists;
}

std::string little_endian_uint32(std::uint32_t n)
{
  std::string bytes(4, '\0');
  for(int i = 0; i < 4; ++i) bytes[std::size_t(i)] = char((n >> (8 * i)) & 0xff);
  return bytes;
}

std::string little_endian_float(float x)
{
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  return little_endian_uint32(bits);
}

/// A binary STL file: 80-byte header, the count (`declared`, or the number of triangles), and
/// one 50-byte record per triangle.
std::string binary_stl(const std::vector<std::array<std::array<float, 3>, 3>>& triangles, std::string header = "",
                       long long declared = -1)
{
  header.resize(80, ' ');
  std::string bytes = header + little_endian_uint32(std::uint32_t(declared < 0 ? triangles.size() : std::size_t(declared)));
  for(const auto& t : triangles) {
    for(int i = 0; i < 3; ++i) bytes += little_endian_float(0.f); // normal
    for(const auto& p : t)
      for(float x : p) bytes += little_endian_float(x);
    bytes += std::string(2, '\0');
  }
  return bytes;
}

std::string ascii_stl_facet(const std::vector<std::string>& corners)
{
  std::string facet = "facet normal 0 0 1\n  outer loop\n";
  for(const std::string& c : corners) facet += "    vertex " + c + "\n";
  return facet + "  endloop\nendfacet\n";
}

} // namespace

TEST(Bad_file, Truncated_files)
{
  Temporary_directory dir;
  const Triangle_soup s = strip(); // 28 vertices, 36 faces
  // A long comment keeps the byte count above what the header declares, so that the reader
  // itself must notice the end of the data.
  const std::string off = off_text(s, std::string(2000, '~'));
  EXPECT_THAT(read_error(dir, "cut_in_vertices.off", first_lines(off, 3 + 14)),
              AllOf(HasSubstr("after 14 of its 28 vertices"), HasSubstr("truncated")));
  EXPECT_THAT(read_error(dir, "cut_in_faces.off", first_lines(off, 3 + 28 + 10)),
              AllOf(HasSubstr("after 10 of its 36 faces"), HasSubstr("truncated")));
  // Cut inside a line: a vertex with two coordinates, a face with one of its three indices.
  const std::string vertex_line = first_lines(off, 3 + 14);
  const std::string cut_vertex = vertex_line + off.substr(vertex_line.size(), off.find(' ', vertex_line.size() + 1) -
                                                                                   vertex_line.size());
  EXPECT_THAT(read_error(dir, "cut_in_a_vertex.off", cut_vertex + "\n"),
              AllOf(HasSubstr("vertex 14"), HasSubstr("three numeric coordinates")));
  const std::string face_lines = first_lines(off, 3 + 28 + 5);
  EXPECT_THAT(read_error(dir, "cut_in_a_face.off", face_lines + off.substr(face_lines.size(), 4)),
              AllOf(HasSubstr("face 5 declares 3 vertices but lists only 1"), HasSubstr("truncated")));
  // Without the padding the header check refuses it before reading any vertex.
  EXPECT_THAT(read_error(dir, "cut_short.off", first_lines(off_text(s), 2 + 3)),
              AllOf(HasSubstr("declares 28 vertices and 36 faces"), HasSubstr("truncated")));

  // PLY, ASCII and binary, cut in the face list and inside the last face.
  const Mesh tm = strip_mesh();
  const std::string ascii_ply = written_by_cgal(dir, "a.ply", tm, false);
  const ::testing::Matcher<std::string> refused_ply = AnyOf(HasSubstr("truncated"), HasSubstr("not a readable ply"));
  EXPECT_THAT(read_error(dir, "cut.ply", ascii_ply.substr(0, ascii_ply.size() - 40)), refused_ply);
  const std::string binary_ply = written_by_cgal(dir, "b.ply", tm, true);
  ASSERT_NE(binary_ply.find("binary_little_endian"), std::string::npos);
  EXPECT_THAT(read_bytes_error(dir, "cut_binary.ply", binary_ply.substr(0, binary_ply.size() - 7)), refused_ply);
  EXPECT_THAT(read_bytes_error(dir, "cut_binary_in_vertices.ply", binary_ply.substr(0, binary_ply.find("end_header") + 11 + 24 * 10 + 5)),
              refused_ply);

  // STL: binary cut inside a triangle record, ASCII cut inside a facet.
  const std::string binary = written_by_cgal(dir, "b.stl", tm, true);
  ASSERT_EQ(binary.size(), 84u + 50u * 36u);
  EXPECT_THAT(read_bytes_error(dir, "cut_binary.stl", binary.substr(0, binary.size() - 20)),
              AllOf(HasSubstr("36 triangles"), HasSubstr("truncated or not STL")));
  const std::string ascii = written_by_cgal(dir, "a.stl", tm, false);
  ASSERT_EQ(ascii.compare(0, 5, "solid"), 0);
  EXPECT_THAT(read_error(dir, "cut.stl", ascii.substr(0, ascii.find("endloop", ascii.size() / 2))),
              AllOf(HasSubstr("ends inside facet"), HasSubstr("truncated")));
  EXPECT_THAT(read_error(dir, "no_endsolid.stl", ascii.substr(0, ascii.rfind("endsolid"))),
              AllOf(HasSubstr("endsolid"), HasSubstr("truncated")));

  // OBJ: cut inside a vertex line and inside a face line.
  EXPECT_THAT(read_error(dir, "cut_vertex.obj", "v 0 0 0\nv 1 0 0\nv 0 1"),
              AllOf(HasSubstr("line 3"), HasSubstr("vertex 2 has 2 numbers")));
  EXPECT_THAT(read_error(dir, "cut_face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nf 1 2 3\nf 2 1"),
              AllOf(HasSubstr("face 1"), HasSubstr("2 vertices")));
}

TEST(Bad_file, Header_counts_larger_than_the_data)
{
  Temporary_directory dir;
  const std::string padding = "# " + std::string(200, '~') + "\n"; // past the byte check: the reader must notice
  // OFF: 5 vertices declared, 3 given (the face line reads as a fourth vertex), or 4 faces declared, 1 given.
  EXPECT_THAT(read_error(dir, "vertices.off", "OFF\n5 1 0\n" + padding + TRIANGLE + "3 0 1 2\n"),
              AllOf(HasSubstr("after 4 of its 5 vertices"), HasSubstr("truncated")));
  EXPECT_THAT(read_error(dir, "faces.off", "OFF\n3 4 0\n" + padding + TRIANGLE + "3 0 1 2\n"),
              AllOf(HasSubstr("after 1 of its 4 faces"), HasSubstr("truncated")));
  // PLY: more vertices or faces declared than given.
  EXPECT_THAT(read_error(dir, "vertices.ply", ply_header(5, 1) + TRIANGLE + "3 0 1 2\n"), HasSubstr("not a readable ply"));
  EXPECT_THAT(read_error(dir, "faces.ply", ply_header(3, 4) + TRIANGLE + "3 0 1 2\n"), HasSubstr("not a readable ply"));
  // Negative or non-integer counts.
  EXPECT_THAT(read_error(dir, "negative.off", "OFF\n-3 1 0\n" + TRIANGLE + "3 0 1 2\n"),
              AllOf(HasSubstr("counts must be non-negative integers"), HasSubstr("-3")));
  std::string header = ply_header(3, 1);
  header.replace(header.find("vertex 3"), 8, "vertex -3");
  EXPECT_THAT(read_error(dir, "negative.ply", header + TRIANGLE + "3 0 1 2\n"),
              AllOf(HasSubstr("'vertex'"), HasSubstr("-3"), HasSubstr("not a non-negative integer")));
}

#if defined(__SANITIZE_ADDRESS__)
#define ISI_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ISI_TEST_UNDER_ASAN 1
#endif
#endif

TEST(Bad_file, Huge_declared_counts_are_refused_without_allocating)
{
  Temporary_directory dir;
  const std::string huge = "1000000000000"; // 10^12
  struct Case
  {
    std::string name, bytes, count;
  };
  std::string ply_vertices = ply_header(3, 1), ply_faces = ply_header(3, 1);
  ply_vertices.replace(ply_vertices.find("vertex 3"), 8, "vertex " + huge);
  ply_faces.replace(ply_faces.find("face 1"), 6, "face " + huge);
  const std::vector<Case> cases = {
    {"vertices.off", "OFF\n" + huge + " 1 0\n" + TRIANGLE + "3 0 1 2\n", huge + " vertices"},
    {"faces.off", "OFF\n3 " + huge + " 0\n" + TRIANGLE + "3 0 1 2\n", huge + " faces"},
    {"vertices.ply", ply_vertices + TRIANGLE + "3 0 1 2\n", huge + " vertex"},
    {"faces.ply", ply_faces + TRIANGLE + "3 0 1 2\n", huge + " face"},
    {"triangles.stl", binary_stl({{{{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}}}, "", 4000000000LL), "4000000000 triangles"}};
  for(const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto start = std::chrono::steady_clock::now();
    const std::string m = read_bytes_error(dir, c.name, c.bytes);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_THAT(m, AllOf(HasSubstr(c.count), HasSubstr("truncated")));
    // Reading, or merely allocating, 10^12 entries would take far longer (or fail with bad_alloc).
    EXPECT_LT(seconds, 1.) << "the refusal took " << seconds << " s";
  }

#ifdef ISI_TEST_UNDER_ASAN
  std::cout << "AddressSanitizer reserves terabytes of address space: skipping the run under an address-space limit" << std::endl;
#else
  // Under an address-space limit of 256 MB above the current size, reserving the 10^8 declared
  // vertices (2.4 GB) throws std::bad_alloc: only a reader that refuses first passes.
  for(const Case& c : {Case{"limited.off", "OFF\n100000000 1 0\n" + TRIANGLE + "3 0 1 2\n", ""},
                       Case{"limited.ply", [] {
                              std::string h = ply_header(3, 1);
                              return h.replace(h.find("vertex 3"), 8, "vertex 100000000") + TRIANGLE + "3 0 1 2\n";
                            }(), ""}}) {
    SCOPED_TRACE(c.name);
    const std::string fname = dir.file(c.name);
    write_bytes(fname, c.bytes);
    std::cout.flush();
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if(child == 0) {
      long pages = 0;
      std::ifstream("/proc/self/statm") >> pages;
      const rlim_t limit = rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE)) + (rlim_t(256) << 20);
      const struct rlimit r = {limit, limit};
      if(setrlimit(RLIMIT_AS, &r) != 0) _exit(5);
      Mesh tm;
      try {
        isi_support::read_key_frame(fname, tm);
      } catch(const isi_support::Key_frame_file_error&) {
        _exit(0);
      } catch(const std::bad_alloc&) {
        _exit(3);
      } catch(...) {
        _exit(4);
      }
      _exit(6);
    }
    int status = 0;
    ASSERT_EQ(waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status)) << "the reader was killed by signal " << WTERMSIG(status);
    EXPECT_EQ(WEXITSTATUS(status), 0) << "3: std::bad_alloc (it allocated the declared size), 4: another exception, "
                                         "5: setrlimit failed, 6: the file was accepted";
  }
#endif
}

TEST(Bad_file, Negative_and_out_of_range_indices)
{
  Temporary_directory dir;
  EXPECT_THAT(read_error(dir, "negative.off", "OFF\n3 1 0\n" + TRIANGLE + "3 0 1 -1\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("'-1'"), HasSubstr("3 vertices")));
  EXPECT_THAT(read_error(dir, "one_past.off", "OFF\n3 1 0\n" + TRIANGLE + "3 0 1 3\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("'3'"), HasSubstr("3 vertices")));
  EXPECT_THAT(read_error(dir, "overflow.off", "OFF\n3 1 0\n" + TRIANGLE + "3 0 1 99999999999999999999\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("99999999999999999999"), HasSubstr("3 vertices")));
  EXPECT_THAT(read_error(dir, "negative.ply", ply_header(3, 1) + TRIANGLE + "3 0 1 -1\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("vertex -1 (a negative index)"), HasSubstr("3 vertices")));
  EXPECT_THAT(read_error(dir, "one_past.ply", ply_header(3, 1) + TRIANGLE + "3 0 1 3\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("vertex 3"), HasSubstr("3 vertices")));
  // Binary PLY: two faces, the second with the index -2.
  std::string binary = ply_header(4, 2, "binary_little_endian");
  for(double x : {0., 0., 0., 1., 0., 0., 0., 1., 0., 0., -1., 0.}) {
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    binary += little_endian_uint32(std::uint32_t(bits)) + little_endian_uint32(std::uint32_t(bits >> 32));
  }
  auto face = [](int a, int b, int c) {
    std::string bytes(1, char(3));
    for(int i : {a, b, c}) bytes += little_endian_uint32(std::uint32_t(i));
    return bytes;
  };
  EXPECT_THAT(read_bytes_error(dir, "negative_binary.ply", binary + face(0, 1, 2) + face(1, 0, -2)),
              AllOf(HasSubstr("face 1"), HasSubstr("vertex -2 (a negative index)"), HasSubstr("4 vertices")));
}

TEST(Bad_file, Obj_files)
{
  Temporary_directory dir;
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // Relative indices, texture and normal indices, tabs, CRLF, groups and materials: the same
  // mesh as with plain 1-based indices.
  const Mesh plain = read_good(dir, "plain.obj", v + "v 0 -1 0\nf 1 2 3\nf 2 1 4\n");
  const Mesh forms = read_good(dir, "forms.obj",
                               "# a comment\r\nmtllib m.mtl\r\no part\r\n" + v + "vt 0 0\r\nvn 0 0 1\r\ns off\r\nusemtl red\r\n"
                               "f -3/1/1 -2/1/1 -1/1/1\r\nv 0 -1 0\r\nf\t2//1\t1//1\t-1//1\r\nl 1 2\r\n");
  ASSERT_EQ(num_vertices(plain), 4u);
  EXPECT_EQ(num_vertices(forms), 4u);
  EXPECT_EQ(face_lists(forms), face_lists(plain));
  EXPECT_EQ(max_distance(positions(forms), positions(plain)), 0.);

  EXPECT_THAT(read_error(dir, "zero.obj", v + "f 0 1 2\n"),
              AllOf(HasSubstr("line 4"), HasSubstr("face 0"), HasSubstr("index 0"), HasSubstr("start at 1")));
  EXPECT_THAT(read_error(dir, "past.obj", v + "f 1 2 4\n"),
              AllOf(HasSubstr("line 4"), HasSubstr("face 0"), HasSubstr("vertex 4 (1-based)"), HasSubstr("3 vertices")));
  EXPECT_THAT(read_error(dir, "before.obj", v + "f 1 2 -4\n"),
              AllOf(HasSubstr("line 4"), HasSubstr("face 0"), HasSubstr("-4"), HasSubstr("counts back past the first vertex")));
  // A relative index counts from the vertices read so far, not from all of them.
  EXPECT_THAT(read_error(dir, "relative_early.obj", "v 0 0 0\nv 1 0 0\nf 1 2 -3\nv 0 1 0\n"),
              AllOf(HasSubstr("line 3"), HasSubstr("-3"), HasSubstr("2 vertices read so far")));
  EXPECT_THAT(read_error(dir, "overflow.obj", v + "f 1 2 99999999999999999999\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("99999999999999999999")));
  // What CGAL's OBJ reader would drop silently.
  EXPECT_THAT(read_error(dir, "junk.obj", v + "f 1 2 3 junk\n"), AllOf(HasSubstr("line 4"), HasSubstr("'junk' is not a vertex index")));
  EXPECT_THAT(read_error(dir, "fraction.obj", v + "f 1 2 3.7\n"), AllOf(HasSubstr("face 0"), HasSubstr("'3.7'")));
  EXPECT_THAT(read_error(dir, "bad_normal.obj", v + "f 1/1/x 2 3\n"), AllOf(HasSubstr("face 0"), HasSubstr("'1/1/x'")));
  EXPECT_THAT(read_error(dir, "quad.obj", v + "v 1 1 0\nf 1 2 4 3\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("4 vertices"), HasSubstr("triangulate")));
  EXPECT_THAT(read_error(dir, "empty_face.obj", v + "f 1 2 3\nf\n"), AllOf(HasSubstr("face 1"), HasSubstr("0 vertices")));
  for(const std::string bad : {"nan", "inf", "-inf"})
    EXPECT_THAT(read_error(dir, "non_finite.obj", "v 0 0 0\nv 1 " + bad + " 0\nv 0 1 0\nf 1 2 3\n"),
                AllOf(HasSubstr("vertex 1"), HasSubstr("non-finite")));
  EXPECT_THAT(read_error(dir, "two_coordinates.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
              AllOf(HasSubstr("line 1"), HasSubstr("vertex 0 has 2 numbers")));
  EXPECT_THAT(read_error(dir, "word.obj", "v 0 0 zero\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
              AllOf(HasSubstr("line 1"), HasSubstr("'zero' is not a number")));
  EXPECT_THAT(read_error(dir, "statement.obj", v + "hello world\nf 1 2 3\n"),
              AllOf(HasSubstr("line 4"), HasSubstr("'hello' is not an OBJ statement")));
  EXPECT_THAT(read_error(dir, "vertices_only.obj", v), HasSubstr("no faces"));
}

TEST(Bad_file, Stl_files)
{
  Temporary_directory dir;
  // Binary and ASCII STL of the strip: corners with equal coordinates become one vertex, so
  // the mesh has the strip's vertices (in the order of first appearance) and faces.
  const Triangle_soup s = strip();
  const Mesh tm = strip_mesh();
  for(bool binary : {true, false}) {
    SCOPED_TRACE(binary ? "binary" : "ASCII");
    std::string bytes = written_by_cgal(dir, "strip.stl", tm, binary);
    if(binary) bytes.replace(0, 5, "solid"); // many binary files start so: the size decides
    const Mesh read = read_good(dir, "strip.stl", bytes);
    ASSERT_EQ(num_vertices(read), s.points.size());
    ASSERT_EQ(num_faces(read), s.triangles.size());
    // Face f has the corners of triangle f (the writer may start a face at another corner).
    const Positions P = positions(read);
    std::size_t f = 0;
    double worst = 0.;
    for(const auto& corners : face_lists(read)) {
      for(std::size_t c : corners) {
        double nearest = std::numeric_limits<double>::infinity();
        for(std::size_t k : s.triangles[f])
          nearest = (std::min)(nearest, (P.col(Eigen::Index(c)) - Eigen::Vector3d(s.points[k][0], s.points[k][1], s.points[k][2])).norm());
        worst = (std::max)(worst, nearest);
      }
      ++f;
    }
    EXPECT_LE(worst, binary ? 1e-6 : 1e-12); // binary STL stores floats
  }

  const std::string triangle = ascii_stl_facet({"0 0 0", "1 0 0", "0 1 0"});
  EXPECT_EQ(num_faces(read_good(dir, "two_solids.stl", "solid a b\n" + triangle + "endsolid a b\nsolid c\n" +
                                                         ascii_stl_facet({"1 0 0", "0 0 0", "0 -1 0"}) + "endsolid\n")),
            2u);
  EXPECT_THAT(read_error(dir, "quad.stl", "solid q\n" + ascii_stl_facet({"0 0 0", "1 0 0", "1 1 0", "0 1 0"}) + "endsolid q\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("4 vertices"), HasSubstr("triangulate")));
  EXPECT_THAT(read_error(dir, "nan.stl", "solid n\n" + triangle + ascii_stl_facet({"1 0 0", "0 0 0", "0 nan 0"}) + "endsolid n\n"),
              AllOf(HasSubstr("facet 1, corner 2"), HasSubstr("non-finite")));
  EXPECT_THAT(read_error(dir, "word.stl", "solid w\n" + ascii_stl_facet({"0 0 0", "1 zero 0", "0 1 0"}) + "endsolid w\n"),
              AllOf(HasSubstr("facet 0"), HasSubstr("'zero' is not a number")));
  EXPECT_THAT(read_error(dir, "keyword.stl", "solid k\nfacet normal 0 0 1\nouter hoop\n"),
              AllOf(HasSubstr("line 3"), HasSubstr("expected 'loop'"), HasSubstr("'hoop'")));
  EXPECT_THAT(read_error(dir, "text.stl", "just some words\n"), HasSubstr("not an STL file"));
  EXPECT_THAT(read_error(dir, "repeated_corner.stl", "solid r\n" + ascii_stl_facet({"0 0 0", "1 0 0", "0 0 0"}) + "endsolid r\n"),
              AllOf(HasSubstr("face 0"), HasSubstr("twice")));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_THAT(read_bytes_error(dir, "nan_binary.stl", binary_stl({{{{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}},
                                                                   {{{{1, 0, 0}}, {{nan, 0, 0}}, {{0, -1, 0}}}}})),
              AllOf(HasSubstr("facet 1, corner 1"), HasSubstr("non-finite")));
}

// =============================================================================================
// Files that crashed CGAL's PLY reader, made it exhaust memory or were misread (found by
// fuzzing and by reading CGAL/IO/PLY.h; the inputs are also in fuzz/corpus)

namespace {

/// A PLY header for three float vertices and `faces` faces whose list has the count type
/// `count_type`; `face_extra` ends the face element, `extra` follows it.
std::string float_ply_header(const std::string& format, const std::string& count_type, std::size_t faces = 1,
                             const std::string& face_extra = "", const std::string& extra = "")
{
  return "ply\nformat " + format + " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face " + std::to_string(faces) + "\nproperty list " + count_type + " int vertex_indices\n" + face_extra +
         extra + "end_header\n";
}

/// The three vertices (0 0 0), (1 0 0), (0 1 0) as binary floats, little or big endian.
std::string binary_triangle(bool is_big_endian = false)
{
  std::string bytes;
  for(float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
    std::string f = little_endian_float(x);
    if(is_big_endian) std::reverse(f.begin(), f.end());
    bytes += f;
  }
  return bytes;
}

/// `n` as `size` bytes, little or big endian.
std::string integer_bytes(std::uint64_t n, std::size_t size, bool is_big_endian = false)
{
  std::string bytes(size, '\0');
  for(std::size_t i = 0; i < size; ++i) bytes[is_big_endian ? size - 1 - i : i] = char((n >> (8 * i)) & 0xff);
  return bytes;
}

} // namespace

TEST(Bad_file, Ply_list_counts_are_checked_before_cgal_resizes_a_list_to_them)
{
  // CGAL's reader resizes a list to its count before reading it: -1 threw std::length_error
  // (the first fuzzer finding: a char count), 4000000000 asked for 16 GB.
  Temporary_directory dir;
  const std::string ints = integer_bytes(0, 4) + integer_bytes(1, 4) + integer_bytes(2, 4);
  struct Case
  {
    std::string name, bytes;
    std::vector<std::string> parts; // of the message
  };
  const std::vector<Case> cases = {
    {"char_minus_one.ply", float_ply_header("binary_little_endian", "char") + binary_triangle() + "\xff" + ints,
     {"face 0 of 1", "'vertex_indices'", "the count -1"}},
    {"int_minus_one.ply", float_ply_header("ascii", "int") + TRIANGLE + "-1 0 1 2\n", {"face 0 of 1", "'-1'", "int"}},
    {"int_overflow.ply", float_ply_header("ascii", "int") + TRIANGLE + "99999999999 0 1 2\n", {"face 0", "'99999999999'"}},
    {"uchar_259.ply", float_ply_header("ascii", "uchar") + TRIANGLE + "259 0 1 2\n", {"face 0", "'259'", "uchar"}},
    {"uint_huge.ply", float_ply_header("ascii", "uint") + TRIANGLE + "4000000000 0 1 2\n",
     {"face 0", "4000000000 entries", "ends after 3 of them", "forged count"}},
    {"uint_huge_binary.ply",
     float_ply_header("binary_little_endian", "uint") + binary_triangle() + integer_bytes(0xfffffff0u, 4) + ints,
     {"face 0", "4294967280 entries", "only 12 bytes remain", "forged count"}},
    {"ushort_big_endian.ply",
     float_ply_header("binary_big_endian", "ushort") + binary_triangle(true) + integer_bytes(0xff00, 2, true) + ints,
     {"face 0", "65280 entries", "only 12 bytes remain"}}};
  for(const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const auto start = std::chrono::steady_clock::now();
    const std::string m = read_bytes_error(dir, c.name, c.bytes);
    for(const std::string& part : c.parts) EXPECT_THAT(m, HasSubstr(part));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.);
  }

  // The same lists with sound counts are read, whatever the count type and byte order.
  const std::vector<std::vector<std::size_t>> triangle = {{0, 1, 2}};
  for(const auto& good : std::vector<std::pair<std::string, std::string>>{
        {"int_count.ply", float_ply_header("ascii", "int") + TRIANGLE + "3 0 1 2\n"},
        {"uint_count_binary.ply",
         float_ply_header("binary_little_endian", "uint") + binary_triangle() + integer_bytes(3, 4) + ints},
        {"ushort_big_endian.ply", float_ply_header("binary_big_endian", "ushort") + binary_triangle(true) +
                                    integer_bytes(3, 2, true) + integer_bytes(0, 4, true) + integer_bytes(1, 4, true) +
                                    integer_bytes(2, 4, true)}}) {
    SCOPED_TRACE(good.first);
    const Mesh tm = read_good(dir, good.first, good.second);
    ASSERT_EQ(num_vertices(tm), 3u);
    EXPECT_EQ(face_lists(tm), triangle);
    EXPECT_EQ(positions(tm).col(1), Eigen::Vector3d(1, 0, 0));
  }
}

TEST(Bad_file, More_data_than_the_header_declares_is_refused)
{
  // An understated face count used to drop the faces after it without a word.
  Temporary_directory dir;
  EXPECT_THAT(read_error(dir, "extra_face.off",
                         "OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n# a comment is fine\n3 0 3 1\n"),
              HasSubstr("line 9: the file goes on after the 1 faces its header declares"));
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  EXPECT_THAT(read_error(dir, "extra_face.ply", header + "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 3 1\n"),
              HasSubstr("the file goes on for 8 bytes after the 4 vertex and 1 face elements its header declares"));
  std::string binary = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                       "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  binary += std::string(36, '\0');                   // three vertices at the origin ...
  binary += std::string("\x03\x00\x00\x00\x00\x01\x00\x00\x00\x02\x00\x00\x00", 13); // ... one face
  binary += std::string("\x03\x00\x00", 3);          // and the start of another
  EXPECT_THAT(read_error(dir, "extra_bytes.ply", binary), HasSubstr("the file goes on for 3 bytes after"));
  // Trailing blank lines and comments are not data.
  const std::string fine = dir.file("trailing_blank.off");
  write_text(fine, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n\n# end\n\n");
  Mesh tm;
  EXPECT_NO_THROW(isi_support::read_key_frame(fine, tm));
  EXPECT_EQ(num_faces(tm), 1u);
}

TEST(Bad_file, Ply_cut_short_is_refused_where_it_ends)
{
  // After a value it failed to read in one face element CGAL's reader goes on with the next
  // one, reading its list count from uninitialised memory (the second fuzzer finding); every
  // value is now checked to be there, and whole, first.
  Temporary_directory dir;
  const std::string two_face_elements = "property float quality\n";
  const std::string second = "element face 1\nproperty list char int vertex_indices\n";
  EXPECT_THAT(read_bytes_error(dir, "binary.ply",
                               float_ply_header("binary_little_endian", "uchar", 1, two_face_elements, second) +
                                 binary_triangle() + std::string(1, '\0')),
              AllOf(HasSubstr("face 0 of 1, property 'quality'"), HasSubstr("truncated")));
  std::string second_int = second;
  second_int.replace(second_int.find("char"), 4, "int");
  EXPECT_THAT(read_error(dir, "ascii.ply", float_ply_header("ascii", "uchar", 1, two_face_elements, second_int) + TRIANGLE + "0\n"),
              AllOf(HasSubstr("face 0 of 1, property 'quality'"), HasSubstr("truncated")));
  // The reader stops a value where its syntax ends: "1.5-1" would be 1.5, then the count -1.
  EXPECT_THAT(read_error(dir, "joined.ply", float_ply_header("ascii", "int") + "0 0 0\n1 0 0\n0 1 1.5-1 0 1 2\n"),
              AllOf(HasSubstr("vertex 2 of 3, property 'z'"), HasSubstr("'1.5-1' is not a value of type float")));
  EXPECT_THAT(read_error(dir, "overflow.ply", float_ply_header("ascii", "uchar") + "0 0 0\n1 0 0\n0 1 1e39\n3 0 1 2\n"),
              AllOf(HasSubstr("vertex 2 of 3, property 'z'"), HasSubstr("'1e39'")));
  EXPECT_THAT(read_error(dir, "cut_face.ply", float_ply_header("ascii", "uchar", 2) + TRIANGLE + "3 0 1 2\n"),
              AllOf(HasSubstr("face 1 of 2, property 'vertex_indices'"), HasSubstr("truncated")));
}

TEST(Bad_file, Ply_headers_cgals_reader_would_crash_on_or_misread)
{
  Temporary_directory dir;
  const std::string data = TRIANGLE + "3 0 1 2\n";
  auto with = [&](std::string header, const std::string& from, const std::string& to) {
    header.replace(header.find(from), from.size(), to);
    return header;
  };
  const std::string h = float_ply_header("ascii", "uchar");
  // Null pointer dereferences in CGAL's reader (UndefinedBehaviorSanitizer reports; a crash
  // without it): a property it reads as another type than the file's.
  EXPECT_THAT(read_error(dir, "halfedge.ply", float_ply_header("ascii", "uchar", 1, "", "element halfedge 1\nproperty float source\n") +
                                                data + "1.5\n"),
              AllOf(HasSubstr("'source'"), HasSubstr("halfedge"), HasSubstr("uint, not float")));
  EXPECT_THAT(read_error(dir, "vertices.ply", with(h, "element face", "element vertices 1\nproperty int x\nelement face") +
                                                TRIANGLE + "7\n3 0 1 2\n"),
              AllOf(HasSubstr("coordinate x"), HasSubstr("not int")));
  EXPECT_THAT(read_error(dir, "colours.ply",
                         with(h, "element face", "property uchar red\nproperty float green\nproperty uchar g\n"
                                                 "property uchar blue\nelement face") +
                           "0 0 0 1 0.5 2 3\n1 0 0 1 0.5 2 3\n0 1 0 1 0.5 2 3\n3 0 1 2\n"),
              AllOf(HasSubstr("colour 'green'"), HasSubstr("uchar")));
  // Read, but not as the file says: a property of a type CGAL does not know is skipped (the
  // values after it shift), a float list count is dropped, z defaults to 0, 259 is read as 3,
  // "3e0" as 3, a second format line ignored.
  EXPECT_THAT(read_error(dir, "unknown_type.ply", with(h, "element face", "property float16 q\nelement face") +
                                                    "0 0 0 9\n1 0 0 9\n0 1 0 9\n3 0 1 2\n"),
              AllOf(HasSubstr("'q'"), HasSubstr("unknown type 'float16'")));
  EXPECT_THAT(read_error(dir, "float_count.ply", float_ply_header("ascii", "uchar", 1, "", "element edge 1\nproperty list float int vertex\n") +
                                                   data + "2 0 1\n"),
              AllOf(HasSubstr("'vertex'"), HasSubstr("count type 'float'")));
  EXPECT_THAT(read_error(dir, "twice_x.ply", with(h, "property float z", "property float x") + data),
              AllOf(HasSubstr("x, y and z once each"), HasSubstr("2 called x")));
  EXPECT_THAT(read_error(dir, "exponent_count.ply", with(h, "vertex 3", "vertex 3e0") + data),
              AllOf(HasSubstr("'vertex'"), HasSubstr("3e0"), HasSubstr("not a non-negative integer")));
  EXPECT_THAT(read_error(dir, "second_format.ply", with(h, "end_header", "format binary_little_endian 1.0\nend_header") + data),
              HasSubstr("a second format line"));
  // What they have in common with a good file is still read: colours, comments, other elements.
  const Mesh tm = read_good(dir, "good.ply",
                            with(with(h, "element face", "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face"),
                                 "element vertex", "comment made by hand\nelement vertex") +
                              "0 0 0 1 2 3\n1 0 0 1 2 3\n0 1 0 1 2 3\n3 0 1 2\n");
  EXPECT_EQ(num_faces(tm), 1u);
  EXPECT_EQ(positions(tm).col(2), Eigen::Vector3d(0, 1, 0));
}

TEST(Bad_file, Obj_corners_and_vertex_lines_are_checked_in_full)
{
  Temporary_directory dir;
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // Formerly accepted: texture and normal fields that are not indices, a fourth field, an
  // empty normal, a vertex with five numbers.
  for(const std::string corner : {"1/-/-", "1/2/3/4", "1//", "1/", "1/x", "1/-"})
    EXPECT_THAT(read_error(dir, "corner.obj", v + "f " + corner + " 2 3\n"),
                AllOf(HasSubstr("line 4"), HasSubstr("face 0"), HasSubstr("'" + corner + "' is not a vertex index")));
  EXPECT_THAT(read_error(dir, "five.obj", "v 0 0 0 1 1\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
              AllOf(HasSubstr("line 1"), HasSubstr("vertex 0 has 5 numbers")));
  // The well-formed ones are still read: i/t, i//n, i/t/n, negative texture and normal indices, w, r g b.
  const Mesh tm = read_good(dir, "forms.obj", "v 0 0 0\nv 1 0 0 1\nv 0 1 0 0.5 0.5 0.5\nvt 0 0\nvn 0 0 1\n"
                                              "f 1/1 2/-1 3/1\nv 0 -1 0\nf 2//1 1//-1 4/1/1\n");
  const Mesh plain = read_good(dir, "plain.obj", v + "v 0 -1 0\nf 1 2 3\nf 2 1 4\n");
  ASSERT_EQ(num_vertices(plain), 4u);
  EXPECT_EQ(num_vertices(tm), 4u);
  EXPECT_EQ(face_lists(tm), face_lists(plain));
  EXPECT_EQ(max_distance(positions(tm), positions(plain)), 0.);
}

TEST(Bad_file, Binary_stl_whose_header_says_solid_cut_short)
{
  // Not binary (the size does not match the count), so read as ASCII; the message must still
  // tell that it may be a truncated binary file.
  Temporary_directory dir;
  const std::string bytes = binary_stl({{{{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}}, {{{{1, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}}}},
                                       "solid exported by a CAD program");
  EXPECT_THAT(read_bytes_error(dir, "cut.stl", bytes.substr(0, bytes.size() - 20)),
              AllOf(HasSubstr("may be binary STL"), HasSubstr("2 triangles, 184 bytes"), HasSubstr("164 bytes")));
  EXPECT_EQ(num_faces(read_good(dir, "whole.stl", bytes)), 2u);
}

TEST(Robust_file, Ply_coordinates_of_either_type_read_into_float_and_double_meshes)
{
  // CGAL's PLY reader looked coordinates up by the mesh's number type: a float mesh met a file
  // of doubles with a null property (assertion; a crash under NDEBUG).
  typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<float>::Point_3> Float_mesh;
  const double points[4][3] = {{0., 0., 0.}, {1., 0., 0.}, {0., 1., 0.}, {0.25, 0.5, 1.}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  auto little_endian = [](std::string& out, const void* value, std::size_t size) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, value, size);
    for(std::size_t b = 0; b < size; ++b) out.push_back(char((bits >> (8 * b)) & 0xff));
  };
  Temporary_directory dir;
  for(const std::string type : {"float", "double"})
    for(const bool binary : {false, true}) {
      std::string text = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                         " 1.0\nelement vertex 4\nproperty " + type + " x\nproperty " + type + " y\nproperty " + type +
                         " z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
      for(const auto& p : points)
        for(int c = 0; c < 3; ++c) {
          if(!binary) text += std::to_string(p[c]) + (c == 2 ? "\n" : " ");
          else if(type == "float") { const float f = float(p[c]); little_endian(text, &f, 4); }
          else little_endian(text, &p[c], 8);
        }
      for(const auto& f : faces) {
        if(!binary) { text += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n"; continue; }
        text.push_back(char(3));
        for(int i : f) little_endian(text, &i, 4);
      }
      const std::string fname = dir.file(type + (binary ? "_binary.ply" : "_ascii.ply"));
      write_text(fname, text);
      Float_mesh float_mesh;
      Mesh double_mesh;
      ASSERT_NO_THROW(isi_support::read_key_frame(fname, float_mesh)) << fname;
      ASSERT_NO_THROW(isi_support::read_key_frame(fname, double_mesh)) << fname;
      ASSERT_EQ(num_faces(float_mesh), 4u) << fname;
      ASSERT_EQ(num_faces(double_mesh), 4u) << fname;
      std::size_t v = 0;
      for(auto vd : vertices(float_mesh)) {
        for(int c = 0; c < 3; ++c) EXPECT_EQ(float_mesh.point(vd)[c], float(points[v][c])) << fname << " vertex " << v;
        ++v;
      }
    }
  // A double beyond float's range is infinite in a float mesh: refused, not read as inf.
  const std::string fname = dir.file("huge.ply");
  write_text(fname, "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\nproperty double z\n"
                    "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0\n1e300 0 0\n0 1 0\n3 0 1 2\n");
  Float_mesh float_mesh;
  EXPECT_THAT(error_message([&] { isi_support::read_key_frame(fname, float_mesh); }),
              AllOf(StartsWith(fname), HasSubstr("vertex 1 has a non-finite coordinate")));
  EXPECT_EQ(num_vertices(float_mesh), 0u);
}

TEST(Robust_file, Isolated_vertices_are_kept_in_file_order)
{
  // Vertex 1 is in no face: it stays vertex 1, so the vertices are those of the file.
  Temporary_directory dir;
  const std::vector<std::array<double, 3>> expected = {{0, 0, 0}, {5, 6, 7}, {1, 0, 0}, {0, 1, 0}};
  const std::string v = "0 0 0\n5 6 7\n1 0 0\n0 1 0\n";
  std::string obj;
  for(const auto& p : expected) obj += "v " + std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  for(const auto& file : std::vector<std::pair<std::string, std::string>>{
        {"isolated.off", "OFF\n4 1 0\n" + v + "3 0 2 3\n"},
        {"isolated.ply", ply_header(4, 1) + v + "3 0 2 3\n"},
        {"isolated.obj", obj + "f 1 3 4\n"}}) {
    SCOPED_TRACE(file.first);
    const Mesh tm = read_good(dir, file.first, file.second);
    ASSERT_EQ(num_vertices(tm), 4u);
    EXPECT_EQ(num_faces(tm), 1u);
    const Positions P = positions(tm);
    for(std::size_t i = 0; i < expected.size(); ++i)
      EXPECT_EQ(P.col(Eigen::Index(i)), Eigen::Vector3d(expected[i][0], expected[i][1], expected[i][2])) << "vertex " << i;
    EXPECT_EQ(face_lists(tm), (std::vector<std::vector<std::size_t>>{{0, 2, 3}}));
  }
}

TEST(Robust_file, Isolated_vertices_are_carried_through_as_the_blend_of_their_positions)
{
  // The strip's key-frames with an extra vertex in no face, inserted as vertex 5 of the files.
  Temporary_directory dir;
  const std::size_t at = 5;
  auto with_isolated_vertex = [&](Triangle_soup s, const std::array<double, 3>& p) {
    s.points.insert(s.points.begin() + std::ptrdiff_t(at), p);
    for(auto& t : s.triangles)
      for(std::size_t& c : t) c += (c >= at);
    return s;
  };
  const Triangle_soup s0 = strip(), s1 = isi_support::rolled_strip(6, 3, 3., 1., 1.5);
  const std::array<double, 3> a = {{2., 3., 4.}}, b = {{-1., 0.5, 8.}};
  write_text(dir.file("k0.off"), off_text(with_isolated_vertex(s0, a)));
  write_text(dir.file("k1.off"), off_text(with_isolated_vertex(s1, b)));
  Mesh k0, k1;
  isi_support::read_key_frame(dir.file("k0.off"), k0);
  isi_support::read_key_frame(dir.file("k1.off"), k1);
  ASSERT_EQ(num_vertices(k0), s0.points.size() + 1);
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k1);
  // The same key-frames without the isolated vertex: the other vertices must not notice it.
  const Mesh plain0 = isi_support::to_mesh<Mesh>(s0), plain1 = isi_support::to_mesh<Mesh>(s1);
  Interpolation plain(plain0);
  plain.add_key_frame(plain0);
  plain.add_key_frame(plain1);
  for(const std::vector<double>& w : {std::vector<double>{0.75, 0.25}, std::vector<double>{1.5, -0.5}}) {
    SCOPED_TRACE(w[1]);
    Mesh out(k0), plain_out(plain0);
    interpolation.blend(w, out);
    plain.blend(w, plain_out);
    const Positions P = positions(out), Q = positions(plain_out);
    ASSERT_EQ(P.cols(), Eigen::Index(s0.points.size() + 1));
    ASSERT_TRUE(all_finite(P));
    const Eigen::Vector3d blend = w[0] * Eigen::Vector3d(a[0], a[1], a[2]) + w[1] * Eigen::Vector3d(b[0], b[1], b[2]);
    EXPECT_LE((P.col(Eigen::Index(at)) - blend).norm(), 1e-12);
    double worst = 0.;
    for(Eigen::Index i = 0; i < Q.cols(); ++i) worst = (std::max)(worst, (P.col(i + (i >= Eigen::Index(at))) - Q.col(i)).norm());
    EXPECT_LE(worst, 1e-9 * bbox_diagonal(Q));
  }
}

