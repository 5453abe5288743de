// SPDX-License-Identifier: MIT
// Size distributions of a granular sample (the AWJ granulometry, MODEL.md §0.1 step 1): distributions of bead DIAMETERS d [m]
// sampled BY NUMBER (one draw = one bead), by inverse transform of the number CDF F(d) driven by
// split_mix64 only, so a seed gives the same beads everywhere. Distributions given by mass (the
// way sieves report them) are converted exactly: number density n(d) ∝ m(d)/d³. Also the
// two-sample Kolmogorov–Smirnov statistic (MODEL.md §2.3 "same granulometry" check) and histograms.
#pragma once

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/random.hpp>

namespace moreau::generation {

/// A distribution of bead diameters that can be sampled by number.
///
/// | expression             | type   | semantics                                                  |
/// |------------------------|--------|------------------------------------------------------------|
/// | `d.validate()`         | void   | throws moreau::error naming the bad field                  |
/// | `d.sample(rng)`        | double | one diameter [m], distributed by number; O(1) or O(log k)  |
/// | `d.number_cdf(x)`      | double | fraction by number of beads with diameter ≤ x [-]           |
template <class D>
concept DiameterDistribution = requires(const D& d, split_mix64& rng, double x) {
  { d.validate() } -> std::same_as<void>;
  { d.sample(rng) } -> std::same_as<double>;
  { d.number_cdf(x) } -> std::same_as<double>;
};

namespace detail {

inline void require_diameter_range(double d_min, double d_max, const char* where, bool allow_open) {
  if (allow_open) {
    require(std::isfinite(d_min) && d_min >= 0.0, where, "d_min must be finite and >= 0", d_min);
    require(!std::isnan(d_max), where, "d_max must not be NaN", d_max);
  } else {
    require_positive(d_min, where, "d_min");
    require_positive(d_max, where, "d_max");
  }
  require(d_max > d_min, where, "d_max must be > d_min", d_max);
}

/// Standard normal CDF Φ(z) = erfc(−z/√2)/2.
[[nodiscard]] inline double normal_cdf(double z) noexcept { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

/// Φ⁻¹(p) for p ∈ (0, 1): Acklam's rational approximation (|rel. error| < 1.2e-9) followed by
/// one Halley step on Φ(z) − p, which brings it to ~1e-15. Returns ∓inf at p = 0, 1.
[[nodiscard]] inline double normal_quantile(double p) noexcept {
  if (p <= 0.0) return -std::numeric_limits<double>::infinity();
  if (p >= 1.0) return std::numeric_limits<double>::infinity();
  constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                          1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                          6.680131188771972e+01,  -1.328068155288572e+01};
  constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                          -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  constexpr double e[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                          3.754408661907416e+00};
  constexpr double p_low = 0.02425;
  double z;
  if (p < p_low) {
    const double q = std::sqrt(-2.0 * std::log(p));
    z = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((e[0] * q + e[1]) * q + e[2]) * q + e[3]) * q + 1.0);
  } else if (p <= 1.0 - p_low) {
    const double q = p - 0.5;
    const double r = q * q;
    z = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    z = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((e[0] * q + e[1]) * q + e[2]) * q + e[3]) * q + 1.0);
  }
  // Halley: err = Φ(z) − p, u = err·√(2π)·exp(z²/2), z ← z − u/(1 + z u/2).
  const double err = normal_cdf(z) - p;
  const double u = err * std::sqrt(2.0 * 3.141592653589793238462643) * std::exp(0.5 * z * z);
  return z - u / (1.0 + 0.5 * z * u);
}

/// Inverse of the number CDF of n(d) ∝ d⁻³ on [a, b]: F(d) = (a⁻² − d⁻²)/(a⁻² − b⁻²).
[[nodiscard]] inline double inverse_cube_quantile(double a, double b, double u) noexcept {
  const double ia2 = 1.0 / (a * a);
  const double ib2 = 1.0 / (b * b);
  const double d = 1.0 / std::sqrt(ia2 - u * (ia2 - ib2));
  return std::clamp(d, a, b);
}

}  // namespace detail

/// Uniform by number: every diameter in [d_min, d_max] equally likely per bead (MODEL.md §7
/// reference scene: [0.12, 0.24] mm). Number mean (d_min + d_max)/2.
struct uniform_by_number {
  double d_min = 0.12e-3;  ///< smallest diameter, > 0 [m]
  double d_max = 0.24e-3;  ///< largest diameter, > d_min [m]

  void validate() const { detail::require_diameter_range(d_min, d_max, "moreau::generation::uniform_by_number", false); }
  [[nodiscard]] double sample(split_mix64& rng) const noexcept { return d_min + (d_max - d_min) * rng.uniform(); }
  [[nodiscard]] double number_cdf(double d) const noexcept {
    return std::clamp((d - d_min) / (d_max - d_min), 0.0, 1.0);
  }
};

/// Uniform by volume (mass): the bead VOLUME per unit diameter is constant on [d_min, d_max],
/// so the number density is n(d) ∝ d⁻³ (many small beads, few large ones). Number CDF
/// F(d) = (d_min⁻² − d⁻²)/(d_min⁻² − d_max⁻²); number mean 2 d_min d_max/(d_min + d_max).
struct uniform_by_volume {
  double d_min = 0.12e-3;  ///< smallest diameter, > 0 [m]
  double d_max = 0.24e-3;  ///< largest diameter, > d_min [m]

  void validate() const { detail::require_diameter_range(d_min, d_max, "moreau::generation::uniform_by_volume", false); }
  [[nodiscard]] double sample(split_mix64& rng) const noexcept {
    return detail::inverse_cube_quantile(d_min, d_max, rng.uniform());
  }
  [[nodiscard]] double number_cdf(double d) const noexcept {
    if (d <= d_min) return 0.0;
    if (d >= d_max) return 1.0;
    return (1.0 / (d_min * d_min) - 1.0 / (d * d)) / (1.0 / (d_min * d_min) - 1.0 / (d_max * d_max));
  }
};

/// Log-normal by number, truncated to [d_min, d_max]: ln d ~ N(ln median, ln² geometric_sd)
/// conditioned on d_min ≤ d ≤ d_max. d_min = 0, d_max = inf leave it untruncated. `median` is
/// the median of the UNtruncated law (it stays the median when the cut is symmetric in ln d).
struct log_normal {
  double median = 0.18e-3;                                  ///< median diameter e^μ, > 0 [m]
  double geometric_sd = 1.3;                                ///< geometric standard deviation e^σ, > 1 [-]
  double d_min = 0.0;                                       ///< lower cut, ≥ 0 (0: none) [m]
  double d_max = std::numeric_limits<double>::infinity();   ///< upper cut, > d_min (inf: none) [m]

  void validate() const {
    constexpr const char* where = "moreau::generation::log_normal";
    require_positive(median, where, "median");
    require(std::isfinite(geometric_sd) && geometric_sd > 1.0, where, "geometric_sd must be finite and > 1",
            geometric_sd);
    detail::require_diameter_range(d_min, d_max, where, true);
    require(number_mass_between(d_min, d_max) > 1e-12, where,
            "the window [d_min, d_max] must hold a non-negligible fraction (> 1e-12) of the law; d_max was", d_max);
  }
  [[nodiscard]] double sample(split_mix64& rng) const noexcept {
    const double lo = detail::normal_cdf(z_of(d_min));
    const double hi = detail::normal_cdf(z_of(d_max));
    const double z = detail::normal_quantile(lo + (hi - lo) * rng.uniform());
    return std::clamp(std::exp(std::log(median) + z * std::log(geometric_sd)), d_min, d_max);
  }
  [[nodiscard]] double number_cdf(double d) const noexcept {
    if (d <= d_min) return 0.0;
    if (d >= d_max) return 1.0;
    return number_mass_between(d_min, d) / number_mass_between(d_min, d_max);
  }

 private:
  [[nodiscard]] double z_of(double d) const noexcept {
    if (d <= 0.0) return -std::numeric_limits<double>::infinity();
    return (std::log(d) - std::log(median)) / std::log(geometric_sd);
  }
  [[nodiscard]] double number_mass_between(double a, double b) const noexcept {
    return detail::normal_cdf(z_of(b)) - detail::normal_cdf(z_of(a));
  }
};

/// A sieve analysis: cumulative fraction BY MASS passing each sieve size, piecewise linear in d
/// between the sizes (so the mass density m(d) is constant, m_k, on each interval k).
///
/// Sampling by number (design choice): the number density is n(d) ∝ m(d)/d³. Rather than draw
/// d from the mass CDF and accept it with probability (sizes.front()/d)³ (rejection: the same
/// law, but a variable, possibly large number of draws per bead), we sample that law exactly by
/// composition. Interval k has number weight w_k = m_k ∫ d⁻³ dd = m_k (d_k⁻² − d_{k+1}⁻²)/2;
/// pick k with probability w_k/Σw (one uniform, linear scan), then invert the d⁻³ CDF on
/// [d_k, d_{k+1}] (a second uniform). Two draws per bead, always; the MASS distribution of the
/// beads then matches the table.
struct sieve_table {
  std::vector<double> sizes;                        ///< sieve apertures, strictly increasing, > 0 [m]
  std::vector<double> cumulative_passing_fraction;  ///< mass fraction finer than each size, non-decreasing, 0 first, 1 last [-]

  void validate() const {
    constexpr const char* where = "moreau::generation::sieve_table";
    require(sizes.size() >= 2, where, "needs at least 2 sizes; size count", sizes.size());
    require(cumulative_passing_fraction.size() == sizes.size(), where,
            "cumulative_passing_fraction must have one entry per size; entry count", cumulative_passing_fraction.size());
    for (std::size_t k = 0; k < sizes.size(); ++k) {
      require_positive(sizes[k], where, "sizes[" + std::to_string(k) + "]");
      require_in_range(cumulative_passing_fraction[k], 0.0, 1.0, where,
                       "cumulative_passing_fraction[" + std::to_string(k) + "]");
      if (k > 0) {
        require(sizes[k] > sizes[k - 1], where, "sizes must be strictly increasing; sizes[" + std::to_string(k) + "]",
                sizes[k]);
        require(cumulative_passing_fraction[k] >= cumulative_passing_fraction[k - 1], where,
                "cumulative_passing_fraction must be non-decreasing; entry " + std::to_string(k), cumulative_passing_fraction[k]);
      }
    }
    require(cumulative_passing_fraction.front() == 0.0, where,
            "cumulative_passing_fraction must start at 0 (the first size bounds the grains from below)",
            cumulative_passing_fraction.front());
    require(cumulative_passing_fraction.back() == 1.0, where,
            "cumulative_passing_fraction must end at 1 (the last size bounds the grains from above)",
            cumulative_passing_fraction.back());
  }

  /// Fraction by mass finer than d [-]: the table, interpolated linearly.
  [[nodiscard]] double mass_cdf(double d) const noexcept {
    if (d <= sizes.front()) return 0.0;
    if (d >= sizes.back()) return 1.0;
    const std::size_t k = interval_of(d);
    const double t = (d - sizes[k]) / (sizes[k + 1] - sizes[k]);
    return cumulative_passing_fraction[k] + t * (cumulative_passing_fraction[k + 1] - cumulative_passing_fraction[k]);
  }

  /// One diameter by number: two uniforms, O(k) in the number of sieves k (no hidden state).
  [[nodiscard]] double sample(split_mix64& rng) const noexcept {
    const double target = rng.uniform() * number_weight_below(sizes.size() - 1);
    // First interval k whose cumulative weight W_{k+1} exceeds target; empty intervals
    // (w_k = 0) can only be chosen if target = W_k exactly, so they are skipped explicitly.
    std::size_t k = 0;
    double cumulative = 0.0;
    for (; k + 2 < sizes.size(); ++k) {
      const double wk = number_weight(k);
      if (wk > 0.0 && cumulative + wk > target) break;
      cumulative += wk;
    }
    while (k > 0 && number_weight(k) <= 0.0) --k;
    return detail::inverse_cube_quantile(sizes[k], sizes[k + 1], rng.uniform());
  }
  [[nodiscard]] double number_cdf(double d) const noexcept {
    if (d <= sizes.front()) return 0.0;
    if (d >= sizes.back()) return 1.0;
    const std::size_t k = interval_of(d);
    const double a = sizes[k];
    return (number_weight_below(k) + 0.5 * mass_density(k) * (1.0 / (a * a) - 1.0 / (d * d))) /
           number_weight_below(sizes.size() - 1);
  }

 private:
  [[nodiscard]] std::size_t interval_of(double d) const noexcept {
    const auto it = std::upper_bound(sizes.begin(), sizes.end(), d);
    const auto k = static_cast<std::size_t>(it - sizes.begin());
    return std::min(k == 0 ? 0 : k - 1, sizes.size() - 2);
  }
  /// m_k: mass fraction per unit diameter on interval k [1/m].
  [[nodiscard]] double mass_density(std::size_t k) const noexcept {
    return (cumulative_passing_fraction[k + 1] - cumulative_passing_fraction[k]) / (sizes[k + 1] - sizes[k]);
  }
  /// w_k = m_k (d_k⁻² − d_{k+1}⁻²)/2: number weight of interval k (up to a common factor).
  [[nodiscard]] double number_weight(std::size_t k) const noexcept {
    const double a = sizes[k], b = sizes[k + 1];
    return 0.5 * mass_density(k) * (1.0 / (a * a) - 1.0 / (b * b));
  }
  /// W_k = Σ_{j<k} w_j.
  [[nodiscard]] double number_weight_below(std::size_t k) const noexcept {
    double w = 0.0;
    for (std::size_t j = 0; j < k; ++j) w += number_weight(j);
    return w;
  }
};

static_assert(DiameterDistribution<uniform_by_number>);
static_assert(DiameterDistribution<uniform_by_volume>);
static_assert(DiameterDistribution<log_normal>);
static_assert(DiameterDistribution<sieve_table>);

/// n diameters [m] from `dist`, validated first, drawn in order from split_mix64(seed).
template <DiameterDistribution D>
[[nodiscard]] std::vector<double> sample_diameters(const D& dist, std::size_t n, std::uint64_t seed) {
  dist.validate();
  split_mix64 rng(seed);
  std::vector<double> d(n);
  for (double& x : d) x = dist.sample(rng);
  return d;
}

/// Two-sample Kolmogorov–Smirnov statistic D = sup_x |F_a(x) − F_b(x)| of the empirical CDFs
/// (ties handled: both CDFs step past a repeated value before comparing). O((n+m) log(n+m)).
[[nodiscard]] inline double ks_distance(std::vector<double> a, std::vector<double> b) {
  constexpr const char* where = "moreau::generation::ks_distance";
  require(!a.empty(), where, "first sample must not be empty; size", a.size());
  require(!b.empty(), where, "second sample must not be empty; size", b.size());
  for (double x : a) require(!std::isnan(x), where, "samples must not hold NaN", x);
  for (double x : b) require(!std::isnan(x), where, "samples must not hold NaN", x);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  const double na = static_cast<double>(a.size()), nb = static_cast<double>(b.size());
  std::size_t i = 0, j = 0;
  double d = 0.0;
  while (i < a.size() && j < b.size()) {
    const double x = std::min(a[i], b[j]);
    while (i < a.size() && a[i] == x) ++i;
    while (j < b.size() && b[j] == x) ++j;
    d = std::max(d, std::abs(static_cast<double>(i) / na - static_cast<double>(j) / nb));
  }
  return d;
}

/// Asymptotic critical value of the two-sample KS test at level alpha:
/// D_crit = c(α) sqrt((n + m)/(n m)), c(α) = sqrt(−ln(α/2)/2) (c(0.05) = 1.358). Reject "same
/// law" when ks_distance > D_crit. Fine for n, m ≳ 50.
[[nodiscard]] inline double ks_critical_value(std::size_t n, std::size_t m, double alpha) {
  constexpr const char* where = "moreau::generation::ks_critical_value";
  require(n > 0, where, "first sample size n must be > 0", n);
  require(m > 0, where, "second sample size m must be > 0", m);
  require(alpha > 0.0 && alpha < 1.0, where, "alpha must lie in (0, 1)", alpha);
  const double c = std::sqrt(-0.5 * std::log(0.5 * alpha));
  const double dn = static_cast<double>(n), dm = static_cast<double>(m);
  return c * std::sqrt((dn + dm) / (dn * dm));
}

/// Counts of values in equal bins [edges[k], edges[k+1]) (the last bin closed on the right).
struct histogram {
  std::vector<double> edges;           ///< bin_count + 1 increasing bin edges [unit of the data]
  std::vector<std::size_t> counts;     ///< values per bin [-]
  std::size_t underflow_count = 0;     ///< values below edges.front() (NaN counts here too) [-]
  std::size_t overflow_count = 0;      ///< values above edges.back() [-]
  std::size_t total_count = 0;         ///< all values seen, in range or not [-]

  /// counts[k] / total_count: fraction of all values in bin k [-].
  [[nodiscard]] std::vector<double> fractions() const {
    std::vector<double> f(counts.size(), 0.0);
    if (total_count == 0) return f;
    for (std::size_t k = 0; k < counts.size(); ++k)
      f[k] = static_cast<double>(counts[k]) / static_cast<double>(total_count);
    return f;
  }
  /// counts[k] / (total_count · width_k): a probability density; Σ density·width = in-range fraction [1/unit].
  [[nodiscard]] std::vector<double> density() const {
    std::vector<double> f = fractions();
    for (std::size_t k = 0; k < f.size(); ++k) f[k] /= edges[k + 1] - edges[k];
    return f;
  }
};

/// Histogram of `values` on bin_count equal bins spanning [lo, hi].
[[nodiscard]] inline histogram make_histogram(std::span<const double> values, double lo, double hi,
                                              std::size_t bin_count) {
  constexpr const char* where = "moreau::generation::make_histogram";
  require(std::isfinite(lo), where, "lo must be finite", lo);
  require(std::isfinite(hi) && hi > lo, where, "hi must be finite and > lo", hi);
  require(bin_count > 0, where, "bin_count must be > 0", bin_count);
  histogram h;
  h.edges.resize(bin_count + 1);
  const double width = (hi - lo) / static_cast<double>(bin_count);
  for (std::size_t k = 0; k <= bin_count; ++k) h.edges[k] = lo + width * static_cast<double>(k);
  h.edges.back() = hi;
  h.counts.assign(bin_count, 0);
  for (double x : values) {
    ++h.total_count;
    if (!(x >= lo)) {
      ++h.underflow_count;
    } else if (x > hi) {
      ++h.overflow_count;
    } else {
      auto k = static_cast<std::size_t>((x - lo) / width);
      if (k >= bin_count) k = bin_count - 1;
      // Guard the rounding of (x − lo)/width at the edges.
      while (k > 0 && x < h.edges[k]) --k;
      while (k + 1 < bin_count && x >= h.edges[k + 1]) ++k;
      ++h.counts[k];
    }
  }
  return h;
}

}  // namespace moreau::generation
