// SPDX-License-Identifier: MIT
// Convex polyhedron: incremental 3-D convex hull (Barber, Dobkin & Huhdanpaa 1996, Quickhull
// ordering) with a tolerance relative to the cloud size; exact volume, centroid and inertia by
// the divergence theorem over tetrahedra from an interior point, ∫_T x xᵀ dV = det/120 (Σ vᵢvᵢᵀ + s sᵀ)
// (Tonon 2004, J. Math. Stat. 1; Eberly "Polyhedral mass properties"); body frame moved to the
// centroid and rotated onto principal axes. Models Shape; not isotropic.
//
// Design notes
// - Robustness: a point within `tolerance` = 0.01 √ε · (cloud diagonal) + 64 ε · max|coordinate|
//   of the current hull is dropped (duplicates, points on faces or edges); triangles whose
//   vertices lie within the tolerance of one plane are merged into one polygonal face, and
//   vertices in the middle of a straight edge are removed, so the hull of a cubic lattice is a
//   cube with 8 vertices, 6 square faces and 12 edges. Fewer than 4 points, collinear or flat (thickness ≤ tolerance)
//   clouds throw moreau::error naming the count or the thickness.
// - Frame: vertices are stored relative to the centroid on principal axes. `centroid_offset()`
//   and `principal_rotation()` say where that frame sits in the input frame:
//   x_input = centroid_offset() + principal_rotation() · x_body. When the input inertia is
//   already diagonal (boxes, regular solids) the rotation is exactly the identity, and a
//   centroid within rounding of the input origin is taken as the origin exactly, so symmetric
//   solids keep their exact coordinates (a cube resting on a plane touches it at gap 0).
// - Cost: Quickhull with conflict lists, about O(n log n) for random clouds (maps keyed by
//   directed edges add a log factor).
// - Support map: O(V) scan for support(); support_index_from() hill-climbs the vertex graph
//   (exact on a convex polytope), which the narrow phase warm-starts face after face.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>

#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>
#include <moreau/shapes/concepts.hpp>

namespace moreau::shapes {

/// One planar face of a convex polyhedron, body frame.
template <std::floating_point T> struct polyhedron_face {
  std::vector<int> vertices;  ///< vertex indices, counter-clockwise seen from outside [-]
  vec3<T> normal;             ///< outward unit normal [-]
  T offset;                   ///< plane offset: normal·x = offset on the face [m]
};

/// One edge with its two adjacent faces (the Gauss-map arc used by the SAT edge query).
struct polyhedron_edge {
  int first;         ///< vertex index [-]
  int second;        ///< vertex index, first < second [-]
  int face_left;     ///< face in which the loop runs first → second [-]
  int face_right;    ///< face in which the loop runs second → first [-]
};

template <std::floating_point T> class convex_polyhedron {
 public:
  using scalar_type = T;

  /// Convex hull of a point cloud (≥ 4 points, not coplanar), in the cloud's coordinates.
  explicit convex_polyhedron(const std::vector<vec3<T>>& points) {
    constexpr const char* where = "moreau::shapes::convex_polyhedron";
    require(points.size() >= 4, where, "a convex hull needs at least 4 points (point count)", points.size());
    for (const auto& p : points) require(math::all_finite(p), where, "points must be finite", p);
    // Work about the bounding-box centre: p − c0 is exact for a cloud far from the origin
    // (Sterbenz), so a small grain at a large offset keeps its full relative precision.
    vec3<T> lo = points[0], hi = points[0];
    for (const auto& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const vec3<T> c0 = (lo + hi) / T(2);
    std::vector<vec3<T>> local(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) local[i] = points[i] - c0;
    auto [verts, faces] = hull(local, where);
    finish(std::move(verts), std::move(faces), where);
    centroid_offset_ += c0;
  }

  /// From vertices and faces (index loops, counter-clockwise seen from outside), validated:
  /// closed 2-manifold, outward, planar faces, convex (within the relative tolerance).
  convex_polyhedron(const std::vector<vec3<T>>& vertices, const std::vector<std::vector<int>>& faces) {
    constexpr const char* where = "moreau::shapes::convex_polyhedron(vertices, faces)";
    validate(vertices, faces, where);
    finish(vertices, faces, where);
  }

  // --- Shape ---------------------------------------------------------------------------------
  /// Largest vertex distance from the centroid [m].
  [[nodiscard]] T bounding_radius() const noexcept { return bounding_radius_; }
  /// Volume [m³].
  [[nodiscard]] T volume() const noexcept { return volume_; }
  /// Inertia about the centroid per unit mass, body (principal) frame: diagonal [m²].
  [[nodiscard]] mat3<T> unit_inertia() const noexcept { return principal_moments_.asDiagonal(); }
  /// Farthest vertex along `direction` (body frame) [m]; ties go to the lowest index.
  [[nodiscard]] vec3<T> support(const vec3<T>& direction) const noexcept {
    return vertices_[support_index(direction)];
  }
  /// Index of the support vertex along `direction` (body frame), O(V).
  [[nodiscard]] std::size_t support_index(const vec3<T>& direction) const noexcept {
    std::size_t best = 0;
    T best_h = -std::numeric_limits<T>::infinity();
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      const T h = vertices_[i].dot(direction);
      if (h > best_h) best_h = h, best = i;
    }
    return best;
  }

  /// Support vertex index by hill-climbing the vertex graph from `start`: on a convex
  /// polytope a vertex no neighbour of which is higher is a global maximum, so the result's
  /// height equals support_index's; O(degree · steps), a few neighbours when warm-started.
  [[nodiscard]] std::size_t support_index_from(const vec3<T>& direction, std::size_t start) const noexcept {
    std::size_t at = start;
    T h = vertices_[at].dot(direction);
    for (bool moved = true; moved;) {
      moved = false;
      for (int k = neighbour_offsets_[at]; k < neighbour_offsets_[at + 1]; ++k) {
        const T hk = vertices_[neighbours_[k]].dot(direction);
        if (hk > h) h = hk, at = std::size_t(neighbours_[k]), moved = true;
      }
    }
    return at;
  }
  /// Vertex graph in compressed rows: the neighbours of vertex i are
  /// neighbours()[neighbour_offsets()[i] .. neighbour_offsets()[i + 1]).
  [[nodiscard]] const std::vector<int>& neighbour_offsets() const noexcept { return neighbour_offsets_; }
  [[nodiscard]] const std::vector<int>& neighbours() const noexcept { return neighbours_; }

  // --- Geometry ------------------------------------------------------------------------------
  /// Vertices relative to the centroid on principal axes [m].
  [[nodiscard]] const std::vector<vec3<T>>& vertices() const noexcept { return vertices_; }
  [[nodiscard]] const std::vector<polyhedron_face<T>>& faces() const noexcept { return faces_; }
  [[nodiscard]] const std::vector<polyhedron_edge>& edges() const noexcept { return edges_; }
  [[nodiscard]] std::size_t vertex_count() const noexcept { return vertices_.size(); }
  [[nodiscard]] std::size_t face_count() const noexcept { return faces_.size(); }
  [[nodiscard]] std::size_t edge_count() const noexcept { return edges_.size(); }
  /// Principal moments per unit mass, the diagonal of unit_inertia() [m²].
  [[nodiscard]] const vec3<T>& principal_moments() const noexcept { return principal_moments_; }
  /// Rotation from the body (principal) frame to the input frame, det = +1 [-].
  [[nodiscard]] const mat3<T>& principal_rotation() const noexcept { return principal_rotation_; }
  /// Centroid in the input frame [m].
  [[nodiscard]] const vec3<T>& centroid_offset() const noexcept { return centroid_offset_; }
  /// Geometric tolerance used for hull, merging and validation [m].
  [[nodiscard]] T tolerance() const noexcept { return tolerance_; }
  /// Diameter of the sphere of equal volume, (6V/π)^(1/3) [m].
  [[nodiscard]] T equivalent_diameter() const noexcept { return std::cbrt(T(6) * volume_ / math::pi<T>); }
  /// max over faces of normal·x − offset: ≤ 0 inside, 0 on the surface, > 0 outside (body frame) [m].
  [[nodiscard]] T plane_distance(const vec3<T>& x) const noexcept {
    T d = -std::numeric_limits<T>::infinity();
    for (const auto& f : faces_) d = std::max(d, f.normal.dot(x) - f.offset);
    return d;
  }

  /// The same solid scaled by `factor` > 0 about its centroid.
  [[nodiscard]] convex_polyhedron scaled(T factor) const {
    require_positive(factor, "moreau::shapes::convex_polyhedron::scaled", "factor");
    convex_polyhedron s = *this;
    for (auto& v : s.vertices_) v *= factor;
    for (auto& f : s.faces_) f.offset *= factor;
    s.volume_ *= factor * factor * factor;
    s.principal_moments_ *= factor * factor;
    s.bounding_radius_ *= factor;
    s.tolerance_ *= factor;
    s.centroid_offset_ *= factor;
    return s;
  }
  /// The same shape scaled to volume `target_volume` > 0 [m³].
  [[nodiscard]] convex_polyhedron scaled_to_volume(T target_volume) const {
    require_positive(target_volume, "moreau::shapes::convex_polyhedron::scaled_to_volume", "target_volume");
    return scaled(std::cbrt(target_volume / volume_));
  }

 private:
  struct tri {
    std::array<int, 3> v;
    vec3<T> n;
    T d;
    bool alive;
  };

  static T tolerance_for(const std::vector<vec3<T>>& pts) {
    vec3<T> lo = pts[0], hi = pts[0];
    for (const auto& p : pts) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const T diag = (hi - lo).norm();
    const T magnitude = std::max(lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff());
    return T(0.01) * std::sqrt(std::numeric_limits<T>::epsilon()) * diag +
           T(64) * std::numeric_limits<T>::epsilon() * magnitude;
  }

  static tri make_tri(const std::vector<vec3<T>>& p, int a, int b, int c) {
    vec3<T> n = (p[b] - p[a]).cross(p[c] - p[a]);
    n.normalize();
    return tri{{a, b, c}, n, n.dot((p[a] + p[b] + p[c]) / T(3)), true};
  }

  // Quickhull. Seed: the extreme pair along the widest axis, the point farthest from their
  // line, the point farthest from that plane. Then the farthest outside point of a face is
  // inserted: the faces it sees (n·p − d > tol) are removed and the horizon (edges of seen
  // faces whose twin is unseen) is coned to it. Finally near-coplanar triangles are merged.
  std::pair<std::vector<vec3<T>>, std::vector<std::vector<int>>> hull(const std::vector<vec3<T>>& p,
                                                                      const char* where) {
    tolerance_ = tolerance_for(p);
    const T tol = tolerance_;
    require(tol > T(0), where, "all points coincide (cloud diagonal)", tol);
    const int n = int(p.size());
    // widest axis extremes
    vec3<T> lo = p[0], hi = p[0];
    for (const auto& q : p) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    int axis = 0;
    (hi - lo).maxCoeff(&axis);
    int i0 = 0, i1 = 0;
    for (int i = 0; i < n; ++i) {
      if (p[i][axis] < p[i0][axis]) i0 = i;
      if (p[i][axis] > p[i1][axis]) i1 = i;
    }
    const vec3<T> e01 = (p[i1] - p[i0]).normalized();
    int i2 = -1;
    T best = T(0);
    for (int i = 0; i < n; ++i) {
      const vec3<T> r = p[i] - p[i0];
      const T dl = (r - r.dot(e01) * e01).norm();
      if (dl > best) best = dl, i2 = i;
    }
    require(best > tol, where, "the points are collinear (largest distance from a line, m)", best);
    const vec3<T> nrm = (p[i1] - p[i0]).cross(p[i2] - p[i0]).normalized();
    int i3 = -1;
    best = T(0);
    for (int i = 0; i < n; ++i) {
      const T dp = std::abs((p[i] - p[i0]).dot(nrm));
      if (dp > best) best = dp, i3 = i;
    }
    require(best > tol, where, "the points are coplanar: a flat set has no volume (thickness, m)", best);

    std::vector<tri> tris;
    if ((p[i3] - p[i0]).dot(nrm) < T(0)) {
      tris = {make_tri(p, i0, i1, i2), make_tri(p, i0, i3, i1), make_tri(p, i1, i3, i2), make_tri(p, i2, i3, i0)};
    } else {
      tris = {make_tri(p, i0, i2, i1), make_tri(p, i0, i1, i3), make_tri(p, i1, i2, i3), make_tri(p, i2, i0, i3)};
    }
    // Conflict lists (Quickhull): each outside point is filed under one face it sees. The eye
    // is the farthest point of a face's list; its visible region is grown over the face graph
    // from that face (connected by construction), and the points of the removed faces are
    // refiled under the new ones or dropped as inside.
    std::map<std::pair<int, int>, int> edge_face;  // directed edge → alive triangle holding it
    std::vector<std::vector<int>> outside(tris.size());
    const auto add_tri = [&](int a, int b, int c) {
      tris.push_back(make_tri(p, a, b, c));
      outside.emplace_back();
      const int t = int(tris.size()) - 1;
      edge_face[{a, b}] = t, edge_face[{b, c}] = t, edge_face[{c, a}] = t;
    };
    for (int t = 0; t < 4; ++t)
      for (int k = 0; k < 3; ++k) edge_face[{tris[t].v[k], tris[t].v[(k + 1) % 3]}] = t;
    for (int i = 0; i < n; ++i) {
      if (i == i0 || i == i1 || i == i2 || i == i3) continue;
      for (int t = 0; t < 4; ++t)
        if (tris[t].n.dot(p[i]) - tris[t].d > tol) {
          outside[t].push_back(i);
          break;
        }
    }
    std::vector<int> visible, grow, orphans, touched, pending{0, 1, 2, 3};
    std::vector<std::pair<int, int>> horizon;
    std::vector<char> mark(tris.size(), 0);  // 1 visible from the eye, 2 tested and not visible
    while (!pending.empty()) {
      const int seed_face = pending.back();
      pending.pop_back();
      if (!tris[seed_face].alive || outside[seed_face].empty()) continue;
      int eye = outside[seed_face][0];
      for (const int i : outside[seed_face])
        if (tris[seed_face].n.dot(p[i]) > tris[seed_face].n.dot(p[eye])) eye = i;
      visible.clear();
      horizon.clear();
      touched.assign(1, seed_face);
      grow.assign(1, seed_face);
      mark[seed_face] = 1;
      while (!grow.empty()) {
        const int t = grow.back();
        grow.pop_back();
        visible.push_back(t);
        for (int k = 0; k < 3; ++k) {
          const int a = tris[t].v[k], b = tris[t].v[(k + 1) % 3];
          const int u = edge_face.at({b, a});
          if (mark[u] == 0) {
            touched.push_back(u);
            mark[u] = tris[u].n.dot(p[eye]) - tris[u].d > tol ? 1 : 2;
            if (mark[u] == 1) grow.push_back(u);
          }
          if (mark[u] == 2) horizon.emplace_back(a, b);
        }
      }
      for (const int t : touched) mark[t] = 0;
      orphans.clear();
      for (const int t : visible) {
        tris[t].alive = false;
        for (int k = 0; k < 3; ++k) edge_face.erase({tris[t].v[k], tris[t].v[(k + 1) % 3]});
        for (const int i : outside[t])
          if (i != eye) orphans.push_back(i);
        std::vector<int>().swap(outside[t]);
      }
      const int first_new = int(tris.size());
      for (const auto& [a, b] : horizon) add_tri(a, b, eye);
      mark.resize(tris.size(), 0);
      for (const int i : orphans)
        for (int t = first_new; t < int(tris.size()); ++t)
          if (tris[t].n.dot(p[i]) - tris[t].d > tol) {
            outside[t].push_back(i);
            break;
          }
      for (int t = first_new; t < int(tris.size()); ++t)
        if (!outside[t].empty()) pending.push_back(t);
    }

    // Merge: flood from each seed triangle over neighbours lying within tol of the seed's plane.
    std::vector<int> alive;
    for (int t = 0; t < int(tris.size()); ++t)
      if (tris[t].alive) alive.push_back(t);
    std::map<std::pair<int, int>, int> edge_owner;  // directed edge → position in `alive`
    for (int k = 0; k < int(alive.size()); ++k)
      for (int j = 0; j < 3; ++j) edge_owner[{tris[alive[k]].v[j], tris[alive[k]].v[(j + 1) % 3]}] = k;
    std::vector<int> group(alive.size(), -1);
    std::vector<std::vector<int>> loops;
    for (int s = 0; s < int(alive.size()); ++s) {
      if (group[s] >= 0) continue;
      const int g = int(loops.size());
      const tri& seed = tris[alive[s]];
      std::vector<int> stack{s}, members;
      group[s] = g;
      while (!stack.empty()) {
        const int k = stack.back();
        stack.pop_back();
        members.push_back(k);
        const tri& t = tris[alive[k]];
        for (int j = 0; j < 3; ++j) {
          const auto it = edge_owner.find({t.v[(j + 1) % 3], t.v[j]});
          if (it == edge_owner.end() || group[it->second] >= 0) continue;
          const tri& u = tris[alive[it->second]];
          bool flat = seed.n.dot(u.n) > T(0);
          for (int m = 0; m < 3 && flat; ++m) flat = std::abs(seed.n.dot(p[u.v[m]]) - seed.d) <= tol;
          if (flat) group[it->second] = g, stack.push_back(it->second);
        }
      }
      // boundary loop: directed edges of the group whose twin lies in another group
      std::map<int, int> next;
      std::size_t boundary_count = 0;
      for (const int k : members) {
        const tri& t = tris[alive[k]];
        for (int j = 0; j < 3; ++j) {
          const int a = t.v[j], b = t.v[(j + 1) % 3];
          const auto it = edge_owner.find({b, a});
          if (it == edge_owner.end() || group[it->second] != g) next[a] = b, ++boundary_count;
        }
      }
      std::vector<int> loop;
      const int start = next.begin()->first;
      int v = start;
      do {
        loop.push_back(v);
        v = next[v];
      } while (v != start && loop.size() <= next.size());
      if (v == start && loop.size() == boundary_count) {
        loops.push_back(std::move(loop));
        continue;
      }
      // The group's boundary is not one simple loop (possible only when the tolerance is a
      // sizeable part of the cloud): keep its triangles as separate faces.
      for (std::size_t m = 0; m < members.size(); ++m) {
        if (m > 0) group[members[m]] = int(loops.size());
        const tri& t = tris[alive[members[m]]];
        loops.push_back({t.v[0], t.v[1], t.v[2]});
      }
    }
    // A vertex lying within tol of the chord of its neighbours in every face that holds it
    // sits on a straight edge (points inserted on a cube edge before its corners): drop it.
    std::vector<int> face_uses(p.size(), 0), straight_uses(p.size(), 0);
    for (const auto& loop : loops)
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const vec3<T>& a = p[loop[(i + loop.size() - 1) % loop.size()]];
        const vec3<T>& b = p[loop[(i + 1) % loop.size()]];
        const vec3<T>& x = p[loop[i]];
        const vec3<T> chord = b - a;
        const T t = std::clamp((x - a).dot(chord) / chord.squaredNorm(), T(0), T(1));
        ++face_uses[loop[i]];
        if ((a + t * chord - x).norm() <= tol) ++straight_uses[loop[i]];
      }
    // Only a vertex of exactly two faces (the two sides of that edge) goes, and only if every
    // face keeps ≥ 3 vertices, so the surface stays closed and consistently oriented.
    const auto drop = [&](int v) { return face_uses[v] == 2 && straight_uses[v] == 2; };
    bool all_keep_three = true;
    for (const auto& loop : loops)
      all_keep_three = all_keep_three && std::count_if(loop.begin(), loop.end(), [&](int v) { return !drop(v); }) >= 3;
    if (all_keep_three)
      for (auto& loop : loops) loop.erase(std::remove_if(loop.begin(), loop.end(), drop), loop.end());
    // compact the vertex set to those used by a face
    std::vector<int> remap(p.size(), -1);
    std::vector<vec3<T>> verts;
    for (auto& loop : loops)
      for (int& v : loop) {
        if (remap[v] < 0) remap[v] = int(verts.size()), verts.push_back(p[v]);
        v = remap[v];
      }
    return {std::move(verts), std::move(loops)};
  }

  static vec3<T> newell_normal(const std::vector<vec3<T>>& v, const std::vector<int>& loop) {
    vec3<T> n = vec3<T>::Zero();
    for (std::size_t i = 0; i < loop.size(); ++i) n += v[loop[i]].cross(v[loop[(i + 1) % loop.size()]]);
    return n;
  }

  void validate(const std::vector<vec3<T>>& v, const std::vector<std::vector<int>>& faces, const char* where) {
    require(v.size() >= 4, where, "a polyhedron needs at least 4 vertices (vertex count)", v.size());
    require(faces.size() >= 4, where, "a polyhedron needs at least 4 faces (face count)", faces.size());
    for (const auto& p : v) require(math::all_finite(p), where, "vertices must be finite", p);
    tolerance_ = tolerance_for(v);
    std::map<std::pair<int, int>, int> directed;
    std::vector<int> used(v.size(), 0);
    for (const auto& f : faces) {
      require(f.size() >= 3, where, "every face needs at least 3 vertices (face size)", f.size());
      for (std::size_t i = 0; i < f.size(); ++i) {
        require(f[i] >= 0 && std::size_t(f[i]) < v.size(), where, "face vertex index out of range", f[i]);
        used[f[i]] = 1;
        const std::pair<int, int> e{f[i], f[(i + 1) % f.size()]};
        require(e.first != e.second, where, "a face repeats a vertex", e.first);
        require(++directed[e] == 1, where,
                "a directed edge appears twice: faces are not consistently oriented (edge start vertex)", e.first);
      }
    }
    for (const auto& [e, c] : directed)
      require(directed.count({e.second, e.first}) == 1, where,
              "the surface is not closed: an edge has no opposite face (edge start vertex)", e.first);
    for (std::size_t i = 0; i < v.size(); ++i) require(used[i] == 1, where, "a vertex is used by no face", i);
    const long euler = long(v.size()) - long(directed.size() / 2) + long(faces.size());
    require(euler == 2, where, "V − E + F must be 2 for a convex polyhedron", euler);
    const vec3<T> o = std::accumulate(v.begin(), v.end(), vec3<T>(vec3<T>::Zero())) / T(v.size());
    T signed_volume = T(0);
    for (const auto& f : faces)
      for (std::size_t i = 1; i + 1 < f.size(); ++i)
        signed_volume += (v[f[0]] - o).dot((v[f[i]] - o).cross(v[f[i + 1]] - o)) / T(6);
    require(signed_volume > T(0), where,
            "faces must run counter-clockwise seen from outside (outward normals); signed volume", signed_volume);
    T worst = T(0);
    for (const auto& f : faces) {
      const vec3<T> nf = newell_normal(v, f).normalized();
      T d = T(0);
      for (const int i : f) d += nf.dot(v[i]);
      d /= T(f.size());
      for (const int i : f) require(std::abs(nf.dot(v[i]) - d) <= tolerance_, where, "a face is not planar (m)",
                                    std::abs(nf.dot(v[i]) - d));
      for (const auto& q : v) worst = std::max(worst, nf.dot(q) - d);
    }
    require(worst <= tolerance_, where, "the polyhedron is not convex: a vertex lies outside a face plane (m)", worst);
  }

  // Mass properties about o (vertex mean) by tetrahedra (o, v0, vi, vi+1) fanned over each face:
  //   det = a·(b×c), V = Σ det/6, ∫x = Σ det/24 (a+b+c), ∫x xᵀ = Σ det/120 (aaᵀ+bbᵀ+ccᵀ+ssᵀ), s = a+b+c;
  // then C_c = ∫xxᵀ − V g gᵀ about the centroid g and J = (tr C_c · 1 − C_c)/V per unit mass.
  void finish(std::vector<vec3<T>> v, const std::vector<std::vector<int>>& loops, const char* where) {
    const vec3<T> o = std::accumulate(v.begin(), v.end(), vec3<T>(vec3<T>::Zero())) / T(v.size());
    T vol = T(0);
    vec3<T> first = vec3<T>::Zero();
    mat3<T> second = mat3<T>::Zero();
    for (const auto& f : loops)
      for (std::size_t i = 1; i + 1 < f.size(); ++i) {
        const vec3<T> a = v[f[0]] - o, b = v[f[i]] - o, c = v[f[i + 1]] - o, s = a + b + c;
        const T det = a.dot(b.cross(c));
        vol += det / T(6);
        first += det / T(24) * s;
        second += det / T(120) * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
      }
    require(vol > T(0) && std::isfinite(vol), where, "the solid has no volume (m³)", vol);
    const vec3<T> g = first / vol;
    const mat3<T> cc = second - vol * g * g.transpose();
    const mat3<T> j = (cc.trace() * mat3<T>::Identity() - cc) / vol;
    vec3<T> centroid = o + g;
    const T scale = std::sqrt(std::max(j.trace(), T(0)));
    if (centroid.norm() <= T(64) * std::numeric_limits<T>::epsilon() * scale) centroid.setZero();
    const T off = std::max({std::abs(j(0, 1)), std::abs(j(0, 2)), std::abs(j(1, 2))});
    mat3<T> r = mat3<T>::Identity();
    vec3<T> moments = j.diagonal();
    if (off > T(64) * std::numeric_limits<T>::epsilon() * j.trace()) {
      Eigen::SelfAdjointEigenSolver<mat3<T>> eig(j);
      moments = eig.eigenvalues();
      r = eig.eigenvectors();
      if (r.determinant() < T(0)) r.col(2) = -r.col(2);
    }
    centroid_offset_ = centroid;
    principal_rotation_ = r;
    principal_moments_ = moments;
    volume_ = vol;
    for (auto& x : v) x = r.transpose() * (x - centroid);
    vertices_ = std::move(v);
    bounding_radius_ = T(0);
    for (const auto& x : vertices_) bounding_radius_ = std::max(bounding_radius_, x.norm());
    faces_.clear();
    for (const auto& f : loops) {
      const vec3<T> nf = newell_normal(vertices_, f).normalized();
      T d = T(0);
      for (const int i : f) d += nf.dot(vertices_[i]);
      faces_.push_back({f, nf, d / T(f.size())});
    }
    std::map<std::pair<int, int>, int> owner;
    for (int fi = 0; fi < int(faces_.size()); ++fi) {
      const auto& f = faces_[fi].vertices;
      for (std::size_t i = 0; i < f.size(); ++i) owner[{f[i], f[(i + 1) % f.size()]}] = fi;
    }
    edges_.clear();
    for (const auto& [e, fi] : owner) {
      const auto twin = owner.find({e.second, e.first});
      require(twin != owner.end(), where, "the hull is not closed (numerically degenerate cloud; edge start vertex)",
              e.first);
      if (e.first < e.second) edges_.push_back({e.first, e.second, fi, twin->second});
    }
    neighbour_offsets_.assign(vertices_.size() + 1, 0);
    for (const auto& e : edges_) ++neighbour_offsets_[e.first + 1], ++neighbour_offsets_[e.second + 1];
    for (std::size_t i = 0; i < vertices_.size(); ++i) neighbour_offsets_[i + 1] += neighbour_offsets_[i];
    neighbours_.assign(2 * edges_.size(), 0);
    std::vector<int> fill(neighbour_offsets_.begin(), neighbour_offsets_.end() - 1);
    for (const auto& e : edges_) neighbours_[fill[e.first]++] = e.second, neighbours_[fill[e.second]++] = e.first;
    require(long(vertices_.size()) - long(edges_.size()) + long(faces_.size()) == 2, where,
            "the hull is not a closed convex surface (numerically degenerate cloud; V − E + F)",
            long(vertices_.size()) - long(edges_.size()) + long(faces_.size()));
  }

  std::vector<vec3<T>> vertices_;
  std::vector<polyhedron_face<T>> faces_;
  std::vector<polyhedron_edge> edges_;
  std::vector<int> neighbour_offsets_, neighbours_;
  vec3<T> principal_moments_ = vec3<T>::Zero();
  mat3<T> principal_rotation_ = mat3<T>::Identity();
  vec3<T> centroid_offset_ = vec3<T>::Zero();
  T volume_ = T(0);
  T bounding_radius_ = T(0);
  T tolerance_ = T(0);
};

// --- Generators --------------------------------------------------------------------------------

/// Axis-aligned box with full side lengths a, b, c > 0 [m]; I = m (b² + c²)/12 etc.
template <std::floating_point T> [[nodiscard]] convex_polyhedron<T> box(T a, T b, T c) {
  constexpr const char* where = "moreau::shapes::box";
  require_positive(a, where, "side a");
  require_positive(b, where, "side b");
  require_positive(c, where, "side c");
  std::vector<vec3<T>> v;
  for (int k = 0; k < 8; ++k)
    v.emplace_back((k & 1 ? a : -a) / 2, (k & 2 ? b : -b) / 2, (k & 4 ? c : -c) / 2);
  return convex_polyhedron<T>(v, {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}});
}

/// Cube of edge length `edge` > 0 [m], faces normal to the body axes.
template <std::floating_point T> [[nodiscard]] convex_polyhedron<T> cube(T edge) { return box(edge, edge, edge); }

/// Regular tetrahedron of edge length `edge` > 0 [m]; V = a³/(6√2), I = m a²/20.
template <std::floating_point T> [[nodiscard]] convex_polyhedron<T> regular_tetrahedron(T edge) {
  require_positive(edge, "moreau::shapes::regular_tetrahedron", "edge");
  const T s = edge / (T(2) * std::sqrt(T(2)));
  return convex_polyhedron<T>({{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}},
                              {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}});
}

/// Regular octahedron of edge length `edge` > 0 [m], vertices on the body axes; V = √2 a³/3, I = m a²/10.
template <std::floating_point T> [[nodiscard]] convex_polyhedron<T> octahedron(T edge) {
  require_positive(edge, "moreau::shapes::octahedron", "edge");
  const T s = edge / std::sqrt(T(2));
  return convex_polyhedron<T>({{s, 0, 0}, {-s, 0, 0}, {0, s, 0}, {0, -s, 0}, {0, 0, s}, {0, 0, -s}},
                              {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

/// Edge lengths giving volume V > 0 [m³]: a = (6√2 V)^(1/3), a = V^(1/3), a = (3V/√2)^(1/3).
template <std::floating_point T> [[nodiscard]] T tetrahedron_edge_for_volume(T v) {
  return std::cbrt(T(6) * std::sqrt(T(2)) * v);
}
template <std::floating_point T> [[nodiscard]] T cube_edge_for_volume(T v) { return std::cbrt(v); }
template <std::floating_point T> [[nodiscard]] T octahedron_edge_for_volume(T v) {
  return std::cbrt(T(3) * v / std::sqrt(T(2)));
}

/// Parameters of a random garnet-like grain: the hull of `vertex_count` points drawn uniformly
/// in direction on an ellipsoid of semi-axes (1, aspect_middle, aspect_short), scaled so that
/// its volume-equivalent diameter is `equivalent_diameter`.
template <std::floating_point T> struct grain_parameters {
  int vertex_count = 20;         ///< points drawn, ≥ 4; more points → rounder grain [-]
  T aspect_middle = T(0.8);      ///< middle / long semi-axis, in (0, 1] [-]
  T aspect_short = T(0.6);       ///< short / long semi-axis, in (0, 1] [-]
  T equivalent_diameter = T(1);  ///< (6V/π)^(1/3) of the result, > 0 [m]
};

/// A reproducible random grain: the same parameters and seed give the same polyhedron on every platform.
template <std::floating_point T>
[[nodiscard]] convex_polyhedron<T> random_grain(const grain_parameters<T>& params, std::uint64_t seed) {
  constexpr const char* where = "moreau::shapes::random_grain";
  require(params.vertex_count >= 4, where, "vertex_count must be at least 4", params.vertex_count);
  require_in_range(params.aspect_middle, std::numeric_limits<T>::min(), T(1), where, "aspect_middle");
  require_in_range(params.aspect_short, std::numeric_limits<T>::min(), T(1), where, "aspect_short");
  require_positive(params.equivalent_diameter, where, "equivalent_diameter");
  split_mix64 rng(seed);
  std::vector<vec3<T>> pts;
  for (int k = 0; k < params.vertex_count; ++k) {
    // uniform direction: z uniform in [-1, 1], azimuth uniform (Archimedes)
    const T z = T(2 * rng.uniform() - 1), phi = T(2 * math::pi<double> * rng.uniform());
    const T rho = std::sqrt(std::max(T(0), T(1) - z * z));
    pts.emplace_back(rho * std::cos(phi), params.aspect_middle * rho * std::sin(phi), params.aspect_short * z);
  }
  const T d = params.equivalent_diameter;
  return convex_polyhedron<T>(pts).scaled_to_volume(math::pi<T> * d * d * d / T(6));
}

}  // namespace moreau::shapes

namespace moreau {
static_assert(Shape<shapes::convex_polyhedron<double>>);
static_assert(Shape<shapes::convex_polyhedron<float>>);
static_assert(!is_isotropic_v<shapes::convex_polyhedron<double>>);
}  // namespace moreau
