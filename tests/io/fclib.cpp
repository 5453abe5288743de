// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include <moreau/core/random.hpp>
#include <moreau/io/fclib.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>
#include <moreau/solvers/local_problem.hpp>

using namespace moreau;
namespace fs = std::filesystem;

static_assert(io::fclib_available, "tests/io/ is built only with moreau::hdf5");

namespace {

const fs::path fclib_dir = fs::path(MOREAU_SHARED_DIR) / "fclib";

struct fclib_case {
  const char* file;
  io::fclib_formulation formulation;
  std::size_t contacts;
  const char* title;
};

const std::vector<fclib_case> cases{
    {"Box_Stacks-i0122-82-5.hdf5", io::fclib_formulation::global, 82, "Box_stacks"},
    {"Spheres-i099-356-679.hdf5", io::fclib_formulation::global, 356, "Spheres Tower"},
    {"LMGC_100_PR_PerioBox-i00361-60-03000.hdf5", io::fclib_formulation::local, 60, "LMGC dump in hdf5"},
};

// A fresh scratch folder per call, removed by the caller.
fs::path scratch_dir() {
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const fs::path dir = fs::temp_directory_path() / ("moreau_io_tests_" + std::to_string(stamp));
  fs::create_directories(dir);
  return dir;
}

Eigen::MatrixXd dense(const solvers::block_sparse_matrix& w) { return Eigen::MatrixXd(w.to_sparse()); }

// Writes a local-form file by hand with W in the given sparse layout (the reader's job is to
// undo each layout; a non-symmetric W tells rows from columns).
void write_local_by_hand(const fs::path& path, const Eigen::SparseMatrix<double>& w, io::detail::sparse_layout layout,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& mu) {
  const io::detail::hdf5_context ctx{"test", path.string()};
  const io::detail::hdf5_handle file(H5Fcreate(path.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  REQUIRE(file.valid());
  const auto local = io::detail::create_group(file.get(), "fclib_local", ctx);
  io::detail::write_sparse(local.get(), "W", w, layout, ctx);
  const auto vectors = io::detail::create_group(local.get(), "vectors", ctx);
  io::detail::write_vector(vectors.get(), "q", q, ctx);
  io::detail::write_vector(vectors.get(), "mu", mu, ctx);
  io::detail::write_integers(local.get(), "spacedim", {3}, ctx);
}

void write_global_by_hand(const fs::path& path, const Eigen::SparseMatrix<double>& m, io::detail::sparse_layout m_layout,
                          const Eigen::SparseMatrix<double>& h, io::detail::sparse_layout h_layout,
                          const Eigen::VectorXd& f, const Eigen::VectorXd& w, const Eigen::VectorXd& mu) {
  const io::detail::hdf5_context ctx{"test", path.string()};
  const io::detail::hdf5_handle file(H5Fcreate(path.string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  REQUIRE(file.valid());
  const auto global = io::detail::create_group(file.get(), "fclib_global", ctx);
  io::detail::write_sparse(global.get(), "M", m, m_layout, ctx);
  io::detail::write_sparse(global.get(), "H", h, h_layout, ctx);
  const auto vectors = io::detail::create_group(global.get(), "vectors", ctx);
  io::detail::write_vector(vectors.get(), "f", f, ctx);
  io::detail::write_vector(vectors.get(), "w", w, ctx);
  io::detail::write_vector(vectors.get(), "mu", mu, ctx);
  io::detail::write_integers(global.get(), "spacedim", {3}, ctx);
}

}  // namespace

// The three shared FCLIB problems read with the sizes, formulation and info they document;
// a condensed W is the Delassus operator of a mechanical system, so it is symmetric positive
// semi-definite (checked on random quadratic forms) with W_αα,nn > 0.
TEST_CASE("FCLIB files: sizes, info and a symmetric positive semi-definite W", "[io][fclib]") {
  split_mix64 rng(1);
  for (const fclib_case& c : cases) {
    INFO(c.file);
    const io::fclib_problem data = io::read_fclib(fclib_dir / c.file);
    const solvers::local_problem& p = data.problem;
    CHECK(data.formulation == c.formulation);
    CHECK(data.space_dimension == 3);
    CHECK(p.contact_count() == c.contacts);
    CHECK(std::size_t(p.free_velocity.size()) == 3 * c.contacts);
    CHECK(p.delassus.block_count == c.contacts);
    REQUIRE(data.info);
    CHECK(data.info->title == c.title);
    CHECK(data.global.has_value() == (c.formulation == io::fclib_formulation::global));
    if (c.formulation == io::fclib_formulation::global) {
      // The stored solution and guess are all zeros (README): read, but no reference.
      REQUIRE(data.solution);
      CHECK(std::size_t(data.solution->reaction.size()) == 3 * c.contacts);
      CHECK(data.solution->global_velocity.size() == data.global->mass.rows());
      CHECK(data.guesses.size() == 1);
    }
    const Eigen::MatrixXd w = dense(p.delassus);
    const double scale = w.cwiseAbs().maxCoeff();
    CHECK((w - w.transpose()).cwiseAbs().maxCoeff() <= 1e-10 * scale);
    for (int k = 0; k < 20; ++k) {
      Eigen::VectorXd x(w.rows());
      for (Eigen::Index i = 0; i < x.size(); ++i) x[i] = rng.uniform() - 0.5;
      CHECK(x.dot(w * x) >= -1e-12 * scale * x.squaredNorm());
    }
    for (std::size_t a = 0; a < p.contact_count(); ++a) CHECK(p.delassus.diagonal_block(a)(0, 0) > 0);
    CHECK(p.friction.minCoeff() > 0);
  }
}

// The global form condenses as W = Hᵀ M⁻¹ H, q = Hᵀ M⁻¹ f + w: recomputed densely for the
// box stack (450 DOFs), the reader's sparse LDLᵀ result agrees to round-off.
TEST_CASE("FCLIB global condensation agrees with the dense formula", "[io][fclib]") {
  const io::fclib_problem data = io::read_fclib(fclib_dir / cases[0].file);
  REQUIRE(data.global);
  const Eigen::MatrixXd m(data.global->mass), h(data.global->constraint);
  const Eigen::LLT<Eigen::MatrixXd> llt(m);
  REQUIRE(llt.info() == Eigen::Success);
  const Eigen::MatrixXd w = h.transpose() * llt.solve(h);
  const Eigen::VectorXd q = h.transpose() * llt.solve(data.global->momentum) + data.global->offset;
  CHECK((dense(data.problem.delassus) - w).cwiseAbs().maxCoeff() <= 1e-12 * w.cwiseAbs().maxCoeff());
  CHECK((data.problem.free_velocity - q).norm() <= 1e-12 * q.norm());
}

// Block NLGS solves the three real problems to natural-map error ≤ 1e-6 (and 1e-8) in a bounded
// number of sweeps, in fixed and shuffled order; the error is re-measured independently.
TEST_CASE("block NLGS solves the FCLIB problems", "[io][fclib][block_gauss_seidel]") {
  for (const fclib_case& c : cases) {
    const io::fclib_problem data = io::read_fclib(fclib_dir / c.file);
    for (const double tolerance : {1e-6, 1e-8}) {
      INFO(c.file << " tol " << tolerance);
      solvers::block_gauss_seidel<solvers::criteria::natural_map, solvers::order::fixed> fixed;
      decltype(fixed)::parameters params;
      params.tolerance = tolerance;
      params.sweeps_per_check = 1;
      params.max_checks = 2000;
      Eigen::VectorXd r;
      const solve_report report = fixed.solve(data.problem, r, params);
      CHECK(report.converged);
      CHECK(report.iterations <= 500);
      CHECK(solvers::natural_map_error(data.problem, r) <= tolerance);
      CHECK(report.measures.loaded_contacts > c.contacts / 2);

      solvers::block_gauss_seidel<> shuffled;
      decltype(shuffled)::parameters shuffled_params;
      shuffled_params.tolerance = tolerance;
      shuffled_params.sweeps_per_check = 1;
      shuffled_params.max_checks = 2000;
      Eigen::VectorXd rs;
      const solve_report rep_shuffled = shuffled.solve(data.problem, rs, shuffled_params);
      CHECK(rep_shuffled.converged);
      CHECK(rep_shuffled.iterations <= 500);
      CHECK(solvers::natural_map_error(data.problem, rs) <= tolerance);
    }
  }
}

// Writing the local form and reading it back gives the same problem bit for bit (W with its
// block structure, q, μ), the same info, solution and guesses; a global file comes back local.
TEST_CASE("FCLIB local writer round-trips", "[io][fclib]") {
  const fs::path dir = scratch_dir();
  for (const fclib_case& c : cases) {
    INFO(c.file);
    io::fclib_problem data = io::read_fclib(fclib_dir / c.file);
    if (!data.solution) data.solution = io::fclib_solution{{}, Eigen::VectorXd::Zero(data.problem.free_velocity.size()),
                                                           Eigen::VectorXd::LinSpaced(data.problem.free_velocity.size(), 0, 1)};
    const fs::path path = dir / c.file;
    io::write_fclib_local(path, data);
    const io::fclib_problem back = io::read_fclib(path);
    CHECK(back.formulation == io::fclib_formulation::local);
    CHECK_FALSE(back.global);
    CHECK(back.problem.delassus.row_start == data.problem.delassus.row_start);
    CHECK(back.problem.delassus.column == data.problem.delassus.column);
    CHECK(back.problem.delassus.diagonal == data.problem.delassus.diagonal);
    CHECK(dense(back.problem.delassus) == dense(data.problem.delassus));
    CHECK(back.problem.free_velocity == data.problem.free_velocity);
    CHECK(back.problem.friction == data.problem.friction);
    REQUIRE(back.info);
    CHECK(back.info->title == data.info->title);
    CHECK(back.info->description == data.info->description);
    CHECK(back.info->math_info == data.info->math_info);
    REQUIRE(back.solution);
    CHECK(back.solution->reaction == data.solution->reaction);
    CHECK(back.solution->local_velocity == data.solution->local_velocity);
    CHECK(back.solution->global_velocity == data.solution->global_velocity);
    REQUIRE(back.guesses.size() == data.guesses.size());
    for (std::size_t k = 0; k < back.guesses.size(); ++k) CHECK(back.guesses[k].reaction == data.guesses[k].reaction);
  }
  // The short overload: problem plus optional info only.
  const io::fclib_problem data = io::read_fclib(fclib_dir / cases[2].file);
  io::write_fclib_local(dir / "plain.hdf5", data.problem, io::fclib_info{"step 12", "moreau dump", ""});
  const io::fclib_problem back = io::read_fclib(dir / "plain.hdf5");
  CHECK(back.info->title == "step 12");
  CHECK_FALSE(back.solution);
  CHECK(back.guesses.empty());
  CHECK(back.problem.free_velocity == data.problem.free_velocity);
  fs::remove_all(dir);
}

// FCLIB's three sparse layouts (nz = −1 compressed columns, −2 compressed rows, ≥ 0 triplets
// with i = rows and p = columns) read back to the same non-symmetric matrix, and a global
// problem with a non-diagonal SPD M condenses to Hᵀ M⁻¹ H, Hᵀ M⁻¹ f + w whatever the layouts.
TEST_CASE("FCLIB sparse layouts and global condensation on hand-written files", "[io][fclib]") {
  const fs::path dir = scratch_dir();
  split_mix64 rng(5);
  const auto random_matrix = [&](int rows, int cols) {
    Eigen::MatrixXd a(rows, cols);
    for (int i = 0; i < rows; ++i)
      for (int j = 0; j < cols; ++j) a(i, j) = (i + 2 * j) % 5 == 0 ? 0.0 : rng.uniform() - 0.5;
    return a;
  };
  const Eigen::MatrixXd w = random_matrix(6, 6) + 3 * Eigen::MatrixXd::Identity(6, 6);  // non-symmetric
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -1, 1), mu = Eigen::Vector2d(0.3, 0.5);
  using io::detail::sparse_layout;
  for (const sparse_layout layout : {sparse_layout::compressed_column, sparse_layout::compressed_row, sparse_layout::triplet}) {
    const fs::path path = dir / "local.hdf5";
    write_local_by_hand(path, w.sparseView(), layout, q, mu);
    const io::fclib_problem back = io::read_fclib(path);
    CHECK(dense(back.problem.delassus) == w);
    CHECK(back.problem.free_velocity == q);
    CHECK_FALSE(back.info);
  }
  const Eigen::MatrixXd a = random_matrix(9, 9);
  const Eigen::MatrixXd m = a.transpose() * a + Eigen::MatrixXd::Identity(9, 9);
  const Eigen::MatrixXd h = random_matrix(9, 6);
  const Eigen::VectorXd f = Eigen::VectorXd::LinSpaced(9, -2, 1), offset = Eigen::VectorXd::LinSpaced(6, 0.5, -0.5);
  const Eigen::MatrixXd w_expected = h.transpose() * m.llt().solve(h);
  const Eigen::VectorXd q_expected = h.transpose() * m.llt().solve(f) + offset;
  for (const auto& [m_layout, h_layout] : std::vector<std::pair<sparse_layout, sparse_layout>>{
           {sparse_layout::compressed_row, sparse_layout::triplet},
           {sparse_layout::triplet, sparse_layout::compressed_column},
           {sparse_layout::compressed_column, sparse_layout::compressed_row}}) {
    const fs::path path = dir / "global.hdf5";
    write_global_by_hand(path, m.sparseView(), m_layout, h.sparseView(), h_layout, f, offset, mu);
    const io::fclib_problem back = io::read_fclib(path);
    CHECK(back.formulation == io::fclib_formulation::global);
    CHECK((dense(back.problem.delassus) - w_expected).norm() <= 1e-12 * w_expected.norm());
    CHECK((back.problem.free_velocity - q_expected).norm() <= 1e-12 * q_expected.norm());
    CHECK(Eigen::MatrixXd(back.global->constraint) == h);
  }
  // M that is not positive definite, a missing file and a non-FCLIB file are refused.
  write_global_by_hand(dir / "bad.hdf5", (-m).sparseView(), sparse_layout::compressed_column, h.sparseView(),
                       sparse_layout::triplet, f, offset, mu);
  CHECK_THROWS_AS(io::read_fclib(dir / "bad.hdf5"), moreau::error);
  CHECK_THROWS_AS(io::read_fclib(dir / "missing.hdf5"), moreau::error);
  {
    const io::detail::hdf5_handle file(H5Fcreate((dir / "empty.hdf5").string().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                                       H5Fclose);
  }
  CHECK_THROWS_AS(io::read_fclib(dir / "empty.hdf5"), moreau::error);
  fs::remove_all(dir);
}

// Malformed local problems: each refused with what is wrong and the file named.
TEST_CASE("FCLIB local problems with a bad value or size are refused with the reason", "[io][fclib][bad_input]") {
  using Catch::Matchers::Contains;
  const fs::path dir = scratch_dir();
  const Eigen::MatrixXd w = 2 * Eigen::MatrixXd::Identity(6, 6);
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -1, 1);
  const auto refused = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& mu) {
    const fs::path path = dir / "malformed.hdf5";
    write_local_by_hand(path, w.sparseView(), io::detail::sparse_layout::compressed_column, qq, mu);
    try {
      (void)io::read_fclib(path);
    } catch (const moreau::error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(refused(q, Eigen::Vector2d(0.3, -0.1)), Contains("friction") || Contains("mu"));
  Eigen::VectorXd q_nan = q;
  q_nan[2] = std::nan("");
  CHECK_THAT(refused(q_nan, Eigen::Vector2d(0.3, 0.5)), !Contains("accepted"));
  CHECK_THAT(refused(q.head(5), Eigen::Vector2d(0.3, 0.5)), !Contains("accepted"));
  CHECK_THAT(refused(q, Eigen::Vector3d(0.3, 0.5, 0.1)), Contains("3n x 3n"));
  fs::remove_all(dir);
}

// A real FCLIB file with bytes flipped at random (1 000 cases): the reader either refuses it with
// moreau::error or returns a problem that passes its own validation; it never crashes or hangs.
// (HDF5 keeps no checksum of raw data, so a flipped digit of a value can read as another valid
// problem: what the test rules out is a crash, a hang or an invalid problem handed on.) It found
// a header that declared 2^60 elements (std::length_error before the check of read_array). At
// exit HDF5 1.10 prints "infinite loop closing library" after these damaged files; the exit
// code stays 0.
TEST_CASE("FCLIB reader on 1 000 randomly corrupted copies of a real file", "[io][fclib][bad_input]") {
  const fs::path dir = scratch_dir();
  const fs::path source = fclib_dir / "Box_Stacks-i0122-82-5.hdf5";
  std::ifstream in(source, std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  REQUIRE(good.size() > 10000);
  split_mix64 rng(23);
  int refused = 0, read = 0, truncated_refused = 0;
  for (int k = 0; k < 1000; ++k) {
    std::string bytes = good;
    const int flips = 1 + int(rng() % 4);
    for (int f = 0; f < flips; ++f) {
      const std::size_t at = std::size_t(rng() % bytes.size());
      bytes[at] = char(bytes[at] ^ char(1 + rng() % 255));
    }
    const bool truncated = k % 10 == 0;
    if (truncated) bytes.resize(std::size_t(rng() % bytes.size()));  // truncated too
    const fs::path path = dir / "corrupt.hdf5";
    std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
    try {
      const io::fclib_problem p = io::read_fclib(path);
      contact::validate(p.problem, "test");
      ++read;
    } catch (const moreau::error&) {
      ++refused;
      truncated_refused += truncated;
    }
  }
  UNSCOPED_INFO("refused " << refused << ", read " << read << ", truncated copies refused " << truncated_refused);
  CHECK(truncated_refused == 100);  // a file cut short is never read as a problem
  CHECK(refused > 0);
  fs::remove_all(dir);
}
