// SPDX-License-Identifier: MIT
// The step of world<minimal_config> (frictionless spheres, translation only, no drag, NLGS in a
// fixed order) written out by hand: no templates, no policies, one function per stage, the
// engine's algorithm in the engine's order, so that the two end in the same state bit for bit
// (bench_zero_cost checks it) and the difference in time is what the policy machinery costs
// (STYLE.md §5.4 item 7, Odeint's performance/). The same arithmetic as the engine, expression
// by expression: Moreau–Jean θ, the alert rule of world_definition, the dense cell grid of
// contact/detection/uniform_grid.hpp (the box of cells, a cursor per cell; this baseline
// supports the dense case only and stops otherwise), pairs first then the floor per body, the
// IQS bias, warm start by (a, partner) from a CSR of last step's contacts, Gauss–Seidel sweeps
// that skip an unloaded contact that is not closing, then the memory for the next step.
#pragma once

#include <algorithm>
#include <array>
#include <chrono>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <Eigen/Core>

namespace baseline {

using v3 = Eigen::Matrix<double, 3, 1>;

struct contact {
  std::uint32_t a, partner, b;  // partner: body b, or wall_bit for the floor (b = n, the static slot)
  v3 n;
  double im_a, im_b, inv_w, bias, p;
};

class sphere_loop {
 public:
  static constexpr std::uint32_t wall_bit = 0x80000000u;
  std::vector<v3> q, v;
  std::vector<double> r, im;
  v3 gravity{0, 0, -9.81};
  double theta = 0.5, alert_fraction = 0.05;
  int sweeps = 20;

  void add(const v3& x, double radius, double density) {
    q.push_back(x);
    v.push_back(v3::Zero());
    r.push_back(radius);
    const double volume = 4.0 / 3.0 * 3.141592653589793 * radius * radius * radius;
    im.push_back(1 / (density * volume));
  }

  /// One step; the memory pass (the engine takes it inside its timed-and-subtracted check)
  /// adds its time to memory_seconds.
  [[nodiscard]] const std::vector<contact>& contacts() const noexcept { return contacts_; }

  /// Seconds per stage, summed over the steps, at the world's step_report boundaries.
  struct stage_seconds {
    double detection = 0, free_velocity = 0, solve = 0, update = 0, memory = 0;
  };
  stage_seconds seconds{};

  /// One step; the memory pass (the engine takes it inside its timed-and-subtracted check) is
  /// timed apart, in seconds.memory.
  template <class Clock> void step(double dt) {
    const auto since = [](typename Clock::time_point t) {
      return std::chrono::duration<double>(Clock::now() - t).count();
    };
    auto t = Clock::now();
    predict(dt);
    detect();
    index_previous();
    seconds.detection += since(t);
    t = Clock::now();
    free_velocity(dt);
    assemble(dt);
    seconds.free_velocity += since(t);
    t = Clock::now();
    for (int s = 0; s < sweeps; ++s) sweep();
    seconds.solve += since(t);
    t = Clock::now();
    update(dt);
    seconds.update += since(t);
    t = Clock::now();
    remember();
    seconds.memory += since(t);
  }

 private:
  void predict(double dt) {
    const std::size_t n = q.size();
    double v_max = 0, r_min = 1e300;
    for (std::size_t i = 0; i < n; ++i) {
      v_max = std::max(v_max, v[i].norm());
      r_min = std::min(r_min, r[i]);
    }
    alert_ = 0.0 + alert_fraction * r_min + 2 * (v_max + gravity.norm() * dt) * dt;
    qm_.resize(n);
    const double h = (1 - theta) * dt;
    for (std::size_t i = 0; i < n; ++i) qm_[i] = q[i] + h * v[i];
  }

  // The dense cell grid over q_m: counting sort by cell, then each body's 27 neighbour cells.
  void detect() {
    const std::size_t n = q.size();
    double r_max = 0;
    for (const double x : r) r_max = std::max(r_max, x);
    const double inv_cell = 1.0 / double(2 * r_max + alert_);
    cell_.resize(n);
    std::array<std::int64_t, 3> low{}, high{};
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < 3; ++a) {
        const auto c = static_cast<std::int64_t>(std::floor(std::clamp(double(qm_[i][a]) * inv_cell, -4.0e15, 4.0e15)));
        cell_[i][a] = c;
        low[a] = i == 0 ? c : std::min(low[a], c);
        high[a] = i == 0 ? c : std::max(high[a], c);
      }
    }
    const std::uint64_t limit = 2 * std::bit_ceil(std::max<std::size_t>(2 * n, 16));
    std::uint64_t box = 1;
    for (int a = 0; a < 3; ++a) {
      extent_[a] = static_cast<std::uint64_t>(high[a] - low[a]) + 1;
      box *= extent_[a];
    }
    if (box > limit) {
      std::fprintf(stderr, "baseline::sphere_loop: the cells do not fit a dense box (only that case is written)\n");
      std::exit(3);
    }
    low_ = low;
    start_.assign(box + 1, 0);
    slot_of_.resize(n);
    for (std::size_t i = 0; i < n; ++i) ++start_[slot_of_[i] = index(cell_[i])];
    std::uint32_t sum = 0;
    cursor_.resize(box + 1);
    for (std::size_t s = 0; s <= box; ++s) {
      const std::uint32_t count = start_[s];
      start_[s] = sum;
      sum += count;
      cursor_[s] = sum;
    }
    sorted_.resize(n);
    for (std::size_t i = n; i-- > 0;) sorted_[--cursor_[slot_of_[i]]] = std::uint32_t(i);

    detected_.clear();
    std::array<std::uint32_t, 27> visit{};
    std::size_t visits = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i == 0 || cell_[i] != cell_[i - 1]) {
        visits = 0;
        const std::array<std::int64_t, 3> x{cell_[i][0] - low_[0], cell_[i][1] - low_[1], cell_[i][2] - low_[2]};
        const auto inside = [&](int a, int d) { return x[a] + d >= 0 && std::uint64_t(x[a] + d) < extent_[a]; };
        const auto centre = std::int64_t(index(cell_[i]));
        const auto sy = std::int64_t(extent_[0]), sz = std::int64_t(extent_[0] * extent_[1]);
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz)
              if (inside(0, dx) && inside(1, dy) && inside(2, dz)) {
                const auto b = std::uint32_t(centre + dx + dy * sy + dz * sz);
                if (start_[b] != start_[b + 1]) visit[visits++] = b;
              }
      }
      const auto ii = std::uint32_t(i);
      for (std::size_t k = 0; k < visits; ++k) {
        const std::uint32_t b = visit[k], end = start_[b + 1];
        std::uint32_t e = cursor_[b];
        while (e < end && sorted_[e] <= ii) ++e;
        cursor_[b] = e;
        for (; e < end; ++e) collide(ii, sorted_[e]);
      }
    }
    for (std::uint32_t i = 0; i < n; ++i) {  // the floor z = 0, normal +z
      const double gap = (qm_[i] - v3::Zero()).dot(v3::UnitZ()) - r[i];
      if (gap <= alert_) detected_.push_back({i, wall_bit, v3::UnitZ(), gap});
    }
  }

  void collide(std::uint32_t i, std::uint32_t j) {
    const v3 d = qm_[i] - qm_[j];
    const double reach = r[i] + r[j] + alert_;
    const double dist2 = d.squaredNorm();
    if (dist2 > reach * reach) return;
    const double dist = std::sqrt(dist2);
    const double gap = dist - r[i] - r[j];
    detected_.push_back({i, j, dist > 0 ? v3(d / dist) : v3::UnitZ(), gap});
  }

  void index_previous() {
    const std::size_t n = q.size();
    prev_start_.assign(n + 2, 0);
    for (const auto& m : memory_) ++prev_start_[m.a + 2];
    for (std::size_t i = 2; i < n + 2; ++i) prev_start_[i] += prev_start_[i - 1];
    prev_sorted_.resize(memory_.size());
    for (std::uint32_t k = 0; k < memory_.size(); ++k) prev_sorted_[prev_start_[memory_[k].a + 1]++] = k;
  }

  void free_velocity(double dt) {
    const std::size_t n = q.size();
    w_.resize(n + 1);
    const v3 dv = dt * gravity;
    for (std::size_t i = 0; i < n; ++i) w_[i] = v[i] + dv;
    w_[n].setZero();
  }

  void assemble(double dt) {
    const auto n = std::uint32_t(q.size());
    const double inv_dt = 1.0 / dt;
    contacts_.clear();
    for (const auto& d : detected_) {
      contact c{d.a, d.partner, d.partner & wall_bit ? n : d.partner, d.n, im[d.a], 0, 0, 0, 0};
      c.im_b = d.partner & wall_bit ? 0.0 : im[c.b];
      c.inv_w = 1 / (c.im_a + c.im_b);
      c.bias = std::max(0.0, d.gap * inv_dt);
      for (std::uint32_t k = prev_start_[c.a]; k < prev_start_[c.a + 1]; ++k)
        if (memory_[prev_sorted_[k]].partner == c.partner) {
          c.p = memory_[prev_sorted_[k]].p;
          break;
        }
      contacts_.push_back(c);
      apply(c, c.p);
    }
  }

  void sweep() {
    for (auto& c : contacts_) {
      const double u = (w_[c.a] - w_[c.b]).dot(c.n);
      if (c.p == 0 && u + c.bias >= 0) continue;
      const double p = std::max(0.0, c.p - (u + c.bias) * c.inv_w);
      const double dp = p - c.p;
      c.p = p;
      apply(c, dp);
    }
  }

  void apply(const contact& c, double dp) {
    w_[c.a] += (c.im_a * dp) * c.n;
    w_[c.b] -= (c.im_b * dp) * c.n;
  }

  void update(double dt) {
    const double h = theta * dt;
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = qm_[i] + h * w_[i];
    std::copy_n(w_.begin(), q.size(), v.begin());
  }

  void remember() {
    memory_.resize(contacts_.size());
    for (std::size_t k = 0; k < contacts_.size(); ++k) memory_[k] = {contacts_[k].a, contacts_[k].partner, contacts_[k].p};
  }

  [[nodiscard]] std::uint32_t index(const std::array<std::int64_t, 3>& c) const noexcept {
    const auto x = std::uint64_t(c[0] - low_[0]), y = std::uint64_t(c[1] - low_[1]), z = std::uint64_t(c[2] - low_[2]);
    return std::uint32_t(x + extent_[0] * (y + extent_[1] * z));
  }

  struct detected {
    std::uint32_t a, partner;
    v3 n;
    double gap;
  };
  struct memory {
    std::uint32_t a, partner;
    double p;
  };
  double alert_ = 0;
  std::vector<v3> qm_, w_;
  std::vector<std::array<std::int64_t, 3>> cell_;
  std::array<std::int64_t, 3> low_{};
  std::array<std::uint64_t, 3> extent_{};
  std::vector<std::uint32_t> start_, cursor_, slot_of_, sorted_, prev_start_, prev_sorted_;
  std::vector<detected> detected_;
  std::vector<contact> contacts_;
  std::vector<memory> memory_;
};

}  // namespace baseline
