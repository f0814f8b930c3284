// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// Bad input: every case raises CGAL::Isometric_interpolation::Invalid_input with a message naming
// the problem and where it is; the example program interpolate_two_meshes exits with status 2
// on bad input and writes nothing. The key-frame files of the command-line tool are tested in
// test_key_frame_files.cpp, an executable of its own (the suites Bad_file, Good_file and
// Robust_file).
//
// The bad inputs and their tests (here, in test_key_frame_files.cpp for Bad_file.*, Good_file.*
// and Robust_file.*, unless named otherwise; tool_* are the ctest cases of
// demo/Isometric_shape_interpolation/tests/test_tool.sh; the manual's section isi_errors says
// what each refusal means):
//
//
// | input                                          | tests                                                    |
// |------------------------------------------------|----------------------------------------------------------|
// | missing, empty, truncated or non-mesh file     | Bad_file.Missing_empty_not_a_mesh_no_faces, Bad_file.Truncated_files, |
// |                                                | Example_program.Returns_two_and_writes_nothing_on_bad_input,    |
// |                                                | tool_missing_file, tool_empty_file, tool_truncated_file, |
// |                                                | tool_non_mesh_file                                       |
// | header counts above the data, negative or      | Bad_file.Header_counts_larger_than_the_data,                  |
// | out-of-range indices, 10^12 declared elements  | Bad_file.Negative_and_out_of_range_indices,                   |
// |                                                | Bad_file.Non_triangle_face_and_bad_index, Bad_file.Obj_files,  |
// |                                                | Bad_file.Huge_declared_counts_are_refused_without_allocating   |
// | PLY data or headers that crash CGAL's reader,  | Bad_file.Ply_list_counts_are_checked_before_cgal_resizes_a_list_to_them, |
// | exhaust memory or are misread; malformed OBJ   | Bad_file.Ply_cut_short_is_refused_where_it_ends,                |
// | corners; binary STL with a 'solid' header, cut | Bad_file.Ply_headers_cgals_reader_would_crash_on_or_misread,     |
// | (found by fuzzing, see fuzz/)                  | Bad_file.Obj_corners_and_vertex_lines_are_checked_in_full,       |
// |                                                | Bad_file.Binary_stl_whose_header_says_solid_cut_short           |
// | quads or polygons                              | Bad_mesh.Non_triangle_face, Bad_file.Non_triangle_face_and_bad_index, |
// |                                                | Bad_file.Obj_files, Bad_file.Stl_files                     |
// | other vertex count, face count or face lists   | Bad_key_frame.Different_vertex_count,                      |
// |                                                | Bad_key_frame.Different_face_count_names_the_first_differing_face, |
// |                                                | Bad_key_frame.Different_connectivity, tool_mismatched_connectivity |
// | NaN or infinite coordinates                    | Bad_key_frame.Non_finite_coordinates, Bad_file.Non_finite_coordinate, |
// |                                                | Bad_file.Obj_files, Bad_file.Stl_files, tool_no_partial_output |
// | zero-area or collinear face; sliver            | Bad_key_frame.Zero_area_face, tool_no_partial_output;      |
// |                                                | Robustness.Sliver_faces_work_and_give_finite_output (test_properties.cpp) |
// | non-manifold edge or vertex, inconsistent      | Bad_file.Inconsistent_orientation_non_manifold_edge_and_vertex |
// | orientation                                    |                                                          |
// | isolated vertices: carried through, kept in    | Robust_file.Isolated_vertices_are_kept_in_file_order,          |
// | file order, placed at the blend of positions   | Robust_file.Isolated_vertices_are_carried_through_as_the_blend_of_their_positions, |
// |                                                | tool_isolated_vertex                                     |
// | several components, open boundaries, one or    | Robustness.Single_triangle_two_triangles_open_boundaries_and_several_components_work |
// | two triangles                                  | (test_properties.cpp); Round_trip.*, Key_frames.Each_component_is_placed_on_its_own (test_core.cpp) |
// | extreme extrapolation (t = +-10, weights 5/-4) | Robustness.Extreme_extrapolation_is_finite_and_counts_clamped_faces, |
// |                                                | Properties.Random_meshes_and_rigid_motions (test_properties.cpp), |
// |                                                | Options.Extrapolation_clamps_faces_and_never_gives_nan (test_core.cpp), tool_weights |
// | mirror-image key-frames (goast/hyperbolic)     | Real_data.Mirror_image_key_frames_give_finite_in_betweens_with_the_documented_error |
// |                                                | (test_real_data.cpp)                                     |
// | output in a missing or read-only directory     | tool_missing_output_directory, tool_read_only_output_directory, |
// |                                                | tool_no_partial_output, Example_program.Returns_two_and_writes_nothing_on_bad_input |
// | more data than the header declares (OFF, PLY)  | Bad_file.More_data_than_the_header_declares_is_refused          |
// | PLY float or double coordinates read into a    | Robust_file.Ply_coordinates_of_either_type_read_into_float_and_double_meshes |
// | float or double mesh (CGAL's reader crashed)   |                                                          |

#include "test_support.h"

#include "test_support.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gmock/gmock.h>

#include <limits>
#include <sys/wait.h>

using namespace ISI_test;
using ::testing::AllOf;
using ::testing::HasSubstr;

namespace {

const double NaN = std::numeric_limits<double>::quiet_NaN();
const double INF = std::numeric_limits<double>::infinity();

/// The message of the Invalid_input that `f` throws (see message_of()).
template <typename F>
std::string error_message(F f)
{
  return message_of<ISI::Invalid_input>(f);
}

/// A strip with a moved vertex.
Mesh moved(std::size_t vertex, double x, double y, double z)
{
  Triangle_soup s = strip();
  s.points[vertex] = {x, y, z};
  return isi_support::to_mesh<Mesh>(s);
}

/// An interpolation of the strip with two key-frames.
struct Two_keys
{
  Mesh k0 = strip_mesh();
  Mesh k1 = isi_support::to_mesh<Mesh>(isi_support::rolled_strip(6, 3, 3., 1., 1.5));
  Interpolation interpolation{k0};
  Two_keys()
  {
    interpolation.add_key_frame(k0);
    interpolation.add_key_frame(k1);
  }
};

} // namespace

// =============================================================================================
// Meshes and key-frames

TEST(Bad_mesh, Non_triangle_face)
{
  Mesh tm;
  std::vector<Mesh::Vertex_index> v;
  for(const auto& p : std::vector<Point_3>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}})
    v.push_back(tm.add_vertex(p));
  tm.add_face(v[0], v[4], v[1]); // face 0: a triangle
  tm.add_face(v[0], v[1], v[2], v[3]); // face 1: a quad
  const std::string m = error_message([&] { Interpolation interpolation(tm); });
  EXPECT_THAT(m, AllOf(HasSubstr("face 1"), HasSubstr("4 vertices"), HasSubstr("triangle")));
  EXPECT_THAT(error_message([&] { coordinates_of(tm); }), HasSubstr("face 1"));
}

TEST(Bad_mesh, No_face)
{
  Mesh tm;
  tm.add_vertex(Point_3(0, 0, 0));
  EXPECT_THAT(error_message([&] { Interpolation interpolation(tm); }), HasSubstr("no faces"));
}

TEST(Bad_key_frame, Different_vertex_count)
{
  const Mesh k0 = strip_mesh();
  Mesh k1 = strip_mesh();
  k1.add_vertex(Point_3(5, 5, 5));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  const std::string m = error_message([&] { interpolation.add_key_frame(k1); });
  EXPECT_THAT(m, AllOf(HasSubstr("key-frame 1"), HasSubstr("connectivity"), HasSubstr("vertices")));
  EXPECT_EQ(interpolation.number_of_key_frames(), 1u) << "a refused key-frame must not be added";
}

TEST(Bad_key_frame, Different_connectivity)
{
  // Same vertices and face count; one quad's diagonal flipped.
  Triangle_soup s = strip();
  const std::size_t a = s.triangles[4][0], b = s.triangles[4][1], c = s.triangles[4][2], d = s.triangles[5][2];
  s.triangles[4] = {a, b, d};
  s.triangles[5] = {b, c, d};
  const Mesh k0 = strip_mesh(), k1 = isi_support::to_mesh<Mesh>(s);
  ASSERT_EQ(num_faces(k1), num_faces(k0));
  ASSERT_EQ(num_vertices(k1), num_vertices(k0));
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  const std::string m = error_message([&] { interpolation.add_key_frame(k1); });
  EXPECT_THAT(m, AllOf(HasSubstr("key-frame 1"), HasSubstr("face 4")));
  // The one-call function refuses it too and leaves its output untouched.
  Mesh out = strip_mesh();
  const Positions before = positions(out);
  EXPECT_THAT(error_message([&] { ISI::interpolate_isometrically(k0, k1, 0.5, out); }), HasSubstr("face 4"));
  EXPECT_EQ(max_distance(positions(out), before), 0.);
}

TEST(Bad_key_frame, Different_face_count_names_the_first_differing_face)
{
  // The strip without one interior face (all its corners interior, so the rest stays manifold):
  // the face lists agree up to that face.
  const Mesh k0 = strip_mesh();
  std::size_t removed = 0;
  for(Mesh::Face_index f : k0.faces()) {
    bool is_interior = true;
    for(Mesh::Vertex_index v : vertices_around_face(k0.halfedge(f), k0)) is_interior = is_interior && !k0.is_border(v);
    if(is_interior) break;
    ++removed;
  }
  ASSERT_LT(removed, num_faces(k0));
  Triangle_soup s = strip();
  s.triangles.erase(s.triangles.begin() + std::ptrdiff_t(removed));
  const Mesh holed = isi_support::to_mesh<Mesh>(s);
  ASSERT_EQ(num_vertices(holed), num_vertices(k0));
  ASSERT_EQ(num_faces(holed) + 1, num_faces(k0));
  const std::string face = "face " + std::to_string(removed);
  // A key-frame with one face less, given third.
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  interpolation.add_key_frame(k0);
  EXPECT_THAT(error_message([&] { interpolation.add_key_frame(holed); }),
              AllOf(HasSubstr("key-frame 2"), HasSubstr("35 faces"), HasSubstr("36"), HasSubstr(face)));
  EXPECT_EQ(interpolation.number_of_key_frames(), 2u);
  // A key-frame with one face more.
  Interpolation other(holed);
  EXPECT_THAT(error_message([&] { other.add_key_frame(k0); }),
              AllOf(HasSubstr("key-frame 0"), HasSubstr("36 faces"), HasSubstr("35"), HasSubstr(face)));
  // Without its last face (a corner of the strip, whose vertex is then in no face): the faces
  // agree as far as both go, and the first differing face is the one only the reference has.
  Triangle_soup shorter = strip();
  shorter.triangles.pop_back();
  const Mesh k_shorter = isi_support::to_mesh<Mesh>(shorter);
  EXPECT_THAT(error_message([&] { interpolation.add_key_frame(k_shorter); }),
              AllOf(HasSubstr("key-frame 2"), HasSubstr("35 faces"), HasSubstr("face 35")));
}

TEST(Bad_key_frame, Non_finite_coordinates)
{
  const Mesh k0 = strip_mesh();
  for(double bad : {NaN, INF, -INF}) {
    SCOPED_TRACE(bad);
    Interpolation interpolation(k0);
    interpolation.add_key_frame(k0);
    const Mesh k1 = moved(5, 0.5, bad, 0.);
    EXPECT_THAT(error_message([&] { interpolation.add_key_frame(k1); }),
                AllOf(HasSubstr("key-frame 1"), HasSubstr("vertex 5"), HasSubstr("non-finite")));
    // Through a vertex point map of the reference mesh.
    EXPECT_THAT(error_message([&] { interpolation.add_key_frame(get(CGAL::vertex_point, k1)); }),
                AllOf(HasSubstr("key-frame 1"), HasSubstr("vertex 5"), HasSubstr("non-finite")));
    EXPECT_EQ(interpolation.number_of_key_frames(), 1u);
    EXPECT_THAT(error_message([&] { coordinates_of(k1); }), HasSubstr("vertex 5"));
  }
}

TEST(Bad_key_frame, Zero_area_face)
{
  // Vertex 8 moved onto the line through two other corners of face f: find a face using it.
  Triangle_soup s = strip();
  std::size_t f = 0;
  while(s.triangles[f][0] != 8 && s.triangles[f][1] != 8 && s.triangles[f][2] != 8) ++f;
  std::size_t others[2], n = 0;
  for(std::size_t c : s.triangles[f]) if(c != 8) others[n++] = c;
  for(int i = 0; i < 3; ++i) s.points[8][i] = 0.5 * (s.points[others[0]][i] + s.points[others[1]][i]);
  const Mesh k0 = strip_mesh(), k1 = isi_support::to_mesh<Mesh>(s);
  Interpolation interpolation(k0);
  interpolation.add_key_frame(k0);
  const std::string m = error_message([&] { interpolation.add_key_frame(k1); });
  EXPECT_THAT(m, AllOf(HasSubstr("key-frame 1"), HasSubstr("face " + std::to_string(f)), HasSubstr("zero area")));
  // The reference's own key-frame is checked too (it is key-frame 0).
  Interpolation other(k1);
  EXPECT_THAT(error_message([&] { other.add_key_frame(k1); }), AllOf(HasSubstr("key-frame 0"), HasSubstr("zero area")));
  // Coinciding vertices are zero-area faces as well.
  const Mesh k2 = moved(8, s.points[others[0]][0], s.points[others[0]][1], s.points[others[0]][2]);
  EXPECT_THAT(error_message([&] { interpolation.add_key_frame(k2); }), HasSubstr("zero area"));
}

TEST(Bad_key_frame, Output_mesh_with_other_connectivity)
{
  Two_keys c;
  Mesh out = c.k0;
  out.add_vertex(Point_3(0, 0, 0));
  EXPECT_THAT(error_message([&] { c.interpolation.interpolate(0.5, out); }), HasSubstr("the output mesh"));
}

// =============================================================================================
// Weights, time, options, coordinates

TEST(Bad_weights, Empty_non_finite_wrong_count_not_summing_to_one)
{
  Two_keys c;
  Mesh out = c.k0;
  auto vpm = get(CGAL::vertex_point, out);
  EXPECT_THAT(error_message([&] { c.interpolation.blend({}, out); }), HasSubstr("none given"));
  EXPECT_THAT(error_message([&] { c.interpolation.blend({0.5, NaN}, out); }),
              AllOf(HasSubstr("weight 1"), HasSubstr("not finite")));
  EXPECT_THAT(error_message([&] { c.interpolation.blend({INF, 0.5}, vpm); }),
              AllOf(HasSubstr("weight 0"), HasSubstr("not finite")));
  EXPECT_THAT(error_message([&] { c.interpolation.blend({0.2, 0.3, 0.5}, out); }),
              AllOf(HasSubstr("3 weights"), HasSubstr("2 key-frames")));
  EXPECT_THAT(error_message([&] { c.interpolation.blend({1.}, vpm); }), AllOf(HasSubstr("1 weights"), HasSubstr("2 key-frames")));
  EXPECT_THAT(error_message([&] { c.interpolation.blend({0.5, 0.6}, out); }), AllOf(HasSubstr("sum to 1.1"), HasSubstr("not to 1")));
  // The sum as the shortest decimal that reads back as it, not 17 digits of its binary value.
  EXPECT_THAT(error_message([&] { c.interpolation.blend({0.4, 0.5}, out); }), HasSubstr("they sum to 0.9, not to 1"));
  EXPECT_THAT(error_message([&] { c.interpolation.blend({0.5, 0.49999999}, out); }), HasSubstr("sum to 0.99999999"));
  EXPECT_THAT(error_message([&] { blended_coordinates(c.interpolation, c.k0, {0.5, 0.6}); }), HasSubstr("sum to"));
  EXPECT_THAT(error_message([&] { blended_coordinates(c.interpolation, c.k0, {0.5}); }), HasSubstr("1 weights"));
  EXPECT_THAT(error_message([&] { ISI::check_blend_weights({0.5, 0.6}, 2); }), HasSubstr("sum to"));
  EXPECT_NO_THROW(ISI::check_blend_weights({1.5, -0.5}, 2));
  // A refused blend leaves the output untouched.
  Mesh untouched = c.k0;
  const Positions before = positions(untouched);
  error_message([&] { c.interpolation.blend({0.5, 0.6}, untouched); });
  EXPECT_EQ(max_distance(positions(untouched), before), 0.);
}

TEST(Bad_weights, No_key_frame)
{
  const Mesh k0 = strip_mesh();
  Interpolation interpolation(k0);
  Mesh out = k0;
  EXPECT_THAT(error_message([&] { interpolation.interpolate(0.5, out); }), HasSubstr("no key-frame"));
  EXPECT_THAT(error_message([&] { interpolation.blend({1.}, out); }), HasSubstr("no key-frame"));
}

TEST(Bad_time, Non_finite_time)
{
  Two_keys c;
  Mesh out = c.k0;
  for(double t : {NaN, INF, -INF}) {
    EXPECT_THAT(error_message([&] { c.interpolation.interpolate(t, out); }), HasSubstr("invalid time parameter"));
    EXPECT_THAT(error_message([&] { c.interpolation.interpolate(t, get(CGAL::vertex_point, out)); }), HasSubstr("not finite"));
    EXPECT_THAT(error_message([&] { c.interpolation.time_weights(t); }), HasSubstr("invalid time parameter"));
    EXPECT_THAT(error_message([&] { ISI::interpolate_isometrically(c.k0, c.k1, t, out); }), HasSubstr("time"));
  }
}

TEST(Bad_options, Anchor_faces)
{
  const Mesh tm = strip_mesh(); // one component, 36 faces
  auto face = [](const Mesh& m, std::size_t i) { return *std::next(faces(m).begin(), std::ptrdiff_t(i)); };
  typedef std::vector<Mesh::Face_index> Faces;
  const Mesh other = isi_support::to_mesh<Mesh>(concatenated(strip(), strip()));
  EXPECT_THAT(error_message([&] { Interpolation i(tm, Faces{face(other, 50)}, Options()); }),
              AllOf(HasSubstr("anchor faces"), HasSubstr("not a face of the mesh")));
  EXPECT_THAT(error_message([&] { Interpolation i(tm, Faces{face(tm, 1), face(tm, 2)}, Options()); }),
              AllOf(HasSubstr("2 anchor faces"), HasSubstr("1 connected components")));
  // Two components, both anchors in the first.
  const Triangle_soup two = concatenated(strip(), translated(strip(), 0., 5., 0.));
  const Mesh tm2 = isi_support::to_mesh<Mesh>(two);
  EXPECT_THAT(error_message([&] { Interpolation i(tm2, Faces{face(tm2, 3), face(tm2, 7)}, Options()); }),
              AllOf(HasSubstr("face 7"), HasSubstr("already has an anchor face")));
  EXPECT_NO_THROW(Interpolation i(tm2, Faces{face(tm2, 3), face(tm2, 40)}, Options()));
}

TEST(Bad_options, Refinement_weight)
{
  const Mesh tm = strip_mesh();
  for(double w : {0., -1., NaN, INF}) {
    Options options;
    options.refinement_weight = w;
    EXPECT_THAT(error_message([&] { Interpolation i(tm, options); }), HasSubstr("refinement_weight"));
  }
}

TEST(Bad_coordinates, Non_finite_coordinates_and_target_lengths)
{
  Two_keys c;
  Mesh out = c.k0;
  Coordinates x = key_frame_coordinates(c.interpolation, c.k0, 1);
  std::size_t interior = 0;
  while(x.is_border[interior]) ++interior;
  x.dihedral_angles[interior] = NaN;
  EXPECT_THAT(error_message([&] { reconstruct(c.interpolation, c.k0, x, get(CGAL::vertex_point, out)); }),
              AllOf(HasSubstr("edge " + std::to_string(interior)), HasSubstr("non-finite")));
  x = key_frame_coordinates(c.interpolation, c.k0, 1);
  x.lengths[3] = INF;
  EXPECT_THAT(error_message([&] { reconstruct(c.interpolation, c.k0, x, get(CGAL::vertex_point, out)); }),
              AllOf(HasSubstr("edge 3"), HasSubstr("non-finite")));
  // A distortion needs positive finite target lengths (it divides by them).
  x = key_frame_coordinates(c.interpolation, c.k0, 1);
  x.lengths[5] = 0.;
  EXPECT_THAT(error_message([&] { distortion(c.k1, x); }), AllOf(HasSubstr("edge 5"), HasSubstr("target length")));
}

// =============================================================================================
// The example program interpolate_two_meshes

#ifdef ISI_INTERPOLATE_TWO_MESHES

namespace {

/// Runs interpolate_two_meshes with `arguments` and returns its exit status (-1 if it did not exit).
int run_example(const std::string& arguments)
{
  const std::string command = std::string("\"") + ISI_INTERPOLATE_TWO_MESHES + "\" " + arguments + " 2>&1";
  std::cout << "running: " << command << std::endl;
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string in_quotes(const std::string& s) { return "\"" + s + "\""; }

struct Example_files
{
  Temporary_directory dir;
  std::string source = dir.file("source.off"), target = dir.file("target.ply"), output = dir.file("out.obj");
  Example_files()
  {
    const Mesh k0 = isi_support::to_mesh<Mesh>(isi_support::rolled_strip(20, 4, 4., 1., 0.));
    const Mesh k1 = isi_support::to_mesh<Mesh>(isi_support::rolled_strip(20, 4, 4., 1., 1.5 * PI));
    EXPECT_TRUE(CGAL::IO::write_polygon_mesh(source, k0, CGAL::parameters::stream_precision(17)));
    EXPECT_TRUE(CGAL::IO::write_polygon_mesh(target, k1, CGAL::parameters::stream_precision(17)));
  }
  /// No output file, nor any temporary left behind.
  bool wrote_nothing() const
  {
    for(const auto& entry : std::filesystem::directory_iterator(dir.path()))
      if(entry.path().string() != source && entry.path().string() != target && entry.path().string() != output &&
         entry.path().filename().string().rfind("bad", 0) != 0) {
        std::cout << "left behind: " << entry.path() << std::endl;
        return false;
      }
    return !std::filesystem::exists(output);
  }
};

} // namespace

TEST(Example_program, Interpolates_a_good_pair)
{
  Example_files files;
  ASSERT_EQ(run_example(in_quotes(files.source) + " " + in_quotes(files.target) + " 0.5 " + in_quotes(files.output)), 0);
  ASSERT_TRUE(std::filesystem::exists(files.output));
  Mesh out, k0;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(files.output, out));
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(files.source, k0));
  ASSERT_EQ(num_vertices(out), num_vertices(k0));
  ASSERT_EQ(num_faces(out), num_faces(k0));
  // It is the in-between of the library, not a copy of an input.
  Mesh k1, expected;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(files.target, k1));
  ISI::interpolate_isometrically(k0, k1, 0.5, expected);
  EXPECT_LE(max_distance(positions(out), positions(expected)), 1e-9 * bbox_diagonal(positions(k0)));
  // No temporary file is left next to the output.
  std::size_t n = 0;
  for(const auto& entry : std::filesystem::directory_iterator(files.dir.path())) { (void)entry; ++n; }
  EXPECT_EQ(n, 3u);
}

TEST(Example_program, Returns_two_and_writes_nothing_on_bad_input)
{
  Example_files files;
  const std::string out = in_quotes(files.output);
  const std::string bad_orientation = files.dir.file("bad_orientation.off");
  write_text(bad_orientation, "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n3 0 1 2\n3 0 1 3\n");
  const std::string other_connectivity = files.dir.file("bad_other.off");
  write_text(other_connectivity, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string empty = files.dir.file("bad_empty.off");
  write_text(empty, "");

  EXPECT_EQ(run_example(in_quotes(files.dir.file("missing.off")) + " " + in_quotes(files.target) + " 0.5 " + out), 2);
  EXPECT_TRUE(files.wrote_nothing());
  EXPECT_EQ(run_example(in_quotes(files.source) + " " + in_quotes(bad_orientation) + " 0.5 " + out), 2);
  EXPECT_TRUE(files.wrote_nothing());
  EXPECT_EQ(run_example(in_quotes(files.source) + " " + in_quotes(other_connectivity) + " 0.5 " + out), 2);
  EXPECT_TRUE(files.wrote_nothing());
  EXPECT_EQ(run_example(in_quotes(empty) + " " + in_quotes(files.target) + " 0.5 " + out), 2);
  EXPECT_TRUE(files.wrote_nothing());
  EXPECT_EQ(run_example(in_quotes(files.source) + " " + in_quotes(files.target) + " nan " + out), 2);
  EXPECT_TRUE(files.wrote_nothing());
  EXPECT_EQ(run_example(in_quotes(files.source) + " " + in_quotes(files.target) + " 0.5x " + out), 2);
  EXPECT_TRUE(files.wrote_nothing());
  EXPECT_EQ(run_example(in_quotes(files.source) + " " + in_quotes(files.target) + " 0.5"), 2);
  EXPECT_TRUE(files.wrote_nothing());
  // An output format it cannot write.
  EXPECT_EQ(run_example(in_quotes(files.source) + " " + in_quotes(files.target) + " 0.5 " + in_quotes(files.dir.file("out.xyz"))), 2);
  EXPECT_TRUE(files.wrote_nothing());
  EXPECT_FALSE(std::filesystem::exists(files.dir.file("out.xyz")));
}

#else

TEST(Example_program, Not_built)
{
  GTEST_SKIP() << "interpolate_two_meshes is not built (ISI_BUILD_EXAMPLES=OFF): skipping its tests";
}

#endif
