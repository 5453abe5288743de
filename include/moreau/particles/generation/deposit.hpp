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
// query of radius ≤ 4 r_max visits 27 cells). The vertices touching a sphere j are enumerated
// once (not for every new radius): the lowest 6 for a sphere of the smallest radius, of the middle
// and of the largest class bound are j's candidates (the smallest fits pockets the others do
// not; the others reach vertices such pockets crowd out of the first list). The radii are cut
// into 8 classes; every candidate is re-solved at each of the 9 class bounds and checked there,
// and class k's key for j is its lowest candidate valid at the lower bound r_k. Each class has
// a min-heap of keys. Placing sphere s removes the bound positions s overlaps (and notes where,
// inside a class, a candidate then stops being valid); a class left with no candidate keeps its
// key as a lower bound and is "dirty": j is enumerated again when that entry reaches the top.
// Vertices touching s come from s's own entry (key z_s − r_s − r_k, a lower bound, dirty).
// A sphere of radius r in class k: entries leave class k's heap in key order and offer their
// lowest candidate at r, interpolated between the two class bounds (a vertex moves smoothly
// with r); the best offer is then solved at r exactly, until an exact offer lies below every
// offer and below every key left plus r − r_k (a sphere on the same supports rises at least as
// fast as its radius grows: the key is a lower bound at r). An entry whose expected candidate is
// not valid at r is enumerated at r (its candidates may miss a vertex) and that candidate marked
// as ending below r. An entry with nothing for the smallest radius is retired (buried).
// Equal radii: one class at r itself; the chosen centre is the exact lowest vertex of the deposit.
// Unequal radii (default, fast): the vertex is valid and touches 3 supports, and is the lowest of
// the candidates; against brute force (50 beads in R = 0.5 mm, radii 0.06–0.12 mm) 46 of 48 exact,
// worst 0.007 r above. The memory is per live (not yet buried) sphere, i.e. it grows with the
// free surface, not with N (benchmarks/README.md, "Geometric deposit").
// enable_exact_search: every live sphere is enumerated at each new radius, so the lowest vertex
// is exact (only retirement stays heuristic); the cost grows with the live spheres, for samples
// of a few thousand beads.
//
// Timings: benchmarks/kernels/bench_deposit.cpp (benchmarks/README.md, "Geometric deposit").
#pragma once

#include <algorithm>
#include <array>
#include <bitset>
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
  static constexpr int radius_classes = 8;      // K: classes of radius, each with its own heap
  static constexpr int cache_size = 6;          // lowest valid vertices kept per enumeration radius
  static constexpr int candidate_capacity = 3 * cache_size;  // from the smallest, the middle and the largest class radius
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
    slot_of_.assign(n, no_slot);
    suffix_min_.assign(n + 1, std::numeric_limits<double>::infinity());
    suffix_max_.assign(n + 1, 0.0);
    for (std::size_t i = n; i-- > 0;) {
      suffix_min_[i] = std::min(suffix_min_[i + 1], radii_[i]);
      suffix_max_[i] = std::max(suffix_max_[i + 1], radii_[i]);
    }
    class_count_ = r_all_max_ > r_all_min_ ? radius_classes : 1;
    class_width_ = (r_all_max_ - r_all_min_) / class_count_;
    bound_count_ = class_count_ == 1 ? 1 : class_count_ + 1;
    for (int q = 0; q < bound_count_; ++q) class_radius_[q] = r_all_min_ + q * class_width_;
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
        placed = placed_count_ > 0 && (is_exact_ ? find_lowest_exact(r, x) : find_lowest(r, x));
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
  static constexpr std::uint32_t no_slot = std::numeric_limits<std::uint32_t>::max();

  /// Lowest valid vertices at one radius, by z (the output of an enumeration).
  struct vertex_list {
    std::array<deposit_vertex, cache_size> v{};
    int count = 0;
  };
  /// What a live sphere j offers to each class of radius: its candidates (the vertices touching
  /// j found at the smallest, the middle and the largest class bound) re-solved at every bound.
  struct class_cache {
    std::array<deposit_vertex, candidate_capacity> candidate{};     // as enumerated (the reference to re-solve from)
    std::array<std::array<vec3<double>, radius_classes + 1>, candidate_capacity> at{};  // candidate c at the class bound q
    std::array<double, candidate_capacity> spread{};                 // max over q of |at[c][q] − candidate[c].x| [m]
    std::array<double, radius_classes> key{};                        // lowest valid z at class k, or a lower bound of it when dirty [m]
    std::array<std::uint32_t, radius_classes> version{};             // heap entries of another version are stale
    std::bitset<candidate_capacity * (radius_classes + 1)> valid;     // bit (c, q): at[c][q] is a valid centre
    std::bitset<candidate_capacity * (radius_classes + 1)> solved;    // bit (c, q): at[c][q] exists (valid or not)
    std::array<int, candidate_capacity> end_class{};                 // class k where candidate c stops being valid (valid at bound k, not at k + 1); −1 none known
    std::array<double, candidate_capacity> end_radius{};             // estimated radius in class end_class[c] where it stops [m]
    std::uint32_t dirty = 0;                                         // bit k: key[k] is only a lower bound (enumerate before use)
    int count = 0;
  };
  struct heap_entry {
    double key;
    std::uint32_t index;
    std::uint32_t version;
    // Min-heap by key, ties by index (deterministic).
    bool operator>(const heap_entry& o) const noexcept { return key > o.key || (key == o.key && index > o.index); }
  };
  using min_heap = std::priority_queue<heap_entry, std::vector<heap_entry>, std::greater<heap_entry>>;

  /// What an entry offers a sphere of radius r during one search: its lowest vertex's height,
  /// predicted from the class bounds or, once solved at r, exact (with the centre).
  struct offer {
    double z;
    std::uint32_t index;
    int candidate;  // the candidate predicted to be the lowest
    bool is_exact;
    vec3<double> x;
  };
  /// A neighbour of the owner as the overlap check reads it: centre, radius, distance from the
  /// owner's surface (the sort key).
  struct blocker {
    vec3<double> centre;
    double radius;
    double gap;
    std::uint32_t index;
  };

  /// The constraint set of one candidate at radius r, owner j: centre of sphere j at ρ_j, etc.
  struct triplet {
    support_triplet kind;
    std::uint32_t j, k, l;
  };

  [[nodiscard]] double tol(double r) const noexcept { return rel_tol_ * r; }
  [[nodiscard]] static std::size_t bit(int c, int q) noexcept { return static_cast<std::size_t>(c * (radius_classes + 1) + q); }
  // Candidate a serves class k when it is valid at the class's lower bound, the key's radius.
  [[nodiscard]] static bool serves(const class_cache& c, int a, int k) noexcept { return c.valid.test(bit(a, k)); }
  [[nodiscard]] int class_of(double r) const noexcept {
    if (class_count_ == 1) return 0;
    return std::clamp(static_cast<int>((r - r_all_min_) / class_width_), 0, class_count_ - 1);
  }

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

  void push(std::uint32_t j, int k) {
    class_cache& c = pool_[slot_of_[j]];
    heaps_[k].push({c.key[k], j, ++c.version[k]});
  }

  void place(std::uint32_t s, const vec3<double>& x) {
    const double rs = radii_[s];
    centres_[s] = x;
    ++placed_count_;
    if (is_exact_) {
      grid_.insert(s, x);
      live_.push_back(s);
      return;
    }
    // A vertex of j at radius ≤ r_max is within r_j + r_max of c_j: only j with
    // |c_j − c_s| < r_j + r_s + 2 r_max can lose one.
    grid_.for_each_near(x, rs + 3.0 * r_all_max_, [&](std::uint32_t j) { remove_overlapped(j, s); });
    grid_.insert(s, x);
    // s's own vertices: unknown yet; a vertex touching s at radius r_k has z ≥ z_s − r_s − r_k.
    std::uint32_t slot;
    if (free_slots_.empty()) {
      slot = static_cast<std::uint32_t>(pool_.size());
      pool_.emplace_back();
    } else {
      slot = free_slots_.back();
      free_slots_.pop_back();
    }
    slot_of_[s] = slot;
    class_cache& c = pool_[slot];
    c.count = 0;
    c.valid.reset();
    c.dirty = (std::uint32_t(1) << class_count_) - 1;
    for (int k = 0; k < class_count_; ++k) {
      c.key[k] = x.z() - rs - class_radius_[k];
      push(s, k);
    }
  }

  // The new sphere s removes the class positions of j it overlaps. A class that loses its last
  // valid candidate keeps its key, still a lower bound (the valid set only shrank), and is dirty.
  void remove_overlapped(std::uint32_t j, std::uint32_t s) {
    if (slot_of_[j] == no_slot) return;
    class_cache& c = pool_[slot_of_[j]];
    if (c.count == 0) return;
    const vec3<double> xs = centres_[s];
    const double rs = radii_[s];
    std::uint32_t changed = 0;
    for (int a = 0; a < c.count; ++a) {
      const double reach = rs + r_all_max_ + c.spread[a];
      if ((c.candidate[a].x - xs).squaredNorm() >= reach * reach) continue;
      for (int q = 0; q < bound_count_; ++q) {
        if (!c.valid.test(bit(a, q))) continue;
        const double min_dist = class_radius_[q] + rs - tol(class_radius_[q]);
        if ((c.at[a][q] - xs).squaredNorm() >= min_dist * min_dist) continue;
        c.valid.reset(bit(a, q));
        if (q > 0 && c.valid.test(bit(a, q - 1))) {
          // s cuts it between the bounds q − 1 and q: the gap to s, linear in r, gives where.
          const double g0 = (c.at[a][q - 1] - xs).norm() - class_radius_[q - 1] - rs;
          const double g1 = (c.at[a][q] - xs).norm() - class_radius_[q] - rs;
          if (g0 >= 0.0 && g1 < 0.0) end_at(c, a, q - 1, class_radius_[q - 1] + class_width_ * g0 / (g0 - g1));
        }
        changed |= std::uint32_t(1) << std::min(q, class_count_ - 1);
        if (q > 0) changed |= std::uint32_t(1) << (q - 1);
      }
    }
    for (int k = 0; k < class_count_; ++k)
      if (changed & (std::uint32_t(1) << k)) update_key(j, c, k, true);
  }
  // Class k's key after its candidates changed: the lowest one still serving it; with none
  // left the old key stays, a lower bound (the valid set only shrank), and the class is dirty.
  void update_key(std::uint32_t j, class_cache& c, int k, bool push_now) {
    const double z = lowest_serving(c, k);
    if (std::isinf(z)) {
      c.dirty |= std::uint32_t(1) << k;
    } else if (z != c.key[k]) {
      c.key[k] = z;
      if (push_now) push(j, k);
    }
  }
  // Candidate a stops being valid at radius r_end inside class k (the earliest end wins).
  static void end_at(class_cache& c, int a, int k, double r_end) noexcept {
    if (c.end_class[a] >= 0 && (c.end_class[a] < k || (c.end_class[a] == k && c.end_radius[a] <= r_end))) return;
    c.end_class[a] = k;
    c.end_radius[a] = r_end;
  }
  [[nodiscard]] double lowest_serving(const class_cache& c, int k) const noexcept {
    double z = std::numeric_limits<double>::infinity();
    for (int a = 0; a < c.count; ++a)
      if (serves(c, a, k)) z = std::min(z, c.at[a][k].z());
    return z;
  }

  // Lowest valid vertex for radius r (see the design notes): the entries of r's class in key
  // order, each offering its lowest vertex at r as predicted from the class bounds; the best
  // offer is then solved at r, until an exact offer is below every other offer and every key
  // still in the heap (a key at the class's lower bound plus the rise r − r_k bounds a vertex
  // at r from below: a sphere on the same supports rises at least as fast as its radius grows).
  bool find_lowest(double r, vec3<double>& best) {
    const int k = class_of(r);
    min_heap& heap = heaps_[k];
    const double rise = r - class_radius_[k];
    const double t = class_count_ == 1 ? 0.0 : rise / class_width_;
    bool found = false;
    aside_.clear();
    offers_.clear();
    std::size_t b = 0;  // the best offer, offers_.size() for none
    auto add = [&](const offer& o) {
      offers_.push_back(o);
      if (b == offers_.size() - 1 || o.z < offers_[b].z) b = offers_.size() - 1;
    };
    for (;;) {
      const double bound = b < offers_.size() ? offers_[b].z : std::numeric_limits<double>::infinity();
      if (!heap.empty() && heap.top().key + rise <= bound) {
        const heap_entry e = heap.top();
        heap.pop();
        if (slot_of_[e.index] == no_slot) continue;
        const class_cache& c = pool_[slot_of_[e.index]];
        if (e.version != c.version[k]) continue;
        if (c.dirty & (std::uint32_t(1) << k)) {
          rebuild(e.index);  // pushes its fresh keys, or retires it
          continue;
        }
        aside_.push_back(e.index);
        const prediction p = predicted_lowest(c, k, r, t, rise);
        if (p.z_open >= p.z) {
          if (p.candidate >= 0) add({p.z, e.index, p.candidate, false, vec3<double>::Zero()});
          continue;
        }
        vec3<double> x;
        if (lowest_at(e.index, r, p.open_candidate, x)) add({x.z(), e.index, -1, true, x});
        continue;
      }
      if (b == offers_.size()) break;  // nothing anywhere
      if (offers_[b].is_exact) {
        best = offers_[b].x;
        found = true;
        break;
      }
      // The best offer was a prediction: solve it, then find the best again.
      vec3<double> x;
      if (lowest_at(offers_[b].index, r, offers_[b].candidate, x)) {
        offers_[b] = {x.z(), offers_[b].index, -1, true, x};
      } else {
        offers_[b].z = std::numeric_limits<double>::infinity();
      }
      b = offers_.size();
      for (std::size_t o = 0; o < offers_.size(); ++o)
        if (!std::isinf(offers_[o].z) && (b == offers_.size() || offers_[o].z < offers_[b].z)) b = o;
    }
    for (std::uint32_t j : aside_) push(j, k);
    return found;
  }

  // j's lowest candidate at radius r = r_k + t (r_{k+1} − r_k) of class k, predicted without
  // solving: between the bounds a vertex moves smoothly, so its z is interpolated. A candidate
  // valid at the lower bound but with no known end below the upper one has no prediction, only
  // the bound z_k + rise ("open").
  struct prediction {
    double z = std::numeric_limits<double>::infinity();
    int candidate = -1;
    double z_open = std::numeric_limits<double>::infinity();
    int open_candidate = -1;
  };
  [[nodiscard]] prediction predicted_lowest(const class_cache& c, int k, double r, double t, double rise) const {
    prediction out;
    auto take = [](double z, int a, double& z_min, int& a_min) {
      if (z < z_min) {
        z_min = z;
        a_min = a;
      }
    };
    for (int a = 0; a < c.count; ++a) {
      if (!serves(c, a, k)) continue;
      const double zk = c.at[a][k].z();
      if (bound_count_ == 1) {
        take(zk, a, out.z, out.candidate);
      } else if (c.valid.test(bit(a, k + 1)) || (c.end_class[a] == k && c.solved.test(bit(a, k + 1)))) {
        if (c.end_class[a] != k || r <= c.end_radius[a]) take(zk + t * (c.at[a][k + 1].z() - zk), a, out.z, out.candidate);
      } else if (c.end_class[a] != k || r <= c.end_radius[a]) {
        take(zk + rise, a, out.z_open, out.open_candidate);
      }
    }
    return out;
  }

  // Enumerates j's vertices at the smallest and the largest class radius (the candidates), then
  // places every candidate at every class radius; j is retired when it has none.
  void rebuild(std::uint32_t j) {
    class_cache& c = pool_[slot_of_[j]];
    c.count = 0;
    c.valid.reset();
    c.solved.reset();
    c.dirty = 0;
    const int last = bound_count_ - 1;
    auto add = [&](const vertex_list& found) {
      for (int m = 0; m < found.count; ++m) {
        const deposit_vertex& v = found.v[m];
        bool duplicate = false;
        for (int a = 0; a < c.count; ++a) {
          const deposit_vertex& u = c.candidate[a];
          duplicate |= u.kind == v.kind && u.k == v.k && u.l == v.l && (u.x - v.x).norm() < class_radius_[last];
        }
        if (!duplicate) c.candidate[c.count++] = v;
      }
    };
    vertex_list smallest;
    enumerate(j, class_radius_[0], smallest);
    add(smallest);
    // Nothing for the smallest sphere: nothing for a larger one. Else the middle and largest bound.
    if (c.count > 0 && last > 0) {
      const std::array<double, 2> rs{class_radius_[last / 2], class_radius_[last]};
      const int n = last / 2 > 0 ? 2 : 1;
      std::array<vertex_list, 2> larger{};
      enumerate(j, rs.data() + (2 - n), n, larger.data());
      for (int m = 0; m < n; ++m) add(larger[m]);
    }
    if (c.count == 0) {
      free_slots_.push_back(slot_of_[j]);
      slot_of_[j] = no_slot;
      return;
    }
    // neighbours_ is the set of the largest radius, a superset of every smaller one's.
    for (int a = 0; a < c.count; ++a) {
      const deposit_vertex& v = c.candidate[a];
      c.spread[a] = 0.0;
      c.end_class[a] = -1;
      for (int q = 0; q < bound_count_; ++q) {
        vec3<double> p;
        if (!resolve(v, j, class_radius_[q], v.x, p)) continue;
        c.at[a][q] = p;
        c.solved.set(bit(a, q));
        if (!is_free(p, class_radius_[q], loose)) continue;
        c.valid.set(bit(a, q));
        c.spread[a] = std::max(c.spread[a], (p - v.x).norm());
      }
      // Where its validity ends inside a class: the first crossing of a gap, linear in r.
      for (int k = 0; k + 1 < bound_count_; ++k) {
        if (!c.valid.test(bit(a, k)) || c.valid.test(bit(a, k + 1))) continue;
        if (c.solved.test(bit(a, k + 1))) {
          const double t_end = first_crossing(c.at[a][k], class_radius_[k], c.at[a][k + 1], class_radius_[k + 1], {v.kind, j, v.k, v.l});
          end_at(c, a, k, class_radius_[k] + class_width_ * t_end);
        }
        break;
      }
    }
    for (int k = 0; k < class_count_; ++k) {
      c.key[k] = lowest_serving(c, k);
      if (std::isinf(c.key[k])) {
        ++c.version[k];  // j offers nothing to class k: its older entries are stale
      } else {
        push(j, k);
      }
    }
  }

  // The candidates of j re-solved at the exact radius r, polished and checked: the lowest valid.
  // When the candidate expected to be the lowest (`expected`) is not valid at r, j may hold a
  // vertex its candidates miss: j is enumerated at r, and the candidate is marked as ending
  // below r.
  bool lowest_at(std::uint32_t j, double r, int expected, vec3<double>& best) {
    class_cache& c = pool_[slot_of_[j]];
    const int k = class_of(r);
    begin(j, r);
    vertex_list found;
    bool expected_holds = false;
    for (int a = 0; a < c.count; ++a) {
      const deposit_vertex& v = c.candidate[a];
      const triplet t{v.kind, j, v.k, v.l};
      vec3<double> p;
      if (!resolve(v, j, r, serves(c, a, k) ? c.at[a][k] : v.x, p)) continue;
      if (a == expected) {
        vec3<double> q = p;
        expected_holds = is_free(q, r, loose) && polish(q, t, r) && is_free(q, r, rel_tol_);
      }
      try_vertex(p, t, r, found);
    }
    if (!expected_holds) {
      if (expected < 0) {
        // no candidate was expected: nothing to mark
      } else if (bound_count_ == 1) {
        c.valid.reset(bit(expected, 0));
        update_key(j, c, 0, false);  // pushed with the entries set aside
      } else {
        end_at(c, expected, k, r);
      }
      found.count = 0;
      enumerate(j, r, found);
    }
    if (found.count == 0) return false;
    best = found.v[0].x;
    return true;
  }

  // The solution of v's triplet (owner j) at radius r nearest to ref; false if there is none.
  bool resolve(const deposit_vertex& v, std::uint32_t j, double r, const vec3<double>& ref, vec3<double>& out) const {
    if (v.kind == support_triplet::sphere_wall &&
        two_spheres_wall_near(centres_[j], radii_[j] + r, centres_[v.k], radii_[v.k] + r, R_ - r, ref, out))
      return true;
    std::array<vec3<double>, 4> pts;
    const int n = solve({v.kind, j, v.k, v.l}, r, pts);
    out = ref;
    double d2 = std::numeric_limits<double>::infinity();
    for (int m = 0; m < n; ++m)
      if ((pts[m] - ref).squaredNorm() < d2) {
        d2 = (pts[m] - ref).squaredNorm();
        out = pts[m];
      }
    return n > 0;
  }

  // enable_exact_search: every live sphere enumerated at r. A sphere with nothing at r nor at
  // the smallest and largest radii still to come is retired.
  bool find_lowest_exact(double r, vec3<double>& best) {
    double z_best = std::numeric_limits<double>::infinity();
    std::size_t kept = 0;
    for (std::uint32_t j : live_) {
      vertex_list found;
      enumerate(j, r, found);
      bool alive = found.count > 0;
      for (double r2 : {suffix_min_[current_ + 1], suffix_max_[current_ + 1]}) {
        if (alive || !std::isfinite(r2) || r2 <= 0.0 || r2 == r) continue;
        vertex_list later;
        enumerate(j, r2, later);
        alive = later.count > 0;
      }
      if (!alive) continue;
      live_[kept++] = j;
      if (found.count > 0 && found.v[0].x.z() < z_best) {
        z_best = found.v[0].x.z();
        best = found.v[0].x;
      }
    }
    live_.resize(kept);
    return std::isfinite(z_best);
  }

  // Gathers the neighbours of owner j for a new sphere of radius r: every sphere i a sphere of
  // radius r can touch together with j, which also covers every sphere a candidate could
  // overlap (|c_i − c_j| < r_i + r_j + 2r).
  void begin(std::uint32_t j, double r) {
    const vec3<double> cj = centres_[j];
    const double rho_j = radii_[j] + r;
    neighbours_.clear();
    blockers_.clear();
    grid_.for_each_near(cj, radii_[j] + r_all_max_ + 2.0 * r, [&](std::uint32_t i) {
      if (i == j) return;
      const double reach = radii_[i] + rho_j + r;
      const double d2 = (centres_[i] - cj).squaredNorm();
      if (d2 >= reach * reach) return;
      neighbours_.push_back(i);
      blockers_.push_back({centres_[i], radii_[i], std::sqrt(d2) - radii_[i], i});
    });
    // A candidate lies on the sphere ρ_j about c_j: the spheres nearest j's surface block most of
    // it, so checking them first ends most rejections early.
    std::sort(blockers_.begin(), blockers_.end(), [](const blocker& a, const blocker& b) { return a.gap < b.gap; });
  }

  // The core: every vertex touching j for new spheres of the radii rs[0..n) (ascending, n ≤ 3),
  // validated, the lowest kept in lists[m]. One pass serves every radius: the neighbours of the
  // largest (a superset of the others'), the pair tests and each triplet's trilateration frame.
  void enumerate(std::uint32_t j, const double* rs, int n, vertex_list* lists) {
    begin(j, rs[n - 1]);
    // Lowest first, so the lists fill with low vertices early and prune the rest.
    std::sort(neighbours_.begin(), neighbours_.end(), [&](std::uint32_t a, std::uint32_t b) {
      const double za = centres_[a].z() - radii_[a], zb = centres_[b].z() - radii_[b];
      return za < zb || (za == zb && a < b);
    });
    const vec3<double> cj = centres_[j];
    const double hyp_j = std::hypot(cj.x(), cj.y());
    std::array<double, 3> rho_j{}, rw{}, low_j{};
    std::array<bool, 3> floor_j{}, wall_j{};
    for (int m = 0; m < n; ++m) {
      rho_j[m] = radii_[j] + rs[m];
      rw[m] = R_ - rs[m];
      low_j[m] = cj.z() - rho_j[m];
      floor_j[m] = std::abs(cj.z() - rs[m]) <= rho_j[m];
      wall_j[m] = rw[m] > 0.0 && hyp_j + rho_j[m] >= rw[m];
    }
    std::array<vec3<double>, 4> pts;
    auto run = [&](const triplet& t, int m) {
      const int found = solve(t, rs[m], pts);
      for (int q = 0; q < found; ++q) try_vertex(pts[q], t, rs[m], lists[m]);
    };
    // A vertex touching sphere i has z ≥ z_i − ρ_i: triplets whose bound is above the highest
    // listed vertex (list full) cannot enter the list and are not solved.
    auto worst = [&](int m) {
      return lists[m].count == cache_size ? lists[m].v[cache_size - 1].x.z() + loose * rs[m]
                                          : std::numeric_limits<double>::infinity();
    };
    for (int m = 0; m < n; ++m)
      if (floor_j[m] && wall_j[m]) run({support_triplet::floor_wall, j, 0, 0}, m);
    for (std::size_t a = 0; a < neighbours_.size(); ++a) {
      const std::uint32_t k = neighbours_[a];
      const vec3<double> ck = centres_[k];
      const double d_jk2 = (ck - cj).squaredNorm();
      const double hyp_k = std::hypot(ck.x(), ck.y());
      std::array<double, 3> rho_k{}, low_jk{};
      unsigned active = 0;
      for (int m = 0; m < n; ++m) {
        rho_k[m] = radii_[k] + rs[m];
        if (d_jk2 > (rho_j[m] + rho_k[m]) * (rho_j[m] + rho_k[m])) continue;
        if (floor_j[m] && std::abs(ck.z() - rs[m]) <= rho_k[m] && rs[m] < worst(m))
          run({support_triplet::sphere_floor, j, k, 0}, m);
        low_jk[m] = std::max(low_j[m], ck.z() - rho_k[m]);
        if (low_jk[m] >= worst(m)) continue;
        if (wall_j[m] && hyp_k + rho_k[m] >= rw[m]) run({support_triplet::sphere_wall, j, k, 0}, m);
        active |= 1u << m;
      }
      if (active == 0) continue;
      trilateration f;
      if (!trilateration_axis(cj, ck, f)) continue;
      for (std::size_t b = a + 1; b < neighbours_.size(); ++b) {
        const std::uint32_t l = neighbours_[b];
        const vec3<double> cl = centres_[l];
        const double d_jl2 = (cl - cj).squaredNorm(), d_kl2 = (cl - ck).squaredNorm();
        unsigned wanted = 0;
        for (int m = 0; m < n; ++m) {
          if (!(active & (1u << m))) continue;
          const double rho_l = radii_[l] + rs[m];
          if (std::max(low_jk[m], cl.z() - rho_l) >= worst(m)) continue;
          if (d_jl2 > (rho_j[m] + rho_l) * (rho_j[m] + rho_l)) continue;
          if (d_kl2 > (rho_k[m] + rho_l) * (rho_k[m] + rho_l)) continue;
          wanted |= 1u << m;
        }
        if (wanted == 0) continue;
        if (!trilateration_plane(cl, f)) continue;
        const triplet t{support_triplet::sphere_sphere, j, k, l};
        for (int m = 0; m < n; ++m) {
          if (!(wanted & (1u << m))) continue;
          const int found = three_spheres(f, rho_j[m], rho_k[m], radii_[l] + rs[m], rs[m], pts);
          for (int q = 0; q < found; ++q) try_vertex(pts[q], t, rs[m], lists[m]);
        }
      }
    }
  }
  void enumerate(std::uint32_t j, double r, vertex_list& list) { enumerate(j, &r, 1, &list); }

  // Validity of centre x at radius r with relative tolerance rel: above the floor, below the
  // lid, inside the wall, clear of every neighbour (the supports sit at distance ≈ ρ, inside rel).
  [[nodiscard]] bool is_free(const vec3<double>& x, double r, double rel) const {
    const double t = rel * r;
    if (!math::all_finite(x)) return false;
    if (x.z() < r - t || x.z() + r > lid_ + t) return false;
    const double rw = R_ - r + t;
    if (x.x() * x.x() + x.y() * x.y() > rw * rw) return false;
    for (const blocker& b : blockers_) {
      const double min_dist = b.radius + r - t;
      if ((x - b.centre).squaredNorm() < min_dist * min_dist) return false;
    }
    return true;
  }

  // A vertex valid at x0 (radius r0) and not at x1 (r1), on the supports of t: the fraction of
  // [r0, r1] where it first stops being valid, each gap (floor, lid, wall, the neighbours but
  // the supports) taken linear in r. 0 when no gap crosses (the end is then unknown: at r0).
  [[nodiscard]] double first_crossing(const vec3<double>& x0, double r0, const vec3<double>& x1, double r1,
                                      const triplet& t) const {
    double first = 1.0;
    bool crossed = false;
    auto gap = [&](double g0, double g1) {
      if (g0 >= 0.0 && g1 < 0.0) {
        first = std::min(first, g0 / (g0 - g1));
        crossed = true;
      }
    };
    const bool on_floor = t.kind == support_triplet::floor_wall || t.kind == support_triplet::sphere_floor;
    const bool on_wall = t.kind == support_triplet::floor_wall || t.kind == support_triplet::sphere_wall;
    if (!on_floor) gap(x0.z() - r0, x1.z() - r1);
    if (!on_wall) gap(R_ - r0 - std::hypot(x0.x(), x0.y()), R_ - r1 - std::hypot(x1.x(), x1.y()));
    gap(lid_ - x0.z() - r0, lid_ - x1.z() - r1);
    const bool k_supports = t.kind != support_triplet::floor_wall, l_supports = t.kind == support_triplet::sphere_sphere;
    for (const blocker& b : blockers_) {
      if ((k_supports && b.index == t.k) || (l_supports && b.index == t.l)) continue;
      gap((x0 - b.centre).norm() - b.radius - r0, (x1 - b.centre).norm() - b.radius - r1);
    }
    return crossed ? first : 0.0;
  }

  // Raw point → (z prune, loose check) → Newton polish → exact check → sorted insert.
  // Returns whether x entered the list.
  bool try_vertex(vec3<double> x, const triplet& t, double r, vertex_list& list) {
    const bool full = list.count == cache_size;
    if (full && x.z() >= list.v[cache_size - 1].x.z() + loose * r) return false;
    if (!is_free(x, r, loose)) return false;
    if (!polish(x, t, r)) return false;
    if (full && x.z() >= list.v[cache_size - 1].x.z()) return false;
    if (!is_free(x, r, rel_tol_)) return false;
    int pos = std::min(list.count, cache_size - 1);
    while (pos > 0 && list.v[pos - 1].x.z() > x.z()) {
      list.v[pos] = list.v[pos - 1];
      --pos;
    }
    list.v[pos] = {x, t.k, t.l, t.kind};
    list.count = std::min(list.count + 1, cache_size);
    return true;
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
      case support_triplet::sphere_sphere: {
        trilateration f;
        if (!trilateration_axis(cj, centres_[t.k], f) || !trilateration_plane(centres_[t.l], f)) return 0;
        return three_spheres(f, rho_j, radii_[t.k] + r, radii_[t.l] + r, r, out);
      }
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
  // with (i, j) the coordinates of c3. The frame depends on the centres only.
  struct trilateration {
    vec3<double> c1, ex, ey, ez;
    double d, i, jn;
  };
  // The part of the frame that c1 and c2 fix (e_x, d); false for coincident centres.
  static bool trilateration_axis(const vec3<double>& c1, const vec3<double>& c2, trilateration& f) {
    const vec3<double> d12 = c2 - c1;
    f.d = d12.norm();
    if (!(f.d > 0.0)) return false;
    f.c1 = c1;
    f.ex = d12 / f.d;
    return true;
  }
  // The rest, from c3; false for collinear centres (a circle, not two points).
  static bool trilateration_plane(const vec3<double>& c3, trilateration& f) {
    const vec3<double> d13 = c3 - f.c1;
    f.i = f.ex.dot(d13);
    const vec3<double> perp = d13 - f.i * f.ex;
    f.jn = perp.norm();
    if (f.jn < 1e-9 * (f.d + d13.norm())) return false;
    f.ey = perp / f.jn;
    f.ez = f.ex.cross(f.ey);
    return true;
  }
  int three_spheres(const trilateration& f, double r1, double r2, double r3, double r,
                    std::array<vec3<double>, 4>& out) const {
    const double x = (r1 * r1 - r2 * r2 + f.d * f.d) / (2.0 * f.d);
    const double y = (r1 * r1 - r3 * r3 + f.i * f.i + f.jn * f.jn - 2.0 * f.i * x) / (2.0 * f.jn);
    const double z2 = r1 * r1 - x * x - y * y;
    if (z2 < -tol(r) * r1) return 0;
    const double z = std::sqrt(std::max(0.0, z2));
    const vec3<double> base = f.c1 + x * f.ex + y * f.ey;
    out[0] = base - z * f.ez;
    if (z == 0.0) return 1;
    out[1] = base + z * f.ez;
    return 2;
  }

  // S S W: the circle of the two spheres against the cylinder of radius rw (see design notes).
  // With M, U, V the horizontal parts of m, q u, q v, |x(θ)_xy|² − rw² is
  //   g(θ) = A + B cos θ + C sin θ + D cos 2θ + E sin 2θ,
  //   A = |M|² + (|U|² + |V|²)/2 − rw², B = 2 M·U, C = 2 M·V, D = (|U|² − |V|²)/2, E = U·V;
  // sampled from a table of 64 angles, each sign change refined by safeguarded Newton.
  struct wall_circle {
    vec3<double> m, u, v;
    double q, A, B, C, D, E;
    [[nodiscard]] double g(double c, double s) const noexcept { return A + B * c + C * s + D * (c * c - s * s) + 2.0 * E * c * s; }
    // g'(θ) = −B s + C c − 2D sin 2θ + 2E cos 2θ
    [[nodiscard]] double dg(double c, double s) const noexcept { return -B * s + C * c - 4.0 * D * s * c + 2.0 * E * (c * c - s * s); }
    [[nodiscard]] vec3<double> at(double th) const { return m + q * (std::cos(th) * u + std::sin(th) * v); }
  };
  // The circle of the two spheres and its g(θ); false when it cannot meet the cylinder.
  static bool wall_circle_of(const vec3<double>& c1, double r1, const vec3<double>& c2, double r2, double rw,
                             wall_circle& w) {
    const vec3<double> d12 = c2 - c1;
    const double d = d12.norm();
    if (!(d > 0.0)) return false;
    const vec3<double> n = d12 / d;
    const double a = (r1 * r1 - r2 * r2 + d * d) / (2.0 * d);
    const double q2 = r1 * r1 - a * a;
    if (q2 <= 0.0) return false;
    w.q = std::sqrt(q2);
    w.m = c1 + a * n;
    const double mr = std::hypot(w.m.x(), w.m.y());
    if (mr + w.q < rw || mr - w.q > rw) return false;  // circle entirely inside or outside the wall's reach
    w.u = math::any_orthogonal_unit(n);
    w.v = n.cross(w.u);
    const double Mx = w.m.x(), My = w.m.y(), Ux = w.q * w.u.x(), Uy = w.q * w.u.y(), Vx = w.q * w.v.x(), Vy = w.q * w.v.y();
    const double UU = Ux * Ux + Uy * Uy, VV = Vx * Vx + Vy * Vy;
    w.A = Mx * Mx + My * My + 0.5 * (UU + VV) - rw * rw;
    w.B = 2.0 * (Mx * Ux + My * Uy);
    w.C = 2.0 * (Mx * Vx + My * Vy);
    w.D = 0.5 * (UU - VV);
    w.E = Ux * Vx + Uy * Vy;
    return true;
  }
  static int two_spheres_wall(const vec3<double>& c1, double r1, const vec3<double>& c2, double r2, double rw,
                              std::array<vec3<double>, 4>& out) {
    wall_circle w;
    if (!wall_circle_of(c1, r1, c2, r2, rw, w)) return 0;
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
    double g0 = w.g(table[0][0], table[0][1]);
    for (int k = 1; k <= wall_samples && count < 4; ++k) {
      const double g1 = w.g(table[k][0], table[k][1]);
      if ((g0 < 0.0) != (g1 < 0.0)) {
        double lo = 2.0 * math::pi<double> * (k - 1) / wall_samples, hi = 2.0 * math::pi<double> * k / wall_samples;
        const bool rising = g0 < 0.0;
        double th = lo + (hi - lo) * g0 / (g0 - g1);  // secant start; Newton to 1e-12 rad, polish does the rest
        // (cos θ, sin θ) carried by rotations of at most one sample step (no sincos in the loop).
        double c = table[k - 1][0], s = table[k - 1][1];
        rotate(c, s, th - lo);
        for (int it = 0; it < 30; ++it) {
          const double gv = w.g(c, s);
          if ((gv < 0.0) == rising) lo = th; else hi = th;
          double next = th - gv / w.dg(c, s);
          if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
          const double step = next - th;
          rotate(c, s, step);
          th = next;
          if (std::abs(step) < 1e-12) break;
        }
        out[count++] = w.m + w.q * (c * w.u + s * w.v);
      }
      g0 = g1;
    }
    return count;
  }
  // (c, s) = (cos θ, sin θ) turned by δ, |δ| ≤ 2π/64: the Taylor series to δ⁷ are exact to ~1e-13·δ.
  static void rotate(double& c, double& s, double d) noexcept {
    const double d2 = d * d;
    const double cd = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0));
    const double sd = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0)));
    const double c2 = c * cd - s * sd;
    s = s * cd + c * sd;
    c = c2;
  }
  // The root nearest a known point ref of the circle (a candidate re-solved at a nearby radius):
  // Newton from ref's angle, no scan; false if it does not converge within a few steps.
  static bool two_spheres_wall_near(const vec3<double>& c1, double r1, const vec3<double>& c2, double r2, double rw,
                                    const vec3<double>& ref, vec3<double>& out) {
    wall_circle w;
    if (!wall_circle_of(c1, r1, c2, r2, rw, w)) return false;
    const vec3<double> e = ref - w.m;
    double th = std::atan2(e.dot(w.v), e.dot(w.u));
    for (int it = 0; it < 8; ++it) {
      const double c = std::cos(th), s = std::sin(th);
      const double step = w.g(c, s) / w.dg(c, s);
      if (!std::isfinite(step) || std::abs(step) > 0.5) return false;
      th -= step;
      if (std::abs(step) < 1e-12) {
        out = w.at(th);
        return true;
      }
    }
    return false;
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
  std::vector<double> suffix_min_, suffix_max_;
  int class_count_ = 1;
  double class_width_ = 0.0;
  int bound_count_ = 1;                      // class bounds: class k spans [class_radius_[k], class_radius_[k + 1]]
  std::array<double, radius_classes + 1> class_radius_{};
  std::array<min_heap, radius_classes> heaps_;
  std::vector<std::uint32_t> slot_of_;      // sphere → its class_cache in pool_; no_slot before placement and once retired
  std::vector<class_cache> pool_;
  std::vector<std::uint32_t> free_slots_;
  std::vector<std::uint32_t> live_;         // enable_exact_search: the spheres not retired
  std::vector<std::uint32_t> aside_;
  std::vector<offer> offers_;
  std::vector<std::uint32_t> neighbours_;
  std::vector<blocker> blockers_;           // the neighbours as is_free reads them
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
