// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Isometric_shape_interpolation authors

// The interchangeable numerical paths give the same results: conjugate-gradient and direct
// frame solves, sequential and TBB runs, Eigen and CHOLMOD factorizations; and the nonlinear
// polish does what it promises (monotone energy, key-frames kept, finite outputs).

#include "test_support.h"

#include <CGAL/Isometric_shape_interpolation/internal/Nonlinear_polish.h>
#ifdef CGAL_ISI_HAS_CHOLMOD
#include <CGAL/Isometric_shape_interpolation/Cholmod_solver_traits.h>
#endif

#include <iostream>
#include <thread>

#if defined(__has_include)
#if __has_include(<dlfcn.h>)
#include <dlfcn.h>
#define ISI_TEST_CAN_LOOK_UP_THREAD_CONTROLS 1
#endif
#endif
#ifndef ISI_TEST_CAN_LOOK_UP_THREAD_CONTROLS
#define ISI_TEST_CAN_LOOK_UP_THREAD_CONTROLS 0
#endif

using namespace ISI_test;

namespace {

struct Key_frame_pair
{
  std::string name;
  Triangle_soup a, b;
};

/// A square grid rolled about y (A) or about x (B): the two rolls are isometric to the flat
/// square, their blend is doubly curved and has no isometric realisation.
Triangle_soup rolled_square(std::size_t n, double roll, bool about_x)
{
  if(!about_x) return isi_support::rolled_strip(n, n, 1., 1., roll);
  Triangle_soup s = isi_support::rolled_strip(n, n, 1., 1., 0.); // flat: points (u, v, 0)
  const double R = 1. / roll;
  for(auto& p : s.points) {
    const double v = p[1];
    p[1] = R * std::sin(v / R);
    p[2] = R * (1. - std::cos(v / R));
  }
  return s;
}

std::vector<Key_frame_pair> cases()
{
  using namespace isi_support;
  std::vector<Key_frame_pair> c;
  c.push_back({"tube bent by 270 degrees", bent_tube(16, 48, 0.5, 10., 0.), bent_tube(16, 48, 0.5, 10., 1.5 * PI)});
  c.push_back({"twisted bar", twisted_bar(40, 1., 10., 0.), twisted_bar(40, 1., 10., PI)});
  c.push_back({"strip rolled", rolled_strip(40, 8, 6., 1., 0.), rolled_strip(40, 8, 6., 1., 1.8 * PI)});
  return c;
}

template <typename Interp>
Positions in_between(const Mesh& a, const Mesh& b, const Options& options, double t,
                     Report* report = nullptr)
{
  Interp interpolation(a, options);
  interpolation.add_key_frame(a);
  interpolation.add_key_frame(b);
  Mesh out(a);
  const auto r = interpolation.interpolate(t, out);
  if(report != nullptr) *report = r;
  return positions(out);
}

} // namespace

TEST(Frame_solvers, Conjugate_gradients_agree_with_the_direct_solve)
{
  const std::vector<Key_frame_pair> all = cases();
  for(std::size_t i = 0; i < all.size(); ++i) {
    const Key_frame_pair& c = all[i];
    const Mesh a = isi_support::to_mesh<Mesh>(c.a), b = isi_support::to_mesh<Mesh>(c.b);
    Options cg, direct;
    cg.frame_solver = ISI::Frame_solver::CONJUGATE_GRADIENT;
    direct.frame_solver = ISI::Frame_solver::DIRECT;
    for(double t : {0.25, 0.5, 1.7}) {
      Report report;
      const Positions P_cg = in_between<Interpolation>(a, b, cg, t, &report);
      const Positions P_direct = in_between<Interpolation>(a, b, direct, t);
      const double d = max_distance(P_cg, P_direct) / bbox_diagonal(positions(a));
      EXPECT_LE(d, 1e-6) << c.name << " at t = " << t;
      EXPECT_FALSE(report.used_direct_frame_solver_fallback) << c.name;
      EXPECT_GT(report.frame_solver_iterations, 0u) << c.name;
      if(t == 0.5) {
        report_figure("cg_vs_direct_" + std::to_string(i) + "_relative_distance", d);
        std::cout << c.name << ": " << report.frame_solver_iterations << " CG iterations" << std::endl;
      }
    }
  }
}

TEST(Frame_solvers, Automatic_choice_keeps_the_accuracy_of_the_direct_solve_far_from_isometry)
{
  // Poses that differ in proportions: conjugate gradients converge slowly there, and the
  // automatic choice solves directly; near isometry it keeps them.
  const Mesh a = isi_support::to_mesh<Mesh>(isi_support::proportioned_tube(16, 64, 0.3, 4., 3., 0.));
  const Mesh b = isi_support::to_mesh<Mesh>(isi_support::proportioned_tube(16, 64, 0.3, 4., 3., 1.));
  Options direct;
  direct.frame_solver = ISI::Frame_solver::DIRECT;
  const double diagonal = bbox_diagonal(positions(b));
  double worst = 0.;
  for(double t : {0.125, 0.5, 0.875}) {
    Report report;
    const Positions P = in_between<Interpolation>(a, b, Options(), t, &report);
    const double d = max_distance(P, in_between<Interpolation>(a, b, direct, t)) / diagonal;
    EXPECT_LE(d, 1e-7) << "t = " << t << ": " << report.frame_solver_choice;
    EXPECT_FALSE(report.frame_solver_choice.empty());
    worst = (std::max)(worst, d);
    std::cout << "t = " << t << ": " << report.frame_solver_choice << std::endl;
  }
  report_figure("automatic_vs_direct_far_from_isometry_relative_distance", worst);

  // Near isometry the conjugate gradients give the frames, within the tolerance of the direct solve.
  const Key_frame_pair tube = cases()[0];
  const Mesh ta = isi_support::to_mesh<Mesh>(tube.a), tb = isi_support::to_mesh<Mesh>(tube.b);
  Report report;
  const Positions P = in_between<Interpolation>(ta, tb, Options(), 0.5, &report);
  EXPECT_EQ(report.frame_solver_used, ISI::Frame_solver::CONJUGATE_GRADIENT) << report.frame_solver_choice;
  EXPECT_LE(max_distance(P, in_between<Interpolation>(ta, tb, direct, 0.5)) / bbox_diagonal(positions(tb)), 1e-7);
  std::cout << tube.name << ": " << report.frame_solver_choice << std::endl;
}

TEST(Frame_solvers, Automatic_choice_on_small_meshes_wastes_no_iterations)
{
  // A few hundred faces: a direct solve costs a few conjugate-gradient iterations there, so
  // every iteration given up is a large share of the in-between.
  Options direct;
  direct.frame_solver = ISI::Frame_solver::DIRECT;
  {
    // Far from isometry: the gauge frames' residual says so before any iteration.
    const Mesh a = isi_support::to_mesh<Mesh>(isi_support::proportioned_tube(8, 24, 0.3, 4., 3., 0.));
    const Mesh b = isi_support::to_mesh<Mesh>(isi_support::proportioned_tube(8, 24, 0.3, 4., 3., 1.));
    ASSERT_EQ(a.number_of_faces(), 384u);
    for(double t : {0.25, 0.5, 0.75}) {
      Report report;
      const Positions P = in_between<Interpolation>(a, b, Options(), t, &report);
      EXPECT_EQ(report.frame_solver_used, ISI::Frame_solver::DIRECT) << report.frame_solver_choice;
      EXPECT_EQ(report.frame_solver_iterations, 0u) << report.frame_solver_choice;
      EXPECT_EQ(max_distance(P, in_between<Interpolation>(a, b, direct, t)), 0.);
      if(t == 0.5) std::cout << "proportioned tube, 384 faces: " << report.frame_solver_choice << std::endl;
    }
  }
  {
    // Nearly isometric but slow to converge (ten iterations and more): the gauge defect, or
    // the rate of the first iteration, already predicts more than the direct solve costs.
    const Key_frame_pair bar = cases()[1];
    const Mesh a = isi_support::to_mesh<Mesh>(bar.a), b = isi_support::to_mesh<Mesh>(bar.b);
    Report report;
    const Positions P = in_between<Interpolation>(a, b, Options(), 0.5, &report);
    EXPECT_EQ(report.frame_solver_used, ISI::Frame_solver::DIRECT) << report.frame_solver_choice;
    EXPECT_LE(report.frame_solver_iterations, 1u) << report.frame_solver_choice;
    EXPECT_EQ(max_distance(P, in_between<Interpolation>(a, b, direct, 0.5)), 0.);
    std::cout << bar.name << ", " << a.number_of_faces() << " faces: " << report.frame_solver_choice << std::endl;
  }
  {
    // Nearly isometric at 1k faces (the speed ladder's smallest bent tube): the defect's lower
    // bound of the iterations stays below the budget, and the conjugate gradients, twice as fast
    // as the direct solve there, run.
    const Mesh a = isi_support::to_mesh<Mesh>(isi_support::bent_tube(16, 32, 1., 4. * PI, 0.));
    const Mesh b = isi_support::to_mesh<Mesh>(isi_support::bent_tube(16, 32, 1., 4. * PI, 1.5 * PI));
    for(double t : {0.25, 0.5, 0.75}) {
      Report report;
      in_between<Interpolation>(a, b, Options(), t, &report);
      EXPECT_EQ(report.frame_solver_used, ISI::Frame_solver::CONJUGATE_GRADIENT) << report.frame_solver_choice;
      std::cout << "bent tube, " << a.number_of_faces() << " faces, t = " << t << ": " << report.frame_solver_choice
                << std::endl;
    }
  }
  {
    // A rigid motion: the gauge is exact, one iteration converges, far cheaper than a direct solve.
    const Triangle_soup s = isi_support::bent_tube(8, 24, 0.5, 4., 1.);
    const Mesh a = isi_support::to_mesh<Mesh>(s);
    const Mesh b = isi_support::to_mesh<Mesh>(isi_support::rotated(s, 0., 0., 1., 1.));
    Report report;
    in_between<Interpolation>(a, b, Options(), 0.5, &report);
    EXPECT_EQ(report.frame_solver_used, ISI::Frame_solver::CONJUGATE_GRADIENT) << report.frame_solver_choice;
    std::cout << "rigid motion, " << a.number_of_faces() << " faces: " << report.frame_solver_choice << std::endl;
  }
}

TEST(Frame_solvers, Refinement_iterations_agree_across_frame_solvers)
{
  const Key_frame_pair c = cases()[0];
  const Mesh a = isi_support::to_mesh<Mesh>(c.a), b = isi_support::to_mesh<Mesh>(c.b);
  Options cg, direct;
  cg.refinement_iterations = direct.refinement_iterations = 2;
  direct.frame_solver = ISI::Frame_solver::DIRECT;
  const double d = max_distance(in_between<Interpolation>(a, b, cg, 0.5), in_between<Interpolation>(a, b, direct, 0.5));
  EXPECT_LE(d / bbox_diagonal(positions(a)), 1e-6);
}

#ifdef CGAL_LINKED_WITH_TBB
TEST(Concurrency, Parallel_runs_give_identical_positions)
{
  typedef CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, CGAL::Default, CGAL::Parallel_tag>
    Parallel_interpolation;
  // Large enough for the parallel loops to split (they stay sequential below 1024 elements).
  const Mesh a = isi_support::to_mesh<Mesh>(isi_support::bent_tube(32, 96, 0.5, 10., 0.));
  const Mesh b = isi_support::to_mesh<Mesh>(isi_support::bent_tube(32, 96, 0.5, 10., 1.5 * PI));
  for(ISI::Frame_solver solver : {ISI::Frame_solver::CONJUGATE_GRADIENT, ISI::Frame_solver::DIRECT}) {
    Options options;
    options.frame_solver = solver;
    options.refinement_iterations = 1;
    const Positions sequential = in_between<Interpolation>(a, b, options, 0.4);
    const Positions parallel = in_between<Parallel_interpolation>(a, b, options, 0.4);
    EXPECT_EQ(max_distance(sequential, parallel), 0.);
  }
}
#else
TEST(Concurrency, Parallel_runs_give_identical_positions)
{
  GTEST_SKIP() << "built without TBB: CGAL::Parallel_tag is not available";
}
#endif

#ifdef CGAL_ISI_HAS_CHOLMOD
TEST(Solver_traits, Cholmod_agrees_with_the_default)
{
  typedef CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, ISI::Cholmod_supernodal_solver_traits>
    Cholmod_interpolation;
  for(const Key_frame_pair& c : cases()) {
    const Mesh a = isi_support::to_mesh<Mesh>(c.a), b = isi_support::to_mesh<Mesh>(c.b);
    for(ISI::Frame_solver solver : {ISI::Frame_solver::CONJUGATE_GRADIENT, ISI::Frame_solver::DIRECT}) {
      Options options;
      options.frame_solver = solver;
      const double d = max_distance(in_between<Interpolation>(a, b, options, 0.5),
                                    in_between<Cholmod_interpolation>(a, b, options, 0.5));
      EXPECT_LE(d / bbox_diagonal(positions(a)), 1e-9) << c.name;
    }
  }
}
#endif

// The speed kernels must not change results: the Newton polar decomposition against the SVD,
// the row-wise multi-right-hand-side LDLT solve against Eigen's column-wise solve.
TEST(Kernels, Nearest_rotation_matches_the_svd)
{
  using namespace CGAL::Isometric_interpolation::internal;
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  std::vector<Matrix3> matrices;
  for(int i = 0; i < 4000; ++i) {
    const Matrix3 R = Eigen::Quaterniond(normal(rng), normal(rng), normal(rng), normal(rng)).normalized().toRotationMatrix();
    Matrix3 N;
    for(int k = 0; k < 9; ++k) N(k) = normal(rng);
    const double noise[] = {0., 1e-6, 1e-2, 0.5, 3.};
    const double scale[] = {1., 1e-6, 1e6};
    matrices.push_back(scale[i % 3] * (R + noise[i % 5] * N)); // includes reflections (large noise)
  }
  Matrix3 D = Matrix3::Identity();
  for(double d : {1e-12, 1e-9, 1e-7, 0., -1e-3}) { D(2, 2) = d; matrices.push_back(D); }
  matrices.push_back(Matrix3::Zero());
  double worst = 0.;
  for(const Matrix3& M : matrices) {
    const Matrix3 R = nearest_rotation(M);
    ASSERT_TRUE(R.allFinite());
    EXPECT_LE((R.transpose() * R - Matrix3::Identity()).norm(), 1e-13);
    EXPECT_NEAR(R.determinant(), 1., 1e-13);
    worst = (std::max)(worst, (R - nearest_rotation_by_svd(M)).norm());
  }
  EXPECT_LE(worst, 1e-12);
  report_figure("nearest_rotation_newton_vs_svd", worst);
}

TEST(Kernels, Row_wise_ldlt_solve_matches_eigen)
{
  using namespace CGAL::Isometric_interpolation::internal;
  // A random sparse symmetric positive definite matrix: a graph Laplacian plus the identity.
  const int n = 3000;
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> pick(0, n - 1);
  std::vector<Eigen::Triplet<double>> entries;
  for(int i = 0; i < n; ++i) entries.emplace_back(i, i, 1.);
  for(int e = 0; e < 4 * n; ++e) {
    const int i = pick(rng), j = pick(rng);
    if(i == j) continue;
    entries.emplace_back(i, i, 1.);
    entries.emplace_back(j, j, 1.);
    entries.emplace_back(i, j, -1.);
    entries.emplace_back(j, i, -1.);
  }
  Sparse_matrix A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  Sparse_solver<CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<Sparse_matrix>>> solver;
  ASSERT_TRUE(solver.factor(A));
  Eigen::SimplicialLDLT<Sparse_matrix> reference(A);
  for(int columns : {1, 3, 5, 9}) {
    const Dense_matrix B = Dense_matrix::Random(n, columns);
    Row_matrix X = B;
    ASSERT_TRUE(solver.solve_rows(X));
    const Dense_matrix expected = reference.solve(B);
    EXPECT_LE((Dense_matrix(X) - expected).norm(), 1e-12 * expected.norm()) << columns << " columns";
    EXPECT_LE((A * Dense_matrix(X) - B).norm(), 1e-9 * B.norm()) << columns << " columns";
  }
}

TEST(Polish, Dihedral_gradient_matches_finite_differences)
{
  using namespace CGAL::Isometric_interpolation::internal;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1., 1.);
  for(int trial = 0; trial < 20; ++trial) {
    std::array<Vector3, 4> p;
    for(Vector3& q : p) q = Vector3(uniform(rng), uniform(rng), uniform(rng));
    std::array<Vector3, 4> grad;
    ASSERT_TRUE(dihedral_gradient(p[0], p[1], p[2], p[3], grad));
    for(int v = 0; v < 4; ++v)
      for(int c = 0; c < 3; ++c) {
        std::array<Vector3, 4> plus = p, minus = p;
        const double h = 1e-6;
        plus[v][c] += h;
        minus[v][c] -= h;
        const double fd = wrap_angle(dihedral_angle(plus[0], plus[1], plus[2], plus[3]) -
                                     dihedral_angle(minus[0], minus[1], minus[2], minus[3])) / (2. * h);
        EXPECT_NEAR(grad[v][c], fd, 1e-6 * (1. + std::abs(fd))) << "vertex " << v << " coordinate " << c;
      }
  }
}

TEST(Polish, Lowers_the_energy_monotonically_and_the_length_error)
{
  const Mesh a = isi_support::to_mesh<Mesh>(rolled_square(12, 0.8 * PI, false));
  const Mesh b = isi_support::to_mesh<Mesh>(rolled_square(12, 0.8 * PI, true));
  Interpolation linear(a);
  linear.add_key_frame(a);
  linear.add_key_frame(b);
  Mesh out(a);
  linear.interpolate(0.5, out);
  const auto target = blended_coordinates(linear, a, {0.5, 0.5});
  const double linear_rms = distortion(out, target).edge_length_rms;

  double previous = std::numeric_limits<double>::infinity();
  for(unsigned int iterations = 1; iterations <= 6; ++iterations) {
    Options options;
    options.polish = true;
    options.polish_iterations = iterations;
    options.polish_tolerance = 0.; // run every iteration asked for
    Interpolation polished(a, options);
    polished.add_key_frame(a);
    polished.add_key_frame(b);
    const auto report = polished.interpolate(0.5, out);
    EXPECT_TRUE(all_finite(positions(out)));
    EXPECT_LE(report.polish_final_energy, report.polish_initial_energy);
    EXPECT_LE(report.polish_final_energy, previous * (1. + 1e-12)) << iterations << " iterations";
    previous = report.polish_final_energy;
    if(iterations == 6) {
      const double polished_rms = distortion(out, target).edge_length_rms;
      report_figure("doubly_curved_linear_rms", linear_rms);
      report_figure("doubly_curved_polished_rms", polished_rms);
      EXPECT_LT(polished_rms, 0.5 * linear_rms);
    }
  }
}

TEST(Polish, Does_not_depend_on_how_the_key_frames_are_oriented)
{
  // Damping by Marquardt's diag(J^T J) did: an edge along an axis puts nothing on the other two
  // entries of its vertices, and plate121 rolledA -> rolledB stopped at E = 2.24 instead of 0.018.
  const Mesh a = isi_support::to_mesh<Mesh>(rolled_square(12, 0.8 * PI, false));
  const Mesh b = isi_support::to_mesh<Mesh>(rolled_square(12, 0.8 * PI, true));
  auto polish = [&](const Eigen::Matrix3d& R, Mesh& out) {
    Options options;
    options.polish = true;
    options.polish_iterations = 6;
    options.polish_tolerance = 0.;
    const Eigen::Vector3d t(0.3, -2., 5.);
    const Mesh ra = with_positions(a, moved(positions(a), R, t)), rb = with_positions(b, moved(positions(b), R, t));
    Interpolation interpolation(ra, options);
    interpolation.add_key_frame(ra);
    interpolation.add_key_frame(rb);
    out = ra;
    return interpolation.interpolate(0.5, out);
  };
  Mesh reference_out;
  const auto reference = polish(Eigen::Matrix3d::Identity(), reference_out);
  ASSERT_LT(reference.polish_final_energy, 0.5 * reference.polish_initial_energy);
  const double diagonal = bbox_diagonal(positions(reference_out));
  std::mt19937 rng(11);
  for(int trial = 0; trial < 6; ++trial) {
    Mesh out;
    const auto report = polish(random_rotation(rng), out);
    EXPECT_EQ(report.polish_iterations, reference.polish_iterations) << "rotation " << trial;
    EXPECT_NEAR(report.polish_final_energy, reference.polish_final_energy, 1e-9 * reference.polish_initial_energy)
      << "rotation " << trial;
    EXPECT_LE(rigid_distance(positions(out), positions(reference_out)), 1e-8 * diagonal) << "rotation " << trial;
  }
}

TEST(Polish, Keeps_key_frames_and_extrapolations_finite)
{
  const Mesh a = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 30, 0.5, 6., 0.));
  const Mesh b = isi_support::to_mesh<Mesh>(isi_support::bent_tube(12, 30, 0.5, 6., PI));
  Options options;
  options.polish = true;
  Interpolation interpolation(a, options);
  interpolation.add_key_frame(a);
  interpolation.add_key_frame(b);
  const double diagonal = bbox_diagonal(positions(b));
  Mesh out(a);
  interpolation.interpolate(0., out);
  EXPECT_LE(max_distance(positions(out), positions(a)), 1e-9 * diagonal);
  interpolation.interpolate(1., out);
  EXPECT_LE(max_distance(positions(out), positions(b)), 1e-9 * diagonal);
  for(double t : {-3., 4.}) {
    interpolation.interpolate(t, out);
    EXPECT_TRUE(all_finite(positions(out))) << "t = " << t;
  }
}

TEST(Polish, Chooses_the_factorization_by_the_work_it_predicts)
{
  const Mesh small_a = isi_support::to_mesh<Mesh>(rolled_square(12, 0.8 * PI, false));
  const Mesh small_b = isi_support::to_mesh<Mesh>(rolled_square(12, 0.8 * PI, true));
  const Mesh large_a = isi_support::to_mesh<Mesh>(isi_support::bent_tube(24, 48, 1., 4. * PI, 0.));
  const Mesh large_b = isi_support::to_mesh<Mesh>(isi_support::bent_tube(24, 48, 1., 4. * PI, PI));
  Options options;
  options.polish = true;
  Report small, large;
  in_between<Interpolation>(small_a, small_b, options, 0.5, &small);
  const Positions by_default = in_between<Interpolation>(large_a, large_b, options, 0.5, &large);
#ifdef CGAL_ISI_HAS_CHOLMOD
  EXPECT_NE(small.polish_solver_choice.find("the solver traits: the symbolic analysis predicts"), std::string::npos)
    << small.polish_solver_choice;
  EXPECT_NE(large.polish_solver_choice.find("CHOLMOD's supernodal Cholesky"), std::string::npos)
    << large.polish_solver_choice;
#else
  EXPECT_NE(large.polish_solver_choice.find("this build has no CHOLMOD"), std::string::npos) << large.polish_solver_choice;
#endif
  // Solver traits other than the default are used as given.
  typedef CGAL::Isometric_shape_interpolation<
    Mesh, CGAL::Default, CGAL::Eigen_solver_traits<Eigen::SimplicialLLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>>
    Llt_interpolation;
  Report llt;
  const Positions by_llt = in_between<Llt_interpolation>(large_a, large_b, options, 0.5, &llt);
  EXPECT_EQ(llt.polish_solver_choice, "the solver traits: they are not the default, so they are used as given");
  EXPECT_EQ(llt.polish_iterations, large.polish_iterations);
  EXPECT_LE(max_distance(by_default, by_llt), 1e-9 * bbox_diagonal(positions(large_a)));
}

#if defined(CGAL_ISI_HAS_CHOLMOD) && ISI_TEST_CAN_LOOK_UP_THREAD_CONTROLS
// A library lives in its host's process: the polish on CHOLMOD leaves the threads of OpenMP and
// OpenBLAS as the caller set them (observed through the libraries' own functions, found among
// those CHOLMOD brought in).
TEST(Polish, Leaves_the_callers_thread_settings_alone)
{
  const auto get_dynamic = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "omp_get_dynamic"));
  const auto set_dynamic = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "omp_set_dynamic"));
  const auto get_blas = reinterpret_cast<int (*)()>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  const auto set_blas = reinterpret_cast<void (*)(int)>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  ASSERT_TRUE(get_dynamic != nullptr && set_dynamic != nullptr) << "CHOLMOD is linked but no OpenMP runtime is loaded";
  if(get_blas == nullptr) std::cout << "[ INFO     ] the BLAS is not OpenBLAS: only the OpenMP setting is checked\n";
  const int callers_dynamic = get_dynamic(), callers_blas = get_blas ? get_blas() : 0;
  const int cores = int(std::thread::hardware_concurrency());

  const Mesh a = isi_support::to_mesh<Mesh>(isi_support::bent_tube(24, 48, 1., 4. * CGAL_PI, 0.));
  const Mesh b = isi_support::to_mesh<Mesh>(isi_support::bent_tube(24, 48, 1., 4. * CGAL_PI, CGAL_PI));
  Options options;
  options.polish = true;
  for(int setting : {0, 1}) {
    set_dynamic(setting);
    const int blas_setting = setting == 0 ? (std::max)(2, cores) : 1;
    if(set_blas) set_blas(blas_setting);
    Report report;
    in_between<Interpolation>(a, b, options, 0.5, &report);
    EXPECT_NE(report.polish_solver_choice.find("CHOLMOD's supernodal Cholesky"), std::string::npos);
    EXPECT_EQ(get_dynamic(), setting) << "after a polish on CHOLMOD";
    if(get_blas) {
      EXPECT_EQ(get_blas(), blas_setting) << "after a polish on CHOLMOD";
    }
  }
  set_dynamic(callers_dynamic);
  if(set_blas) set_blas(callers_blas);
}
#endif

namespace {

/// The default factorization, made to fail on demand: a stand-in for a solver that meets a
/// singular matrix or runs out of memory on input the package accepted. It goes through the
/// generic path of the concept (it is not an Eigen_solver_traits).
struct Failing_solver_traits
  : CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>>
{
  typedef CGAL::Eigen_solver_traits<Eigen::SimplicialLDLT<CGAL::Eigen_sparse_matrix<double>::EigenType>> Base;
  static int failures_left; // the next factorizations that fail, in all objects

  bool factor(const Matrix& A, NT& D)
  {
    if(failures_left > 0) {
      --failures_left;
      return false;
    }
    return Base::factor(A, D);
  }
};
int Failing_solver_traits::failures_left = 0;

} // namespace

// A factorization that fails on valid input is a numerical failure, not the caller's bad
// input; the object that threw gives the right in-between at the next call.
TEST(Errors, A_failed_factorization_is_a_numerical_failure_and_the_object_stays_usable)
{
  typedef CGAL::Isometric_shape_interpolation<Mesh, CGAL::Default, Failing_solver_traits> Interpolation_type;
  const Mesh a = isi_support::to_mesh<Mesh>(isi_support::bent_tube(8, 16, 0.5, 4., 0.));
  const Mesh b = isi_support::to_mesh<Mesh>(isi_support::bent_tube(8, 16, 0.5, 4., 0.5 * CGAL_PI));
  Options options;
  options.frame_solver = ISI::Frame_solver::DIRECT; // one factorization per in-between

  Failing_solver_traits::failures_left = 1; // the set-up's first factorization
  EXPECT_THROW(Interpolation_type(a, options), ISI::Numerical_failure);
  Failing_solver_traits::failures_left = 0;

  Interpolation_type interpolation(a, options);
  interpolation.add_key_frame(a);
  interpolation.add_key_frame(b);
  Mesh out(a);
  Failing_solver_traits::failures_left = 1; // the frame system of the next in-between
  try {
    interpolation.interpolate(0.5, out);
    ADD_FAILURE() << "no exception";
  } catch(const ISI::Numerical_failure& e) {
    EXPECT_NE(std::string(e.what()).find("the sparse solver failed on the frame system"), std::string::npos) << e.what();
    const ISI::Error& base = e; // one base for all the package's errors
    EXPECT_STREQ(base.what(), e.what());
  } catch(const std::exception& e) {
    ADD_FAILURE() << "not a numerical failure: " << e.what();
  }
  EXPECT_EQ(Failing_solver_traits::failures_left, 0);

  const Positions after_failure = positions((interpolation.interpolate(0.5, out), out));
  const Positions expected = in_between<Interpolation_type>(a, b, options, 0.5);
  EXPECT_EQ(max_distance(after_failure, expected), 0.);
  // Bad input is not a numerical failure.
  EXPECT_THROW(interpolation.blend({0.4, 0.5}, out), ISI::Invalid_input);
}
