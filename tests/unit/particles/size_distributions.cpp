// SPDX-License-Identifier: MIT
// Bead-diameter distributions, KS statistic and histograms of <moreau/particles/generation/size_distributions.hpp>.
#include <moreau/particles/generation/size_distributions.hpp>

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

namespace {

using namespace moreau::generation;

// The diameter range [a, b] of the reference scene (MODEL.md §7), called a and b in the comments
// below; named so that no other test file's locals a, b shadow them in a unity batch [m].
constexpr double d_min = 0.12e-3;
constexpr double d_max = 0.24e-3;

double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / double(v.size()); }

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * double(v.size() - 1))];
}

// sup |F_empirical − F| of a sample against an analytic number CDF (one-sample KS statistic).
template <class D>
double one_sample_ks(std::vector<double> v, const D& dist) {
  std::sort(v.begin(), v.end());
  double d = 0.0;
  const double n = double(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double f = dist.number_cdf(v[i]);
    d = std::max({d, std::abs(double(i + 1) / n - f), std::abs(double(i) / n - f)});
  }
  return d;
}

// Fraction of the total bead volume (∝ Σ d³) carried by beads finer than x.
double mass_fraction_below(const std::vector<double>& v, double x) {
  double below = 0.0, total = 0.0;
  for (double d : v) {
    total += d * d * d;
    if (d <= x) below += d * d * d;
  }
  return below / total;
}

}  // namespace

TEST_CASE("uniform_by_number has mean (a+b)/2 and linear quantiles", "[generation][granulometry]") {
  // Uniform by number on [a, b]: mean (a+b)/2, q-quantile a + q(b−a), all samples in [a, b].
  const auto d = sample_diameters(uniform_by_number{d_min, d_max}, 20000, 7);
  REQUIRE(mean(d) == Approx((d_min + d_max) / 2).epsilon(0.005));
  REQUIRE(quantile(d, 0.25) == Approx(d_min + 0.25 * (d_max - d_min)).epsilon(0.01));
  REQUIRE(quantile(d, 0.90) == Approx(d_min + 0.90 * (d_max - d_min)).epsilon(0.01));
  REQUIRE(*std::min_element(d.begin(), d.end()) >= d_min);
  REQUIRE(*std::max_element(d.begin(), d.end()) <= d_max);
  REQUIRE(one_sample_ks(d, uniform_by_number{d_min, d_max}) < 1.63 / std::sqrt(20000.0));  // α = 1 %
}

TEST_CASE("uniform_by_volume has number density ∝ d^-3 and uniform mass", "[generation][granulometry]") {
  // n(d) ∝ d⁻³ on [a, b]: mean ∫d·d⁻³/∫d⁻³ = 2ab/(a+b) (= 0.16 mm here); by mass, half the
  // volume lies below the midpoint because the mass density is uniform.
  const uniform_by_volume dist{d_min, d_max};
  const auto d = sample_diameters(dist, 40000, 11);
  REQUIRE(2 * d_min * d_max / (d_min + d_max) == Approx(0.16e-3));
  REQUIRE(mean(d) == Approx(2 * d_min * d_max / (d_min + d_max)).epsilon(0.005));
  REQUIRE(mass_fraction_below(d, 0.5 * (d_min + d_max)) == Approx(0.5).margin(0.01));
  REQUIRE(mass_fraction_below(d, d_min + 0.25 * (d_max - d_min)) == Approx(0.25).margin(0.01));
  // Number median: F(d) = 1/2 ⇒ d = (a⁻²/2 + b⁻²/2)^(−1/2).
  REQUIRE(quantile(d, 0.5) == Approx(1.0 / std::sqrt(0.5 / (d_min * d_min) + 0.5 / (d_max * d_max))).epsilon(0.01));
  REQUIRE(dist.number_cdf(d_min) == 0.0);
  REQUIRE(dist.number_cdf(d_max) == 1.0);
  REQUIRE(one_sample_ks(d, dist) < 1.63 / std::sqrt(40000.0));
}

TEST_CASE("log_normal: median, log-moments and truncation", "[generation][granulometry]") {
  // Untruncated: ln d has mean ln(median) and standard deviation ln(geometric_sd).
  const log_normal free{0.18e-3, 1.3};
  const auto d = sample_diameters(free, 40000, 3);
  std::vector<double> ln(d.size());
  std::transform(d.begin(), d.end(), ln.begin(), [](double x) { return std::log(x); });
  const double m = mean(ln);
  double var = 0.0;
  for (double x : ln) var += (x - m) * (x - m);
  var /= double(ln.size() - 1);
  REQUIRE(m == Approx(std::log(0.18e-3)).margin(0.004));  // SE of the mean: 0.26/200 = 0.0013
  REQUIRE(std::sqrt(var) == Approx(std::log(1.3)).epsilon(0.02));
  REQUIRE(quantile(d, 0.5) == Approx(0.18e-3).epsilon(0.01));
  // Φ(1) = 0.8413: the 84 % quantile is median·gsd.
  REQUIRE(quantile(d, 0.8413447) == Approx(0.18e-3 * 1.3).epsilon(0.01));

  // Cut symmetric in ln d at median/1.5 and median·1.5: median unchanged, bounds respected,
  // sample follows the truncated CDF.
  const log_normal cut{0.18e-3, 1.3, 0.12e-3, 0.27e-3};
  const auto dc = sample_diameters(cut, 40000, 5);
  REQUIRE(quantile(dc, 0.5) == Approx(0.18e-3).epsilon(0.01));
  REQUIRE(*std::min_element(dc.begin(), dc.end()) >= 0.12e-3);
  REQUIRE(*std::max_element(dc.begin(), dc.end()) <= 0.27e-3);
  REQUIRE(cut.number_cdf(0.18e-3) == Approx(0.5).margin(1e-12));
  REQUIRE(one_sample_ks(dc, cut) < 1.63 / std::sqrt(40000.0));
  // Truncation really removes the tails: the untruncated law puts 2·(1 − Φ(z)) ≈ 12.2 %
  // outside the cut (z = ln 1.5/ln 1.3 = 1.545).
  const double outside = 1.0 - (free.number_cdf(0.27e-3) - free.number_cdf(0.12e-3));
  REQUIRE(outside == Approx(2 * (1 - moreau::generation::detail::normal_cdf(std::log(1.5) / std::log(1.3)))).epsilon(1e-9));
  REQUIRE(outside == Approx(0.1222).margin(0.001));
}

TEST_CASE("normal_quantile inverts normal_cdf to ~1e-14", "[generation][granulometry]") {
  // Φ⁻¹(Φ(z)) = z over the body and the tails (Acklam + one Halley step).
  for (double z : {-6.0, -3.0, -1.5, -0.3, 0.0, 0.7, 2.0, 4.5, 6.0})
    REQUIRE(moreau::generation::detail::normal_quantile(moreau::generation::detail::normal_cdf(z)) == Approx(z).margin(1e-9));
  REQUIRE(moreau::generation::detail::normal_quantile(0.975) == Approx(1.959963984540054).epsilon(1e-13));
}

TEST_CASE("sieve_table: beads sampled by number reproduce the mass-passing table", "[generation][granulometry]") {
  // A garnet #80-like sieve curve by mass; Σd³ of the number sample below each sieve must give
  // the tabulated passing fraction.
  const sieve_table sieve{{0.10e-3, 0.15e-3, 0.18e-3, 0.25e-3, 0.30e-3}, {0.0, 0.20, 0.50, 0.90, 1.0}};
  const auto d = sample_diameters(sieve, 60000, 13);
  for (std::size_t k = 0; k < sieve.sizes.size(); ++k)
    REQUIRE(mass_fraction_below(d, sieve.sizes[k]) == Approx(sieve.cumulative_passing_fraction[k]).margin(0.01));
  REQUIRE(sieve.mass_cdf(0.165e-3) == Approx(0.35));
  REQUIRE(one_sample_ks(d, sieve) < 1.63 / std::sqrt(60000.0));
  // By NUMBER the fine end dominates: 49 % of the beads are below 0.15 mm (w_0/Σw), against 20 % of the mass.
  const double f = sieve.number_cdf(0.15e-3);
  REQUIRE(f > 0.35);
  REQUIRE(quantile(d, f) == Approx(0.15e-3).epsilon(0.01));

  // A two-point table [a, b] with 0 → 1 is uniform by volume, exactly.
  const sieve_table two{{d_min, d_max}, {0.0, 1.0}};
  for (double x : {0.13e-3, 0.16e-3, 0.2e-3, 0.23e-3})
    REQUIRE(two.number_cdf(x) == Approx(uniform_by_volume{d_min, d_max}.number_cdf(x)).epsilon(1e-12));

  // An empty interval (flat cumulative fraction) holds no beads.
  const sieve_table gap{{0.1e-3, 0.2e-3, 0.3e-3, 0.4e-3}, {0.0, 0.5, 0.5, 1.0}};
  const auto dg = sample_diameters(gap, 5000, 17);
  REQUIRE(std::none_of(dg.begin(), dg.end(), [](double x) { return x > 0.2e-3 && x < 0.3e-3; }));
}

TEST_CASE("ks_distance matches hand-computed values and separates laws", "[generation][granulometry]") {
  // D = sup|F_a − F_b|: {1,2,3} vs {1.5,2.5,3.5,4.5} peaks at x = 3 with 1 − 1/2; with ties
  // {1,1,2} vs {1,2,2} it is 2/3 − 1/3 at x = 1.
  REQUIRE(ks_distance({1, 2, 3}, {1.5, 2.5, 3.5, 4.5}) == Approx(0.5));
  REQUIRE(ks_distance({1, 1, 2}, {1, 2, 2}) == Approx(1.0 / 3.0));
  REQUIRE(ks_distance({1, 2, 3}, {1, 2, 3}) == 0.0);
  REQUIRE(ks_distance({1, 2}, {3, 4}) == 1.0);
  // c(0.05) = sqrt(−ln(0.025)/2) = 1.35810.
  REQUIRE(ks_critical_value(100, 100, 0.05) == Approx(1.358102 * std::sqrt(0.02)).epsilon(1e-6));
  REQUIRE(ks_critical_value(400, 100, 0.01) == Approx(1.627624 * std::sqrt(500.0 / 40000.0)).epsilon(1e-6));

  // Same law, independent seeds: D = 0.022 < D_crit(5 %) = 0.027. Uniform by number vs by
  // volume on the same range: D = 0.245 (≈ max|F_n − F_v| analytically), far above.
  const auto x1 = sample_diameters(uniform_by_number{d_min, d_max}, 5000, 1);
  const auto x2 = sample_diameters(uniform_by_number{d_min, d_max}, 5000, 2);
  const auto y = sample_diameters(uniform_by_volume{d_min, d_max}, 5000, 3);
  const double crit = ks_critical_value(5000, 5000, 0.05);
  REQUIRE(ks_distance(x1, x2) < crit);
  REQUIRE(ks_distance(x1, y) > 4 * crit);
  double analytic = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double x = d_min + (d_max - d_min) * i / 1000.0;
    analytic = std::max(analytic, std::abs(uniform_by_number{d_min, d_max}.number_cdf(x) -
                                           uniform_by_volume{d_min, d_max}.number_cdf(x)));
  }
  REQUIRE(ks_distance(x1, y) == Approx(analytic).margin(3 * crit / 1.358));
}

TEST_CASE("sample_diameters is reproducible from its seed", "[generation][granulometry]") {
  // The same seed gives the same beads bit for bit; another seed gives other beads.
  const log_normal dist{0.18e-3, 1.25, 0.1e-3, 0.3e-3};
  REQUIRE(sample_diameters(dist, 500, 42) == sample_diameters(dist, 500, 42));
  REQUIRE(sample_diameters(dist, 500, 42) != sample_diameters(dist, 500, 43));
}

TEST_CASE("make_histogram counts, normalises and reports out-of-range values", "[generation][granulometry]") {
  // Bins [0,1), [1,2), [2,3]; the last edge is closed, out-of-range values are counted apart.
  const std::vector<double> v{0.0, 0.5, 1.0, 1.5, 1.99, 3.0, -0.1, 3.1, std::nan("")};
  const histogram h = make_histogram(v, 0.0, 3.0, 3);
  REQUIRE(h.edges == std::vector<double>{0.0, 1.0, 2.0, 3.0});
  REQUIRE(h.counts == std::vector<std::size_t>{2, 3, 1});
  REQUIRE(h.underflow_count == 2);
  REQUIRE(h.overflow_count == 1);
  REQUIRE(h.total_count == 9);
  REQUIRE(h.fractions()[1] == Approx(3.0 / 9.0));
  const auto dens = make_histogram(v, 0.0, 3.0, 3).density();
  REQUIRE(dens[0] + dens[1] + dens[2] == Approx(6.0 / 9.0));  // widths are 1
  // A uniform sample has a flat density 1/(b − a) within sampling noise.
  const auto d = sample_diameters(uniform_by_number{d_min, d_max}, 40000, 9);
  for (double x : make_histogram(d, d_min, d_max, 10).density())
    REQUIRE(x * (d_max - d_min) == Approx(1.0).margin(0.06));
}

TEST_CASE("granulometry rejects bad input, naming the value", "[generation][granulometry]") {
  // Each malformed distribution throws moreau::error from validate() (also via sample_diameters).
  REQUIRE_THROWS_AS((uniform_by_number{0.2e-3, 0.1e-3}.validate()), moreau::error);
  REQUIRE_THROWS_AS((uniform_by_number{-1.0, 0.1e-3}.validate()), moreau::error);
  REQUIRE_THROWS_AS((uniform_by_volume{0.0, 0.1e-3}.validate()), moreau::error);
  REQUIRE_THROWS_WITH((sample_diameters(uniform_by_volume{0.3e-3, 0.2e-3}, 10, 1)), Catch::Contains("d_max must be > d_min"));
  REQUIRE_THROWS_WITH((log_normal{0.18e-3, 1.0}.validate()), Catch::Contains("geometric_sd"));
  REQUIRE_THROWS_AS((log_normal{-0.18e-3, 1.3}.validate()), moreau::error);
  REQUIRE_THROWS_AS((log_normal{0.18e-3, 1.3, 0.3e-3, 0.2e-3}.validate()), moreau::error);
  REQUIRE_THROWS_AS((log_normal{0.18e-3, 1.01, 10e-3, 20e-3}.validate()), moreau::error);  // no mass in window
  REQUIRE_NOTHROW((log_normal{0.18e-3, 1.3}.validate()));
  REQUIRE_THROWS_WITH((sieve_table{{0.1e-3, 0.2e-3}, {0.0, 0.5}}.validate()), Catch::Contains("end at 1"));
  REQUIRE_THROWS_WITH((sieve_table{{0.1e-3, 0.2e-3}, {0.1, 1.0}}.validate()), Catch::Contains("start at 0"));
  REQUIRE_THROWS_WITH((sieve_table{{0.2e-3, 0.1e-3}, {0.0, 1.0}}.validate()), Catch::Contains("strictly increasing"));
  REQUIRE_THROWS_AS((sieve_table{{0.1e-3, 0.2e-3, 0.3e-3}, {0.0, 0.6, 0.5}}.validate()), moreau::error);
  REQUIRE_THROWS_AS((sieve_table{{0.1e-3, 0.2e-3}, {0.0}}.validate()), moreau::error);
  REQUIRE_THROWS_AS((sieve_table{{0.1e-3}, {1.0}}.validate()), moreau::error);
  REQUIRE_THROWS_AS((ks_distance({}, {1.0})), moreau::error);
  REQUIRE_THROWS_AS((ks_critical_value(10, 10, 1.5)), moreau::error);
  REQUIRE_THROWS_AS((ks_critical_value(0, 10, 0.05)), moreau::error);
  REQUIRE_THROWS_AS((make_histogram(std::vector<double>{1.0}, 1.0, 1.0, 4)), moreau::error);
  REQUIRE_THROWS_AS((make_histogram(std::vector<double>{1.0}, 0.0, 1.0, 0)), moreau::error);
}
