// SPDX-License-Identifier: MIT
// The second solver on real problems (issue #28): ADMM (solvers/admm.hpp) reaches a natural-map
// error of 1e-8 on our four hard FCLIB files (benchmarks/fclib_problems) and on the three of
// ../shared/fclib, cold; NLGS does not on the mass-ratio stack; the automatic policy keeps NLGS
// on an easy file and hands over on the tower.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include <moreau/io/fclib.hpp>
#include <moreau/solvers/admm.hpp>
#include <moreau/solvers/automatic.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>
#include <moreau/solvers/local_problem.hpp>

using namespace moreau;
namespace fs = std::filesystem;

namespace {
const fs::path hard_dir = MOREAU_HARD_PROBLEMS_DIR;
const fs::path shared_fclib = fs::path(MOREAU_SHARED_DIR) / "fclib";

solvers::stored_automatic<>::parameters automatic_to(double tol) {
  solvers::stored_automatic<>::parameters p;
  p.tolerance = tol;
  p.sweeps_per_check = 1;
  p.max_checks = 100000;
  return p;
}
}  // namespace

TEST_CASE("admm: 1e-8 on every hard and shared FCLIB problem from a cold start", "[fclib][admm]") {
  for (const fs::path& file :
       {hard_dir / "Moreau_KaplaTower-6x2.hdf5", hard_dir / "Moreau_MassRatioStack-12.hdf5",
        hard_dir / "Moreau_RockPile-48.hdf5", hard_dir / "Moreau_TightColumn-30.hdf5",
        shared_fclib / "Box_Stacks-i0122-82-5.hdf5", shared_fclib / "LMGC_100_PR_PerioBox-i00361-60-03000.hdf5",
        shared_fclib / "Spheres-i099-356-679.hdf5"}) {
    INFO(file.filename().string());
    const io::fclib_problem data = io::read_fclib(file);
    solvers::admm solver;
    solvers::admm::parameters params;
    params.tolerance = 1e-8;
    Eigen::VectorXd r;
    const solve_report report = solver.solve(data.problem, r, params);
    CHECK(report.converged);
    // The error the solver stopped on is the error of what it returns, recomputed from scratch.
    CHECK(solvers::natural_map_error(data.problem, r) <= 1e-8);
  }
}

TEST_CASE("block NLGS stalls on the mass-ratio stack where ADMM converges", "[fclib][admm]") {
  const io::fclib_problem data = io::read_fclib(hard_dir / "Moreau_MassRatioStack-12.hdf5");
  solvers::block_gauss_seidel<solvers::criteria::natural_map, solvers::order::fixed> nlgs;
  Eigen::VectorXd r;
  const solve_report report = nlgs.solve(data.problem, r, {.tolerance = 1e-8, .sweeps_per_check = 100, .max_checks = 100});
  CHECK_FALSE(report.converged);
  CHECK(report.error > 1e-4);  // 10 000 sweeps leave it far from solved (measured 3e-3)
}

TEST_CASE("stored_automatic: NLGS on an easy problem, a hand-over on the Kapla tower", "[fclib][admm]") {
  {
    const io::fclib_problem data = io::read_fclib(shared_fclib / "LMGC_100_PR_PerioBox-i00361-60-03000.hdf5");
    solvers::stored_automatic<> solver;
    Eigen::VectorXd r;
    const solve_report report = solver.solve(data.problem, r, automatic_to(1e-8));
    CHECK(report.converged);
    CHECK(report.finished_by == solver_family::gauss_seidel);
    CHECK(report.admm_iterations == 0);
  }
  {
    const io::fclib_problem data = io::read_fclib(hard_dir / "Moreau_KaplaTower-6x2.hdf5");
    solvers::stored_automatic<> solver;
    Eigen::VectorXd r;
    const solve_report report = solver.solve(data.problem, r, automatic_to(1e-8));
    CHECK(report.converged);
    CHECK(report.finished_by != solver_family::gauss_seidel);
    CHECK(report.admm_iterations > 0);  // Newton alone fails on the tower's redundant contacts (measured)
    CHECK(solvers::natural_map_error(data.problem, r) <= 1e-8);
    CHECK(report.iterations < 73231);  // NLGS alone: 73 231 sweeps to 1e-8 (fclib_solve, measured)
  }
}
