// SPDX-License-Identifier: MIT
// Ring binning, time-averaged ring pressures, plateau window and window sensitivity of
// <moreau/post/ring_pressure.hpp> (MODEL.md §5).
#include <moreau/post/ring_pressure.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <cstddef>
#include <vector>

#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>

namespace {

using namespace moreau::post;
using moreau::math::pi;  // π, as pi<double>

}  // namespace

TEST_CASE("ring_grid: rings iΔr ≤ r < (i+1)Δr out to r_max with areas π(r_{i+1}² − r_i²)", "[post][ring_pressure]") {
  // Δr = 0.1 mm to 2 mm gives 20 rings; their areas add up to π r_max²; edges belong to the outer ring.
  const ring_grid g{0.1e-3, 2e-3};
  REQUIRE(g.ring_count() == 20);
  REQUIRE(g.inner_radius(3) == Approx(0.3e-3));
  REQUIRE(g.outer_radius(3) == Approx(0.4e-3));
  REQUIRE(g.area(0) == Approx(pi<double> * 0.01e-6));
  REQUIRE(g.area(5) == Approx(pi<double> * (0.36e-6 - 0.25e-6)));
  double total = 0.0;
  for (std::size_t i = 0; i < g.ring_count(); ++i) total += g.area(i);
  REQUIRE(total == Approx(pi<double> * 4e-6).epsilon(1e-12));
  REQUIRE(g.ring_of(0.0) == 0);
  REQUIRE(g.ring_of(0.05e-3) == 0);
  for (std::size_t i = 1; i < 20; ++i) REQUIRE(g.ring_of(g.inner_radius(i)) == i);
  REQUIRE(g.ring_of(0.1e-3 * (1 - 1e-12)) == 0);
  REQUIRE(g.ring_of(1.99999e-3) == 19);
  REQUIRE(g.ring_of(2e-3) == 20);  // beyond: no ring
  REQUIRE(g.ring_of(std::nan("")) == 20);
  // r_max not a multiple of Δr: the last ring is cut at r_max.
  const ring_grid cut{0.3e-3, 1e-3};
  REQUIRE(cut.ring_count() == 4);
  REQUIRE(cut.outer_radius(3) == Approx(1e-3));
  REQUIRE(cut.area(3) == Approx(pi<double> * (1e-6 - 0.81e-6)));
}

TEST_CASE("ring pressures: P̄_i = Σp_n/((t_b − t_a) A_i) and F̄ = Σp_n/(t_b − t_a)", "[post][ring_pressure]") {
  // Hand-made impulses: two in ring 0, one in ring 2 (about an off-origin axis), one beyond r_max
  // (in F̄ only), one outside the time window (ignored).
  const ring_grid g{0.1e-3, 0.5e-3};
  const double ax = 1e-3, ay = -2e-3;
  const std::vector<impulse_sample> samples{
      {1.0e-6, ax + 0.03e-3, ay, 2e-6},
      {1.5e-6, ax, ay - 0.05e-3, 1e-6},
      {2.0e-6, ax + 0.15e-3, ay + 0.2e-3, 4e-6},  // r = 0.25 mm → ring 2
      {2.5e-6, ax + 0.6e-3, ay, 8e-6},            // r = 0.6 mm > r_max
      {5.0e-6, ax, ay, 100e-6},                   // after t_b
  };
  const double ta = 1e-6, tb = 3e-6;
  const ring_pressure_profile prof = ring_pressures(samples, g, ta, tb, ax, ay);
  REQUIRE(prof.mean_pressure.size() == 5);
  REQUIRE(prof.mean_pressure[0] == Approx(3e-6 / (2e-6 * pi<double> * 0.01e-6)));
  REQUIRE(prof.mean_pressure[1] == 0.0);
  REQUIRE(prof.mean_pressure[2] == Approx(4e-6 / (2e-6 * pi<double> * (0.09e-6 - 0.04e-6))));
  REQUIRE(prof.contact_count[0] == 2);
  REQUIRE(prof.contact_count[2] == 1);
  REQUIRE(prof.mean_force == Approx(15e-6 / 2e-6));
  REQUIRE(prof.mean_force_in_rings == Approx(7e-6 / 2e-6));
  REQUIRE(prof.window_begin == ta);
  REQUIRE(prof.window_end == tb);
}

TEST_CASE("ring pressures of a uniform load are flat", "[post][ring_pressure]") {
  // Impulses spread uniformly over the disk r < 1 mm with total J over T give P̄ = J/(T π r²) in
  // every ring (statistically: 200000 contacts, 20 rings ⇒ ~1 % per ring in the outer rings).
  const ring_grid g{0.05e-3, 1e-3};
  ring_pressure_accumulator acc(g);
  moreau::split_mix64 rng(3);
  const std::size_t n = 200000;
  const double j = 1e-6;
  for (std::size_t k = 0; k < n;) {
    const double x = (2 * rng.uniform() - 1) * 1e-3, y = (2 * rng.uniform() - 1) * 1e-3;
    if (x * x + y * y >= 1e-6) continue;
    acc.add(x, y, j);
    ++k;
  }
  const auto prof = acc.average(0.0, 1e-5);
  const double expected = double(n) * j / (1e-5 * pi<double> * 1e-6);
  REQUIRE(prof.mean_force == Approx(double(n) * j / 1e-5));
  for (std::size_t i = 10; i < 20; ++i) REQUIRE(prof.mean_pressure[i] == Approx(expected).epsilon(0.06));
  acc.clear();
  REQUIRE(acc.total_impulse() == 0.0);
  REQUIRE(acc.average(0.0, 1.0).mean_pressure[19] == 0.0);
}

TEST_CASE("find_plateau locates the plateau of a ramp–plateau–tail force signal", "[post][ring_pressure]") {
  // F rises linearly over 20 steps to 47 N, stays there with ±2 % noise for 200 steps, then falls
  // linearly to 0 over 60 steps. A flat run spans at most (1 + β)/(1 − β) = 1.22 (β = 10 %), so
  // it reaches into ramp and tail down to ~82 % of the plateau top: up to ~4 ramp steps early
  // and ~11 tail steps late (measured: steps 16–229).
  std::vector<double> t, f;
  moreau::split_mix64 rng(11);
  const double dt = 1e-8;
  for (int n = 0; n < 20; ++n) f.push_back(47.0 * (n + 1) / 20.0);
  for (int n = 0; n < 200; ++n) f.push_back(47.0 * (1.0 + 0.04 * (rng.uniform() - 0.5)));
  for (int n = 0; n < 60; ++n) f.push_back(47.0 * (1.0 - (n + 1) / 60.0));
  for (std::size_t n = 0; n < f.size(); ++n) t.push_back(1e-6 + dt * double(n));
  const plateau_window w = find_plateau(t, f);
  REQUIRE(w.first >= 15);
  REQUIRE(w.first <= 21);
  REQUIRE(w.last >= 218);
  REQUIRE(w.last <= 231);
  REQUIRE(w.level == Approx(47.0).epsilon(0.01));
  REQUIRE(w.t_begin == t[w.first]);
  REQUIRE(w.t_end == Approx(t[w.last] + dt));
  // No raw sample in the window is below (1 − β)/(1 + β) of the plateau top, less the smoothing.
  for (std::size_t n = w.first; n <= w.last; ++n) REQUIRE(f[n] >= 0.78 * w.level);
  // A narrower band drops the ramp and tail samples.
  const plateau_window tight = find_plateau(t, f, {5, 0.03});
  REQUIRE(tight.first >= w.first);
  REQUIRE(tight.last <= w.last);
  REQUIRE(tight.last - tight.first >= 190);
  // A flat series is one plateau from end to end; its t_end extrapolates one step.
  const std::vector<double> flat(10, 2.0), tf{0, 1, 2, 3, 4, 5, 6, 7, 8, 9};
  const plateau_window all = find_plateau(tf, flat, {1, 0.1});
  REQUIRE(all.first == 0);
  REQUIRE(all.last == 9);
  REQUIRE(all.t_end == 10.0);
  REQUIRE(all.level == 2.0);
}

TEST_CASE("window_sensitivity recomputes a statistic on ±30 % windows", "[post][ring_pressure]") {
  // With statistic = window mean of f(t) = t on [a, b] (= (a + b)/2) every window has the same
  // centre, so the value is unchanged; the durations are 0.7 and 1.3 times the nominal one.
  auto mean_t = [](double a, double b) { return 0.5 * (a + b); };
  const auto s = window_sensitivity(4e-6, 10e-6, mean_t);
  REQUIRE(s.nominal.value == Approx(7e-6));
  REQUIRE(s.shrunk.t_end - s.shrunk.t_begin == Approx(0.7 * 6e-6));
  REQUIRE(s.grown.t_end - s.grown.t_begin == Approx(1.3 * 6e-6));
  REQUIRE(s.shrunk.value == Approx(7e-6));
  REQUIRE(s.max_relative_deviation == Approx(0.0).margin(1e-12));
  // Statistic = window length: deviation exactly 30 %; clipping the grown window to the data
  // range [3 µs, 10.5 µs] shortens it.
  auto length = [](double a, double b) { return b - a; };
  const auto l = window_sensitivity(4e-6, 10e-6, length, 0.3);
  REQUIRE(l.max_relative_deviation == Approx(0.3));
  const auto c = window_sensitivity(4e-6, 10e-6, length, 0.3, 3e-6, 10.5e-6);
  REQUIRE(c.grown.t_begin == Approx(3.1e-6));
  REQUIRE(c.grown.t_end == Approx(10.5e-6));
}

TEST_CASE("ring pressure tools reject bad input", "[post][ring_pressure]") {
  // Non-positive widths, negative impulses, empty or reversed windows and bad series throw moreau::error.
  REQUIRE_THROWS_AS((ring_pressure_accumulator(ring_grid{0.0, 2e-3})), moreau::error);
  REQUIRE_THROWS_AS((ring_pressure_accumulator(ring_grid{0.1e-3, 0.05e-3})), moreau::error);
  ring_pressure_accumulator acc(ring_grid{});
  REQUIRE_THROWS_WITH(acc.add(0.0, 0.0, -1.0), Catch::Contains("normal_impulse"));
  REQUIRE_THROWS_AS(acc.add(std::nan(""), 0.0, 1.0), moreau::error);
  REQUIRE_THROWS_WITH(acc.average(1.0, 1.0), Catch::Contains("t_end"));
  const std::vector<double> t{0, 1, 2}, f{1, 1, 1}, back{0, 2, 1}, zero{0, 0, 0};
  REQUIRE_THROWS_AS(find_plateau(t, std::vector<double>{1, 1}), moreau::error);
  REQUIRE_THROWS_WITH(find_plateau(back, f), Catch::Contains("strictly increasing"));
  REQUIRE_THROWS_AS(find_plateau(t, f, {0, 0.1}), moreau::error);
  REQUIRE_THROWS_AS(find_plateau(t, f, {3, 1.0}), moreau::error);
  REQUIRE_THROWS_WITH(find_plateau(t, zero), Catch::Contains("no positive sample"));
  REQUIRE_THROWS_AS(window_sensitivity(1.0, 0.5, [](double, double) { return 1.0; }), moreau::error);
  REQUIRE_THROWS_AS(window_sensitivity(0.0, 1.0, [](double, double) { return 1.0; }, 1.5), moreau::error);
}
