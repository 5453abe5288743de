// SPDX-License-Identifier: MIT
// The assembled frictional contact problem in local coordinates (FCLIB "local" form; MODEL.md
// §4.1 step 4 with W stored): find r ∈ R^{3n}, u = W r + q, such that for every contact α,
// K_μ ∋ r_α ⟂ û_α = u_α + μ_α‖u_T,α‖e_N ∈ K_μ*, components ordered (n, t, s). The data only:
// the world exports it, io/fclib.hpp reads and writes it, solvers/ solve it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>

namespace moreau::contact {

/// Square sparse matrix of 3×3 blocks in block-CSR order: row α holds the blocks
/// blocks[row_start[α] .. row_start[α+1]) at block columns column[...], sorted by column.
/// This is the layout a Gauss–Seidel sweep wants: contact α reads its row, W_αα included.
struct block_sparse_matrix {
  std::size_t block_count = 0;             ///< n: block rows = block columns (contacts) [-]
  std::vector<std::size_t> row_start;      ///< n + 1 offsets into column/blocks [-]
  std::vector<std::size_t> column;         ///< block column β of each stored block [-]
  std::vector<Eigen::Matrix3d> blocks;     ///< W_αβ, one per stored block [1/kg]
  std::vector<std::size_t> diagonal;       ///< index into blocks of W_αα, one per row [-]

  /// Matrix of n×n zero blocks except the diagonal ones, which are stored (as zeros).
  [[nodiscard]] static block_sparse_matrix diagonal_only(std::size_t n) {
    block_sparse_matrix w;
    w.block_count = n;
    w.row_start.resize(n + 1);
    w.column.resize(n);
    w.blocks.assign(n, Eigen::Matrix3d::Zero());
    w.diagonal.resize(n);
    for (std::size_t a = 0; a <= n; ++a) w.row_start[a] = a;
    for (std::size_t a = 0; a < n; ++a) w.column[a] = w.diagonal[a] = a;
    return w;
  }

  /// Blocks a scalar sparse matrix (3n × 3n). A block is stored when any of its entries is;
  /// a missing diagonal block is stored as zeros so that `diagonal` is always valid.
  [[nodiscard]] static block_sparse_matrix from_sparse(const Eigen::SparseMatrix<double>& a) {
    constexpr std::string_view where = "moreau::solvers::block_sparse_matrix::from_sparse";
    require(a.rows() == a.cols(), where, "matrix must be square", a.cols());
    require(a.rows() % 3 == 0, where, "matrix size must be a multiple of 3", a.rows());
    const std::size_t n = std::size_t(a.rows()) / 3;
    // Entries sorted by (block row, block column); duplicates summed into one block.
    struct entry {
      std::size_t row, col;
      double value;
    };
    std::vector<entry> entries;
    entries.reserve(std::size_t(a.nonZeros()) + n * 9);
    for (Eigen::Index k = 0; k < a.outerSize(); ++k)
      for (Eigen::SparseMatrix<double>::InnerIterator it(a, k); it; ++it)
        entries.push_back({std::size_t(it.row()), std::size_t(it.col()), it.value()});
    for (std::size_t b = 0; b < n; ++b) entries.push_back({3 * b, 3 * b, 0.0});  // diagonal always present
    std::sort(entries.begin(), entries.end(), [](const entry& x, const entry& y) {
      return std::tuple(x.row / 3, x.col / 3) < std::tuple(y.row / 3, y.col / 3);
    });
    block_sparse_matrix w;
    w.block_count = n;
    w.row_start.assign(n + 1, 0);
    w.diagonal.assign(n, 0);
    std::size_t last_row = n, last_col = n;
    for (const entry& e : entries) {
      const std::size_t br = e.row / 3, bc = e.col / 3;
      if (br != last_row || bc != last_col) {
        w.column.push_back(bc);
        w.blocks.push_back(Eigen::Matrix3d::Zero());
        ++w.row_start[br + 1];
        if (br == bc) w.diagonal[br] = w.blocks.size() - 1;
        last_row = br;
        last_col = bc;
      }
      w.blocks.back()(Eigen::Index(e.row % 3), Eigen::Index(e.col % 3)) += e.value;
    }
    for (std::size_t b = 0; b < n; ++b) w.row_start[b + 1] += w.row_start[b];
    return w;
  }

  /// The same matrix as scalar sparse (3n × 3n), all 9 entries of every stored block kept.
  [[nodiscard]] Eigen::SparseMatrix<double> to_sparse() const {
    std::vector<Eigen::Triplet<double>> triplets;
    triplets.reserve(blocks.size() * 9);
    for (std::size_t a = 0; a < block_count; ++a)
      for (std::size_t k = row_start[a]; k < row_start[a + 1]; ++k)
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            triplets.emplace_back(int(3 * a) + i, int(3 * column[k]) + j, blocks[k](i, j));
    Eigen::SparseMatrix<double> s(Eigen::Index(3 * block_count), Eigen::Index(3 * block_count));
    s.setFromTriplets(triplets.begin(), triplets.end());
    return s;
  }

  /// W_αα.
  [[nodiscard]] const Eigen::Matrix3d& diagonal_block(std::size_t a) const noexcept { return blocks[diagonal[a]]; }

  /// Σ_β W_αβ x_β for one block row α (x of size 3n).
  [[nodiscard]] Eigen::Vector3d row_times(std::size_t a, const Eigen::VectorXd& x) const noexcept {
    Eigen::Vector3d y = Eigen::Vector3d::Zero();
    for (std::size_t k = row_start[a]; k < row_start[a + 1]; ++k)
      y.noalias() += blocks[k] * x.segment<3>(Eigen::Index(3 * column[k]));
    return y;
  }

  /// W x (x of size 3n).
  [[nodiscard]] Eigen::VectorXd operator*(const Eigen::VectorXd& x) const {
    Eigen::VectorXd y(Eigen::Index(3 * block_count));
    for (std::size_t a = 0; a < block_count; ++a) y.segment<3>(Eigen::Index(3 * a)) = row_times(a, x);
    return y;
  }
};

/// One assembled frictional contact problem: n contacts, impulses r ∈ R^{3n} ordered
/// (n, t, s) per contact, local velocity u = W r + q.
struct local_problem {
  block_sparse_matrix delassus;      ///< W = Hᵀ M⁻¹ H, 3n × 3n in 3×3 blocks [1/kg]
  Eigen::VectorXd free_velocity;     ///< q ∈ R^{3n}: u at r = 0, (n, t, s) per contact [m/s]
  Eigen::VectorXd friction;          ///< μ_α ≥ 0, one per contact [-]

  /// n, the number of contacts.
  [[nodiscard]] std::size_t contact_count() const noexcept { return std::size_t(friction.size()); }
};

/// Throws moreau::error unless the sizes agree, every number is finite, μ_α ≥ 0 and each
/// W_αα has a positive normal entry (W_αα,nn > 0: the contact can push). O(nnz(W)).
inline void validate(const local_problem& p, std::string_view where) {
  const std::size_t n = p.contact_count();
  require(p.delassus.block_count == n, where, "W must have one block row per contact (block rows)",
          p.delassus.block_count);
  require(std::size_t(p.free_velocity.size()) == 3 * n, where, "q must have 3 entries per contact (size)",
          p.free_velocity.size());
  require(p.delassus.row_start.size() == n + 1 && p.delassus.diagonal.size() == n, where,
          "W's block-CSR index arrays must have n + 1 and n entries (row_start size)", p.delassus.row_start.size());
  require(p.free_velocity.allFinite(), where, "q must be finite", p.free_velocity.norm());
  for (std::size_t a = 0; a < n; ++a) {
    require(std::isfinite(p.friction[Eigen::Index(a)]) && p.friction[Eigen::Index(a)] >= 0.0, where,
            "friction coefficients must be finite and >= 0", p.friction[Eigen::Index(a)]);
    const Eigen::Matrix3d& waa = p.delassus.diagonal_block(a);
    require(waa.allFinite() && waa(0, 0) > 0.0, where, "every W_aa must be finite with W_aa(n, n) > 0 (contact)", a);
  }
  for (const Eigen::Matrix3d& b : p.delassus.blocks) require(b.allFinite(), where, "W must be finite", b.norm());
}

}  // namespace moreau::contact
