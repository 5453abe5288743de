// SPDX-License-Identifier: MIT
// Double-Gaussian fit with the force forced, its F test and AICc rule, in
// <moreau/post/double_gaussian_fit.hpp>.
#include <moreau/post/double_gaussian_fit.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>
#include <moreau/post/gaussian_fit.hpp>
#include <moreau/post/ring_pressure.hpp>

// Named, not anonymous: the unit tests are unity-built with the other post tests.
namespace moreau_double_gaussian_fit_test {

using namespace moreau::post;
constexpr double dg_force = 50.0;      // F [N]
constexpr double dg_core = 0.3e-3;     // a [m]
constexpr double dg_wide = 0.9e-3;     // b [m]
constexpr double dg_weight = 0.6;      // w [-]
constexpr double dg_single = 0.56e-3;  // rG of the single-Gaussian data [m]

// Standard normal deviate from split_mix64 (Box–Muller).
double dg_normal(moreau::split_mix64& rng) {
  const double u1 = 1.0 - rng.uniform(), u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * moreau::math::pi<double> * u2);
}

struct dg_rings {
  std::vector<double> inner, outer, pressure;
};

enum class dg_shape { double_gaussian, single_gaussian };

// Ring averages on Δr = 0.05 mm rings out to 3 mm (60 rings, 59 fitted), times (1 + noise·N(0, 1)).
dg_rings dg_synthetic(dg_shape shape, double noise, std::uint64_t seed,
                      ring_model model = ring_model::exact_ring_average) {
  const ring_grid g{0.05e-3, 3e-3};
  moreau::split_mix64 rng(seed);
  dg_rings r;
  for (std::size_t i = 0; i < g.ring_count(); ++i) {
    r.inner.push_back(g.inner_radius(i));
    r.outer.push_back(g.outer_radius(i));
    const double clean = shape == dg_shape::double_gaussian
                             ? double_gaussian_ring_pressure(dg_force, dg_core, dg_wide, dg_weight, r.inner.back(),
                                                             r.outer.back(), model)
                             : gaussian_ring_pressure(dg_force, dg_single, r.inner.back(), r.outer.back(), model);
    r.pressure.push_back(clean * (1.0 + noise * dg_normal(rng)));
  }
  return r;
}

TEST_CASE("fit_double_gaussian recovers a, b, w from noise-free ring averages", "[post][double_gaussian]") {
  // Exact ring averages of the double Gaussian: a, b, w back to 1e-9 (measured ≤ 4e-13), peaks by
  // hand (w F/(π a²) = 106.10 MPa, (1 − w) F/(π b²) = 7.860 MPa), correlation 100 % where the
  // single Gaussian reaches only 98.9 %, and both tests call for the second Gaussian.
  const dg_rings d = dg_synthetic(dg_shape::double_gaussian, 0.0, 1);
  const double_gaussian_fit_result r = fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force);
  REQUIRE(r.core_radius == Approx(dg_core).epsilon(1e-9));
  REQUIRE(r.wide_radius == Approx(dg_wide).epsilon(1e-9));
  REQUIRE(r.core_weight == Approx(dg_weight).epsilon(1e-9));
  REQUIRE(r.core_peak_pressure == Approx(106.103e6).epsilon(1e-5));
  REQUIRE(r.wide_peak_pressure == Approx(7.8595e6).epsilon(1e-4));
  REQUIRE(r.model_pressure.size() == 60);
  REQUIRE(r.model_pressure[0] == Approx(d.pressure[0]).epsilon(1e-9));  // ring 0 is modelled, not fitted
  REQUIRE(r.correlation_percent > 99.99);
  REQUIRE(r.r_squared == Approx(1.0).epsilon(1e-12));
  // The single fit beside it is fit_gaussian itself, and a poorer fit.
  const gaussian_fit_result s = fit_gaussian(d.inner, d.outer, d.pressure, dg_force);
  REQUIRE(r.single.gaussian_radius == s.gaussian_radius);
  REQUIRE(r.single.correlation_percent == Approx(98.92).margin(0.01));
  REQUIRE(r.residual_sum_of_squares < 1e-20 * r.single.residual_sum_of_squares);
  REQUIRE(r.f_test_p_value < 1e-100);
  REQUIRE(r.aicc_difference < -1000.0);
  REQUIRE(r.aic_difference < r.aicc_difference);  // the AICc correction penalises the extra parameters
  REQUIRE_FALSE(r.degenerate);
  REQUIRE(r.warranted);
  // Ring 0 is left out: spoiling it changes nothing; included, it pulls the fit off by > 10 %.
  dg_rings spoilt = d;
  spoilt.pressure[0] *= 0.3;
  REQUIRE(fit_double_gaussian(spoilt.inner, spoilt.outer, spoilt.pressure, dg_force).core_radius ==
          Approx(dg_core).epsilon(1e-9));
  double_gaussian_fit_parameters all;
  all.first_ring = 0;
  REQUIRE(
      std::abs(fit_double_gaussian(spoilt.inner, spoilt.outer, spoilt.pressure, dg_force, all).core_radius / dg_core -
               1.0) > 0.1);
  // Midpoint form on midpoint data is exact too.
  const dg_rings dm = dg_synthetic(dg_shape::double_gaussian, 0.0, 1, ring_model::midpoint);
  double_gaussian_fit_parameters mid;
  mid.model = ring_model::midpoint;
  const double_gaussian_fit_result rm = fit_double_gaussian(dm.inner, dm.outer, dm.pressure, dg_force, mid);
  REQUIRE(rm.core_radius == Approx(dg_core).epsilon(1e-9));
  REQUIRE(rm.wide_radius == Approx(dg_wide).epsilon(1e-9));
  REQUIRE(rm.core_weight == Approx(dg_weight).epsilon(1e-9));
}

// Data made without the fitter's forward model: each ring's pressure is the field
// p(r) = w F/(π a²) e^(−r²/a²) + (1 − w) F/(π b²) e^(−r²/b²) integrated over the ring's area by
// composite Simpson (64 panels, relative error < 1e-10 here), divided by the area. The fit finds
// a, b, w to the quadrature's accuracy.
TEST_CASE("fit_double_gaussian recovers a field integrated numerically over the rings", "[post][double_gaussian]") {
  const auto field = [](double r) {
    const double pi = moreau::math::pi<double>;
    return dg_weight * dg_force / (pi * dg_core * dg_core) * std::exp(-r * r / (dg_core * dg_core)) +
           (1 - dg_weight) * dg_force / (pi * dg_wide * dg_wide) * std::exp(-r * r / (dg_wide * dg_wide));
  };
  std::vector<double> inner, outer, pressure;
  for (int i = 0; i < 60; ++i) {
    const double a = 0.05e-3 * i, b = 0.05e-3 * (i + 1), h = (b - a) / 64;
    double sum = 0;
    for (int k = 0; k <= 64; ++k) {
      const double r = a + h * k;
      sum += (k == 0 || k == 64 ? 1 : (k % 2 ? 4 : 2)) * field(r) * 2 * moreau::math::pi<double> * r;
    }
    inner.push_back(a);
    outer.push_back(b);
    pressure.push_back(sum * h / 3 / (moreau::math::pi<double> * (b * b - a * a)));
  }
  const double_gaussian_fit_result r = fit_double_gaussian(inner, outer, pressure, dg_force);
  CHECK(r.core_radius == Approx(dg_core).epsilon(1e-6));
  CHECK(r.wide_radius == Approx(dg_wide).epsilon(1e-6));
  CHECK(r.core_weight == Approx(dg_weight).epsilon(1e-6));
  CHECK(r.warranted);
}

// A profile the engine measured (the committed paper study, h = 0, Cv = 0, 10 seeds, rings of
// 0.1 mm; F = 45.3611 N): the double Gaussian holds the single one as w = 1, so it fits at least
// as well; on this profile the least squares of the ring pressures take no second width (w = 1,
// a = rG, the F test does not warrant it): beyond 1.1 mm the rings hold < 0.5 % of the peak.
TEST_CASE("fit_double_gaussian on a measured footprint fits at least as well as the single Gaussian", "[post][double_gaussian]") {
  const std::vector<double> mpa{62.2957, 58.3619, 48.8128, 41.0072, 25.1436, 16.0367, 8.89795, 4.07197,
                                2.09795, 1.13239, 0.685846, 0.296139, 0.19598, 0.144833, 0.100143, 0.0657142,
                                0.0382834, 0.021399, 0.0147902, 0.00594051};
  std::vector<double> inner, outer, pressure;
  for (std::size_t i = 0; i < mpa.size(); ++i) {
    inner.push_back(0.1e-3 * double(i));
    outer.push_back(0.1e-3 * double(i + 1));
    pressure.push_back(mpa[i] * 1e6);
  }
  const double force = 45.3611;
  const double_gaussian_fit_result d = fit_double_gaussian(inner, outer, pressure, force);
  const gaussian_fit_result s = fit_gaussian(inner, outer, pressure, force);
  INFO("single rG " << s.gaussian_radius << " m at " << s.correlation_percent << " %; double a " << d.core_radius
                    << ", b " << d.wide_radius << ", w " << d.core_weight << " at " << d.correlation_percent << " %");
  CHECK(d.residual_sum_of_squares <= s.residual_sum_of_squares * (1 + 1e-12));
  CHECK(d.correlation_percent >= s.correlation_percent - 1e-9);
  CHECK(s.gaussian_radius == Approx(0.4659e-3).epsilon(2e-3));  // the study's rG_mm = 0.465932
  CHECK(d.core_weight == Approx(1.0).margin(1e-6));
  CHECK(d.core_radius == Approx(s.gaussian_radius).epsilon(1e-6));
  CHECK_FALSE(d.warranted);
}

TEST_CASE("fit_double_gaussian on a ring_pressure_profile forces F to its mean force", "[post][double_gaussian]") {
  const dg_rings d = dg_synthetic(dg_shape::double_gaussian, 0.03, 7);
  ring_pressure_profile prof;
  prof.inner_radius = d.inner;
  prof.outer_radius = d.outer;
  prof.mean_pressure = d.pressure;
  prof.mean_force = dg_force;
  const double_gaussian_fit_result a = fit_double_gaussian(prof);
  const double_gaussian_fit_result b = fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force);
  REQUIRE(a.core_radius == b.core_radius);
  REQUIRE(a.wide_radius == b.wide_radius);
  REQUIRE(a.core_weight == b.core_weight);
  REQUIRE(a.force == dg_force);
  // Five fitted rings is the least the F test allows; AICc (K = 4 with σ²) is then undefined (+∞),
  // so even a perfect double Gaussian is not warranted there.
  const std::vector<double> in{0, 1e-4, 2e-4, 3e-4, 4e-4, 5e-4}, out{1e-4, 2e-4, 3e-4, 4e-4, 5e-4, 6e-4};
  std::vector<double> pr;
  for (std::size_t i = 0; i < in.size(); ++i)
    pr.push_back(double_gaussian_ring_pressure(dg_force, dg_core, dg_wide, dg_weight, in[i], out[i]));
  const double_gaussian_fit_result five = fit_double_gaussian(in, out, pr, dg_force);
  REQUIRE(five.fitted_ring_count == 5);
  REQUIRE(five.core_radius == Approx(dg_core).epsilon(1e-6));
  REQUIRE(five.f_test_p_value < 1e-10);
  REQUIRE(std::isinf(five.aicc_difference));
  REQUIRE_FALSE(five.warranted);
}

TEST_CASE("fit_double_gaussian recovers a, b, w under 3 % multiplicative noise", "[post][double_gaussian]") {
  // P̄_i (1 + 0.03 N(0, 1)). Measured over seeds 1–1000: rms relative error of a 2.2 %, b 4.1 %,
  // w 3.8 % (worst 9.8 %, 18 %, 18 %); over seeds 1–20: rms 1.9 %, 3.3 %, 2.9 %, worst 4.4 %,
  // 6.0 %, 6.8 %. Bounds: each seed within 4× the 1000-seed rms, the 20-seed rms within 1.5× it.
  // b and w are the looser ones: the wide part lies where the pressures are small, and an
  // unweighted fit is ruled by the inner rings. Every seed of the 1000 is warranted.
  double ms_a = 0.0, ms_b = 0.0, ms_w = 0.0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const dg_rings d = dg_synthetic(dg_shape::double_gaussian, 0.03, seed);
    const double_gaussian_fit_result r = fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force);
    INFO("seed " << seed);
    const double ea = r.core_radius / dg_core - 1.0, eb = r.wide_radius / dg_wide - 1.0,
                 ew = r.core_weight / dg_weight - 1.0;
    REQUIRE(std::abs(ea) < 0.09);
    REQUIRE(std::abs(eb) < 0.16);
    REQUIRE(std::abs(ew) < 0.15);
    ms_a += ea * ea / 20.0;
    ms_b += eb * eb / 20.0;
    ms_w += ew * ew / 20.0;
    REQUIRE(r.correlation_percent > 99.9);
    REQUIRE(r.correlation_percent > r.single.correlation_percent);
    REQUIRE(r.f_test_p_value < 1e-30);
    REQUIRE(r.aicc_difference < -100.0);
    REQUIRE(r.warranted);
  }
  REQUIRE(std::sqrt(ms_a) < 0.033);
  REQUIRE(std::sqrt(ms_b) < 0.061);
  REQUIRE(std::sqrt(ms_w) < 0.057);
}

TEST_CASE("a single Gaussian under the same noise does not warrant the second one", "[post][double_gaussian]") {
  // rG = 0.56 mm, P̄_i (1 + 0.03 N(0, 1)), seeds 1–20: none warranted (measured: 22 of seeds
  // 1–1000). The F test alone is anti-conservative here (p < 0.01 for 199 of 1000, not ~10): the
  // noise is multiplicative, so the unweighted residuals are not of one variance, and the null sits
  // on the boundary w = 1. A tiny core (w < 2 %) or a = b fitting a noisy inner ring is what
  // it finds, and the degeneracy limits refuse it. The models are nested: RSS2 ≤ RSS1, always.
  int warranted = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const dg_rings d = dg_synthetic(dg_shape::single_gaussian, 0.03, seed);
    const double_gaussian_fit_result r = fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force);
    INFO("seed " << seed);
    REQUIRE(r.residual_sum_of_squares <= r.single.residual_sum_of_squares);
    REQUIRE(r.core_radius <= r.wide_radius);
    REQUIRE(r.f_test_p_value >= 0.0);
    REQUIRE(r.f_test_p_value <= 1.0);
    REQUIRE(r.single.gaussian_radius == Approx(dg_single).epsilon(0.03));
    if (r.warranted) ++warranted;
  }
  REQUIRE(warranted == 0);
  // Noise-free single-Gaussian data: the double collapses onto it (measured a/rG = 0.99913,
  // b/rG = 1). Its residuals are rounding, where F test and AICc see only noise fitted better
  // (measured p ~ 1e-130): the degeneracy limits are what refuse it.
  const dg_rings d = dg_synthetic(dg_shape::single_gaussian, 0.0, 1);
  const double_gaussian_fit_result r = fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force);
  REQUIRE(r.residual_sum_of_squares <= r.single.residual_sum_of_squares);
  REQUIRE(r.peak_pressure == Approx(r.single.peak_pressure).epsilon(1e-6));
  REQUIRE(r.wide_radius / r.core_radius < 1.01);
  REQUIRE(r.degenerate);
  REQUIRE_FALSE(r.warranted);
}

TEST_CASE("fit_double_gaussian rejects bad input, naming the value", "[post][double_gaussian]") {
  // Mismatched spans, non-positive force, non-finite pressure, fewer than 5 fitted rings, bad
  // rule limits, inverted bracket: moreau::error, the message naming what and the value.
  const dg_rings d = dg_synthetic(dg_shape::double_gaussian, 0.0, 1);
  CHECK_THROWS_AS(fit_double_gaussian(d.inner, d.outer, std::vector<double>{1.0, 2.0}, dg_force), moreau::error);
  CHECK_THROWS_WITH(fit_double_gaussian(d.inner, d.outer, std::vector<double>{1.0, 2.0}, dg_force),
                    Catch::Contains("same length") && Catch::Contains("(got 2)"));
  CHECK_THROWS_WITH(fit_double_gaussian(d.inner, d.outer, d.pressure, -1.0),
                    Catch::Contains("force must be finite and > 0") && Catch::Contains("(got -1)"));
  CHECK_THROWS_WITH(fit_double_gaussian(d.inner, d.outer, d.pressure, 0.0), Catch::Contains("force"));
  dg_rings nan = d;
  nan.pressure[4] = std::nan("");
  CHECK_THROWS_AS(fit_double_gaussian(nan.inner, nan.outer, nan.pressure, dg_force), moreau::error);
  CHECK_THROWS_WITH(fit_double_gaussian(nan.inner, nan.outer, nan.pressure, dg_force),
                    Catch::Contains("pressures must be finite") && Catch::Contains("nan"));
  // 5 rings with ring 0 left out fit only 4.
  const std::vector<double> in{0, 1e-4, 2e-4, 3e-4, 4e-4}, out{1e-4, 2e-4, 3e-4, 4e-4, 5e-4}, pr{5, 4, 3, 2, 1};
  CHECK_THROWS_WITH(fit_double_gaussian(in, out, pr, dg_force),
                    Catch::Contains("at least 5 rings") && Catch::Contains("(got 5)"));
  double_gaussian_fit_parameters from0;
  from0.first_ring = 0;
  CHECK_NOTHROW(fit_double_gaussian(in, out, pr, dg_force, from0));
  double_gaussian_fit_parameters late;
  late.first_ring = 57;
  CHECK_THROWS_AS(fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force, late), moreau::error);
  double_gaussian_fit_parameters bad;
  bad.significance = 1.5;
  CHECK_THROWS_WITH(fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force, bad),
                    Catch::Contains("significance") && Catch::Contains("(got 1.5)"));
  bad = {};
  bad.min_core_weight = 0.5;
  CHECK_THROWS_WITH(fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force, bad),
                    Catch::Contains("min_core_weight"));
  bad = {};
  bad.min_radius_ratio = 0.9;
  CHECK_THROWS_WITH(fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force, bad),
                    Catch::Contains("min_radius_ratio"));
  bad = {};
  bad.aicc_margin = -1.0;
  CHECK_THROWS_WITH(fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force, bad), Catch::Contains("aicc_margin"));
  // The radii and the bracket are checked by the single fit it runs first.
  bad = {};
  bad.min_radius = 1e-3;
  bad.max_radius = 1e-4;
  CHECK_THROWS_AS(fit_double_gaussian(d.inner, d.outer, d.pressure, dg_force, bad), moreau::error);
  dg_rings inverted = d;
  inverted.outer[3] = inverted.inner[3];
  CHECK_THROWS_AS(fit_double_gaussian(inverted.inner, inverted.outer, inverted.pressure, dg_force), moreau::error);
}

}  // namespace moreau_double_gaussian_fit_test
