// SPDX-License-Identifier: MIT
// Gaussian fit with the force forced (eq. 4) and the predictors of eq. 5 in
// <moreau/post/gaussian_fit.hpp> (MODEL.md §5, §8.2 item 4).
#include <moreau/post/gaussian_fit.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>
#include <moreau/post/ring_pressure.hpp>

namespace {

using namespace moreau::post;
using moreau::math::pi;  // π, as pi<double>
constexpr double force = 47.0;      // [N], MODEL.md §8.2.4
constexpr double rg_true = 0.56e-3; // [m]

// Standard normal deviate from split_mix64 (Box–Muller; the test needs no portability of libm).
double normal(moreau::split_mix64& rng) {
  const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * pi<double> * u2);
}

struct rings {
  std::vector<double> inner, outer, pressure;
};

// How the multiplicative noise is drawn.
enum class noise_kind { uniform, gaussian };

// Eq. 4 ring averages on Δr = 0.1 mm rings out to 2 mm, times (1 + noise·U(−1, 1)) or
// (1 + noise·N(0, 1)).
rings synthetic(double noise, std::uint64_t seed, ring_model model = ring_model::exact_ring_average,
                noise_kind kind = noise_kind::uniform) {
  const ring_grid g{0.1e-3, 2e-3};
  moreau::split_mix64 rng(seed);
  rings r;
  for (std::size_t i = 0; i < g.ring_count(); ++i) {
    r.inner.push_back(g.inner_radius(i));
    r.outer.push_back(g.outer_radius(i));
    const double e = kind == noise_kind::uniform ? 2.0 * rng.uniform() - 1.0 : normal(rng);
    r.pressure.push_back(gaussian_ring_pressure(force, rg_true, r.inner.back(), r.outer.back(), model) *
                         (1.0 + noise * e));
  }
  return r;
}

}  // namespace

TEST_CASE("eq. 4 ring averages integrate to F and match the paper's magnitudes", "[post][gaussian_fit]") {
  // Σ G_i A_i over all rings → F (1 − exp(−(r_max/rG)²)); Pmax = F/(π rG²) = 47.71 MPa; ring 0:
  // exact 46.95 MPa, midpoint 47.33 MPa, 0.80 % apart (< 1 %). MODEL.md quotes "47.45 vs
  // 47.83 MPa": their ratio 0.99206 is exp(−(0.05/0.56)²) = midpoint/Pmax, i.e. that pair is the
  // midpoint ring-0 value against the PEAK (with F ≈ 47.12 N), not midpoint against exact.
  const ring_grid g{0.1e-3, 2e-3};
  double sum = 0.0;
  for (std::size_t i = 0; i < g.ring_count(); ++i)
    sum += gaussian_ring_pressure(force, rg_true, g.inner_radius(i), g.outer_radius(i)) * g.area(i);
  REQUIRE(sum == Approx(force * (1.0 - std::exp(-std::pow(2e-3 / rg_true, 2)))).epsilon(1e-12));
  const double pmax = force / (pi<double> * rg_true * rg_true);
  const double exact0 = gaussian_ring_pressure(force, rg_true, 0.0, 0.1e-3, ring_model::exact_ring_average);
  const double mid0 = gaussian_ring_pressure(force, rg_true, 0.0, 0.1e-3, ring_model::midpoint);
  REQUIRE(pmax == Approx(47.706e6).epsilon(1e-4));
  REQUIRE(exact0 == Approx(46.953e6).epsilon(1e-4));
  REQUIRE(mid0 == Approx(47.327e6).epsilon(1e-4));
  REQUIRE(std::abs(mid0 - exact0) / exact0 < 0.01);
  REQUIRE(std::abs(mid0 - exact0) / exact0 == Approx(0.00797).epsilon(0.01));
  REQUIRE(47.45 / 47.83 == Approx(mid0 / pmax).epsilon(2e-4));
  // Exact ring average of ring [a, b] = mean of P over the annulus (checked by quadrature).
  const double a = 0.7e-3, b = 0.8e-3;
  double q = 0.0;
  const int m = 20000;
  for (int k = 0; k < m; ++k) {
    const double rr = a + (b - a) * (k + 0.5) / m;
    q += force / (pi<double> * rg_true * rg_true) * std::exp(-rr * rr / (rg_true * rg_true)) * 2 * pi<double> * rr *
         (b - a) / m;
  }
  REQUIRE(gaussian_ring_pressure(force, rg_true, a, b) == Approx(q / (pi<double> * (b * b - a * a))).epsilon(1e-7));
}

TEST_CASE("fit_gaussian recovers rG from noise-free eq. 4 data to 1e-6", "[post][gaussian_fit]") {
  // Data drawn from eq. 4 (exact ring averages), ring 0 excluded: rG = 0.56 mm back to 1e-6,
  // Pmax = 47.706 MPa (F/(π rG²) by hand for F = 47 N), correlation and R² = 1 (> 99 %).
  const rings d = synthetic(0.0, 1);
  const gaussian_fit_result r = fit_gaussian(d.inner, d.outer, d.pressure, force);
  REQUIRE(r.gaussian_radius == Approx(rg_true).epsilon(1e-6));
  REQUIRE(r.peak_pressure == Approx(47.706e6).epsilon(1e-4));
  REQUIRE(r.force == force);
  REQUIRE(r.correlation_percent > 99.0);
  REQUIRE(r.correlation_percent == Approx(100.0).epsilon(1e-9));
  REQUIRE(r.r_squared == Approx(1.0).epsilon(1e-9));
  REQUIRE(r.fitted_ring_count == 19);
  REQUIRE(r.model_pressure.size() == 20);
  REQUIRE(r.model_pressure[3] == Approx(d.pressure[3]).epsilon(1e-6));
  // Ring 0 is excluded: spoiling it (granular arch, under-loaded centre) changes nothing.
  rings spoilt = d;
  spoilt.pressure[0] *= 0.3;
  REQUIRE(fit_gaussian(spoilt.inner, spoilt.outer, spoilt.pressure, force).gaussian_radius ==
          Approx(rg_true).epsilon(1e-6));
  // ... unless it is included: then the fit moves.
  gaussian_fit_parameters all;
  all.first_ring = 0;
  REQUIRE(std::abs(fit_gaussian(spoilt.inner, spoilt.outer, spoilt.pressure, force, all).gaussian_radius / rg_true - 1) >
          0.01);
  // Midpoint form on midpoint data is exact too; on exact-average data it is biased a little.
  const rings dm = synthetic(0.0, 1, ring_model::midpoint);
  gaussian_fit_parameters mid;
  mid.model = ring_model::midpoint;
  REQUIRE(fit_gaussian(dm.inner, dm.outer, dm.pressure, force, mid).gaussian_radius == Approx(rg_true).epsilon(1e-6));
  const double biased = fit_gaussian(d.inner, d.outer, d.pressure, force, mid).gaussian_radius;
  REQUIRE(biased / rg_true - 1 == Approx(0.0042).margin(0.0002));  // +0.42 %
}

TEST_CASE("fit_gaussian recovers rG within 2 % under 5 % multiplicative noise", "[post][gaussian_fit]") {
  // P̄_i (1 + 0.05 U(−1, 1)), seeds 1–10: rG within 2 % each time (measured worst 1.7 %),
  // correlation still > 99 %. Over 200 seeds the rms error is 1.04 % (worst 2.5 %, 7 beyond 2 %);
  // with Gaussian noise of σ = 5 % it is 1.8 % (worst 5 %): the unweighted fit is ruled by the
  // 3–4 inner rings, rings near r = rG carry no information on rG (∂ln G/∂ln rG = 2r²/rG² − 2 ≈ 0).
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const rings d = synthetic(0.05, seed);
    const gaussian_fit_result r = fit_gaussian(d.inner, d.outer, d.pressure, force);
    INFO("seed " << seed);
    REQUIRE(r.gaussian_radius == Approx(rg_true).epsilon(0.02));
    REQUIRE(r.correlation_percent > 99.0);
    REQUIRE(r.r_squared > 0.98);
  }
  double uniform_ms = 0.0, gaussian_ms = 0.0;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    const rings u = synthetic(0.05, seed);
    const rings g = synthetic(0.05, seed, ring_model::exact_ring_average, noise_kind::gaussian);
    uniform_ms += std::pow(fit_gaussian(u.inner, u.outer, u.pressure, force).gaussian_radius / rg_true - 1, 2) / 200;
    gaussian_ms += std::pow(fit_gaussian(g.inner, g.outer, g.pressure, force).gaussian_radius / rg_true - 1, 2) / 200;
  }
  REQUIRE(std::sqrt(uniform_ms) == Approx(0.0104).epsilon(0.05));
  REQUIRE(std::sqrt(gaussian_ms) == Approx(0.0181).epsilon(0.05));
}

TEST_CASE("ring pressures + fit: Monte Carlo Gaussian impacts on the target", "[post][gaussian_fit]") {
  // 400000 impulses at points with x, y ~ N(0, rG²/2) (so the areal density ∝ exp(−r²/rG²)) over
  // T = 6 µs, F = ΣJ/T = 47 N: binning + forced fit gives rG within 1 % and F̄ = 47 N.
  const ring_grid g{0.1e-3, 2e-3};
  ring_pressure_accumulator acc(g, 0.2e-3, -0.1e-3);
  moreau::split_mix64 rng(17);
  const std::size_t n = 400000;
  const double t = 6e-6, j = force * t / double(n);
  for (std::size_t k = 0; k < n; ++k)
    acc.add(0.2e-3 + rg_true / std::sqrt(2.0) * normal(rng), -0.1e-3 + rg_true / std::sqrt(2.0) * normal(rng), j);
  const ring_pressure_profile prof = acc.average(4e-6, 10e-6);
  REQUIRE(prof.mean_force == Approx(force));
  const gaussian_fit_result r = fit_gaussian(prof);
  REQUIRE(r.gaussian_radius == Approx(rg_true).epsilon(0.01));
  REQUIRE(r.correlation_percent > 99.5);
}

TEST_CASE("predictors: eq. 5, its mass-conservation variant and rG(h)", "[post][gaussian_fit]") {
  // Reference scene: ρ_w = 1000 kg/m³, D = 0.76 mm, v0 = 319 m/s: ρSv0² = 46.16 N at h = 0; at
  // h = 10 mm with λ = 0.75 m, eq. 5 multiplies by exp(−2h/λ) = 0.97369, mass conservation by
  // exp(−h/λ) = 0.98675, and rG grows by exp(h/2λ) = 1.00669.
  const double s = pi<double> * 0.38e-3 * 0.38e-3, v0 = 319.0, lambda = 0.75;
  const double f0 = jet_force_eq5(1000.0, s, v0, 0.0, lambda);
  REQUIRE(f0 == Approx(1000.0 * s * v0 * v0));
  REQUIRE(f0 == Approx(46.16).epsilon(1e-3));
  REQUIRE(jet_force_mass_conservation(1000.0, s, v0, 0.0, lambda) == f0);
  const double f5 = jet_force_eq5(1000.0, s, v0, 10e-3, lambda);
  const double fm = jet_force_mass_conservation(1000.0, s, v0, 10e-3, lambda);
  REQUIRE(f5 / f0 == Approx(0.973686).epsilon(1e-6));
  REQUIRE(fm / f0 == Approx(0.986755).epsilon(1e-6));
  REQUIRE(gaussian_radius_at(0.56e-3, 10e-3, lambda) == Approx(0.56e-3 * 1.006689).epsilon(1e-6));
  REQUIRE(gaussian_radius_at(0.56e-3, 0.0, lambda) == 0.56e-3);
  // ρ_mix = Cv ρ_ab + (1 − Cv) ρ_w: 5 % garnet in water gives 1155 kg/m³.
  REQUIRE(mixture_density(0.05, 4100.0, 1000.0) == Approx(1155.0));
  REQUIRE(jet_force_eq5(mixture_density(0.05, 4100.0, 1000.0), s, v0, 0.0, lambda) == Approx(1.155 * f0));
}

TEST_CASE("gaussian fit and predictors reject bad input", "[post][gaussian_fit]") {
  // Mismatched or too few rings, non-positive force, inverted rings or bracket, negative
  // stand-off or drag length, Cv outside [0, 1]: moreau::error naming the value.
  const rings d = synthetic(0.0, 1);
  REQUIRE_THROWS_AS(fit_gaussian(d.inner, d.outer, std::vector<double>{1.0, 2.0}, force), moreau::error);
  REQUIRE_THROWS_WITH(fit_gaussian(d.inner, d.outer, d.pressure, -1.0), Catch::Contains("force"));
  REQUIRE_THROWS_AS(fit_gaussian(std::vector<double>{0, 1e-4}, std::vector<double>{1e-4, 2e-4},
                                 std::vector<double>{1, 1}, force),
                    moreau::error);
  REQUIRE_THROWS_AS(fit_gaussian(std::vector<double>{0, 2e-4, 1e-4}, std::vector<double>{1e-4, 1e-4, 2e-4},
                                 std::vector<double>{1, 1, 1}, force),
                    moreau::error);
  gaussian_fit_parameters bad;
  bad.min_gaussian_radius = 1e-3;
  bad.max_gaussian_radius = 1e-4;
  REQUIRE_THROWS_AS(fit_gaussian(d.inner, d.outer, d.pressure, force, bad), moreau::error);
  REQUIRE_THROWS_WITH(jet_force_eq5(1000, 1e-7, 300, -1e-3, 0.75), Catch::Contains("standoff"));
  REQUIRE_THROWS_WITH(jet_force_mass_conservation(1000, 1e-7, 300, 1e-3, 0.0), Catch::Contains("drag_length"));
  REQUIRE_THROWS_WITH(jet_force_eq5(1000, 0.0, 300, 1e-3, 0.75), Catch::Contains("jet_area"));
  REQUIRE_THROWS_AS(gaussian_radius_at(-1.0, 1e-3, 0.75), moreau::error);
  REQUIRE_THROWS_WITH(mixture_density(1.5, 4100, 1000), Catch::Contains("abrasive_volume_ratio"));
}
