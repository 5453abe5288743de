// SPDX-License-Identifier: MIT
// Moreau against Siconos numerics (4.4, Debian libsiconos-numerics-dev) on the FCLIB problems:
// the same local problem (W, q, μ) handed to our assembled solvers (block NLGS with the
// Alart–Curnier local solver, fixed order, error checked every sweep; ADMM; the automatic
// policy, NLGS then ADMM when it stalls) and to Siconos' fc3d solvers through fc3d_driver,
// from r = 0, to the same tolerance on the same error.
//
// The error is Siconos' own fc3d_compute_error, called on every solver's final r (ours
// included), with the norm that Siconos' solvers pass it, ‖q‖; our own natural-map error
// (solvers/local_problem.hpp, normalised by max(‖q‖, ‖r‖, ‖u‖)) is printed beside it so the
// two definitions can be compared on the same r. A run counts as reaching tol when Siconos'
// error does. wall_s is the best of `repeats` solves; Siconos' time includes its per-solve
// set-up inside fc3d_driver (as a user calling it pays), not the conversion of the matrix.
//
// One line per (file, tol, solver):
//   case=<file> tol=… solver=<moreau_block_nlgs|moreau_admm|moreau_automatic|siconos_NAME>
//   iterations=… wall_s=… error=… moreau_error=… reached=<yes|no>
// then per (file, tol): `fastest_siconos=NAME wall_s=…  moreau_automatic_wall_s=…  speedup=…`.
//
// Build: cmake --preset bench -D MOREAU_ENABLE_HDF5=ON -D MOREAU_ENABLE_SICONOS=ON
// Usage: siconos_fclib [folder|file…]   (default: MOREAU_SHARED_DIR/fclib)
#include <cstdio>

#if defined(MOREAU_HAS_SICONOS) && defined(MOREAU_HAS_HDF5)

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <type_traits>
#include <vector>

#include <moreau/io/fclib.hpp>
#include <moreau/solvers/admm.hpp>
#include <moreau/solvers/automatic.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>

#include "../common/fclib_inputs.hpp"

#include <FrictionContactProblem.h>
#include <Friction_cst.h>
#include <NonSmoothDrivers.h>
#include <NumericsMatrix.h>
#include <SolverOptions.h>
#include <SparseBlockMatrix.h>
#include <fc3d_compute_error.h>

namespace {

// Our local problem as a Siconos FrictionContactProblem with W in sparse-block storage (3×3
// blocks, the storage Siconos' own FCLIB reader builds and its Gauss–Seidel solvers expect).
class siconos_problem {
 public:
  explicit siconos_problem(const moreau::solvers::local_problem& p)
      : q_(p.free_velocity.data(), p.free_velocity.data() + p.free_velocity.size()),
        mu_(p.friction.data(), p.friction.data() + p.friction.size()) {
    const int n = int(3 * p.contact_count());
    NumericsMatrix* triplet = NM_create(NM_SPARSE, n, n);
    NM_triplet_alloc(triplet, CS_INT(9 * p.delassus.blocks.size()));
    const Eigen::SparseMatrix<double> w = p.delassus.to_sparse();
    for (Eigen::Index k = 0; k < w.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(w, k); it; ++it)
        NM_zentry(triplet, int(it.row()), int(it.col()), it.value(), 0.0);
    matrix_ = NM_create(NM_SPARSE_BLOCK, n, n);
    matrix_->matrix1 = SBM_new();
    SBM_from_csparse(3, NM_csc(triplet), matrix_->matrix1);
    NM_free(triplet);
    problem_ = frictionContactProblem_new_with_data(3, int(p.contact_count()), matrix_, q_.data(), mu_.data());
  }
  siconos_problem(const siconos_problem&) = delete;
  siconos_problem& operator=(const siconos_problem&) = delete;
  ~siconos_problem() {
    // The problem does not own q and μ here; detach them before Siconos frees it.
    problem_->q = nullptr;
    problem_->mu = nullptr;
    frictionContactProblem_free(problem_);
  }
  [[nodiscard]] FrictionContactProblem* get() const noexcept { return problem_; }
  [[nodiscard]] double norm_q() const noexcept {
    double s = 0;
    for (const double x : q_) s += x * x;
    return std::sqrt(s);
  }

  /// Siconos' error of r (u = W r + q is recomputed by fc3d_compute_error).
  [[nodiscard]] double error(std::vector<double> r) const {
    std::vector<double> u(r.size(), 0.0);
    SolverOptions* options = solver_options_create(SICONOS_FRICTION_3D_NSGS);
    double e = 0;
    fc3d_compute_error(problem_, r.data(), u.data(), 1e-16, options, norm_q(), &e);
    solver_options_delete(options);
    return e;
  }

 private:
  std::vector<double> q_, mu_;
  NumericsMatrix* matrix_ = nullptr;
  FrictionContactProblem* problem_ = nullptr;
};

struct siconos_solver {
  const char* name;
  int id;
  int error_evaluation = -1;  // NSGS: SICONOS_FRICTION_3D_NSGS_ERROR_EVALUATION_*, -1 = default
};

struct outcome {
  int iterations = 0;
  double wall_s = 0;
  std::vector<double> reaction;
  int crashed_signal = 0;  // the solver aborted (some Siconos solvers assert on these problems)
};

// Runs the solver `repeats` times in a child process, so that a solver that aborts (an
// assertion inside Siconos) is reported instead of ending the benchmark.
outcome run_siconos(const siconos_problem& problem, const siconos_solver& s, double tol, int repeats) {
  outcome out;
  const std::size_t n = std::size_t(3 * problem.get()->numberOfContacts);
  int channel[2];
  if (pipe(channel) != 0) std::exit(3);
  std::fflush(stdout);
  const pid_t child = fork();
  if (child == 0) {
    close(channel[0]);
    double best = 1e300;
    int iterations = 0;
    std::vector<double> r(n, 0.0), u(n, 0.0);
    for (int k = 0; k < repeats; ++k) {
      SolverOptions* options = solver_options_create(s.id);
      options->iparam[SICONOS_IPARAM_MAX_ITER] = 100000;
      options->dparam[SICONOS_DPARAM_TOL] = tol;
      if (s.error_evaluation >= 0) options->iparam[SICONOS_FRICTION_3D_IPARAM_ERROR_EVALUATION] = s.error_evaluation;
      std::fill(r.begin(), r.end(), 0.0);
      std::fill(u.begin(), u.end(), 0.0);
      const auto t0 = std::chrono::steady_clock::now();
      (void)fc3d_driver(problem.get(), r.data(), u.data(), options);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      iterations = options->iparam[SICONOS_IPARAM_ITER_DONE];
      solver_options_delete(options);
    }
    const auto put = [&](const void* data, std::size_t bytes) {
      for (auto* p = static_cast<const char*>(data); bytes > 0;) {
        const ssize_t w = write(channel[1], p, bytes);
        if (w <= 0) _exit(4);
        p += w;
        bytes -= std::size_t(w);
      }
    };
    put(&iterations, sizeof iterations);
    put(&best, sizeof best);
    put(r.data(), n * sizeof(double));
    close(channel[1]);
    _exit(0);
  }
  close(channel[1]);
  std::vector<char> bytes;
  char buffer[1 << 16];
  for (ssize_t got; (got = read(channel[0], buffer, sizeof buffer)) > 0;) bytes.insert(bytes.end(), buffer, buffer + got);
  close(channel[0]);
  int status = 0;
  waitpid(child, &status, 0);
  const std::size_t expected = sizeof(int) + sizeof(double) + n * sizeof(double);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || bytes.size() != expected) {
    out.crashed_signal = WIFSIGNALED(status) ? WTERMSIG(status) : -1;
    return out;
  }
  std::memcpy(&out.iterations, bytes.data(), sizeof(int));
  std::memcpy(&out.wall_s, bytes.data() + sizeof(int), sizeof(double));
  out.reaction.resize(n);
  std::memcpy(out.reaction.data(), bytes.data() + sizeof(int) + sizeof(double), n * sizeof(double));
  return out;
}

}  // namespace

/// One of our solvers on the problem: prints its line, returns its best wall time.
template <class Solver>
double run_ours(const moreau::io::fclib_problem& data, const siconos_problem& problem, const std::string& name,
                const char* label, double tol, int repeats) {
  Solver solver;
  typename Solver::parameters params;
  params.tolerance = tol;
  if constexpr (std::is_same_v<Solver, moreau::solvers::admm>) {
    params.max_iterations = 100000;
  } else {
    params.sweeps_per_check = 1;
    params.max_checks = 100000;
  }
  double wall = 1e300;
  moreau::solve_report report;
  Eigen::VectorXd r;
  for (int k = 0; k < repeats; ++k) {
    r = Eigen::VectorXd();
    const auto t0 = std::chrono::steady_clock::now();
    report = solver.solve(data.problem, r, params);
    wall = std::min(wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  const std::vector<double> ours_r(r.data(), r.data() + r.size());
  const double error = problem.error(ours_r);
  std::printf("case=%s tol=%.0e solver=%s iterations=%d wall_s=%.6f error=%.3e moreau_error=%.3e reached=%s\n",
              name.c_str(), tol, label, report.iterations, wall, error, moreau::solvers::natural_map_error(data.problem, r),
              error <= tol ? "yes" : "no");
  return error <= tol ? wall : 1e300;
}

int main(int argc, char** argv) {
  using namespace moreau::solvers;
  const std::vector<std::filesystem::path> files = moreau::bench::fclib_inputs(argc, argv);
  if (files.empty()) {
    std::printf("siconos_fclib: no .hdf5 files given or found\n");
    return 1;
  }
  const std::vector<siconos_solver> solvers = {
      {"NSGS", SICONOS_FRICTION_3D_NSGS},
      {"NSGS_light", SICONOS_FRICTION_3D_NSGS, SICONOS_FRICTION_3D_NSGS_ERROR_EVALUATION_LIGHT_WITH_FULL_FINAL},
      {"PROX", SICONOS_FRICTION_3D_PROX},
      {"NSN_AC", SICONOS_FRICTION_3D_NSN_AC},
      {"NSN_FB", SICONOS_FRICTION_3D_NSN_FB},
      {"NSN_NM", SICONOS_FRICTION_3D_NSN_NM},
      {"ADMM", SICONOS_FRICTION_3D_ADMM},
      {"TFP", SICONOS_FRICTION_3D_TFP},
      {"DSFP", SICONOS_FRICTION_3D_DSFP},
      {"EG", SICONOS_FRICTION_3D_EG},
      {"VI_FPP", SICONOS_FRICTION_3D_VI_FPP},
  };
  constexpr int repeats = 5;
  for (const auto& file : files) {
    const moreau::io::fclib_problem data = moreau::io::read_fclib(file);
    const siconos_problem problem(data.problem);
    const std::string name = file.filename().string();
    for (const double tol : {1e-4, 1e-6}) {
      // Ours, to the same tolerance on our error (max-normalised, never below Siconos' ‖q‖ one).
      // A run that misses tol on Siconos' error counts as not solved (infinite time).
      run_ours<block_gauss_seidel<criteria::natural_map, order::fixed>>(data, problem, name, "moreau_block_nlgs", tol,
                                                                         repeats);
      run_ours<admm>(data, problem, name, "moreau_admm", tol, repeats);
      const double ours_wall = run_ours<stored_automatic<>>(data, problem, name, "moreau_automatic", tol, repeats);
      double fastest = 1e300;
      const char* fastest_name = "none";
      for (const auto& s : solvers) {
        const outcome o = run_siconos(problem, s, tol, repeats);
        if (o.crashed_signal != 0) {
          std::printf("case=%s tol=%.0e solver=siconos_%s crashed (signal %d)\n", name.c_str(), tol, s.name,
                      o.crashed_signal);
          continue;
        }
        const Eigen::Map<const Eigen::VectorXd> rs(o.reaction.data(), Eigen::Index(o.reaction.size()));
        const double e = problem.error(o.reaction);
        const bool reached = e <= tol;
        std::printf("case=%s tol=%.0e solver=siconos_%s iterations=%d wall_s=%.6f error=%.3e moreau_error=%.3e "
                    "reached=%s\n",
                    name.c_str(), tol, s.name, o.iterations, o.wall_s, e,
                    moreau::solvers::natural_map_error(data.problem, rs), reached ? "yes" : "no");
        if (reached && o.wall_s < fastest) {
          fastest = o.wall_s;
          fastest_name = s.name;
        }
      }
      std::printf("case=%s tol=%.0e fastest_siconos=%s wall_s=%.6f moreau_automatic_wall_s=%.6f speedup=%.2f\n",
                  name.c_str(), tol, fastest_name, fastest, ours_wall,
                  fastest < 1e300 && ours_wall < 1e300 ? fastest / ours_wall : 0.0);
      std::fflush(stdout);
    }
  }
  return 0;
}

#else

int main() {
  std::printf("siconos_fclib: built without Siconos numerics or HDF5 "
              "(-D MOREAU_ENABLE_HDF5=ON -D MOREAU_ENABLE_SICONOS=ON, libsiconos-numerics-dev)\n");
  return 0;
}

#endif
