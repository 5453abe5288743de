// SPDX-License-Identifier: MIT
// Geometric deposit of spheres in a vertical cylinder (MODEL.md §2.1, the LMGC90 `deposit3D`
// family, "drop at the lowest stable position"): each sphere, in list order, is put at the
// lowest centre that touches three supports among {placed spheres, floor z = 0, wall
// x² + y² = R²} without overlapping anything. Centre constraints for a sphere of radius r:
// |x − c_i| = r_i + r (sphere i), z = r (floor), x² + y² = (R − r)² (wall).
//
// Design notes
// ------------
// Triplets (every candidate touches at least one sphere j, its "reference"):
//   S S S  trilateration (intersection of 3 spheres of radii ρ_i = r_i + r), 0 or 2 points;
//   S S F  z = r: intersection of 2 circles in that plane, radii sqrt(ρ_i² − (z_i − r)²);
//   S F W  z = r: circle of sphere j and the circle ρ = R − r about the axis;
//   S S W  the circle |x − c_j| = ρ_j, |x − c_k| = ρ_k, x(θ) = m + q(cos θ u + sin θ v), meets the
//          cylinder where g(θ) = x_x² + x_y² − (R − r)² = 0, a trigonometric polynomial of degree 2
//          (≤ 4 roots): g is sampled at 64 angles, each sign change refined by safeguarded Newton.
//          Roots closer than 2π/64 to each other (near-tangency) can be missed: a candidate is lost.
// Every point is then polished by two Newton steps on its 3 constraint equations and kept only if
// its 3 residuals are below the tolerance, so contacts are exact to ~1e-15 relative.
//
// When no 3-support vertex exists anywhere (the first sphere, a sparse floor early on) the sphere
// goes to a uniformly random free point of the floor (seeded split_mix64, up to 1000 draws); if
// there is none either it is dropped and reported.
//
// Lowest position without O(N²): placed spheres live in a uniform hash grid (cell 4 r_max, so a
// query of radius ≤ 4 r_max visits 27 cells). Each sphere j keeps a cache of its lowest valid
// vertices (up to 4, sorted by z, with their supports) for the radius r_c it was computed at, and
// a min-heap over j orders the caches by their lowest z (the key). Placing sphere s only removes
// cached vertices that s overlaps: the rest stay the lowest valid ones, the valid set having only
// shrunk; an emptied cache keeps its key as a lower bound and is rebuilt when it reaches the top.
// Vertices touching s are found from s's own entry (key z_s − r_s − r_max, a lower bound).
// Equal radii: this is the exact lowest vertex of the whole deposit.
// Unequal radii (default, fast): a cache for r_c ≠ r is only a guess. Its entry is examined when
// key − 2|r − r_c| (a vertex moves by ~1–2 |Δr| when r changes) is below the best z found so
// far; then, for r > r_c, its triplets are re-solved at r (a larger sphere sits on the same
// supports, higher), and for r < r_c it is rebuilt (a smaller one may reach deeper pockets). A
// sphere that offers no vertex at r is not asked again for radii ≥ r until a smaller sphere
// comes (it is "parked": deep pockets only fines fit); one that offers none at r nor at the
// smallest and largest radii still to come is retired for good (buried). So the chosen vertex is
// valid and touches 3 supports, but may be slightly higher than the true lowest (measured against
// brute force, 50 beads in R = 0.5 mm: 44 of 48 exact, worst 0.13 r above).
// enable_exact_search: every live entry is rebuilt at each new radius and none is parked, so the
// lowest vertex is exact (only retirement stays heuristic); the cost grows with the live spheres
// (0.4 s for the 300 beads of the reference scene, 5 s for 3000 in the canon).
//
// Timings (1e5 beads: 6–38 s on one core) are tabulated at the top of tests/unit/jet/deposit.cpp.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>

namespace moreau::generation {

/// The container and the knobs of deposit_in_cylinder.
struct deposit_parameters {
  double cylinder_radius = 0.0;                                ///< inner radius R of the wall, axis z through the origin, > 0 [m]
  double max_height = std::numeric_limits<double>::infinity(); ///< lid height: every sphere must satisfy z + r ≤ max_height, > 0; inf = open [m]
  std::uint64_t seed = 1;                                      ///< split_mix64 seed of the random floor positions (the first sphere, and any sphere with no 3-support vertex) [-]
  double overlap_tolerance = 1e-10;                            ///< accepted overlap and contact residual, relative to the new sphere's radius, in (0, 1e-3]; rounding of coordinates ~1e-16·|x| must stay below it [-]
  bool enable_exact_search = false;                            ///< true: with unequal radii, rebuild every live sphere's vertices for each new radius, so the lowest vertex is exact (up to the retirement rule); cost grows with the live spheres: for samples of a few thousand beads. Equal radii are exact either way [-]

  void validate() const {
    constexpr const char* where = "moreau::generation::deposit_in_cylinder";
    require_positive(cylinder_radius, where, "cylinder_radius");
    require(max_height > 0.0 && !std::isnan(max_height), where, "max_height must be > 0 (inf for no lid)", max_height);
    require(overlap_tolerance > 0.0 && overlap_tolerance <= 1e-3, where, "overlap_tolerance must lie in (0, 1e-3]",
            overlap_tolerance);
  }
};

/// What deposit_in_cylinder built.
struct deposit_result {
  std::vector<vec3<double>> centres;  ///< centre of sphere i (same index as the radii); quiet NaN for a dropped sphere [m]
  std::vector<std::size_t> dropped;   ///< indices of the spheres that could not be placed, increasing [-]
  double bed_height = 0.0;            ///< max over placed spheres of z + r (0 if none) [m]
  double packing_fraction = 0.0;      ///< placed bead volume / (π R² bed_height) (0 if none) [-]
};

namespace detail {

/// Uniform grid of sphere centres stored as a hash table of cells (the column is unbounded in z).
class deposit_grid {
 public:
  explicit deposit_grid(double cell_size) : cell_(cell_size), inv_cell_(1.0 / cell_size) {}

  void insert(std::uint32_t index, const vec3<double>& c) { cells_[key(coord(c.x()), coord(c.y()), coord(c.z()))].push_back(index); }

  /// Calls f(index) for every sphere whose centre lies in a cell meeting the box centre ± reach.
  template <class F> void for_each_near(const vec3<double>& c, double reach, F&& f) const {
    const std::int64_t x0 = coord(c.x() - reach), x1 = coord(c.x() + reach);
    const std::int64_t y0 = coord(c.y() - reach), y1 = coord(c.y() + reach);
    const std::int64_t z0 = coord(c.z() - reach), z1 = coord(c.z() + reach);
    for (std::int64_t iz = z0; iz <= z1; ++iz)
      for (std::int64_t iy = y0; iy <= y1; ++iy)
        for (std::int64_t ix = x0; ix <= x1; ++ix) {
          const auto it = cells_.find(key(ix, iy, iz));
          if (it == cells_.end()) continue;
          for (std::uint32_t i : it->second) f(i);
        }
  }
  [[nodiscard]] double cell_size() const noexcept { return cell_; }

 private:
  [[nodiscard]] std::int64_t coord(double x) const noexcept { return static_cast<std::int64_t>(std::floor(x * inv_cell_)); }
  // 21 bits per axis (±2^20 cells), enough for any column this deposit can fill in memory.
  [[nodiscard]] static std::uint64_t key(std::int64_t ix, std::int64_t iy, std::int64_t iz) noexcept {
    constexpr std::int64_t offset = std::int64_t(1) << 20;
    constexpr std::uint64_t mask = (std::uint64_t(1) << 21) - 1;
    return (static_cast<std::uint64_t>(ix + offset) & mask) | ((static_cast<std::uint64_t>(iy + offset) & mask) << 21) |
           ((static_cast<std::uint64_t>(iz + offset) & mask) << 42);
  }
  double cell_;
  double inv_cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

/// Points of the plane at distance s1 from (x1, y1) and s2 from (x2, y2); returns how many (0–2).
inline int circle_circle(double x1, double y1, double s1, double x2, double y2, double s2, std::array<double, 4>& out) {
  const double dx = x2 - x1, dy = y2 - y1;
  const double d2 = dx * dx + dy * dy;
  const double d = std::sqrt(d2);
  if (!(d > 0.0) || d > s1 + s2 || d < std::abs(s1 - s2)) return 0;
  // Along the centre line at a from (x1, y1): a = (s1² − s2² + d²)/(2d), half-chord h = sqrt(s1² − a²).
  const double a = (s1 * s1 - s2 * s2 + d2) / (2.0 * d);
  const double h = std::sqrt(std::max(0.0, s1 * s1 - a * a));
  const double mx = x1 + a * dx / d, my = y1 + a * dy / d;
  out = {mx - h * dy / d, my + h * dx / d, mx + h * dy / d, my - h * dx / d};
  return h > 0.0 ? 2 : 1;
}

}  // namespace detail

namespace detail {

/// What a vertex touches: sphere j (the cache owner) and, by kind, floor + wall, sphere k +
/// floor, sphere k + wall, or spheres k and l.
enum class support_triplet : std::uint8_t { floor_wall, sphere_floor, sphere_wall, sphere_sphere };

/// A cached vertex: the centre and the supports it was solved from (to re-solve it at another radius).
struct deposit_vertex {
  vec3<double> x;       // candidate centre [m]
  std::uint32_t k = 0;  // second sphere support (kinds with a sphere)
  std::uint32_t l = 0;  // third sphere support (sphere_sphere)
  support_triplet kind = support_triplet::floor_wall;
};

class cylinder_deposit {
 public:
  static constexpr int cache_size = 4;          // lowest valid vertices kept per sphere
  static constexpr double radius_slope = 2.0;   // κ: assumed bound of |dz_vertex/dr| for stale caches
  static constexpr int wall_samples = 64;       // angles sampled on an S S W circle
  static constexpr int floor_tries = 1000;      // random draws for a free floor position
  static constexpr double loose = 1e-3;         // relative tolerance of the checks before polishing (raw points near a tangency are only ~1e-6 r accurate)

  cylinder_deposit(std::span<const double> radii, const deposit_parameters& p)
      : radii_(radii.begin(), radii.end()),
        R_(p.cylinder_radius),
        lid_(p.max_height),
        rel_tol_(p.overlap_tolerance),
        is_exact_(p.enable_exact_search),
        rng_(p.seed),
        r_all_max_(radii.empty() ? 1.0 : *std::max_element(radii.begin(), radii.end())),
        r_all_min_(radii.empty() ? 1.0 : *std::min_element(radii.begin(), radii.end())),
        grid_(4.0 * r_all_max_) {
    const std::size_t n = radii_.size();
    centres_.assign(n, vec3<double>::Constant(std::numeric_limits<double>::quiet_NaN()));
    state_.resize(n);
    suffix_min_.assign(n + 1, std::numeric_limits<double>::infinity());
    suffix_max_.assign(n + 1, 0.0);
    for (std::size_t i = n; i-- > 0;) {
      suffix_min_[i] = std::min(suffix_min_[i + 1], radii_[i]);
      suffix_max_[i] = std::max(suffix_max_[i + 1], radii_[i]);
    }
  }

  deposit_result run() {
    deposit_result out;
    double volume = 0.0;
    for (std::size_t i = 0; i < radii_.size(); ++i) {
      current_ = i;
      const double r = radii_[i];
      bool placed = false;
      if (R_ - r >= 0.0 && 2.0 * r <= lid_ * (1.0 + rel_tol_)) {
        vec3<double> x;
        placed = placed_count_ > 0 && find_lowest(r, x);
        if (!placed) placed = random_free_floor_position(r, x);
        if (placed) place(static_cast<std::uint32_t>(i), x);
      }
      if (!placed) {
        out.dropped.push_back(i);
      } else {
        volume += 4.0 / 3.0 * math::pi<double> * r * r * r;
        out.bed_height = std::max(out.bed_height, centres_[i].z() + r);
      }
    }
    out.centres = std::move(centres_);
    if (out.bed_height > 0.0) out.packing_fraction = volume / (math::pi<double> * R_ * R_ * out.bed_height);
    return out;
  }

 private:
  struct sphere_state {
    std::array<deposit_vertex, cache_size> cache{};  // lowest valid vertices at radius r_c, by z
    int cache_count = 0;
    double r_c = 0.0;          // radius the cache (or the bound in key) was computed for [m]
    double key = 0.0;          // cache[0].x.z, or a lower bound of it when dirty [m]
    double failed_radius = std::numeric_limits<double>::infinity();  // smallest r that found no vertex [m]
    std::uint32_t version = 0; // heap entries with another version are stale
    bool has_entry = false;    // false before placement and once retired
    bool is_dirty = true;      // cache must be rebuilt by a full enumeration before use
  };
  struct heap_entry {
    double key;
    std::uint32_t index;
    std::uint32_t version;
    // Min-heap by key, ties by index (deterministic).
    bool operator>(const heap_entry& o) const noexcept { return key > o.key || (key == o.key && index > o.index); }
  };
  using min_heap = std::priority_queue<heap_entry, std::vector<heap_entry>, std::greater<heap_entry>>;
  struct parked_entry {
    double failed_radius;
    std::uint32_t index;
    std::uint32_t version;
    // Max-heap by failed_radius, ties by index.
    bool operator<(const parked_entry& o) const noexcept {
      return failed_radius < o.failed_radius || (failed_radius == o.failed_radius && index > o.index);
    }
  };

  /// The constraint set of one candidate at radius r, owner j: centre of sphere j at ρ_j, etc.
  struct triplet {
    support_triplet kind;
    std::uint32_t j, k, l;
  };

  [[nodiscard]] double tol(double r) const noexcept { return rel_tol_ * r; }

  // Uniform point of the floor disk ρ ≤ R − r that overlaps no placed sphere: up to
  // floor_tries draws (rejection from the square, then from the placed spheres).
  bool random_free_floor_position(double r, vec3<double>& out) {
    const double rw = R_ - r;
    const double t = tol(r);
    for (int attempt = 0; attempt < floor_tries; ++attempt) {
      const double x = (2.0 * rng_.uniform() - 1.0) * rw;
      const double y = (2.0 * rng_.uniform() - 1.0) * rw;
      if (x * x + y * y > rw * rw) continue;
      const vec3<double> p{x, y, r};
      bool free = true;
      grid_.for_each_near(p, r + r_all_max_, [&](std::uint32_t i) {
        const double min_dist = radii_[i] + r - t;
        if ((p - centres_[i]).squaredNorm() < min_dist * min_dist) free = false;
      });
      if (free) {
        out = p;
        return true;
      }
    }
    return false;
  }

  void push(std::uint32_t j) {
    sphere_state& s = state_[j];
    ++s.version;
    heap_.push({s.key, j, s.version});
  }
  // Sphere j has nothing for radii ≥ failed_radius: it waits outside the heap until a smaller
  // sphere comes (deep holes only small spheres fit would otherwise be popped at every step).
  void park(std::uint32_t j) {
    sphere_state& s = state_[j];
    ++s.version;
    parked_.push({s.failed_radius, j, s.version});
  }

  void place(std::uint32_t s, const vec3<double>& x) {
    const double rs = radii_[s];
    centres_[s] = x;
    // Remove the cached vertices that s overlaps. A cached vertex v of j (radius r_c) is within
    // r_j + r_c of c_j, so only j with |c_j − c_s| < r_j + r_s + 2 r_max can be affected.
    grid_.for_each_near(x, rs + 3.0 * r_all_max_, [&](std::uint32_t j) {
      sphere_state& st = state_[j];
      if (!st.has_entry || st.cache_count == 0) return;
      int kept = 0;
      for (int c = 0; c < st.cache_count; ++c) {
        const double min_dist = st.r_c + rs - tol(st.r_c);
        if ((st.cache[c].x - x).squaredNorm() >= min_dist * min_dist) st.cache[kept++] = st.cache[c];
      }
      if (kept == st.cache_count) return;
      st.cache_count = kept;
      if (kept == 0) {
        st.is_dirty = true;  // the old key stays a lower bound at r_c: the valid set only shrank
      } else {
        st.key = st.cache[0].x.z();
      }
      push(j);
    });
    grid_.insert(s, x);
    ++placed_count_;
    // s's own vertices: unknown yet; any vertex touching s lies at z ≥ z_s − r_s − r ≥ z_s − r_s − r_max.
    sphere_state& st = state_[s];
    st.has_entry = true;
    st.is_dirty = true;
    st.cache_count = 0;
    st.r_c = r_all_max_;
    st.key = x.z() - rs - r_all_max_;
    push(s);
  }

  // Lowest valid vertex for radius r over all cached spheres (see the design notes).
  bool find_lowest(double r, vec3<double>& best) {
    // Stale keys (cache for r_c ≠ r) bound the vertex at r only through the slope heuristic; in
    // exact mode they bound nothing, so every live entry is visited.
    const double stale_range = is_exact_ && r_all_min_ != r_all_max_ ? std::numeric_limits<double>::infinity()
                                                                     : radius_slope * std::max(r - r_all_min_, r_all_max_ - r);
    double z_best = std::numeric_limits<double>::infinity();
    bool found = false;
    while (!parked_.empty() && parked_.top().failed_radius > r) {
      const parked_entry e = parked_.top();
      parked_.pop();
      if (state_[e.index].has_entry && e.version == state_[e.index].version) push(e.index);
    }
    aside_.clear();
    while (!heap_.empty()) {
      const heap_entry e = heap_.top();
      if (e.key - stale_range > z_best) break;
      heap_.pop();
      sphere_state& st = state_[e.index];
      if (!st.has_entry || e.version != st.version) continue;
      if (!is_exact_ && r >= st.failed_radius) {
        park(e.index);
        continue;
      }
      const double bound = st.r_c == r ? st.key
                           : is_exact_ ? -std::numeric_limits<double>::infinity()
                                       : st.key - radius_slope * std::abs(r - st.r_c);
      if (bound > z_best) {
        aside_.push_back(e.index);
        continue;
      }
      if (st.is_dirty) {
        rebuild(e.index, r);
      } else if (st.r_c != r) {
        // A larger sphere sits on the same supports, only higher: re-solving the cached triplets
        // is a good guess. A smaller one may reach pockets the cache never held: rebuild.
        if (!is_exact_ && r > st.r_c) {
          refresh(e.index, r);
        } else {
          rebuild(e.index, r);
        }
      }
      if (!st.has_entry) continue;  // retired
      if (st.r_c == r && st.cache_count > 0 && st.cache[0].x.z() < z_best) {
        z_best = st.cache[0].x.z();
        best = st.cache[0].x;
        found = true;
      }
      aside_.push_back(e.index);
    }
    for (std::uint32_t j : aside_) push(j);
    return found;
  }

  // Full enumeration at r; if j has no valid vertex at r nor at the smallest and largest radii
  // still to come, j is retired.
  void rebuild(std::uint32_t j, double r) {
    sphere_state& st = state_[j];
    enumerate(j, r, st);
    if (st.cache_count > 0) return;
    st.failed_radius = std::min(st.failed_radius, r);
    const double later[2] = {suffix_min_[current_ + 1], suffix_max_[current_ + 1]};
    for (double r2 : later) {
      if (!std::isfinite(r2) || r2 <= 0.0 || r2 == r || (!is_exact_ && r2 >= st.failed_radius)) continue;
      enumerate(j, r2, st);
      if (st.cache_count > 0) return;
      st.failed_radius = std::min(st.failed_radius, r2);
    }
    st.has_entry = false;
  }

  // Cheap update, for a larger radius r > r_c, of a cache built at r_c: re-solve its triplets at
  // r (keeping the solution nearest the old vertex). If none holds the larger sphere, j is taken
  // to offer nothing at r and above (the monotonicity heuristic) and keeps its old, still valid
  // cache for smaller spheres.
  void refresh(std::uint32_t j, double r) {
    sphere_state& st = state_[j];
    const std::array<deposit_vertex, cache_size> old = st.cache;
    const int old_count = st.cache_count;
    const double r_old = st.r_c;
    begin(j, r, st);
    for (int c = 0; c < old_count; ++c) {
      const deposit_vertex& v = old[c];
      const triplet t{v.kind, j, v.k, v.l};
      std::array<vec3<double>, 4> pts;
      const int n = solve(t, r, pts);
      int nearest = -1;
      double d2 = std::numeric_limits<double>::infinity();
      for (int m = 0; m < n; ++m)
        if ((pts[m] - v.x).squaredNorm() < d2) {
          d2 = (pts[m] - v.x).squaredNorm();
          nearest = m;
        }
      if (nearest >= 0) try_vertex(pts[nearest], t, r, st);
    }
    finish(st);
    if (st.cache_count > 0) return;
    st.cache = old;
    st.cache_count = old_count;
    st.r_c = r_old;
    st.failed_radius = std::min(st.failed_radius, r);
    finish(st);
  }

  // Starts a cache at radius r for owner j: clears it and gathers the neighbours, i.e. every
  // sphere i a sphere of radius r can touch together with j, which also covers every sphere a
  // candidate could overlap (|c_i − c_j| < r_i + r_j + 2r).
  void begin(std::uint32_t j, double r, sphere_state& st) {
    st.cache_count = 0;
    st.r_c = r;
    st.is_dirty = false;
    const vec3<double> cj = centres_[j];
    const double rho_j = radii_[j] + r;
    neighbours_.clear();
    grid_.for_each_near(cj, radii_[j] + r_all_max_ + 2.0 * r, [&](std::uint32_t i) {
      if (i == j) return;
      const double reach = radii_[i] + rho_j + r;
      if ((centres_[i] - cj).squaredNorm() < reach * reach) neighbours_.push_back(i);
    });
    // Lowest first, so the cache fills with low vertices early and prunes the rest.
    std::sort(neighbours_.begin(), neighbours_.end(), [&](std::uint32_t a, std::uint32_t b) {
      const double za = centres_[a].z() - radii_[a], zb = centres_[b].z() - radii_[b];
      return za < zb || (za == zb && a < b);
    });
  }
  void finish(sphere_state& st) const noexcept {
    if (st.cache_count > 0) st.key = st.cache[0].x.z();
  }

  // The core: every vertex touching j for a new sphere of radius r, validated, lowest kept.
  void enumerate(std::uint32_t j, double r, sphere_state& st) {
    begin(j, r, st);
    const vec3<double> cj = centres_[j];
    const double rho_j = radii_[j] + r;
    const double rw = R_ - r;
    std::array<vec3<double>, 4> pts;
    auto run = [&](const triplet& t) {
      const int n = solve(t, r, pts);
      for (int m = 0; m < n; ++m) try_vertex(pts[m], t, r, st);
    };
    // A vertex touching sphere i has z ≥ z_i − ρ_i: triplets whose bound is above the highest
    // cached vertex (cache full) cannot enter the cache and are not solved.
    auto worst = [&] {
      return st.cache_count == cache_size ? st.cache[cache_size - 1].x.z() + loose * r
                                          : std::numeric_limits<double>::infinity();
    };
    const double low_j = cj.z() - rho_j;
    const bool floor_j = std::abs(cj.z() - r) <= rho_j;
    const bool wall_j = rw > 0.0 && std::hypot(cj.x(), cj.y()) + rho_j >= rw;
    if (floor_j && wall_j) run({support_triplet::floor_wall, j, 0, 0});
    for (std::size_t a = 0; a < neighbours_.size(); ++a) {
      const std::uint32_t k = neighbours_[a];
      const vec3<double> ck = centres_[k];
      const double rho_k = radii_[k] + r;
      if ((ck - cj).squaredNorm() > (rho_j + rho_k) * (rho_j + rho_k)) continue;
      if (floor_j && std::abs(ck.z() - r) <= rho_k && r < worst()) run({support_triplet::sphere_floor, j, k, 0});
      const double low_jk = std::max(low_j, ck.z() - rho_k);
      if (low_jk >= worst()) continue;
      if (wall_j && std::hypot(ck.x(), ck.y()) + rho_k >= rw) run({support_triplet::sphere_wall, j, k, 0});
      for (std::size_t b = a + 1; b < neighbours_.size(); ++b) {
        const std::uint32_t l = neighbours_[b];
        const vec3<double> cl = centres_[l];
        const double rho_l = radii_[l] + r;
        if (std::max(low_jk, cl.z() - rho_l) >= worst()) continue;
        if ((cl - cj).squaredNorm() > (rho_j + rho_l) * (rho_j + rho_l)) continue;
        if ((cl - ck).squaredNorm() > (rho_k + rho_l) * (rho_k + rho_l)) continue;
        run({support_triplet::sphere_sphere, j, k, l});
      }
    }
    finish(st);
  }

  // Validity of centre x at radius r with relative tolerance rel: above the floor, below the
  // lid, inside the wall, clear of every neighbour (the supports sit at distance ≈ ρ, inside rel).
  [[nodiscard]] bool is_free(const vec3<double>& x, double r, double rel) const {
    const double t = rel * r;
    if (!math::all_finite(x)) return false;
    if (x.z() < r - t || x.z() + r > lid_ + t) return false;
    const double rw = R_ - r + t;
    if (x.x() * x.x() + x.y() * x.y() > rw * rw) return false;
    for (std::uint32_t i : neighbours_) {
      const double min_dist = radii_[i] + r - t;
      if ((x - centres_[i]).squaredNorm() < min_dist * min_dist) return false;
    }
    return true;
  }

  // Raw point → (z prune, loose check) → Newton polish → exact check → sorted insert.
  void try_vertex(vec3<double> x, const triplet& t, double r, sphere_state& st) {
    const bool full = st.cache_count == cache_size;
    if (full && x.z() >= st.cache[cache_size - 1].x.z() + loose * r) return;
    if (!is_free(x, r, loose)) return;
    if (!polish(x, t, r)) return;
    if (full && x.z() >= st.cache[cache_size - 1].x.z()) return;
    if (!is_free(x, r, rel_tol_)) return;
    int pos = std::min(st.cache_count, cache_size - 1);
    while (pos > 0 && st.cache[pos - 1].x.z() > x.z()) {
      st.cache[pos] = st.cache[pos - 1];
      --pos;
    }
    st.cache[pos] = {x, t.k, t.l, t.kind};
    st.cache_count = std::min(st.cache_count + 1, cache_size);
  }

  // Raw solutions of a triplet at radius r (up to 4, see the design notes); returns how many.
  int solve(const triplet& t, double r, std::array<vec3<double>, 4>& out) const {
    const vec3<double>& cj = centres_[t.j];
    const double rho_j = radii_[t.j] + r;
    const double rw = R_ - r;
    switch (t.kind) {
      case support_triplet::floor_wall: return in_floor_plane(cj, rho_j, vec3<double>::Zero(), -rw, r, out);
      case support_triplet::sphere_floor: return in_floor_plane(cj, rho_j, centres_[t.k], radii_[t.k] + r, r, out);
      case support_triplet::sphere_wall: return two_spheres_wall(cj, rho_j, centres_[t.k], radii_[t.k] + r, rw, out);
      case support_triplet::sphere_sphere:
        return three_spheres(cj, rho_j, centres_[t.k], radii_[t.k] + r, centres_[t.l], radii_[t.l] + r, r, out);
    }
    return 0;
  }

  // In the plane z = r, sphere (c1, ρ1) leaves the circle of radius sqrt(ρ1² − (z1 − r)²) about
  // (x1, y1); the other circle is sphere (c2, ρ2) likewise, or, for ρ2 < 0, the wall circle of
  // radius −ρ2 about the axis.
  static int in_floor_plane(const vec3<double>& c1, double rho1, const vec3<double>& c2, double rho2, double r,
                            std::array<vec3<double>, 4>& out) {
    const double dz1 = c1.z() - r;
    if (std::abs(dz1) > rho1) return 0;
    const double s1 = std::sqrt(rho1 * rho1 - dz1 * dz1);
    double s2;
    if (rho2 < 0.0) {
      s2 = -rho2;
    } else {
      const double dz2 = c2.z() - r;
      if (std::abs(dz2) > rho2) return 0;
      s2 = std::sqrt(rho2 * rho2 - dz2 * dz2);
    }
    std::array<double, 4> p;
    const int n = circle_circle(c1.x(), c1.y(), s1, c2.x(), c2.y(), s2, p);
    for (int m = 0; m < n; ++m) out[m] = {p[2 * m], p[2 * m + 1], r};
    return n;
  }

  // Trilateration in the frame e_x = (c2 − c1)/d, e_y ⟂ e_x in the plane of the centres, e_z:
  // x = (ρ1² − ρ2² + d²)/(2d), y = (ρ1² − ρ3² + i² + j² − 2ix)/(2j), z = ±sqrt(ρ1² − x² − y²),
  // with (i, j) the coordinates of c3.
  int three_spheres(const vec3<double>& c1, double r1, const vec3<double>& c2, double r2, const vec3<double>& c3,
                    double r3, double r, std::array<vec3<double>, 4>& out) const {
    const vec3<double> d12 = c2 - c1;
    const double d = d12.norm();
    if (!(d > 0.0)) return 0;
    const vec3<double> ex = d12 / d;
    const vec3<double> d13 = c3 - c1;
    const double i = ex.dot(d13);
    const vec3<double> perp = d13 - i * ex;
    const double jn = perp.norm();
    if (jn < 1e-9 * (d + d13.norm())) return 0;  // collinear centres: a circle, not two points
    const vec3<double> ey = perp / jn;
    const vec3<double> ez = ex.cross(ey);
    const double x = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    const double y = (r1 * r1 - r3 * r3 + i * i + jn * jn - 2.0 * i * x) / (2.0 * jn);
    const double z2 = r1 * r1 - x * x - y * y;
    if (z2 < -tol(r) * r1) return 0;
    const double z = std::sqrt(std::max(0.0, z2));
    const vec3<double> base = c1 + x * ex + y * ey;
    out[0] = base - z * ez;
    if (z == 0.0) return 1;
    out[1] = base + z * ez;
    return 2;
  }

  // S S W: the circle of the two spheres against the cylinder of radius rw (see design notes).
  // With M, U, V the horizontal parts of m, q u, q v, |x(θ)_xy|² − rw² is
  //   g(θ) = A + B cos θ + C sin θ + D cos 2θ + E sin 2θ,
  //   A = |M|² + (|U|² + |V|²)/2 − rw², B = 2 M·U, C = 2 M·V, D = (|U|² − |V|²)/2, E = U·V;
  // sampled from a table of 64 angles, each sign change refined by safeguarded Newton.
  static int two_spheres_wall(const vec3<double>& c1, double r1, const vec3<double>& c2, double r2, double rw,
                              std::array<vec3<double>, 4>& out) {
    const vec3<double> d12 = c2 - c1;
    const double d = d12.norm();
    if (!(d > 0.0)) return 0;
    const vec3<double> n = d12 / d;
    const double a = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    const double q2 = r1 * r1 - a * a;
    if (q2 <= 0.0) return 0;
    const double q = std::sqrt(q2);
    const vec3<double> m = c1 + a * n;
    const double mr = std::hypot(m.x(), m.y());
    if (mr + q < rw || mr - q > rw) return 0;  // circle entirely inside or outside the wall's reach
    const vec3<double> u = math::any_orthogonal_unit(n);
    const vec3<double> v = n.cross(u);
    const double Mx = m.x(), My = m.y(), Ux = q * u.x(), Uy = q * u.y(), Vx = q * v.x(), Vy = q * v.y();
    const double UU = Ux * Ux + Uy * Uy, VV = Vx * Vx + Vy * Vy;
    const double A = Mx * Mx + My * My + 0.5 * (UU + VV) - rw * rw;
    const double B = 2.0 * (Mx * Ux + My * Uy), C = 2.0 * (Mx * Vx + My * Vy);
    const double D = 0.5 * (UU - VV), E = Ux * Vx + Uy * Vy;
    auto g = [&](double c, double s) { return A + B * c + C * s + D * (c * c - s * s) + 2.0 * E * c * s; };
    static const std::array<std::array<double, 2>, wall_samples + 1> table = [] {
      std::array<std::array<double, 2>, wall_samples + 1> t{};
      for (int k = 0; k <= wall_samples; ++k) {
        const double th = 2.0 * math::pi<double> * k / wall_samples;
        t[k] = {std::cos(th), std::sin(th)};
      }
      t[wall_samples] = t[0];
      return t;
    }();
    int count = 0;
    double g0 = g(table[0][0], table[0][1]);
    for (int k = 1; k <= wall_samples && count < 4; ++k) {
      const double g1 = g(table[k][0], table[k][1]);
      if ((g0 < 0.0) != (g1 < 0.0)) {
        double lo = 2.0 * math::pi<double> * (k - 1) / wall_samples, hi = 2.0 * math::pi<double> * k / wall_samples;
        const bool rising = g0 < 0.0;
        double th = lo + (hi - lo) * g0 / (g0 - g1);  // secant start; Newton to 1e-12 rad, polish does the rest
        for (int it = 0; it < 30; ++it) {
          const double c = std::cos(th), s = std::sin(th);
          const double gv = g(c, s);
          if ((gv < 0.0) == rising) lo = th; else hi = th;
          // g'(θ) = −B s + C c − 2D sin 2θ + 2E cos 2θ
          const double dg = -B * s + C * c - 4.0 * D * s * c + 2.0 * E * (c * c - s * s);
          double next = th - gv / dg;
          if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
          const double step = std::abs(next - th);
          th = next;
          if (step < 1e-12) break;
        }
        out[count++] = m + q * (std::cos(th) * u + std::sin(th) * v);
      }
      g0 = g1;
    }
    return count;
  }

  // Two Newton steps on the three constraint equations of t, f(p) = 0 with
  //   sphere (c, ρ): |p − c|² − ρ² (∇ = 2(p − c)),  floor: p_z − r (∇ = e_z),
  //   wall: p_x² + p_y² − (R − r)² (∇ = 2(p_x, p_y, 0)),
  // then true iff every constraint holds to tol(r) as a distance.
  bool polish(vec3<double>& p, const triplet& t, double r) const {
    const double rw = R_ - r;
    struct constraint {
      int type;  // 0 sphere, 1 floor, 2 wall
      vec3<double> c;
      double rho;
    };
    std::array<constraint, 3> cs{};
    cs[0] = {0, centres_[t.j], radii_[t.j] + r};
    switch (t.kind) {
      case support_triplet::floor_wall:
        cs[1] = {1, vec3<double>::Zero(), 0.0};
        cs[2] = {2, vec3<double>::Zero(), 0.0};
        break;
      case support_triplet::sphere_floor:
        cs[1] = {0, centres_[t.k], radii_[t.k] + r};
        cs[2] = {1, vec3<double>::Zero(), 0.0};
        break;
      case support_triplet::sphere_wall:
        cs[1] = {0, centres_[t.k], radii_[t.k] + r};
        cs[2] = {2, vec3<double>::Zero(), 0.0};
        break;
      case support_triplet::sphere_sphere:
        cs[1] = {0, centres_[t.k], radii_[t.k] + r};
        cs[2] = {0, centres_[t.l], radii_[t.l] + r};
        break;
    }
    for (int it = 0; it < 2; ++it) {
      mat3<double> J;
      vec3<double> f;
      for (int c = 0; c < 3; ++c) {
        const constraint& k = cs[c];
        if (k.type == 0) {
          J.row(c) = 2.0 * (p - k.c).transpose();
          f[c] = (p - k.c).squaredNorm() - k.rho * k.rho;
        } else if (k.type == 1) {
          J.row(c) = vec3<double>::UnitZ().transpose();
          f[c] = p.z() - r;
        } else {
          J.row(c) = vec3<double>{2.0 * p.x(), 2.0 * p.y(), 0.0}.transpose();
          f[c] = p.x() * p.x() + p.y() * p.y() - rw * rw;
        }
      }
      const double det = J.determinant();
      const double scale = J.row(0).norm() * J.row(1).norm() * J.row(2).norm();
      if (!(std::abs(det) > 1e-10 * scale)) break;  // near-tangent: keep the closed form
      p -= J.inverse() * f;
    }
    const double tl = tol(r);
    for (const constraint& k : cs) {
      const double e = k.type == 0 ? (p - k.c).norm() - k.rho : k.type == 1 ? p.z() - r : std::hypot(p.x(), p.y()) - rw;
      if (!(std::abs(e) <= tl)) return false;
    }
    return true;
  }

  std::vector<double> radii_;
  double R_;
  double lid_;
  double rel_tol_;
  bool is_exact_;
  split_mix64 rng_;
  double r_all_max_;
  double r_all_min_;
  deposit_grid grid_;
  std::vector<vec3<double>> centres_;
  std::vector<sphere_state> state_;
  std::vector<double> suffix_min_, suffix_max_;
  min_heap heap_;
  std::priority_queue<parked_entry> parked_;
  std::vector<std::uint32_t> aside_;
  std::vector<std::uint32_t> neighbours_;
  std::size_t placed_count_ = 0;
  std::size_t current_ = 0;
};

}  // namespace detail

/// Deposits spheres of the given radii [m], in list order, each at the lowest position inside the
/// cylinder x² + y² ≤ R², 0 ≤ z (≤ max_height) where it touches three supports without overlap
/// (MODEL.md §2.1). The first sphere goes to a random floor position (seeded). Spheres that fit
/// nowhere are listed in `dropped`. Roughly O(N log N) for a deposit that grows layer by layer.
[[nodiscard]] inline deposit_result deposit_in_cylinder(std::span<const double> radii, const deposit_parameters& p) {
  constexpr const char* where = "moreau::generation::deposit_in_cylinder";
  p.validate();
  require(radii.size() < (std::size_t(1) << 32), where, "at most 2^32 − 1 spheres; sphere count", radii.size());
  for (std::size_t i = 0; i < radii.size(); ++i) require_positive(radii[i], where, "radii[" + std::to_string(i) + "]");
  return detail::cylinder_deposit(radii, p).run();
}

}  // namespace moreau::generation
