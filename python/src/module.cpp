// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The Python bindings (pybind11) of the package: the extension module
// isometric_shape_interpolation._isometric_shape_interpolation, re-exported by the package's
// __init__.py. Arrays are read in place through their strides, whatever their memory order;
// every result is a new float64 array (or the caller's `out`). Meshes are built from the face
// array with the same routine as the command-line tool's reader, so that the vertex, edge and
// face numbering, the anchors and therefore the results are the tool's on the same files.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Eigen_solver_traits.h>
#include <CGAL/Isometric_shape_interpolation.h>
#include <CGAL/Isometric_shape_interpolation/compute_isometry_invariant_coordinates.h>
#include <CGAL/Isometric_shape_interpolation/count_self_intersecting_face_pairs.h>
#include <CGAL/Isometric_shape_interpolation/measure_distortion.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#ifdef CGAL_ISI_HAS_CHOLMOD
#include <CGAL/Isometric_shape_interpolation/Cholmod_solver_traits.h>
#endif

#include <isi_support/errors.h>
#include <isi_support/frame_solver_names.h>
#include <isi_support/read_key_frame.h>
#include <isi_support/write_mesh.h>

#include <array>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#ifndef ISI_VERSION
#define ISI_VERSION "unknown"
#endif

namespace py = pybind11;
namespace ISI = CGAL::Isometric_interpolation;

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index Vertex_index;
typedef Mesh::Edge_index Edge_index;

constexpr const char* PACKAGE = "isometric_shape_interpolation";

// The package's exceptions as Python classes (created in the module's init).
PyObject* error_class = nullptr;
PyObject* invalid_input_class = nullptr;
PyObject* numerical_failure_class = nullptr;

[[noreturn]] void invalid(const std::string& message) { throw ISI::Invalid_input(message); }

std::string shape_text(const py::array& a)
{
  std::ostringstream out;
  out << "(";
  for(py::ssize_t d = 0; d < a.ndim(); ++d) out << (d ? ", " : "") << a.shape(d);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

std::string dtype_text(const py::array& a) { return py::str(a.dtype()).cast<std::string>(); }

/// `object` as a numpy array without copying when it is one already; a non-native byte order is
/// converted, since the readers below read the bytes as they are.
py::array as_array(py::handle object, const std::string& what)
{
  py::module_ np = py::module_::import("numpy");
  py::array a;
  try {
    a = np.attr("asarray")(object);
  } catch(py::error_already_set& e) {
    invalid(what + ": not an array (" + std::string(e.what()) + ")");
  }
  if(!a.dtype().attr("isnative").cast<bool>()) a = a.attr("astype")(a.dtype().attr("newbyteorder")("="));
  return a;
}

/// A 2-D array read in place through its strides (any memory order, also unaligned).
struct Matrix_view
{
  py::array keep; // holds the memory alive while the view is used
  const char* data = nullptr;
  py::ssize_t rows = 0, cols = 0, s0 = 0, s1 = 0;
  char kind = 'f';
  py::ssize_t itemsize = 8;

  template <typename T>
  T raw(py::ssize_t i, py::ssize_t j) const
  {
    T x;
    std::memcpy(&x, data + i * s0 + j * s1, sizeof(T));
    return x;
  }
  double real(py::ssize_t i, py::ssize_t j) const
  {
    return itemsize == 8 ? raw<double>(i, j) : double(raw<float>(i, j));
  }
  /// An integer entry; `negative` tells a negative value (returned as 0).
  std::uint64_t index(py::ssize_t i, py::ssize_t j, bool& negative) const
  {
    negative = false;
    std::int64_t s = 0;
    if(kind == 'u') {
      switch(itemsize) {
        case 1: return raw<std::uint8_t>(i, j);
        case 2: return raw<std::uint16_t>(i, j);
        case 4: return raw<std::uint32_t>(i, j);
        default: return raw<std::uint64_t>(i, j);
      }
    }
    switch(itemsize) {
      case 1: s = raw<std::int8_t>(i, j); break;
      case 2: s = raw<std::int16_t>(i, j); break;
      case 4: s = raw<std::int32_t>(i, j); break;
      default: s = raw<std::int64_t>(i, j); break;
    }
    if(s < 0) { negative = true; return 0; }
    return std::uint64_t(s);
  }
};

Matrix_view matrix_view(py::array a)
{
  Matrix_view m;
  m.keep = a;
  m.data = static_cast<const char*>(a.data());
  m.rows = a.shape(0);
  m.cols = a.ndim() > 1 ? a.shape(1) : 1;
  m.s0 = a.strides(0);
  m.s1 = a.ndim() > 1 ? a.strides(1) : 0;
  m.kind = a.dtype().kind();
  m.itemsize = a.itemsize();
  return m;
}

/// A real 2-D array of `cols` columns (any number when `cols` is 0): float64 and float32 are read
/// in place, other real dtypes (integers, float16, long double) are converted to float64.
Matrix_view real_matrix(py::handle object, const std::string& what, py::ssize_t cols)
{
  py::array a = as_array(object, what);
  const char kind = a.dtype().kind();
  if(kind != 'f' && kind != 'i' && kind != 'u')
    invalid(what + ": the dtype must be real (float64 or float32), not " + dtype_text(a));
  if(a.ndim() != 2 || (cols > 0 && a.shape(1) != cols)) {
    std::ostringstream out;
    out << what << ": expected an array of shape (n, " << (cols > 0 ? std::to_string(cols) : std::string("K"))
        << "), got shape " << shape_text(a);
    invalid(out.str());
  }
  if(!(kind == 'f' && (a.itemsize() == 8 || a.itemsize() == 4)))
    a = a.attr("astype")(py::module_::import("numpy").attr("float64"));
  return matrix_view(a);
}

/// An (n, 3) array of vertices as points; `check_finite` refuses NaN and infinities (the library
/// checks key-frames itself, with its own message).
std::vector<Point_3> read_vertices(py::handle object, const std::string& what, bool check_finite)
{
  const Matrix_view m = real_matrix(object, what, 3);
  std::vector<Point_3> points;
  points.reserve(std::size_t(m.rows));
  for(py::ssize_t i = 0; i < m.rows; ++i) {
    const double x = m.real(i, 0), y = m.real(i, 1), z = m.real(i, 2);
    if(check_finite && !(std::isfinite(x) && std::isfinite(y) && std::isfinite(z))) {
      std::ostringstream out;
      out << what << ": vertex " << i << " has a non-finite coordinate";
      invalid(out.str());
    }
    points.emplace_back(x, y, z);
  }
  return points;
}

/// An (m, 3) integer array of triangles, its indices checked against the `n` vertices when `n`
/// is given; the largest index + 1 otherwise (in `n`).
std::vector<std::vector<std::size_t>> read_faces(py::handle object, std::optional<std::size_t>& n)
{
  const std::string what = "faces";
  py::array a = as_array(object, what);
  const char kind = a.dtype().kind();
  if(a.ndim() == 2 && a.shape(1) == 4)
    invalid("faces: expected triangles, an array of shape (m, 3), got shape " + shape_text(a) +
            " (quads: split each into two triangles)");
  if(a.ndim() != 2 || a.shape(1) != 3) invalid("faces: expected an array of shape (m, 3), got shape " + shape_text(a));
  if(kind != 'i' && kind != 'u') invalid("faces: the dtype must be an integer type, not " + dtype_text(a));
  if(a.shape(0) == 0) invalid("faces: no face (an array of shape (m, 3) with m >= 1 is needed)");
  const Matrix_view m = matrix_view(a);
  std::vector<std::vector<std::size_t>> polygons(std::size_t(m.rows), std::vector<std::size_t>(3));
  std::uint64_t largest = 0;
  for(py::ssize_t f = 0; f < m.rows; ++f)
    for(py::ssize_t c = 0; c < 3; ++c) {
      bool negative = false;
      const std::uint64_t v = m.index(f, c, negative);
      std::ostringstream out;
      if(negative) {
        out << "faces: face " << f << " has a negative vertex index";
        invalid(out.str());
      }
      if(n && v >= *n) {
        out << "faces: face " << f << " refers to vertex " << v << " but there are " << *n << " vertices";
        invalid(out.str());
      }
      if(v >= std::uint64_t(std::numeric_limits<std::uint32_t>::max())) {
        out << "faces: face " << f << " refers to vertex " << v << ", beyond what a mesh can index";
        invalid(out.str());
      }
      largest = (std::max)(largest, v);
      polygons[std::size_t(f)][std::size_t(c)] = std::size_t(v);
    }
  if(!n) {
    // More vertices than the faces have corners: vertices in no face, which only an explicit
    // count can mean (and a stray huge index would allocate them all).
    if(largest + 1 > 3 * std::uint64_t(m.rows)) {
      std::ostringstream out;
      out << "faces: the largest vertex index, " << largest << ", leaves vertices in no face among only " << m.rows
          << " faces; give the key-frames or number_of_vertices if the mesh has them";
      invalid(out.str());
    }
    n = std::size_t(largest) + 1;
  }
  return polygons;
}

/// The mesh of `points` and `polygons` as the tool's reader builds it from a file: the same
/// checks (their messages prefixed "faces: " instead of a file name) and the same construction,
/// vertex i being point i (also a point in no face) and faces in order.
std::unique_ptr<Mesh> build_mesh(const std::vector<Point_3>& points, const std::vector<std::vector<std::size_t>>& polygons)
{
  try {
    isi_support::file_internal::check_triangle_soup("faces", points.size(), polygons);
  } catch(const isi_support::Key_frame_file_error& e) {
    invalid(e.what());
  }
  auto mesh = std::make_unique<Mesh>();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, *mesh);
  if(std::size_t(num_vertices(*mesh)) != points.size() || std::size_t(num_faces(*mesh)) != polygons.size())
    invalid("faces: the mesh built does not have one vertex per row of the vertices and one face per row of the faces");
  return mesh;
}

std::unique_ptr<Mesh> mesh_of(py::handle V, py::handle F, const std::string& what)
{
  std::vector<Point_3> points = read_vertices(V, what, true);
  std::optional<std::size_t> n = points.size();
  const std::vector<std::vector<std::size_t>> polygons = read_faces(F, n);
  py::gil_scoped_release release;
  return build_mesh(points, polygons);
}

py::array_t<double> new_vertex_array(std::size_t n)
{
  return py::array_t<double>({py::ssize_t(n), py::ssize_t(3)});
}

/// The caller's `out`, checked, or a new (n, 3) float64 array.
py::array_t<double> output_array(py::object out, std::size_t n)
{
  if(out.is_none()) return new_vertex_array(n);
  if(!py::isinstance<py::array>(out)) invalid("out: expected a numpy array of shape (n, 3) and dtype float64");
  py::array a = py::reinterpret_borrow<py::array>(out);
  const bool ok = a.ndim() == 2 && a.shape(0) == py::ssize_t(n) && a.shape(1) == 3 && a.dtype().kind() == 'f' &&
                  a.itemsize() == 8 && a.dtype().attr("isnative").cast<bool>() &&
                  (a.flags() & py::array::c_style) && a.writeable();
  if(!ok) {
    std::ostringstream out_text;
    out_text << "out: expected a writeable C-contiguous float64 array of shape (" << n << ", 3), got " << dtype_text(a)
             << " of shape " << shape_text(a);
    invalid(out_text.str());
  }
  return py::reinterpret_borrow<py::array_t<double>>(a);
}

std::vector<double> read_vector(py::handle object, const std::string& what)
{
  py::array a = as_array(object, what);
  const char kind = a.dtype().kind();
  if(kind != 'f' && kind != 'i' && kind != 'u') invalid(what + ": the dtype must be real, not " + dtype_text(a));
  if(a.ndim() != 1) invalid(what + ": expected a 1-dimensional sequence, got shape " + shape_text(a));
  py::array_t<double> d = a.attr("astype")(py::module_::import("numpy").attr("float64"));
  return std::vector<double>(d.data(), d.data() + d.size());
}

double read_number(py::handle object, const std::string& what)
{
  if(py::isinstance<py::bool_>(object) || !(py::isinstance<py::float_>(object) || py::isinstance<py::int_>(object) ||
                                             py::hasattr(object, "__float__")))
    throw py::type_error(what + " must be a number, not " + std::string(py::str(py::type::of(object).attr("__name__"))));
  const double x = PyFloat_AsDouble(object.ptr());
  if(x == -1. && PyErr_Occurred()) throw py::error_already_set();
  return x;
}

// ----- Property maps over plain memory, for the library's templates ------------------------

/// Writes points into an (n, 3) row-major buffer of doubles at the vertex's index.
struct Output_point_map
{
  typedef Vertex_index key_type;
  typedef Point_3 value_type;
  typedef Point_3 reference;
  typedef boost::writable_property_map_tag category;
  double* data;
  friend void put(const Output_point_map& m, Vertex_index v, const Point_3& p)
  {
    double* q = m.data + 3 * std::size_t(v);
    q[0] = p.x();
    q[1] = p.y();
    q[2] = p.z();
  }
};

/// Edge coordinates kept per edge index, as an (E, 3) row-major buffer (length, dihedral, in-plane).
struct Coordinate_map
{
  typedef Edge_index key_type;
  typedef ISI::Edge_coordinates value_type;
  typedef ISI::Edge_coordinates reference;
  typedef boost::read_write_property_map_tag category;
  double* data;
  friend void put(const Coordinate_map& m, Edge_index e, const ISI::Edge_coordinates& c)
  {
    double* q = m.data + 3 * std::size_t(e);
    q[0] = c.length;
    q[1] = c.dihedral_angle;
    q[2] = c.in_plane_angle;
  }
  friend ISI::Edge_coordinates get(const Coordinate_map& m, Edge_index e)
  {
    const double* q = m.data + 3 * std::size_t(e);
    ISI::Edge_coordinates c;
    c.length = q[0];
    c.dihedral_angle = q[1];
    c.in_plane_angle = q[2];
    return c;
  }
};

/// The painted weights of a vertex: a row of an (n, K) row-major buffer.
struct Weight_row
{
  const double* first;
  const double* last;
  const double* begin() const { return first; }
  const double* end() const { return last; }
};
struct Weight_map
{
  typedef Vertex_index key_type;
  typedef Weight_row value_type;
  typedef Weight_row reference;
  typedef boost::readable_property_map_tag category;
  const double* data;
  std::size_t K;
  friend Weight_row get(const Weight_map& m, Vertex_index v)
  {
    const double* row = m.data + m.K * std::size_t(v);
    return Weight_row{row, row + m.K};
  }
};

// ----- Options ---------------------------------------------------------------------------

typedef CGAL::Eigen_sparse_matrix<double>::EigenType Eigen_matrix;
typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen_matrix>> Ldlt;
typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen_matrix, Eigen::COLAMDOrdering<int>>> Sparse_lu;

std::vector<std::string> available_solvers()
{
  std::vector<std::string> names{"ldlt", "sparselu"};
#ifdef CGAL_ISI_HAS_CHOLMOD
  names.push_back("cholmod");
#endif
  return names;
}

/// The keyword options, in the order of the documentation.
const std::vector<std::string>& option_names()
{
  static const std::vector<std::string> names{
    "time_curve", "in_plane_angle", "placement", "refinement_iterations", "refinement_weight", "frame_solver",
    "frame_solver_tolerance", "polish", "polish_start", "polish_iterations", "polish_tolerance", "bending_weight",
    "solver", "count_self_intersections"};
  return names;
}

std::string joined(const std::vector<std::string>& names)
{
  std::string s;
  for(const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

template <typename T>
struct Choices
{
  std::vector<std::pair<std::string, T>> values;
  std::string names() const
  {
    std::vector<std::string> n;
    for(const auto& v : values) n.push_back(v.first);
    return joined(n);
  }
  T parse(const std::string& option, py::handle value) const
  {
    if(!py::isinstance<py::str>(value))
      throw py::type_error(option + " must be a string, one of " + names() + ", not " +
                           std::string(py::str(py::type::of(value).attr("__name__"))));
    const std::string s = value.cast<std::string>();
    for(const auto& v : values)
      if(v.first == s) return v.second;
    invalid(option + ": '" + s + "' is not one of " + names());
  }
  std::string name_of(T value) const
  {
    for(const auto& v : values)
      if(v.second == value) return v.first;
    return "?";
  }
};

// The tool's value names (its --help), and the lower-case names of the C++ enumerators where
// the tool has no option.
const Choices<ISI::Time_curve> time_curves{{{"linear", ISI::Time_curve::PIECEWISE_LINEAR},
                                            {"cubic", ISI::Time_curve::CATMULL_ROM}}};
const Choices<ISI::In_plane_angle> in_plane_angles{{{"consistent", ISI::In_plane_angle::CONSISTENT},
                                                    {"blended", ISI::In_plane_angle::BLENDED}}};
const Choices<ISI::Placement> placements{{{"align", ISI::Placement::KEY_FRAME_ALIGNMENT},
                                          {"anchor", ISI::Placement::ANCHOR}}};
const Choices<ISI::Frame_solver> frame_solvers{isi_support::frame_solver_choices()};
const Choices<ISI::Polish_start> polish_starts{{{"linear_in_between", ISI::Polish_start::LINEAR_IN_BETWEEN},
                                                {"key_frame_0", ISI::Polish_start::KEY_FRAME_0}}};
const Choices<ISI::Reduced_domain> reduced_domains{{{"time_curve", ISI::Reduced_domain::TIME_CURVE},
                                                    {"convex_hull", ISI::Reduced_domain::CONVEX_HULL}}};

struct Settings
{
  ISI::Options options;
  std::string solver = "ldlt";
};

bool read_flag(const std::string& option, py::handle value)
{
  if(py::isinstance<py::bool_>(value)) return value.cast<bool>();
  const std::string type = py::str(py::type::of(value).attr("__name__"));
  if(type == "bool_" || type == "bool") {
    const int truth = PyObject_IsTrue(value.ptr());
    if(truth < 0) throw py::error_already_set();
    return truth != 0;
  }
  throw py::type_error(option + " must be True or False, not " + type);
}

unsigned int read_count(const std::string& option, py::handle value, long long minimum)
{
  const std::string type = py::str(py::type::of(value).attr("__name__"));
  if(py::isinstance<py::bool_>(value) || !py::hasattr(value, "__index__"))
    throw py::type_error(option + " must be an integer, not " + type);
  const py::int_ i = value.attr("__index__")();
  const long long n = py::cast<long long>(i);
  if(n < minimum || n > 1000000000LL) {
    std::ostringstream out;
    out << option << ": " << n << " is not an integer >= " << minimum << (n > 1000000000LL ? " and <= 1e9" : "");
    invalid(out.str());
  }
  return static_cast<unsigned int>(n);
}

Settings parse_options(const py::kwargs& kwargs)
{
  Settings s;
  bool polish_given = false, polish_implied = false;
  for(const auto& item : kwargs) {
    const std::string name = py::str(item.first);
    const py::handle v = item.second;
    ISI::Options& o = s.options;
    if(name == "time_curve") o.time_curve = time_curves.parse(name, v);
    else if(name == "in_plane_angle") o.in_plane_angle = in_plane_angles.parse(name, v);
    else if(name == "placement") o.placement = placements.parse(name, v);
    else if(name == "refinement_iterations") o.refinement_iterations = read_count(name, v, 0);
    else if(name == "refinement_weight") o.refinement_weight = read_number(v, name);
    else if(name == "frame_solver") o.frame_solver = frame_solvers.parse(name, v);
    else if(name == "frame_solver_tolerance") o.frame_solver_tolerance = read_number(v, name);
    else if(name == "polish") { o.polish = read_flag(name, v); polish_given = true; }
    else if(name == "polish_start") o.polish_start = polish_starts.parse(name, v);
    else if(name == "polish_iterations") { o.polish_iterations = read_count(name, v, 1); polish_implied = true; }
    else if(name == "polish_tolerance") o.polish_tolerance = read_number(v, name);
    else if(name == "bending_weight") { o.bending_weight = read_number(v, name); polish_implied = true; }
    else if(name == "count_self_intersections") o.count_self_intersections = read_flag(name, v);
    else if(name == "solver") {
      Choices<std::string> solvers;
      for(const std::string& n : available_solvers()) solvers.values.push_back({n, n});
      s.solver = solvers.parse(name, v);
    }
    else throw py::type_error("unknown option '" + name + "'; the options are: " + joined(option_names()));
  }
  // As the tool's --polish-iterations and --bending-weight: they imply the polish unless it is
  // switched off explicitly.
  if(polish_implied && !polish_given) s.options.polish = true;
  return s;
}

// The dicts name their entries as the C++ structures name their members (a test reads the
// headers to check it).
py::dict options_dict(const Settings& s)
{
  using namespace py::literals;
  const ISI::Options& o = s.options;
  return py::dict("time_curve"_a = time_curves.name_of(o.time_curve),
                  "in_plane_angle"_a = in_plane_angles.name_of(o.in_plane_angle), "placement"_a = placements.name_of(o.placement), "refinement_iterations"_a = o.refinement_iterations,
                  "refinement_weight"_a = o.refinement_weight, "frame_solver"_a = frame_solvers.name_of(o.frame_solver),
                  "frame_solver_tolerance"_a = o.frame_solver_tolerance, "polish"_a = o.polish,
                  "polish_start"_a = polish_starts.name_of(o.polish_start), "polish_iterations"_a = o.polish_iterations,
                  "polish_tolerance"_a = o.polish_tolerance, "bending_weight"_a = o.bending_weight, "solver"_a = s.solver,
                  "count_self_intersections"_a = o.count_self_intersections);
}

py::dict report_dict(const ISI::Report& r, bool counts_self_intersections)
{
  using namespace py::literals;
  // None, as the tool's report gives null, when not counted (the C++ field is then 0).
  const py::object self_intersections =
    counts_self_intersections ? py::object(py::int_(r.number_of_self_intersecting_face_pairs)) : py::object(py::none());
  return py::dict(
    "number_of_clamped_faces"_a = r.number_of_clamped_faces, "frame_solver_iterations"_a = r.frame_solver_iterations,
    "frame_solver_used"_a = frame_solvers.name_of(r.frame_solver_used), "frame_solver_choice"_a = r.frame_solver_choice,
    "used_direct_frame_solver_fallback"_a = r.used_direct_frame_solver_fallback, "polish_iterations"_a = r.polish_iterations,
    "polish_factorizations"_a = r.polish_factorizations, "polish_solver_choice"_a = r.polish_solver_choice,
    "polish_initial_energy"_a = r.polish_initial_energy, "polish_final_energy"_a = r.polish_final_energy,
    "polish_energies"_a = r.polish_energies, "number_of_flipped_faces"_a = r.number_of_flipped_faces,
    "number_of_self_intersecting_face_pairs"_a = self_intersections, "placement_weights"_a = r.placement_weights,
    "used_reduced_model"_a = r.used_reduced_model, "reduced_model_choice"_a = r.reduced_model_choice,
    "reduced_model_is_certified"_a = r.reduced_model_is_certified,
    "reduced_model_estimated_deviation"_a = r.reduced_model_estimated_deviation);
}

py::dict reduced_report_dict(const ISI::Reduced_model_report& r)
{
  using namespace py::literals;
  return py::dict("number_of_samples"_a = r.number_of_samples, "sample_budget"_a = r.sample_budget,
                  "number_of_modes"_a = r.number_of_modes, "degrees"_a = r.degrees,
                  "estimated_max_deviation"_a = r.estimated_max_deviation, "reached_tolerance"_a = r.reached_tolerance,
                  "memory_bytes"_a = r.memory_bytes, "seconds"_a = r.seconds, "uses_reduced_solve"_a = r.uses_reduced_solve);
}

// ----- The class -------------------------------------------------------------------------

template <typename SolverTraits>
using Engine = CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, SolverTraits>;

typedef std::variant<std::unique_ptr<Engine<Ldlt>>, std::unique_ptr<Engine<Sparse_lu>>
#ifdef CGAL_ISI_HAS_CHOLMOD
                     , std::unique_ptr<Engine<ISI::Cholmod_supernodal_solver_traits>>
#endif
                     >
  Engines;

class Interpolation
{
public:
  Interpolation(py::handle F, py::handle key_frames, py::handle number_of_vertices, const py::kwargs& kwargs)
    : m_settings(parse_options(kwargs))
  {
    std::vector<py::object> frames;
    if(!key_frames.is_none()) {
      // One (n, 3) array would be iterated as n key-frames of shape (3,): refused by name. A
      // stacked (K, n, 3) array is K key-frames.
      if(py::isinstance<py::array>(key_frames) && py::reinterpret_borrow<py::array>(key_frames).ndim() != 3)
        throw py::type_error("key_frames must be a sequence of (n, 3) arrays or a (K, n, 3) array, not an array of shape " +
                             shape_text(py::reinterpret_borrow<py::array>(key_frames)));
      for(py::handle k : key_frames) frames.push_back(py::reinterpret_borrow<py::object>(k));
    }
    std::optional<std::size_t> n;
    if(!number_of_vertices.is_none()) n = read_count("number_of_vertices", number_of_vertices, 1);
    else if(!frames.empty()) n = std::size_t(real_matrix(frames.front(), "key-frame 0", 3).rows);
    const std::vector<std::vector<std::size_t>> polygons = read_faces(F, n);
    m_number_of_vertices = *n;
    {
      py::gil_scoped_release release;
      m_mesh = build_mesh(std::vector<Point_3>(*n, Point_3(0., 0., 0.)), polygons);
      make_engine();
    }
    for(const py::object& k : frames) add_key_frame(k);
  }

  void add_key_frame(py::handle V)
  {
    const std::string name = "key-frame " + std::to_string(number_of_key_frames());
    std::vector<Point_3> points = read_vertices(V, name, false);
    if(points.size() != m_number_of_vertices) {
      std::ostringstream out;
      out << name << ": " << points.size() << " vertices, but the mesh has " << m_number_of_vertices
          << " (every key-frame has the vertices of the faces' mesh, in one order)";
      invalid(out.str());
    }
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(m_mutex);
    std::copy(points.begin(), points.end(), m_mesh->points().begin());
    std::visit([&](auto& e) { e->add_key_frame(*m_mesh); }, m_engine);
  }

  /// The shape `make(engine, point_map)` writes into `out` (or a new array), made without the
  /// GIL and under the object's lock; its report kept for `report`. The inputs are read before.
  template <typename Make>
  py::array_t<double> in_between(py::object out, const Make& make)
  {
    py::array_t<double> result = output_array(out, m_number_of_vertices);
    double* data = result.mutable_data();
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(m_mutex);
    m_report = std::visit([&](auto& e) { return make(*e, Output_point_map{data}); }, m_engine);
    return result;
  }

  py::array_t<double> interpolate(py::handle t_object, py::object out)
  {
    const double t = read_number(t_object, "t");
    return in_between(out, [&](auto& e, Output_point_map m) { return e.interpolate(t, m); });
  }

  py::array_t<double> blend(py::handle weights_object, py::object out)
  {
    const std::vector<double> weights = read_vector(weights_object, "weights");
    return in_between(out, [&](auto& e, Output_point_map m) { return e.blend(weights, m); });
  }

  py::array_t<double> blend_painted(py::handle W_object, py::object out)
  {
    const std::size_t K = number_of_key_frames();
    const Matrix_view W = real_matrix(W_object, "painted weights", 0);
    if(std::size_t(W.rows) != m_number_of_vertices || std::size_t(W.cols) != K) {
      std::ostringstream text;
      text << "painted weights: expected an array of shape (" << m_number_of_vertices << ", " << K
           << "), one row per vertex and one column per key-frame, got shape (" << W.rows << ", " << W.cols << ")";
      invalid(text.str());
    }
    std::vector<double> weights(std::size_t(W.rows) * K);
    for(py::ssize_t i = 0; i < W.rows; ++i)
      for(py::ssize_t j = 0; j < W.cols; ++j) weights[std::size_t(i) * K + std::size_t(j)] = W.real(i, j);
    return in_between(out,
                      [&](auto& e, Output_point_map m) { return e.blend_painted(Weight_map{weights.data(), K}, m); });
  }

  py::array_t<double> time_weights(py::handle t_object) const
  {
    const double t = read_number(t_object, "t");
    std::vector<double> w;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(m_mutex);
      w = std::visit([&](auto& e) { return e->time_weights(t); }, m_engine);
    }
    py::array_t<double> a(py::ssize_t(w.size()));
    std::copy(w.begin(), w.end(), a.mutable_data());
    return a;
  }

  py::array_t<double> blended_coordinates(py::handle weights_object) const
  {
    const std::vector<double> weights = read_vector(weights_object, "weights");
    py::array_t<double> result({py::ssize_t(num_edges(*m_mesh)), py::ssize_t(3)});
    double* data = result.mutable_data();
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(m_mutex);
    std::visit([&](auto& e) { e->blended_coordinates(weights, Coordinate_map{data}); }, m_engine);
    return result;
  }

  py::array_t<std::int64_t> edges() const
  {
    py::array_t<std::int64_t> result({py::ssize_t(num_edges(*m_mesh)), py::ssize_t(2)});
    std::int64_t* data = result.mutable_data();
    for(Edge_index e : m_mesh->edges()) {
      data[2 * std::size_t(e)] = std::int64_t(m_mesh->vertex(e, 0));
      data[2 * std::size_t(e) + 1] = std::int64_t(m_mesh->vertex(e, 1));
    }
    return result;
  }

  py::dict precompute_reduced_model(py::handle domain, py::handle tolerance, py::handle max_samples,
                                    py::handle accept_uncertified)
  {
    ISI::Reduced_model_options o;
    o.domain = reduced_domains.parse("domain", domain);
    o.tolerance = read_number(tolerance, "tolerance");
    o.max_samples = read_count("max_samples", max_samples, 0);
    o.accept_uncertified = read_flag("accept_uncertified", accept_uncertified);
    ISI::Reduced_model_report r;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(m_mutex);
      r = std::visit([&](auto& e) { return e->precompute_reduced_model(o); }, m_engine);
    }
    return reduced_report_dict(r);
  }

  // The accessors too wait for another thread's call on this object without holding the GIL.
  bool has_reduced_model() const
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(m_mutex);
    return std::visit([](auto& e) { return e->has_reduced_model(); }, m_engine);
  }
  void clear_reduced_model()
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(m_mutex);
    std::visit([](auto& e) { e->clear_reduced_model(); }, m_engine);
  }
  std::size_t number_of_key_frames() const
  {
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(m_mutex);
    return std::visit([](auto& e) { return e->number_of_key_frames(); }, m_engine);
  }
  std::size_t number_of_connected_components() const
  {
    return std::visit([](auto& e) { return e->number_of_connected_components(); }, m_engine);
  }
  py::object report() const
  {
    std::optional<ISI::Report> r;
    {
      py::gil_scoped_release release;
      std::lock_guard<std::mutex> lock(m_mutex);
      r = m_report;
    }
    if(!r) return py::none();
    return report_dict(*r, m_settings.options.count_self_intersections);
  }
  py::dict options() const { return options_dict(m_settings); }
  std::size_t number_of_vertices() const { return m_number_of_vertices; }
  std::size_t number_of_faces() const { return num_faces(*m_mesh); }
  std::size_t number_of_edges() const { return num_edges(*m_mesh); }

  std::string repr() const
  {
    std::ostringstream out;
    out << "<" << PACKAGE << ".Interpolation: " << number_of_vertices() << " vertices, " << number_of_faces()
        << " faces, " << number_of_key_frames() << " key-frames, solver '" << m_settings.solver << "'"
        << (has_reduced_model() ? ", reduced model" : "") << ">";
    return out.str();
  }

  /// Seconds per C++ in-between at `t`, `repeats` in a row without Python in between, into one
  /// buffer (as a C++ caller writes into one output mesh): the benchmark's reference.
  /// `thread_clock`: the CPU time of the calling thread (what Python's time.thread_time() reads),
  /// which other processes' load disturbs less than the wall clock.
  double time_cpp_interpolate(double t, std::size_t repeats, bool thread_clock)
  {
    std::vector<double> buffer(3 * m_number_of_vertices);
    py::gil_scoped_release release;
    std::lock_guard<std::mutex> lock(m_mutex);
    const double start = now(thread_clock);
    std::visit(
      [&](auto& e) {
        for(std::size_t i = 0; i < repeats; ++i) m_report = e->interpolate(t, Output_point_map{buffer.data()});
      },
      m_engine);
    return (now(thread_clock) - start) / double(repeats);
  }

  static double now(bool thread_clock)
  {
#if defined(CLOCK_THREAD_CPUTIME_ID)
    if(thread_clock) {
      timespec ts;
      clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
      return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
    }
#endif
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }

private:
  void make_engine()
  {
    const std::string& s = m_settings.solver;
    if(s == "ldlt") m_engine = std::make_unique<Engine<Ldlt>>(*m_mesh, m_settings.options);
    else if(s == "sparselu") m_engine = std::make_unique<Engine<Sparse_lu>>(*m_mesh, m_settings.options);
#ifdef CGAL_ISI_HAS_CHOLMOD
    else if(s == "cholmod")
      m_engine = std::make_unique<Engine<ISI::Cholmod_supernodal_solver_traits>>(*m_mesh, m_settings.options);
#endif
    else invalid("solver: '" + s + "' is not in this build");
  }

  Settings m_settings;
  std::size_t m_number_of_vertices = 0;
  std::unique_ptr<Mesh> m_mesh; // the engine points to it: kept at one address
  Engines m_engine;
  std::optional<ISI::Report> m_report;
  // Serializes the calls on one object from several threads (they would race on its state);
  // taken after the GIL is released, so that a waiting thread never holds the GIL.
  mutable std::mutex m_mutex;
};

// ----- Functions -------------------------------------------------------------------------

/// A path as str or os.PathLike, as Python's own file functions take it.
std::string path_of(py::handle path)
{
  py::object p = py::module_::import("os").attr("fspath")(path);
  if(!py::isinstance<py::str>(p)) throw py::type_error("path must be a str or an os.PathLike of str");
  return p.cast<std::string>();
}

py::tuple read_mesh(py::handle path_object)
{
  const std::string path = path_of(path_object);
  Mesh mesh;
  {
    py::gil_scoped_release release;
    isi_support::read_key_frame(path, mesh);
  }
  py::array_t<double> V = new_vertex_array(num_vertices(mesh));
  double* v = V.mutable_data();
  for(Vertex_index x : mesh.vertices()) {
    const Point_3& p = mesh.point(x);
    v[3 * std::size_t(x)] = p.x();
    v[3 * std::size_t(x) + 1] = p.y();
    v[3 * std::size_t(x) + 2] = p.z();
  }
  py::array_t<std::int64_t> F({py::ssize_t(num_faces(mesh)), py::ssize_t(3)});
  std::int64_t* f = F.mutable_data();
  for(Mesh::Face_index x : mesh.faces()) {
    int c = 0;
    for(Vertex_index w : vertices_around_face(mesh.halfedge(x), mesh)) f[3 * std::size_t(x) + c++] = std::int64_t(w);
  }
  return py::make_tuple(V, F);
}

void write_mesh(py::handle path_object, py::handle V, py::handle F)
{
  const std::string path = path_of(path_object);
  try {
    isi_support::check_mesh_file_format(path, "path");
  } catch(const isi_support::Usage_error& e) {
    invalid(e.what());
  }
  const std::unique_ptr<Mesh> mesh = mesh_of(V, F, "vertices");
  py::gil_scoped_release release;
  isi_support::write_mesh(path, *mesh);
}

py::array_t<double> interpolate_isometrically(py::handle V_source, py::handle V_target, py::handle F, py::handle t,
                                              const py::kwargs& kwargs)
{
  py::list frames;
  frames.append(V_source);
  frames.append(V_target);
  Interpolation interpolation(F, frames, py::none(), kwargs);
  return interpolation.interpolate(t, py::none());
}

py::dict measure_distortion(py::handle V, py::handle F, py::handle target_coordinates, py::handle target_vertices)
{
  if(target_coordinates.is_none() == target_vertices.is_none())
    throw py::type_error("measure_distortion: give exactly one of target_coordinates and target_vertices");
  const std::unique_ptr<Mesh> mesh = mesh_of(V, F, "vertices");
  const std::size_t E = num_edges(*mesh);
  std::vector<double> target(3 * E);
  std::unique_ptr<Mesh> target_mesh;
  if(!target_vertices.is_none()) {
    target_mesh = mesh_of(target_vertices, F, "target_vertices");
  } else {
    const Matrix_view c = real_matrix(target_coordinates, "target_coordinates", 3);
    if(std::size_t(c.rows) != E) {
      std::ostringstream out;
      out << "target_coordinates: expected one row per edge, (" << E << ", 3), got (" << c.rows << ", 3)";
      invalid(out.str());
    }
    for(py::ssize_t i = 0; i < c.rows; ++i)
      for(py::ssize_t j = 0; j < 3; ++j) target[3 * std::size_t(i) + std::size_t(j)] = c.real(i, j);
  }
  ISI::Distortion d;
  {
    py::gil_scoped_release release;
    if(target_mesh) ISI::compute_isometry_invariant_coordinates(*target_mesh, Coordinate_map{target.data()});
    d = ISI::measure_distortion(*mesh, Coordinate_map{target.data()});
  }
  using namespace py::literals;
  return py::dict("edge_length_mean"_a = d.edge_length_mean, "edge_length_rms"_a = d.edge_length_rms,
                  "edge_length_max"_a = d.edge_length_max, "dihedral_mean"_a = d.dihedral_mean,
                  "dihedral_max"_a = d.dihedral_max, "number_of_flipped_faces"_a = d.number_of_flipped_faces);
}

py::array_t<double> isometry_invariant_coordinates(py::handle V, py::handle F)
{
  const std::unique_ptr<Mesh> mesh = mesh_of(V, F, "vertices");
  py::array_t<double> result({py::ssize_t(num_edges(*mesh)), py::ssize_t(3)});
  double* data = result.mutable_data();
  py::gil_scoped_release release;
  ISI::compute_isometry_invariant_coordinates(*mesh, Coordinate_map{data});
  return result;
}

std::size_t count_self_intersecting_face_pairs(py::handle V, py::handle F)
{
  const std::unique_ptr<Mesh> mesh = mesh_of(V, F, "vertices");
  py::gil_scoped_release release;
  return ISI::count_self_intersecting_face_pairs(*mesh);
}

PyObject* new_exception(py::module_& m, const char* name, PyObject* bases, const char* doc)
{
  const std::string qualified = std::string(PACKAGE) + "." + name;
  PyObject* e = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if(e == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(e)); // the module keeps a reference
  return e;
}

} // namespace

#include "docstrings.h"

PYBIND11_MODULE(_isometric_shape_interpolation, m)
{
  // Every docstring starts with its own Python signature: pybind11's, with C++ types such as
  // "handle" and the extension's module path, would only add noise to help().
  py::options options;
  options.disable_function_signatures();
  m.doc() = doc::module;
  m.attr("__version__") = ISI_VERSION;
  m.attr("SOLVERS") = py::tuple(py::cast(available_solvers()));
  m.attr("OPTION_NAMES") = py::tuple(py::cast(option_names()));

  error_class = new_exception(m, "Error", PyExc_Exception, doc::error);
  {
    py::tuple bases = py::make_tuple(py::handle(error_class), py::handle(PyExc_ValueError));
    invalid_input_class = new_exception(m, "InvalidInput", bases.ptr(), doc::invalid_input);
  }
  {
    py::tuple bases = py::make_tuple(py::handle(error_class), py::handle(PyExc_RuntimeError));
    numerical_failure_class = new_exception(m, "NumericalFailure", bases.ptr(), doc::numerical_failure);
  }
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if(p) std::rethrow_exception(p);
    } catch(const ISI::Invalid_input& e) {
      PyErr_SetString(invalid_input_class, e.what());
    } catch(const ISI::Numerical_failure& e) {
      PyErr_SetString(numerical_failure_class, e.what());
    } catch(const ISI::Error& e) {
      PyErr_SetString(error_class, e.what());
    } catch(const isi_support::Key_frame_file_error& e) {
      PyErr_SetString(invalid_input_class, e.what());
    } catch(const isi_support::Write_error& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  py::class_<Interpolation> c(m, "Interpolation", doc::interpolation);
  c.def(py::init([](py::handle F, py::handle key_frames, py::handle number_of_vertices, const py::kwargs& kwargs) {
          return std::make_unique<Interpolation>(F, key_frames, number_of_vertices, kwargs);
        }),
        py::arg("F"),
        py::arg("key_frames") = py::tuple(), py::arg("number_of_vertices") = py::none(), doc::init)
    .def("add_key_frame", &Interpolation::add_key_frame, py::arg("V"), doc::add_key_frame)
    .def("interpolate", &Interpolation::interpolate, py::arg("t"), py::kw_only(), py::arg("out") = py::none(),
         doc::interpolate)
    .def("blend", &Interpolation::blend, py::arg("weights"), py::kw_only(), py::arg("out") = py::none(), doc::blend)
    .def("blend_painted", &Interpolation::blend_painted, py::arg("W"), py::kw_only(), py::arg("out") = py::none(),
         doc::blend_painted)
    .def("time_weights", &Interpolation::time_weights, py::arg("t"), doc::time_weights)
    .def("blended_coordinates", &Interpolation::blended_coordinates, py::arg("weights"), doc::blended_coordinates)
    .def("precompute_reduced_model", &Interpolation::precompute_reduced_model, py::kw_only(),
         // The C++ defaults, so that the two cannot drift apart.
         py::arg("domain") = reduced_domains.name_of(ISI::Reduced_model_options().domain),
         py::arg("tolerance") = ISI::Reduced_model_options().tolerance,
         py::arg("max_samples") = ISI::Reduced_model_options().max_samples,
         py::arg("accept_uncertified") = ISI::Reduced_model_options().accept_uncertified,
         doc::precompute_reduced_model)
    .def("clear_reduced_model", &Interpolation::clear_reduced_model, doc::clear_reduced_model)
    .def_property_readonly("has_reduced_model", &Interpolation::has_reduced_model, doc::has_reduced_model)
    .def_property_readonly("number_of_key_frames", &Interpolation::number_of_key_frames, doc::number_of_key_frames)
    .def_property_readonly("number_of_vertices", &Interpolation::number_of_vertices, doc::number_of_vertices)
    .def_property_readonly("number_of_faces", &Interpolation::number_of_faces, doc::number_of_faces)
    .def_property_readonly("number_of_edges", &Interpolation::number_of_edges, doc::number_of_edges)
    .def_property_readonly("number_of_connected_components", &Interpolation::number_of_connected_components,
                           doc::number_of_connected_components)
    .def_property_readonly("edges", &Interpolation::edges, doc::edges)
    .def_property_readonly("report", &Interpolation::report, doc::report)
    .def_property_readonly("options", &Interpolation::options, doc::options)
    .def("__repr__", &Interpolation::repr);
  c.attr("__module__") = PACKAGE;

  m.def("read_mesh", &read_mesh, py::arg("path"), doc::read_mesh);
  m.def("write_mesh", &write_mesh, py::arg("path"), py::arg("V"), py::arg("F"), doc::write_mesh);
  m.def("interpolate_isometrically", &interpolate_isometrically, py::arg("V_source"), py::arg("V_target"),
        py::arg("F"), py::arg("t"), doc::interpolate_isometrically);
  m.def("measure_distortion", &measure_distortion, py::arg("V"), py::arg("F"), py::kw_only(),
        py::arg("target_coordinates") = py::none(), py::arg("target_vertices") = py::none(), doc::measure_distortion);
  m.def("isometry_invariant_coordinates", &isometry_invariant_coordinates, py::arg("V"), py::arg("F"),
        doc::isometry_invariant_coordinates);
  m.def("count_self_intersecting_face_pairs", &count_self_intersecting_face_pairs, py::arg("V"), py::arg("F"),
        doc::count_self_intersecting_face_pairs);
  m.def(
    "_time_cpp_interpolate",
    [](Interpolation& i, double t, std::size_t repeats, const std::string& clock) {
      if(clock != "wall" && clock != "thread") invalid("clock: '" + clock + "' is not one of wall, thread");
      return i.time_cpp_interpolate(t, repeats == 0 ? 1 : repeats, clock == "thread");
    },
    py::arg("interpolation"), py::arg("t"), py::arg("repeats") = 10, py::arg("clock") = "wall",
    "_time_cpp_interpolate(interpolation, t, repeats=10, clock=\"wall\") -> float\n\n"
    "Seconds per in-between of the C++ call alone (repeats in a row, GIL released, one output buffer), by the "
    "wall clock or the calling thread's CPU clock (clock=\"thread\", as time.thread_time()): the reference of "
    "benchmark/Isometric_shape_interpolation/python_overhead.py. Not part of the API.");
}
