// SPDX-License-Identifier: MIT
// The stored local problem (W, q, μ; local_problem.hpp) of a step's matrix-free problem
// (contact_problem.hpp for spheres, rigid_contact_problem.hpp for polyhedra), built through
// that problem's own kernels, so no second formula for H or M⁻¹ exists:
//   column e of W_βα = u_β after a unit impulse e_e on α alone, in scratch accumulators;
// only the contacts that share a body with α (the static wall slot excluded) are read, so the
// cost is O(Σ_α 3 · neighbours(α)). q_α = u_α(current accumulators) + bias e_N − (W r)_α, with
// r the current impulses: the accumulators hold v_free + M⁻¹ H r (the matrix-free invariant).
// Used when a stalled step hands over to a solver that needs W (solvers/automatic.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <moreau/contact/contact_problem.hpp>
#include <moreau/contact/local_problem.hpp>
#include <moreau/contact/rigid_contact_problem.hpp>
#include <moreau/core/math.hpp>

namespace moreau::contact {

/// Reusable scratch of step_local_problem: accumulators and the body → contacts index.
template <std::floating_point T> struct step_assembly_workspace {
  std::vector<vec3<T>> velocity, spin;
  std::vector<std::size_t> first, next_of;  // per body: its contacts as a linked list
  std::vector<std::size_t> seen;
};

namespace detail {

template <class Record> [[nodiscard]] auto friction_of(const Record& c) noexcept {
  if constexpr (requires { c.tangent.friction; }) return c.tangent.friction; else return c.friction;
}

/// The same problem with its accumulators in the workspace (zeroed).
template <class Record, class T>
[[nodiscard]] contact_problem<Record> on_scratch(const contact_problem<Record>& p, step_assembly_workspace<T>& ws) {
  contact_problem<Record> s = p;
  ws.velocity.assign(p.velocity.size(), vec3<T>::Zero());
  s.velocity = ws.velocity;
  if constexpr (contact_problem<Record>::has_spin) {
    ws.spin.assign(p.spin.size(), vec3<T>::Zero());
    s.spin = ws.spin;
  }
  return s;
}
template <class T>
[[nodiscard]] rigid_contact_problem<T> on_scratch(const rigid_contact_problem<T>& p, step_assembly_workspace<T>& ws) {
  rigid_contact_problem<T> s = p;
  ws.velocity.assign(p.velocity.size(), vec3<T>::Zero());
  ws.spin.assign(p.spin.size(), vec3<T>::Zero());
  s.velocity = ws.velocity;
  s.spin = ws.spin;
  return s;
}

/// Zeroes the scratch slots one unit impulse touched: O(1), not O(bodies).
template <class Record>
void clear_bodies(const contact_problem<Record>& s, std::uint32_t a, std::uint32_t b) noexcept {
  s.velocity[a] = s.velocity[b] = vec3<typename contact_problem<Record>::scalar>::Zero();
  if constexpr (contact_problem<Record>::has_spin) s.spin[a] = s.spin[b] = s.velocity[a];
}
template <class T> void clear_bodies(const rigid_contact_problem<T>& s, std::uint32_t a, std::uint32_t b) noexcept {
  s.velocity[a] = s.velocity[b] = s.spin[a] = s.spin[b] = vec3<T>::Zero();
}

}  // namespace detail

/// The stored local problem of a 3-D frictional step problem (see the file header).
template <class Problem, class T = typename Problem::scalar>
[[nodiscard]] local_problem step_local_problem(const Problem& p, step_assembly_workspace<T>& ws) {
  const std::size_t n = p.size();
  const std::size_t slots = p.velocity.size();
  const std::size_t wall = slots - 1;  // the static slot: no coupling through it
  constexpr std::size_t none = ~std::size_t(0);
  // Per body, its contacts (each contact appears in the lists of both its bodies).
  ws.first.assign(slots, none);
  ws.next_of.assign(2 * n, none);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& c = p.contacts[k];
    const std::uint32_t body[2] = {c.a, c.b};
    for (int end = 0; end < 2; ++end) {
      if (body[end] == wall) continue;
      ws.next_of[2 * k + std::size_t(end)] = ws.first[body[end]];
      ws.first[body[end]] = 2 * k + std::size_t(end);
    }
  }
  const auto s = detail::on_scratch(p, ws);
  ws.seen.assign(n, none);
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(n * 27);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& c = p.contacts[k];
    for (int e = 0; e < 3; ++e) {
      vec3<T> unit = vec3<T>::Zero();
      unit[e] = T(1);
      s.apply_impulse(c, unit);
      const std::size_t stamp = 3 * k + std::size_t(e);
      for (const std::uint32_t body : {c.a, c.b}) {
        if (body == wall) continue;
        for (std::size_t link = ws.first[body]; link != none; link = ws.next_of[link]) {
          const std::size_t other = link / 2;
          if (ws.seen[other] == stamp) continue;  // shares both bodies with k: read once
          ws.seen[other] = stamp;
          const vec3<T> u = s.local_velocity(p.contacts[other]);
          for (int i = 0; i < 3; ++i)
            if (u[i] != T(0)) triplets.emplace_back(int(3 * other) + i, int(3 * k) + e, double(u[i]));
        }
      }
      detail::clear_bodies(s, c.a, c.b);
    }
  }
  Eigen::SparseMatrix<double> w(Eigen::Index(3 * n), Eigen::Index(3 * n));
  w.setFromTriplets(triplets.begin(), triplets.end());
  local_problem out;
  out.delassus = block_sparse_matrix::from_sparse(w);
  out.friction.resize(Eigen::Index(n));
  Eigen::VectorXd r(Eigen::Index(3 * n)), u(Eigen::Index(3 * n));
  for (std::size_t k = 0; k < n; ++k) {
    const auto& c = p.contacts[k];
    const vec3<T> now = p.local_velocity(c);
    for (int i = 0; i < 3; ++i) {
      r[Eigen::Index(3 * k) + i] = double(c.impulse[i]);
      u[Eigen::Index(3 * k) + i] = double(now[i]);
    }
    u[Eigen::Index(3 * k)] += double(c.bias);
    out.friction[Eigen::Index(k)] = double(detail::friction_of(c));
  }
  out.free_velocity = u - out.delassus * r;
  return out;
}

}  // namespace moreau::contact
