// SPDX-License-Identifier: MIT
// LMGC90's convergence norms (MODEL.md §4.4; LMGC90 nlgs compute_convergence_norms_nlgs),
// accumulated contact by contact. For r⁰ the current impulse, r¹ the local solution with the
// others frozen (not applied) and W = W_αα:
//   r̄ = ½(r⁰ + r¹), Δv = W(r⁰ − r¹), DVDV = |Δv|², DVDVRR = |Δv|²|r̄|², DVoR = r̄·Δv,
//   WRR = ½(W r⁰·r⁰ + W r¹·r¹), WRWR = ½(|W r⁰|² + |W r¹|²);
// N = contacts with r¹_n > 0, QuadWR = sqrt(ΣWRWR/N), MeanWRR = ΣWRR/N, and
//   QuadDV = sqrt(ΣDVDV/N)/QuadWR, MaxmDV = sqrt(max DVDV)/QuadWR,
//   QuadDVR = sqrt(ΣDVDVRR/N)/MeanWRR, MaxmDVR = sqrt(max DVDVRR)/MeanWRR, MeanDVoR = ΣDVoR/ΣWRR
// (the division by tol is the criterion's, solvers/convergence.hpp). Shared by the matrix-free
// and the assembled Gauss–Seidel so both report the same numbers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <type_traits>

#include <moreau/report/solve_report.hpp>

namespace moreau::solvers {

struct lmgc90_norm_sums {
  double sum_dvdv = 0, max_dvdv = 0, sum_dvdvrr = 0, max_dvdvrr = 0, sum_dvor = 0, sum_wrr = 0, sum_wrwr = 0;
  std::size_t loaded = 0;

  /// One contact: r⁰, r¹ and W r⁰, W r¹ (scalars for 1-D contacts, 3-vectors otherwise).
  template <class V> void add(const V& r0, const V& r1, const V& wr0, const V& wr1) noexcept {
    const V dv = wr0 - wr1;
    const V rbar = (r0 + r1) / 2;
    const double dvdv = double(square(dv));
    sum_dvdv += dvdv;
    max_dvdv = std::max(max_dvdv, dvdv);
    const double dvdvrr = dvdv * double(square(rbar));
    sum_dvdvrr += dvdvrr;
    max_dvdvrr = std::max(max_dvdvrr, dvdvrr);
    sum_dvor += double(dot(rbar, dv));
    sum_wrr += 0.5 * double(dot(wr0, r0) + dot(wr1, r1));
    sum_wrwr += 0.5 * double(square(wr0) + square(wr1));
    if (normal(r1) > 0) ++loaded;
  }

  /// Adds the sums of a later range of contacts (their maxima taken).
  void merge(const lmgc90_norm_sums& o) noexcept {
    sum_dvdv += o.sum_dvdv;
    max_dvdv = std::max(max_dvdv, o.max_dvdv);
    sum_dvdvrr += o.sum_dvdvrr;
    max_dvdvrr = std::max(max_dvdvrr, o.max_dvdvrr);
    sum_dvor += o.sum_dvor;
    sum_wrr += o.sum_wrr;
    sum_wrwr += o.sum_wrwr;
    loaded += o.loaded;
  }

  /// The normalised norms into m. `negligible`: the reactions change velocities by round-off
  /// only (see nonlinear_gauss_seidel::measure), and the norms are left at 0.
  void finish(convergence_measures& m, bool negligible = false) const noexcept {
    m.loaded_contacts = loaded;
    if (loaded == 0 || !(sum_wrwr > 0) || !(sum_wrr > 0) || negligible) return;
    const double n = double(loaded);
    const double quad_wr = std::sqrt(sum_wrwr / n);
    const double mean_wrr = sum_wrr / n;
    m.quad_dv = std::sqrt(sum_dvdv / n) / quad_wr;
    m.maxm_dv = std::sqrt(max_dvdv) / quad_wr;
    m.quad_dvr = std::sqrt(sum_dvdvrr / n) / mean_wrr;
    m.maxm_dvr = std::sqrt(max_dvdvrr) / mean_wrr;
    m.mean_dv_or = sum_dvor / sum_wrr;
  }

 private:
  template <class V> static auto square(const V& v) noexcept {
    if constexpr (std::is_arithmetic_v<V>) return v * v; else return v.squaredNorm();
  }
  template <class V> static auto dot(const V& a, const V& b) noexcept {
    if constexpr (std::is_arithmetic_v<V>) return a * b; else return a.dot(b);
  }
  template <class V> static auto normal(const V& v) noexcept {
    if constexpr (std::is_arithmetic_v<V>) return v; else return v[0];
  }
};

}  // namespace moreau::solvers
