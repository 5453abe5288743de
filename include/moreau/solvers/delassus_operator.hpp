// SPDX-License-Identifier: MIT
// The Delassus operator W of a local problem as the splitting solvers see it (solvers/admm.hpp):
// W x, W_αα, μ_α, q, and solves with the shifted matrix W + c I (c > 0, so it is positive
// definite even where W is only semi-definite: redundant contacts, a body held by four).
//
//   assembled_delassus   W stored (an FCLIB file, world::local_problem(), or a stalled step's W
//                        from contact/step_assembly.hpp): W + c I factored once per c by a sparse
//                        LDLᵀ (Eigen SimplicialLDLT), exact solves.
// ADMM takes any type with this interface (admm::solve_with); a matrix-free one (conjugate
// gradients on H M⁻¹ Hᵀ + c I) would plug in here, and is not written: on the sizes the
// automatic policy hands over (≤ 1 000 contacts) the direct solve is the cheaper.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <moreau/contact/local_problem.hpp>
#include <moreau/core/math.hpp>

namespace moreau::solvers {

/// W of an assembled local_problem; the problem must outlive the operator.
class assembled_delassus {
 public:
  explicit assembled_delassus(const contact::local_problem& p) : p_(p), w_(p.delassus.to_sparse()) {
    identity_.resize(w_.rows(), w_.cols());
    identity_.setIdentity();
  }

  [[nodiscard]] std::size_t contact_count() const noexcept { return p_.contact_count(); }
  [[nodiscard]] double friction(std::size_t a) const noexcept { return p_.friction[Eigen::Index(a)]; }
  [[nodiscard]] Eigen::Matrix3d diagonal_block(std::size_t a) const { return p_.delassus.diagonal_block(a); }
  [[nodiscard]] const Eigen::VectorXd& free_velocity() const noexcept { return p_.free_velocity; }

  /// y = W x.
  void multiply(const Eigen::VectorXd& x, Eigen::VectorXd& y) const {
    y.resize(x.size());
    for (std::size_t a = 0; a < p_.contact_count(); ++a)
      y.segment<3>(Eigen::Index(3 * a)) = p_.delassus.row_times(a, x);
  }

  /// Factors W + c I (the pattern once, the numbers for every new c). False if LDLᵀ fails.
  bool set_shift(double c) {
    shifted_ = w_ + c * identity_;
    if (!analysed_) {
      ldlt_.analyzePattern(shifted_);
      analysed_ = true;
    }
    ldlt_.factorize(shifted_);
    return ldlt_.info() == Eigen::Success;
  }

  /// x = (W + c I)⁻¹ b for the last c (x enters as a guess, unused: the solve is direct).
  void solve_shifted(const Eigen::VectorXd& b, Eigen::VectorXd& x) { x = ldlt_.solve(b); }

 private:
  const contact::local_problem& p_;
  Eigen::SparseMatrix<double> w_;
  Eigen::SparseMatrix<double> identity_;
  Eigen::SparseMatrix<double> shifted_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt_;
  bool analysed_ = false;
};

}  // namespace moreau::solvers
