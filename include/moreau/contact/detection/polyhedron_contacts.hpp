// SPDX-License-Identifier: MIT
// Narrow phase of convex polyhedra against polyhedra, planes, spheres and the inner wall of a
// tube, returning a contact manifold. Polyhedron pairs: separating-axis test over face normals
// and Minkowski-face edge pairs (Gregorius, "The Separating Axis Test between Convex Polyhedra",
// GDC 2013), then reference/incident face clipping (Sutherland & Hodgman 1974).
//
// Convention (as sphere_contacts.hpp): one unit normal n per manifold, from body b to body a
// (from the wall into the free side); per point a gap g (< 0 when overlapping) and the position
// halfway across the gap, so a's surface point is position + g/2 n and b's is position − g/2 n.
//
// Design notes — why SAT + clipping and not GJK/EPA or the common plane of LMGC90:
// - GJK/EPA return one closest-point pair per call; a face resting on a face then gets one
//   point that wanders over the contact area from step to step (the resting box rocks), unless
//   points are cached and merged across steps, which needs persistent contact ids the world does
//   not keep. The common-plane method (Cundall 1988; LMGC90 POLYR–POLYR) gives a plane between
//   the bodies and the vertices near it, but the plane is found by iteration and its points
//   shift with it. SAT + clipping is exact for the overlap depth (the minimum translation of two
//   convex polyhedra is along a face normal or an edge–edge cross product) and builds the face
//   manifold afresh from the features each step, so identical poses give identical points: a
//   box resting flat gets the 4 corners of the contact polygon, every step.
// - The cost is O(F_a V_b + F_b V_a + E'_a E'_b) per pair, E' the edges within reach of the
//   other body (exact pruning, see the edge query); the Gauss-map test makes each edge pair
//   O(1) (bench_polyhedra). Faces are preferred over edges (bias 1e-4 of r_a + r_b), and face a
//   over face b (bias 1e-8), so the choice does not flicker between near-equal axes.
// - For separated pairs within the alert distance the SAT value is a lower bound of the true
//   distance (vertex–edge directions are not tested); exact whenever the bodies overlap or
//   touch. Face manifolds always put both surface points on the surfaces; a separated pair
//   reported by a single point (edge–edge, or no incident point over the reference face) gives
//   the lower-bound gap at the midpoint of the two features, not an exact closest-point pair:
//   conservative for the Signorini prediction (the contact activates slightly early).
// - Up to 8 points (all pairs): every candidate is kept while there are at most 8 (a box face
//   gives its 4 corners, a triangle 3, a clipped triangle–triangle overlap up to 6). Beyond 8:
//   the deepest point, the one farthest from it, the one spanning the largest triangle with
//   both, the one adding the most area to that triangle (the polygon's extent, which resists
//   rocking), then the deepest of the rest. Why not 4, as game engines do: they push overlaps
//   out at position level, Moreau–Jean does not (the gap enters as max(0, g/Δt), MODEL.md §4.3),
//   so a corner left out of the manifold sinks for good when the body rocks towards it; a
//   20-vertex grain on the floor, 5–6 vertices within the alert distance, sank 7.6 µm in 2
//   steps with 4 points (bench_polyhedra pile).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <limits>
#include <optional>
#include <vector>

#include <moreau/boundaries/cylinder.hpp>
#include <moreau/boundaries/plane.hpp>
#include <moreau/core/math.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>

namespace moreau::contact {

/// Placement of a body: x_world = position + orientation · x_body.
template <std::floating_point T> struct rigid_pose {
  vec3<T> position = vec3<T>::Zero();      ///< body origin (the centroid) in the world [m]
  quat<T> orientation = quat<T>::Identity();  ///< unit quaternion, body to world [-]
};

// 32 bytes for double
template <std::floating_point T> struct manifold_point {
  vec3<T> position = vec3<T>::Zero();  ///< world point halfway across the gap [m]
  T gap = T(0);                        ///< surface separation along the manifold normal, < 0 overlapping [m]
};

/// Most points one manifold holds.
inline constexpr int manifold_capacity = 8;

// 288 bytes for double
template <std::floating_point T> struct contact_manifold {
  vec3<T> normal;                                            ///< unit, from b to a, shared by all points [-]
  std::array<manifold_point<T>, manifold_capacity> points;   ///< the first point_count are valid
  int point_count = 0;  ///< 1 (vertex, edge–edge), 2 (edge–face), 3 … 8 (face–face, vertices near a wall) [-]
};
static_assert(sizeof(manifold_point<double>) == 32);
static_assert(sizeof(contact_manifold<double>) == 288);

namespace detail {

template <std::floating_point T> struct polyhedron_scratch {
  std::vector<vec3<T>> vertices_a, vertices_b, normals_a, normals_b;
  std::vector<T> offsets_a, offsets_b;
  std::vector<vec3<T>> polygon, clipped;
  std::vector<manifold_point<T>> candidates;
  std::vector<std::array<vec3<T>, 3>> arcs_b;
  std::vector<int> near_a, near_b;
};
template <std::floating_point T> polyhedron_scratch<T>& scratch() {
  thread_local polyhedron_scratch<T> s;
  return s;
}

// The 4 spanning points of reduce_to_manifold (fewer when the candidates are collinear or
// coincide); their indices into c go to `kept`.
template <std::floating_point T>
void reduce_to_spanning_four(const std::vector<manifold_point<T>>& c, const vec3<T>& n, contact_manifold<T>& out,
                             std::array<int, manifold_capacity>& kept) {
  const int count = int(c.size());
  int i0 = 0;
  for (int i = 1; i < count; ++i)
    if (c[i].gap < c[i0].gap) i0 = i;
  const auto flat = [&](const vec3<T>& v) { return vec3<T>(v - v.dot(n) * n); };
  int i1 = -1;
  T best = T(0);
  for (int i = 0; i < count; ++i) {
    const T d = flat(c[i].position - c[i0].position).squaredNorm();
    if (d > best) best = d, i1 = i;
  }
  out.points[0] = c[i0];
  kept[0] = i0;
  out.point_count = 1;
  if (i1 < 0) return;
  out.points[1] = c[i1];
  kept[1] = i1;
  out.point_count = 2;
  const vec3<T> p0 = c[i0].position, p1 = c[i1].position;
  int i2 = -1;
  best = T(0);
  T orient = T(0);
  for (int i = 0; i < count; ++i) {
    const T area = (p1 - p0).cross(c[i].position - p0).dot(n);
    if (std::abs(area) > best) best = std::abs(area), i2 = i, orient = area > T(0) ? T(1) : T(-1);
  }
  if (i2 < 0) return;
  out.points[2] = c[i2];
  kept[2] = i2;
  out.point_count = 3;
  const std::array<vec3<T>, 3> tri{p0, p1, c[i2].position};
  int i3 = -1;
  best = T(0);
  for (int i = 0; i < count; ++i) {
    T added = T(0);
    for (int e = 0; e < 3; ++e) {
      const T a = -orient * (tri[(e + 1) % 3] - tri[e]).cross(c[i].position - tri[e]).dot(n);
      added = std::max(added, a);
    }
    if (added > best) best = added, i3 = i;
  }
  if (i3 < 0) return;
  out.points[3] = c[i3];
  kept[3] = i3;
  out.point_count = 4;
}

// Keep ≤ 8 of the candidates: all if they fit; else i0 deepest; i1 farthest from i0; i2
// maximising the triangle area |((p−p0)×(p−p1))·n|; i3 maximising the area it adds outside the
// triangle; then the deepest of the others. Ties go to the lowest index: deterministic.
// Candidates closer than `merge` to a kept one are dropped first (the deeper stays): face
// clipping yields a corner and its clip point a rounding error apart when two faces coincide.
template <std::floating_point T>
void reduce_to_manifold(std::vector<manifold_point<T>>& c, const vec3<T>& n, contact_manifold<T>& out,
                        T merge = T(0)) {
  out.normal = n;
  if (merge > T(0)) {
    std::size_t kept_count = 0;
    for (std::size_t i = 0; i < c.size(); ++i) {
      bool duplicate = false;
      for (std::size_t j = 0; j < kept_count && !duplicate; ++j) {
        if ((c[j].position - c[i].position).squaredNorm() > merge * merge) continue;
        duplicate = true;
        if (c[i].gap < c[j].gap) c[j] = c[i];
      }
      if (!duplicate) c[kept_count++] = c[i];
    }
    c.resize(kept_count);
  }
  const int count = int(c.size());
  if (count <= manifold_capacity) {
    for (int i = 0; i < count; ++i) out.points[std::size_t(i)] = c[std::size_t(i)];
    out.point_count = count;
    return;
  }
  std::array<int, manifold_capacity> kept{};
  reduce_to_spanning_four(c, n, out, kept);
  // fill up with the deepest of the rest (the points most likely to close within the step)
  while (out.point_count < manifold_capacity) {
    int next = -1;
    for (int i = 0; i < count; ++i) {
      if (std::find(kept.begin(), kept.begin() + out.point_count, i) != kept.begin() + out.point_count) continue;
      if (next < 0 || c[std::size_t(i)].gap < c[std::size_t(next)].gap) next = i;
    }
    if (next < 0) break;
    kept[std::size_t(out.point_count)] = next;
    out.points[std::size_t(out.point_count++)] = c[std::size_t(next)];
  }
}

// Closest points of segments p1q1 and p2q2 (Ericson, "Real-Time Collision Detection", §5.1.9).
template <std::floating_point T>
void closest_points_of_segments(const vec3<T>& p1, const vec3<T>& q1, const vec3<T>& p2, const vec3<T>& q2,
                                vec3<T>& c1, vec3<T>& c2) {
  const vec3<T> d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const T a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  const T c = d1.dot(r), b = d1.dot(d2), denom = a * e - b * b;
  T s = denom > T(0) ? std::clamp((b * f - c * e) / denom, T(0), T(1)) : T(0);
  T t = (b * s + f) / e;
  if (t < T(0)) {
    t = T(0);
    s = std::clamp(-c / a, T(0), T(1));
  } else if (t > T(1)) {
    t = T(1);
    s = std::clamp((b - c) / a, T(0), T(1));
  }
  c1 = p1 + d1 * s;
  c2 = p2 + d2 * t;
}

}  // namespace detail

/// Polyhedron a against a plane wall (b): every vertex with signed distance ≤ alert is a
/// candidate (gap = its distance), reduced to ≤ 8 points; normal = the wall's unit normal.
template <std::floating_point T>
[[nodiscard]] std::optional<contact_manifold<T>> collide_polyhedron_plane(const shapes::convex_polyhedron<T>& a,
                                                                          const rigid_pose<T>& pose_a,
                                                                          const boundaries::plane<T>& wall,
                                                                          T alert) {
  const vec3<T> n = wall.normal.normalized();
  if ((pose_a.position - wall.point).dot(n) - a.bounding_radius() > alert) return std::nullopt;
  auto& c = detail::scratch<T>().candidates;
  c.clear();
  const mat3<T> r = pose_a.orientation.toRotationMatrix();
  for (const auto& v : a.vertices()) {
    const vec3<T> x = pose_a.position + r * v;
    const T d = (x - wall.point).dot(n);
    if (d <= alert) c.push_back({vec3<T>(x - d / 2 * n), d});
  }
  if (c.empty()) return std::nullopt;
  contact_manifold<T> m{};
  detail::reduce_to_manifold(c, n, m);
  return m;
}

/// Polyhedron a inside a tube (b), centroid within the radius (else free): every vertex within
/// the axial extent with R − ρ ≤ alert (a vertex through the wall has R − ρ < 0) is
/// a candidate with the exact radial gap R − ρ. The shared normal is the radial direction
/// (towards the axis) of the deepest vertex; vertices whose own radial direction is more than
/// `max_angle` away from it are left out (they belong to another contact region; points along
/// the axis share the normal exactly, as for an edge lying on the wall). Position: halfway
/// across the gap along the vertex's own radial direction. `max_angle` [rad], default 0.1:
/// larger keeps more points of a curved contact but with a less accurate shared normal.
template <std::floating_point T>
[[nodiscard]] std::optional<contact_manifold<T>> collide_polyhedron_cylinder(
    const shapes::convex_polyhedron<T>& a, const rigid_pose<T>& pose_a, const boundaries::cylinder<T>& wall, T alert,
    T max_angle = T(0.1)) {
  const vec3<T> axis = wall.axis.normalized();
  const boundaries::cylinder<T> tube{wall.origin, axis, wall.radius, wall.length};
  const T rho_centre = tube.radial_distance(pose_a.position);
  // a centroid outside the tube is free (only the inner face is modelled, as for spheres)
  if (rho_centre > wall.radius || rho_centre + a.bounding_radius() < wall.radius - alert) return std::nullopt;
  struct cand {
    vec3<T> x, n;
    T gap;
  };
  std::array<cand, 64> small{};
  std::vector<cand> large;
  int count = 0;
  const mat3<T> r = pose_a.orientation.toRotationMatrix();
  int deepest = -1;
  T deepest_gap = std::numeric_limits<T>::infinity();
  for (const auto& v : a.vertices()) {
    const vec3<T> x = pose_a.position + r * v;
    if (!tube.within_extent(x)) continue;
    const T d = wall.radius - tube.radial_distance(x);
    if (!(d <= alert)) continue;
    const cand k{x, tube.normal_at(x), d};
    if (count < 64) small[count] = k;
    else large.push_back(k);
    if (d < deepest_gap) deepest_gap = d, deepest = count;
    ++count;
  }
  if (count == 0) return std::nullopt;
  const auto at = [&](int i) -> const cand& { return i < 64 ? small[i] : large[i - 64]; };
  const vec3<T> n = at(deepest).n;
  const T cos_max = std::cos(max_angle);
  auto& c = detail::scratch<T>().candidates;
  c.clear();
  for (int i = 0; i < count; ++i)
    if (at(i).n.dot(n) >= cos_max) c.push_back({vec3<T>(at(i).x - at(i).gap / 2 * at(i).n), at(i).gap});
  contact_manifold<T> m{};
  detail::reduce_to_manifold(c, n, m);
  return m;
}

/// Polyhedron a inside a tube (b), one contact per vertex: fn(normal, position, gap) for every
/// vertex within the axial extent with R − ρ ≤ alert, each with its own radial normal (towards
/// the axis) and exact gap, position halfway across the gap. The inside of a tube is convex, so
/// a polyhedron whose vertices are inside is inside: the vertices are all the contacts there
/// are, whatever the contact regions (a flat face against the curved wall touches along two
/// edges at normals 2 atan(w/2R) apart, which one shared normal cannot serve). A centroid
/// outside the tube is free, as in collide_polyhedron_cylinder.
template <std::floating_point T, class Fn>
void for_each_vertex_in_tube(const shapes::convex_polyhedron<T>& a, const rigid_pose<T>& pose_a,
                             const boundaries::cylinder<T>& wall, T alert, Fn&& fn) {
  const vec3<T> axis = wall.axis.normalized();
  const boundaries::cylinder<T> tube{wall.origin, axis, wall.radius, wall.length};
  const T rho_centre = tube.radial_distance(pose_a.position);
  if (rho_centre > wall.radius || rho_centre + a.bounding_radius() < wall.radius - alert) return;
  const mat3<T> r = pose_a.orientation.toRotationMatrix();
  for (const auto& v : a.vertices()) {
    const vec3<T> x = pose_a.position + r * v;
    if (!tube.within_extent(x)) continue;
    const T d = wall.radius - tube.radial_distance(x);
    if (!(d <= alert)) continue;
    const vec3<T> n = tube.normal_at(x);
    fn(n, vec3<T>(x - d / 2 * n), d);
  }
}

/// Polyhedron a against a sphere b (centre, radius): the exact closest point q of the
/// polyhedron to the centre c. Outside: q is the nearest of the face projections that fall
/// inside their face and the nearest edge points; n = (q − c)/‖q − c‖, g = ‖q − c‖ − r.
/// Centre inside: q on the nearest face plane f, n = −n_f, g = (n_f·c − d_f) − r. One point.
template <std::floating_point T>
[[nodiscard]] std::optional<contact_manifold<T>> collide_polyhedron_sphere(const shapes::convex_polyhedron<T>& a,
                                                                           const rigid_pose<T>& pose_a,
                                                                           const vec3<T>& centre_b, T radius_b,
                                                                           T alert) {
  const vec3<T> rel = centre_b - pose_a.position;
  if (rel.norm() > a.bounding_radius() + radius_b + alert) return std::nullopt;
  const vec3<T> c = pose_a.orientation.conjugate() * rel;  // body frame
  const auto& faces = a.faces();
  const auto& v = a.vertices();
  int nearest_face = 0;
  T s = -std::numeric_limits<T>::infinity();
  for (int f = 0; f < int(faces.size()); ++f) {
    const T d = faces[f].normal.dot(c) - faces[f].offset;
    if (d > s) s = d, nearest_face = f;
  }
  vec3<T> n_body;
  T gap;
  if (s <= T(0)) {
    n_body = -faces[nearest_face].normal;
    gap = s - radius_b;
  } else {
    T best2 = std::numeric_limits<T>::infinity();
    vec3<T> q = c;
    for (const auto& f : faces) {
      const T d = f.normal.dot(c) - f.offset;
      if (d <= T(0) || d * d >= best2) continue;
      const vec3<T> x = c - d * f.normal;
      bool inside = true;
      for (std::size_t i = 0; i < f.vertices.size() && inside; ++i) {
        const vec3<T>& p = v[f.vertices[i]];
        const vec3<T>& p_next = v[f.vertices[(i + 1) % f.vertices.size()]];
        inside = (p_next - p).cross(x - p).dot(f.normal) >= T(0);
      }
      if (inside) best2 = d * d, q = x;
    }
    for (const auto& e : a.edges()) {
      const vec3<T> p = v[e.first], d = v[e.second] - v[e.first];
      const T t = std::clamp((c - p).dot(d) / d.squaredNorm(), T(0), T(1));
      const vec3<T> x = p + t * d;
      const T dist2 = (x - c).squaredNorm();
      if (dist2 < best2) best2 = dist2, q = x;
    }
    const T dist = std::sqrt(best2);
    n_body = (q - c) / dist;
    gap = dist - radius_b;
  }
  if (!(gap <= alert)) return std::nullopt;
  contact_manifold<T> m{};
  m.normal = pose_a.orientation * n_body;
  m.points[0] = {vec3<T>(centre_b + (radius_b + gap / 2) * m.normal), gap};
  m.point_count = 1;
  return m;
}

/// Sphere a (centre, radius) against polyhedron b: collide_polyhedron_sphere with the roles
/// swapped, so the normal points from the polyhedron to the sphere; same point and gap.
template <std::floating_point T>
[[nodiscard]] std::optional<contact_manifold<T>> collide_sphere_polyhedron(const vec3<T>& centre_a, T radius_a,
                                                                           const shapes::convex_polyhedron<T>& b,
                                                                           const rigid_pose<T>& pose_b, T alert) {
  auto m = collide_polyhedron_sphere(b, pose_b, centre_a, radius_a, alert);
  if (m) m->normal = -m->normal;
  return m;
}

/// Polyhedra a and b: SAT, then a face manifold (reference face, incident face clipped to it)
/// or one edge–edge point. nullopt when some axis separates them by more than `alert`.
template <std::floating_point T>
[[nodiscard]] std::optional<contact_manifold<T>> collide_polyhedra(const shapes::convex_polyhedron<T>& a,
                                                                   const rigid_pose<T>& pose_a,
                                                                   const shapes::convex_polyhedron<T>& b,
                                                                   const rigid_pose<T>& pose_b, T alert) {
  const T reach = a.bounding_radius() + b.bounding_radius();
  if ((pose_a.position - pose_b.position).norm() > reach + alert) return std::nullopt;
  auto& w = detail::scratch<T>();
  const mat3<T> ra = pose_a.orientation.toRotationMatrix(), rb = pose_b.orientation.toRotationMatrix();
  const auto place = [](const shapes::convex_polyhedron<T>& shape, const rigid_pose<T>& placement, const mat3<T>& r,
                        auto& verts, auto& normals, auto& offsets) {
    verts.resize(shape.vertices().size());
    for (std::size_t i = 0; i < verts.size(); ++i) verts[i] = placement.position + r * shape.vertices()[i];
    normals.resize(shape.faces().size());
    offsets.resize(shape.faces().size());
    for (std::size_t f = 0; f < normals.size(); ++f) {
      normals[f] = r * shape.faces()[f].normal;
      offsets[f] = shape.faces()[f].offset + normals[f].dot(placement.position);
    }
  };
  place(a, pose_a, ra, w.vertices_a, w.normals_a, w.offsets_a);
  place(b, pose_b, rb, w.vertices_b, w.normals_b, w.offsets_b);

  // Face query: sep_f = min over the other body's vertices of n_f·x − d_f (> 0: n_f separates).
  // The minimum is found by hill-climbing the other body's vertex graph (exact on a convex
  // polytope), warm-started from the previous face's minimiser.
  const auto face_query = [](const std::vector<vec3<T>>& normals, const std::vector<T>& offsets,
                             const shapes::convex_polyhedron<T>& other, const std::vector<vec3<T>>& other_verts,
                             int& face) {
    T best = -std::numeric_limits<T>::infinity();
    const auto& offs = other.neighbour_offsets();
    const auto& nbrs = other.neighbours();
    int at = 0;
    for (int f = 0; f < int(normals.size()); ++f) {
      const vec3<T>& n = normals[f];
      T lo = n.dot(other_verts[at]);
      for (bool moved = true; moved;) {
        moved = false;
        for (int k = offs[at]; k < offs[at + 1]; ++k) {
          const T hk = n.dot(other_verts[nbrs[k]]);
          if (hk < lo) lo = hk, at = nbrs[k], moved = true;
        }
      }
      const T sep = lo - offsets[f];
      if (sep > best) best = sep, face = f;
    }
    return best;
  };
  int face_a = 0, face_b = 0;
  const T sep_a = face_query(w.normals_a, w.offsets_a, b, w.vertices_b, face_a);
  if (sep_a > alert) return std::nullopt;
  const T sep_b = face_query(w.normals_b, w.offsets_b, a, w.vertices_a, face_b);
  if (sep_b > alert) return std::nullopt;

  // Edge query over pairs whose Gauss-map arcs cross (the pair spans a face of the Minkowski
  // difference a − b). Arc of edge a: normals (u1, u2); of edge b: (−v1, −v2). With
  // e = u2×u1, f = w2×w1 (w = −v): cross iff (w1·e)(w2·e) < 0, (u1·f)(u2·f) < 0 and
  // (w1·e)(u2·f) > 0. Axis N = ea × eb / ‖·‖ pointing out of a, sep = N·(x_b − x_a).
  // Pruning (exact for the result): an edge pair can beat the face axes only with
  // sep_e ≥ sep_f := max(sep_a, sep_b); its edges then pass within |sep_e| ≤ m := max(alert, −sep_f)
  // of each other (they touch once moved apart along the axis), so an edge of a is kept only if
  // some point of it can lie within m of b: inside b's slab n_b·x ≤ d_b + m of b's best face,
  // beyond n_a·x ≥ d_a + sep_a − m of a's best face (every point of b is there), and within
  // r_b + m of b's centre; and vice versa for the edges of b.
  const T margin = std::max(alert, -std::max(sep_a, sep_b));
  const auto near_edges = [](const shapes::convex_polyhedron<T>& shape, const std::vector<vec3<T>>& verts,
                                   const vec3<T>& centre, T reach_sq, const vec3<T>& n_other, T below,
                                   const vec3<T>& n_own, T above, std::vector<int>& out) {
    out.clear();
    for (int i = 0; i < int(shape.edges().size()); ++i) {
      const vec3<T>& p = verts[shape.edges()[i].first];
      const vec3<T>& q = verts[shape.edges()[i].second];
      if (std::min(n_other.dot(p), n_other.dot(q)) > below) continue;
      if (std::max(n_own.dot(p), n_own.dot(q)) < above) continue;
      const vec3<T> d = q - p;
      const T t = std::clamp((centre - p).dot(d) / d.squaredNorm(), T(0), T(1));
      if ((p + t * d - centre).squaredNorm() <= reach_sq) out.push_back(i);
    }
  };
  const T reach_b = b.bounding_radius() + margin, reach_a = a.bounding_radius() + margin;
  near_edges(a, w.vertices_a, pose_b.position, reach_b * reach_b, w.normals_b[face_b], w.offsets_b[face_b] + margin,
             w.normals_a[face_a], w.offsets_a[face_a] + sep_a - margin, w.near_a);
  near_edges(b, w.vertices_b, pose_a.position, reach_a * reach_a, w.normals_a[face_a], w.offsets_a[face_a] + margin,
             w.normals_b[face_b], w.offsets_b[face_b] + sep_b - margin, w.near_b);
  T sep_e = -std::numeric_limits<T>::infinity();
  int edge_a = -1, edge_b = -1;
  vec3<T> axis_e = vec3<T>::Zero();
  auto& arcs = w.arcs_b;  // per near edge of b: w1, w2, f = w2 × w1 (hoisted out of the pair loop)
  arcs.resize(w.near_b.size());
  for (std::size_t j = 0; j < arcs.size(); ++j) {
    const auto& eb = b.edges()[w.near_b[j]];
    arcs[j][0] = -w.normals_b[eb.face_left];
    arcs[j][1] = -w.normals_b[eb.face_right];
    arcs[j][2] = arcs[j][1].cross(arcs[j][0]);
  }
  for (const int i : w.near_a) {
    const auto& ea = a.edges()[i];
    const vec3<T>& u1 = w.normals_a[ea.face_left];
    const vec3<T>& u2 = w.normals_a[ea.face_right];
    const vec3<T> e = u2.cross(u1);
    const vec3<T>& xa = w.vertices_a[ea.first];
    const vec3<T> da = w.vertices_a[ea.second] - xa;
    for (int j = 0; j < int(arcs.size()); ++j) {
      const T cba = arcs[j][0].dot(e), dba = arcs[j][1].dot(e);
      if (!(cba * dba < T(0))) continue;
      const T adc = u1.dot(arcs[j][2]), bdc = u2.dot(arcs[j][2]);
      if (!(adc * bdc < T(0) && cba * bdc > T(0))) continue;
      const auto& eb = b.edges()[w.near_b[j]];
      const vec3<T>& xb = w.vertices_b[eb.first];
      const vec3<T> db = w.vertices_b[eb.second] - xb;
      vec3<T> axis = da.cross(db);
      const T len = axis.norm();
      if (len <= T(1e-6) * da.norm() * db.norm()) continue;  // parallel edges: covered by the face axes
      axis /= len;
      if (axis.dot(xa - pose_a.position) < T(0)) axis = -axis;
      const T sep = axis.dot(xb - xa);
      if (sep > sep_e) sep_e = sep, edge_a = i, edge_b = w.near_b[j], axis_e = axis;
    }
  }
  if (sep_e > alert) return std::nullopt;

  const T face_bias = T(1e-8) * reach, edge_bias = T(1e-4) * reach;
  const T sep_face = std::max(sep_a, sep_b);
  contact_manifold<T> m{};
  // The edge–edge point, when an edge axis wins.
  bool edge_point = false;
  vec3<T> pa, pb;
  if (edge_a >= 0 && (sep_e > sep_face + edge_bias || (sep_e > T(0) && sep_face <= T(0)))) {
    const auto& ea = a.edges()[edge_a];
    const auto& eb = b.edges()[edge_b];
    detail::closest_points_of_segments(w.vertices_a[ea.first], w.vertices_a[ea.second], w.vertices_b[eb.first],
                                       w.vertices_b[eb.second], pa, pb);
    edge_point = true;
  }
  const bool reference_is_a = sep_a + face_bias >= sep_b;
  const vec3<T> n_face = reference_is_a ? vec3<T>(-w.normals_a[face_a]) : w.normals_b[face_b];
  // A separated pair whose best edge axis lies within 10° of its best face normal is two faces
  // nearly parallel, one edge slightly nearer: the single edge point would leave the faces'
  // corners out of the problem, and they sink through when the pair rocks (NSCD does not push
  // overlaps out; bench_polyhedra pile: 1e-5 m in a few steps). Such a pair gets the face
  // manifold: its clipped points where the incident edges cross the reference face's edges sit
  // at the edge pair, their gaps measured along the face normal (≥ sep_e by 1 − cos 10° at most,
  // 1.5 % of a gap that is then small). Crossing edges keep their one point and own normal.
  const bool near_parallel = edge_point && sep_e > T(0) && sep_face <= alert && (-axis_e).dot(n_face) > T(0.985);
  if (edge_point && !near_parallel) {
    m.normal = -axis_e;
    m.points[0] = {vec3<T>((pa + pb) / 2), sep_e};
    m.point_count = 1;
    return m;
  }

  // Face manifold. Reference face (normal n_r, offset d_r) on body R; incident face: the face of
  // the other body I most anti-parallel to n_r. Clip the incident polygon by the side planes
  // (e × n_r)·x ≤ (e × n_r)·x_e of the reference edges e, keep points with g = n_r·x − d_r ≤ alert.
  const auto& ref_poly = reference_is_a ? a : b;
  const auto& inc_poly = reference_is_a ? b : a;
  const auto& ref_verts = reference_is_a ? w.vertices_a : w.vertices_b;
  const auto& inc_verts = reference_is_a ? w.vertices_b : w.vertices_a;
  const auto& inc_normals = reference_is_a ? w.normals_b : w.normals_a;
  const int ref_face = reference_is_a ? face_a : face_b;
  const vec3<T> n_r = reference_is_a ? w.normals_a[face_a] : w.normals_b[face_b];
  const T d_r = reference_is_a ? w.offsets_a[face_a] : w.offsets_b[face_b];
  int inc_face = 0;
  T most = std::numeric_limits<T>::infinity();
  for (int f = 0; f < int(inc_normals.size()); ++f) {
    const T c = inc_normals[f].dot(n_r);
    if (c < most) most = c, inc_face = f;
  }
  auto& polygon = w.polygon;
  auto& next = w.clipped;
  polygon.clear();
  for (const int i : inc_poly.faces()[inc_face].vertices) polygon.push_back(inc_verts[i]);
  const auto& loop = ref_poly.faces()[ref_face].vertices;
  for (std::size_t k = 0; k < loop.size() && !polygon.empty(); ++k) {
    const vec3<T>& p0 = ref_verts[loop[k]];
    const vec3<T> side = (ref_verts[loop[(k + 1) % loop.size()]] - p0).cross(n_r);
    const T off = side.dot(p0);
    // A vertex within `on` of a side plane is on it: coinciding faces (a cube on a cube) would
    // otherwise clip at rounding-level crossings and add points anywhere along the edges.
    const T on = std::numeric_limits<T>::epsilon() * T(64) * side.norm() * reach;
    next.clear();
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const vec3<T>& p = polygon[i];
      const vec3<T>& q = polygon[(i + 1) % polygon.size()];
      const T dp = side.dot(p) - off, dq = side.dot(q) - off;
      if (dp <= on) next.push_back(p);
      if ((dp < -on && dq > on) || (dp > on && dq < -on)) next.push_back(p + (q - p) * (dp / (dp - dq)));
    }
    std::swap(polygon, next);
  }
  // Nearly equal faces (a cube on a cube, slightly turned) clip to their corners plus crossings
  // along nearly coincident edges: drop vertices within 1e-4 reach of the chord of their
  // neighbours, which add nothing to the contact polygon.
  const T straight = T(1e-4) * reach;
  for (bool dropped = true; dropped && polygon.size() > 3;) {
    dropped = false;
    for (std::size_t i = 0; i < polygon.size() && polygon.size() > 3; ++i) {
      const vec3<T>& prev = polygon[(i + polygon.size() - 1) % polygon.size()];
      const vec3<T>& following = polygon[(i + 1) % polygon.size()];
      const vec3<T> chord = following - prev;
      const T length2 = chord.squaredNorm();
      const vec3<T> off_chord = (polygon[i] - prev) - (length2 > T(0) ? (polygon[i] - prev).dot(chord) / length2 : T(0)) * chord;
      if (off_chord.squaredNorm() <= straight * straight) {
        polygon.erase(polygon.begin() + std::ptrdiff_t(i));
        dropped = true;
      }
    }
  }
  auto& c = w.candidates;
  c.clear();
  for (const auto& p : polygon) {
    const T g = n_r.dot(p) - d_r;
    if (g <= alert) c.push_back({vec3<T>(p - g / 2 * n_r), g});
  }
  const vec3<T> n = n_face;
  if (c.empty() && near_parallel) {  // nothing over the reference face: the edge point after all
    m.normal = -axis_e;
    m.points[0] = {vec3<T>((pa + pb) / 2), sep_e};
    m.point_count = 1;
    return m;
  }
  if (c.empty()) {
    // Nothing of the incident face lies over the reference face within the alert (a separated
    // pair seen along a face axis): report the supporting point of I at the SAT separation.
    const T sep = reference_is_a ? sep_a : sep_b;
    const vec3<T> x = inc_verts[inc_poly.support_index(vec3<T>(
        (reference_is_a ? rb : ra).transpose() * (-n_r)))];
    m.normal = n;
    m.points[0] = {vec3<T>(x - sep / 2 * n_r), sep};
    m.point_count = 1;
    return m;
  }
  detail::reduce_to_manifold(c, n, m, T(1e-4) * reach);
  return m;
}

}  // namespace moreau::contact
