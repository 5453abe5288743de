// SPDX-License-Identifier: MIT
// Hand-written frictionless sphere NSCD step, no templates or policies: the baseline of the
// abstraction-penalty benchmark (STYLE.md §5.4 item 7, Odeint's performance/). Same algorithm
// as world<minimal_config>: Moreau–Jean θ, detection at q_m on a hashed cell grid with the same
// alert rule, one plane floor, IQS normal law, warm start by (a, b) key, Gauss–Seidel with a
// fixed number of sweeps, no checks, no drag, no observers.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace baseline {

struct v3 {
  double x, y, z;
};
inline v3 operator+(v3 a, v3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline v3 operator-(v3 a, v3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline v3 operator*(double s, v3 a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(v3 a, v3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct contact {
  std::uint32_t a, b;  // b == n: the floor
  v3 n;
  double im_a, im_b, inv_w, bias, p;
};

class sphere_loop {
 public:
  std::vector<v3> q, v;
  std::vector<double> r, im;
  double gravity = -9.81, theta = 0.5, alert_fraction = 0.05;
  int sweeps = 20;

  void add(v3 x, double radius, double density) {
    q.push_back(x);
    v.push_back({0, 0, 0});
    r.push_back(radius);
    im.push_back(1.0 / (density * 4.0 / 3.0 * 3.141592653589793 * radius * radius * radius));
  }

  void step(double dt) {
    const std::size_t n = q.size();
    double v_max = 0, r_min = 1e300, r_max = 0;
    for (std::size_t i = 0; i < n; ++i) {
      v_max = std::max(v_max, std::sqrt(dot(v[i], v[i])));
      r_min = std::min(r_min, r[i]);
      r_max = std::max(r_max, r[i]);
    }
    const double alert = alert_fraction * r_min + 2 * (v_max + std::abs(gravity) * dt) * dt;
    qm.resize(n);
    for (std::size_t i = 0; i < n; ++i) qm[i] = q[i] + ((1 - theta) * dt) * v[i];
    // Grid: counting sort of bodies into hashed cells.
    const double cell = 2 * r_max + alert, inv_cell = 1 / cell;
    std::size_t buckets = 16;
    while (buckets < 2 * n) buckets *= 2;
    start.assign(buckets + 1, 0);
    cell_of.resize(n);
    bucket_of.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      cell_of[i] = {std::int64_t(std::floor(qm[i].x * inv_cell)), std::int64_t(std::floor(qm[i].y * inv_cell)),
                    std::int64_t(std::floor(qm[i].z * inv_cell))};
      bucket_of[i] = hash(cell_of[i], buckets - 1);
      ++start[bucket_of[i] + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) start[b + 1] += start[b];
    fill.assign(start.begin(), start.end() - 1);
    sorted.resize(n);
    for (std::size_t i = 0; i < n; ++i) sorted[fill[bucket_of[i]]++] = std::uint32_t(i);
    stamp.assign(buckets, 0);
    // Contacts, warm-started from last step's (a, b) → p (CSR by a).
    prev_start.assign(n + 2, 0);
    for (const auto& c : contacts) ++prev_start[c.a + 2];
    for (std::size_t i = 2; i < n + 2; ++i) prev_start[i] += prev_start[i - 1];
    prev.resize(contacts.size());
    for (const auto& c : contacts) prev[prev_start[c.a + 1]++] = {c.b, c.p};
    contacts.clear();
    const double inv_dt = 1 / dt;
    std::uint32_t query = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
      ++query;
      for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dz = -1; dz <= 1; ++dz) {
            const std::uint32_t b = hash({cell_of[i].x + dx, cell_of[i].y + dy, cell_of[i].z + dz}, buckets - 1);
            if (stamp[b] == query) continue;
            stamp[b] = query;
            for (std::uint32_t k = start[b]; k < start[b + 1]; ++k) {
              const std::uint32_t j = sorted[k];
              if (j <= i) continue;
              const v3 d = qm[i] - qm[j];
              const double reach = r[i] + r[j] + alert, d2 = dot(d, d);
              if (d2 > reach * reach) continue;
              const double dist = std::sqrt(d2), gap = dist - r[i] - r[j];
              push(i, j, dist > 0 ? (1 / dist) * d : v3{0, 0, 1}, gap, inv_dt, n);
            }
          }
      const double gap = qm[i].z - r[i];  // floor z = 0
      if (gap <= alert) push(i, std::uint32_t(n), {0, 0, 1}, gap, inv_dt, n);
    }
    // Free velocity, warm start, sweeps.
    w.resize(n + 1);
    for (std::size_t i = 0; i < n; ++i) w[i] = v[i] + v3{0, 0, gravity * dt};
    w[n] = {0, 0, 0};
    for (const auto& c : contacts) apply(c, c.p);
    for (int s = 0; s < sweeps; ++s)
      for (auto& c : contacts) {
        const double u = dot(w[c.a] - w[c.b], c.n);
        const double p = std::max(0.0, c.p - (u + c.bias) * c.inv_w);
        apply(c, p - c.p);
        c.p = p;
      }
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = qm[i] + (theta * dt) * w[i];
      v[i] = w[i];
    }
  }

 private:
  struct i3 {
    std::int64_t x, y, z;
  };
  struct memory {
    std::uint32_t b;
    double p;
  };
  static std::uint32_t hash(i3 c, std::uint64_t mask) {
    std::uint64_t h = std::uint64_t(c.x) * 0x9E3779B97F4A7C15ull;
    h ^= std::uint64_t(c.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= std::uint64_t(c.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    h ^= h >> 29;
    return std::uint32_t(h & mask);
  }
  void push(std::uint32_t a, std::uint32_t b, v3 normal, double gap, double inv_dt, std::size_t n) {
    contact c{a, b, normal, im[a], b == n ? 0.0 : im[b], 0, std::max(0.0, gap * inv_dt), 0};
    c.inv_w = 1 / (c.im_a + c.im_b);
    for (std::uint32_t k = prev_start[a]; k < prev_start[a + 1]; ++k)
      if (prev[k].b == b) c.p = prev[k].p;
    contacts.push_back(c);
  }
  void apply(const contact& c, double dp) {
    w[c.a] = w[c.a] + (c.im_a * dp) * c.n;
    w[c.b] = w[c.b] - (c.im_b * dp) * c.n;
  }

  std::vector<v3> qm, w;
  std::vector<i3> cell_of;
  std::vector<std::uint32_t> bucket_of, start, fill, sorted, stamp, prev_start;
  std::vector<memory> prev;
  std::vector<contact> contacts;
};

}  // namespace baseline
