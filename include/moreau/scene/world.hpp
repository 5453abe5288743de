// SPDX-License-Identifier: MIT
// world<Config>, whatever the shape set (DESIGN.md §1): bodies, walls, materials and the
// persistent contact set of one simulation, stepped by the configured integrator. The shape set
// decides at compile time what the world stores and computes:
//   spheres only        body_store (isotropic inertia, or none with translation_only), one
//                       contact point per pair, W_αα = diag(w_n, w_t, w_t), any integrator;
//   with polyhedra      rigid_body_store (principal inertia, shape type and index, bounding and
//                       inscribed radii), manifolds of up to 8 points, general W_αα, Moreau–Jean.
// A sphere-only world holds no polyhedron array and compiles no polyhedron kernel.
//
// One Moreau–Jean step is integrators::moreau_jean::step over implicit_stages below; the stage
// list, what each does for spheres and for polyhedra, is in docs/architecture.md. Spheres take
// their contact memory during the solver's last check when its checks visit the contacts.
//
// Warm start and persistence: contact/contact_set.hpp, keyed by (body slot a, partner), the
// partner being body slot b > a or a wall. A sphere pair has one point, matched in O(1) by its
// rank among a's contacts. A polyhedral manifold is rebuilt each step, so a point inherits the
// memory of last step's point of the same pair nearest to it in a's body frame, within 0.3 of a's
// inscribed radius (a resting box's corners map to themselves). Removing bodies compacts the
// arrays and renumbers the kept contacts, so the others keep their warm start.
//
// Polyhedral rotation: the torque-free parts are the implicit midpoint rule on Euler's equations
// with a Cayley update of R (integrators/free_rotation.hpp): a free body keeps L exactly. Contacts
// kick L at R_m, where they were detected, so a contact point moves as the θ-method moves the
// centre (a kick at the start of the step, then one rotation over Δt, lets a body pivoting on an
// edge sink through it). Step guard with polyhedra: max (‖v‖ + ‖ω‖ r_bound)Δt ≤
// max_displacement_ratio × the smallest inscribed radius.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <moreau/boundaries/cylinder.hpp>
#include <moreau/boundaries/plane.hpp>
#include <moreau/contact/compliant_record.hpp>
#include <moreau/contact/contact_problem.hpp>
#include <moreau/contact/contact_record.hpp>
#include <moreau/contact/contact_set.hpp>
#include <moreau/contact/detection/polyhedron_contacts.hpp>
#include <moreau/contact/detection/sphere_contacts.hpp>
#include <moreau/contact/laws/compliant_force.hpp>
#include <moreau/contact/laws/material_table.hpp>
#include <moreau/contact/rigid_contact_problem.hpp>
#include <moreau/core/config.hpp>
#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/core/morton.hpp>
#include <moreau/core/parallel.hpp>
#include <moreau/core/prefetch.hpp>
#include <moreau/core/random.hpp>
#include <moreau/core/type_list.hpp>
#include <moreau/integrators/explicit_integrators.hpp>
#include <moreau/integrators/free_rotation.hpp>
#include <moreau/particles/body_store.hpp>
#include <moreau/particles/rigid_body_store.hpp>
#include <moreau/report/step_report.hpp>
#include <moreau/scene/concepts.hpp>
#include <moreau/scene/defaults.hpp>
#include <moreau/scene/wall_set.hpp>
#include <moreau/scene/world_definition.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>
#include <moreau/shapes/sphere.hpp>
#include <moreau/solvers/contact_colouring.hpp>
#include <moreau/solvers/contact_order.hpp>
#include <moreau/solvers/local_problem.hpp>
#include <moreau/solvers/local_solve.hpp>
#include <moreau/solvers/nonlinear_gauss_seidel.hpp>

namespace moreau {

namespace io {
struct checkpoint_access;  // io/checkpoint.hpp: what a checkpoint reads and writes
}  // namespace io

namespace detail {
template <class Config>
concept holds_polyhedra = contains_v<shapes::convex_polyhedron<typename Config::scalar>, typename Config::shapes>;

/// A solver with a solve for the general rigid-body problem (nonlinear_gauss_seidel, automatic).
template <class S, class T>
concept solves_rigid_problems = requires(S& s, const contact::rigid_contact_problem<T>& p,
                                         const typename S::parameters& prm) { s.solve(p, prm); };
}  // namespace detail

/// Initial state of a body (SI units).
template <std::floating_point T> struct body_state {
  vec3<T> position = vec3<T>::Zero();          ///< centre of mass [m]
  quat<T> orientation = quat<T>::Identity();   ///< body (principal axes) → world, unit; kept with rotation [-]
  vec3<T> velocity = vec3<T>::Zero();          ///< [m/s]
  vec3<T> angular_velocity = vec3<T>::Zero();  ///< world frame [rad/s]; ignored with translation_only
  std::uint32_t material = 0;                  ///< from add_material
};

/// Cold per-contact data of a sphere-only world, kept beside the hot records (reports, sensors).
template <std::floating_point T> struct contact_info {
  std::uint32_t a;        ///< body slot
  std::uint32_t partner;  ///< body slot b, or wall_bit | wall key
  T gap;                  ///< gap at the detection configuration q_m [m]
  T local_radius;         ///< smaller radius of the pair (the sphere's for a wall) [m]
};

/// Cold per-contact data of a world with polyhedra (one entry per manifold point).
template <std::floating_point T> struct rigid_contact_info {
  std::uint32_t a;        ///< body slot
  std::uint32_t partner;  ///< body slot b, or wall_bit | wall key
  T gap;                  ///< gap at the detection configuration q_m [m]
  T local_size;           ///< smaller inscribed radius of the pair (a's for a wall) [m]
  vec3<T> point;          ///< world contact point at q_m [m]
};

template <class Config> class world {
  static_assert(detail::check_config<Config>());
  friend struct io::checkpoint_access;

 public:
  using config = Config;
  using scalar = typename Config::scalar;
  using shape_list = typename Config::shapes;
  using sphere_type = shapes::sphere<scalar>;
  using polyhedron_type = shapes::convex_polyhedron<scalar>;
  static constexpr bool has_polyhedra = detail::holds_polyhedra<Config>;
  static constexpr bool has_spheres = contains_v<sphere_type, shape_list>;
  static_assert(has_polyhedra || std::is_same_v<shape_list, shape_set<sphere_type>>,
                "moreau::world: a shape set holds shapes::sphere<T>, or shapes::convex_polyhedron<T> with or without "
                "spheres");
  static_assert(!has_polyhedra || shape_list::size == 1 + (has_spheres ? 1 : 0),
                "moreau::world: a polyhedral shape set holds shapes::convex_polyhedron<T> and optionally "
                "shapes::sphere<T>, nothing else");
  using shape_type = sphere_type;  ///< the shape of a sphere-only world
  using kinematics = typename Config::kinematics;
  using law = typename Config::contact_law;
  using solver_type = typename Config::solver;
  using integrator_type = typename Config::integrator;
  using drag_type = typename Config::drag;
  using broad_phase_type = typename Config::broad_phase;
  static_assert(!has_polyhedra || integrator_type::category == integrator_category::event_capturing,
                "moreau::world: scenes with polyhedra run with integrators::moreau_jean and a non-smooth law in "
                "this version");
  static_assert(!has_polyhedra || detail::solves_rigid_problems<solver_type, scalar>,
                "moreau::world: scenes with polyhedra are solved by solvers::nonlinear_gauss_seidel<...>, "
                "solvers::accelerated_gauss_seidel<...> or solvers::automatic<...>");
  static constexpr bool is_coloured = solvers::order::is_coloured_v<typename solver_type::order>;
  static_assert(!has_polyhedra || !is_coloured,
                "moreau::world: the coloured order (solvers::order::coloured) is for sphere scenes in this version");
  using store_type = std::conditional_t<has_polyhedra, rigid_body_store<scalar>, body_store<sphere_type, kinematics>>;
  static constexpr bool has_rotation = store_type::has_rotation;
  static constexpr bool is_compliant = law::family == law_family::compliant;
  using record_type = std::conditional_t<
      has_polyhedra, contact::rigid_contact_record<scalar>,
      std::conditional_t<is_compliant, contact::compliant_record<scalar>,
                         contact::contact_record<scalar, law::impulse_dim, has_rotation>>>;
  using info_type = std::conditional_t<has_polyhedra, rigid_contact_info<scalar>, contact_info<scalar>>;
  using plane_type = boundaries::plane<scalar>;
  using cylinder_type = boundaries::cylinder<scalar>;

  static constexpr std::uint32_t wall_bit = wall_set<scalar>::wall_bit;
  static constexpr std::uint32_t cylinder_bit = wall_set<scalar>::cylinder_bit;
  // How many contacts ahead the memory in body order is prefetched (a random place in a tile).
  static constexpr std::size_t prefetch_ahead = 8;

  /// Runtime numbers of a world, SI units (scene/world_definition.hpp).
  using definition = world_definition<Config>;

  world() : world(definition{}) {}
  explicit world(const definition& def) : def_(def), materials_(law::pair_defaults(def.contact_law)) {
    def_.validate("moreau::world");
    broad_phase_ = broad_phase_type(def_.broad_phase);
  }

  // ---- scene building ---------------------------------------------------------------

  std::uint32_t add_material(const contact::material& m) { return materials_.add(m); }
  void set_interaction(std::uint32_t a, std::uint32_t b, const typename law::pair_parameters& p) {
    materials_.set_pair(a, b, p);
  }

  wall_handle add(const plane_type& wall, std::uint32_t material = 0) {
    wall.validate("moreau::world::add(plane)");
    require_material(material);
    return walls_.add(wall, material);
  }

  wall_handle add(const cylinder_type& wall, std::uint32_t material = 0) {
    wall.validate("moreau::world::add(cylinder)");
    require_material(material);
    const cylinder_type c = wall.normalized();
    for (std::size_t i = 0; i < bodies_.size(); ++i) check_fits(c, bodies_.position[i], inscribed_radius(i));
    return walls_.add(c, material);
  }

  /// Switches a wall on or off (the jet removes its temporary floor); handles stay valid.
  void set_wall_enabled(wall_handle w, bool enabled) {
    walls_.set_enabled(w, enabled);
  }

  /// Adds a sphere; mass and inertia follow from its radius and its material's density.
  /// Returns its stable id.
  std::uint64_t add_body(const sphere_type& shape, const body_state<scalar>& state)
    requires has_spheres
  {
    constexpr std::string_view where = "moreau::world::add_body";
    require_positive(shape.radius, where, "radius");
    check_state_input(state, where);
    for (const auto& c : walls_.cylinders) check_fits(c, state.position, shape.radius);
    const scalar mass = scalar(materials_[state.material].density) * shape.volume();
    require_positive(mass, where, "mass (density x volume)");
    const std::uint64_t identity = next_id_++;
    if constexpr (has_polyhedra) {
      rigid_.spheres.push_back(shape);
      push_rigid_body(state, mass, vec3<scalar>::Constant(mass * shape.unit_inertia_scalar()), sphere_kind,
                      static_cast<std::uint32_t>(rigid_.spheres.size() - 1), shape.radius, shape.radius, identity);
    } else {
      bodies_.push_back(shape, state.position, state.orientation.normalized(), state.velocity, state.angular_velocity,
                        mass, mass * shape.unit_inertia_scalar(), state.material, identity);
    }
    bodies_changed();
    return identity;
  }

  /// Adds a convex polyhedron, its vertices in its body frame (centroid, principal axes: as
  /// convex_polyhedron stores them). Mass and inertia follow from its material's density.
  /// Returns its stable id.
  std::uint64_t add_body(const polyhedron_type& shape, const body_state<scalar>& state)
    requires has_polyhedra
  {
    constexpr std::string_view where = "moreau::world::add_body(polyhedron)";
    check_state_input(state, where);
    const scalar mass = scalar(materials_[state.material].density) * shape.volume();
    require_positive(mass, where, "mass (density x volume)");
    scalar inscribed = std::numeric_limits<scalar>::infinity();
    for (const auto& f : shape.faces()) inscribed = std::min(inscribed, f.offset);
    require_positive(inscribed, where, "distance of the centroid to the nearest face");
    for (const auto& c : walls_.cylinders) check_fits(c, state.position, inscribed);
    rigid_.polyhedra.push_back(shape);
    rigid_.drag_radius.push_back(shape.equivalent_diameter() / 2);
    const std::uint64_t identity = next_id_++;
    push_rigid_body(state, mass, vec3<scalar>(mass * shape.principal_moments()), polyhedron_kind,
                    static_cast<std::uint32_t>(rigid_.polyhedra.size() - 1), shape.bounding_radius(), inscribed,
                    identity);
    bodies_changed();
    return identity;
  }

  /// Changes the material of body `slot`; its mass and inertia follow the new density.
  void set_body_material(std::size_t slot, std::uint32_t material) {
    require(slot < bodies_.size(), "moreau::world::set_body_material", "no such body slot", slot);
    require_material(material);
    const scalar density = scalar(materials_[material].density);
    bodies_.material[slot] = material;
    if constexpr (has_polyhedra) {
      const std::uint32_t index = bodies_.shape_index[slot];
      scalar mass = 0;
      vec3<scalar> inertia = vec3<scalar>::Zero();
      if (bodies_.shape_type[slot] == polyhedron_kind) {
        mass = density * rigid_.polyhedra[index].volume();
        inertia = mass * rigid_.polyhedra[index].principal_moments();
      } else if constexpr (has_spheres) {
        mass = density * rigid_.spheres[index].volume();
        inertia = vec3<scalar>::Constant(mass * rigid_.spheres[index].unit_inertia_scalar());
      }
      bodies_.inverse_mass[slot] = 1 / mass;
      bodies_.principal_inertia[slot] = inertia;
    } else {
      const scalar mass = density * bodies_.shape[slot].volume();
      bodies_.inverse_mass[slot] = 1 / mass;
      if constexpr (has_rotation) bodies_.inverse_inertia[slot] = 1 / (mass * bodies_.shape[slot].unit_inertia_scalar());
    }
    bodies_changed();
  }

  /// Removes the bodies for which keep(slot) is false. The remaining bodies keep their order
  /// and their contacts' warm start. Returns how many were removed. O(N + contacts).
  template <class Keep> std::size_t remove_bodies_if_not(Keep&& keep) {
    const std::size_t removed = bodies_.compact(keep, new_slot_);
    if (removed == 0) return 0;
    renumber_contacts();
    return removed;
  }

  /// Renumbers the body slots along a Z-order (Morton) curve of cells one largest diameter
  /// wide, so that bodies near in space sit near in memory. Ids, states and the contacts'
  /// warm start are kept; slots change as after remove_bodies_if_not. Bodies added in an
  /// order unrelated to space (a deposit fills a wide bed at random spots) otherwise make
  /// detection and every sweep jump through memory (benchmarks/README.md, "spatial sort").
  /// O(N log N); call it after filling a large scene, or every few thousand steps of a flowing one.
  void sort_bodies_spatially()
    requires(!has_polyhedra)
  {
    const std::size_t n = bodies_.size();
    if (n < 2) return;
    vec3<scalar> low = bodies_.position[0];
    scalar r_max = 0;
    for (std::size_t i = 0; i < n; ++i) {
      low = low.cwiseMin(bodies_.position[i]);
      r_max = std::max(r_max, bodies_.shape[i].radius);
    }
    const double inv_cell = 1.0 / double(2 * r_max);
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(n);
    for (std::size_t i = 0; i < n; ++i) {
      const vec3<scalar> d = bodies_.position[i] - low;
      keyed[i] = {math::morton_key(double(d.x()) * inv_cell, double(d.y()) * inv_cell, double(d.z()) * inv_cell),
                  static_cast<std::uint32_t>(i)};
    }
    std::sort(keyed.begin(), keyed.end());
    std::vector<std::uint32_t> order(n);
    for (std::size_t k = 0; k < n; ++k) order[k] = keyed[k].second;
    bodies_.permute(order, new_slot_);
    renumber_contacts();
  }

  /// Tell the world that body states were edited through bodies(): explicit integrators then
  /// recompute forces, and the energy monitor takes the new energy as its reference.
  void bodies_changed() noexcept {
    forces_valid_ = false;
    energy_reference_set_ = false;
  }

  // ---- stepping ---------------------------------------------------------------------

  /// Advances the world by dt [s] and returns the step's report.
  const step_report& step(scalar dt) {
    require_positive(dt, "moreau::world::step", "dt");
    if constexpr (integrator_type::category == integrator_category::event_capturing)
      step_moreau_jean(dt);
    else
      step_explicit(dt);
    time_ += double(dt);
    ++step_count_;
    if (!report_.solver.converged && def_.unconverged == on_unconverged::stop)
      throw error("moreau::world::step",
                  "the contact solver stopped at its cap (" + std::to_string(report_.solver.iterations) +
                      " sweeps) without meeting its tolerance at step " + std::to_string(step_count_) + " (t = " +
                      detail::to_text(time_) + " s); the world holds that step's last iterate. Error reached",
                  detail::to_text(report_.solver.error));
    return report_;
  }

  // ---- read access ------------------------------------------------------------------

  [[nodiscard]] const store_type& bodies() const noexcept { return bodies_; }
  /// Mutable state access for scene set-up (e.g. launching a sample); keep masses consistent.
  [[nodiscard]] store_type& bodies() noexcept { return bodies_; }
  [[nodiscard]] std::size_t body_count() const noexcept { return bodies_.size(); }
  /// The polyhedron of body `slot` (is_polyhedron(slot) must hold).
  [[nodiscard]] const polyhedron_type& polyhedron(std::size_t slot) const noexcept
    requires has_polyhedra
  {
    return rigid_.polyhedra[bodies_.shape_index[slot]];
  }
  [[nodiscard]] bool is_polyhedron(std::size_t slot) const noexcept {
    if constexpr (has_polyhedra)
      return bodies_.shape_type[slot] == polyhedron_kind;
    else
      return (void)slot, false;
  }
  /// Radius of the smallest ball about the centre of body `slot` that holds it [m].
  [[nodiscard]] scalar bounding_radius(std::size_t slot) const noexcept {
    if constexpr (has_polyhedra)
      return bodies_.bounding_radius[slot];
    else
      return bodies_.shape[slot].radius;
  }
  [[nodiscard]] std::span<const record_type> contacts() const noexcept { return records_; }
  [[nodiscard]] std::span<const info_type> contact_infos() const noexcept { return info_; }
  [[nodiscard]] const step_report& last_report() const noexcept { return report_; }
  /// The broad phase (e.g. verlet_list::builds() for how often its list was rebuilt).
  [[nodiscard]] const broad_phase_type& broad_phase() const noexcept { return broad_phase_; }
  [[nodiscard]] const definition& parameters() const noexcept { return def_; }
  [[nodiscard]] definition& parameters() noexcept { return def_; }
  [[nodiscard]] double time() const noexcept { return time_; }
  /// Length of the last step taken [s] (0 before the first).
  [[nodiscard]] double last_dt() const noexcept { return double(last_dt_); }
  [[nodiscard]] std::uint64_t step_count() const noexcept { return step_count_; }
  [[nodiscard]] std::span<const plane_type> planes() const noexcept { return walls_.planes; }
  [[nodiscard]] std::span<const cylinder_type> cylinders() const noexcept { return walls_.cylinders; }

  /// Is contact k with the given wall?
  [[nodiscard]] bool touches(std::size_t k, wall_handle w) const noexcept {
    return info_[k].partner == walls_.key(w);
  }

  /// Mean reaction of a wall on the bodies over the last step, Σ P_α/Δt [N] (world frame).
  [[nodiscard]] vec3<scalar> wall_reaction(wall_handle w) const noexcept {
    vec3<scalar> f = vec3<scalar>::Zero();
    const std::uint32_t key = walls_.key(w);
    for (std::size_t k = 0; k < records_.size(); ++k)
      if (info_[k].partner == key) f += world_impulse(records_[k]);
    if constexpr (is_compliant) return f;
    return last_dt_ > 0 ? vec3<scalar>(f / last_dt_) : f;
  }

  /// Impulse of contact k on its body a, world frame [N s] (compliant laws: the force [N]).
  [[nodiscard]] static vec3<scalar> world_impulse(const record_type& c) noexcept {
    if constexpr (has_polyhedra)
      return c.frame * c.impulse;
    else if constexpr (is_compliant)
      return c.force;
    else if constexpr (record_type::has_tangent)
      return c.impulse[0] * c.normal + c.impulse[1] * c.tangent.t + c.impulse[2] * c.second_tangent();
    else
      return c.impulse * c.normal;
  }

  /// The local problem of the last step in the FCLIB local form (W, q, μ), components
  /// (n, t, s): W = H M⁻¹ Hᵀ assembled from the contact operators (contact_record.hpp,
  /// rigid_contact_problem.hpp; with polyhedra the full inverse inertia J_m⁻¹ of each body at the
  /// detection configuration), q the free local velocities with the Signorini bias, μ per
  /// contact. With the current impulses r (impulses()), u = W r + q is the local velocity after
  /// the step. For inspection of a hard step (write it with io::write_fclib_local) and for
  /// cross-checks with other solvers.
  [[nodiscard]] solvers::local_problem local_problem() const
    requires(!is_compliant && record_type::has_tangent)
  {
    const std::size_t n = records_.size();
    // H_α restricted to one body: 3×6 from (v, ω) to (u_n, u_t, u_s).
    struct side {
      std::size_t contact;
      Eigen::Matrix<double, 3, 6> h;  // H_α,body
    };
    std::vector<std::vector<side>> by_body(bodies_.size());
    for (std::size_t k = 0; k < n; ++k)
      for (int end = 0; end < 2; ++end) {
        const std::uint32_t body = end == 0 ? records_[k].a : records_[k].b;
        if (body >= bodies_.size()) continue;  // the static wall slot
        by_body[body].push_back({k, contact_operator(records_[k], end == 0 ? 1.0 : -1.0)});
      }
    std::vector<Eigen::Triplet<double>> triplets;
    for (std::size_t body = 0; body < by_body.size(); ++body) {
      const Eigen::Matrix<double, 6, 6> inverse_mass = body_inverse_mass(body);
      for (const side& x : by_body[body])
        for (const side& y : by_body[body]) {
          const Eigen::Matrix3d block = x.h * inverse_mass * y.h.transpose();
          for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
              if (block(i, j) != 0.0)
                triplets.emplace_back(int(3 * x.contact) + i, int(3 * y.contact) + j, block(i, j));
        }
    }
    Eigen::SparseMatrix<double> w(Eigen::Index(3 * n), Eigen::Index(3 * n));
    w.setFromTriplets(triplets.begin(), triplets.end());
    solvers::local_problem out;
    out.delassus = solvers::block_sparse_matrix::from_sparse(w);
    out.free_velocity.setZero(Eigen::Index(3 * n));
    out.friction.resize(Eigen::Index(n));
    if constexpr (has_polyhedra) {
      for (std::size_t k = 0; k < n; ++k) {
        out.free_velocity.template segment<3>(Eigen::Index(3 * k)) = rigid_.free_local[k].template cast<double>();
        out.friction[Eigen::Index(k)] = double(records_[k].friction);
      }
    } else {
      // q = Hᵀ v_free + bias e_N, with the same H, from the step's free velocities (the step
      // keeps only Σ‖q_α‖², not q_α).
      for (std::size_t body = 0; body < by_body.size(); ++body) {
        if (by_body[body].empty()) continue;  // only slots of the last step's contacts are read
        Eigen::Matrix<double, 6, 1> v_free = Eigen::Matrix<double, 6, 1>::Zero();
        v_free.template head<3>() = free_body_velocity_[body].template cast<double>();
        if constexpr (record_type::has_levers) v_free.template tail<3>() = free_spin_[body].template cast<double>();
        for (const side& x : by_body[body])
          out.free_velocity.template segment<3>(Eigen::Index(3 * x.contact)) += x.h * v_free;
      }
      for (std::size_t k = 0; k < n; ++k) {
        out.free_velocity[Eigen::Index(3 * k)] += double(records_[k].bias);
        out.friction[Eigen::Index(k)] = double(records_[k].tangent.friction);
      }
    }
    return out;
  }

  /// The impulses of the last step, stacked (n, t, s) per contact [N s].
  [[nodiscard]] Eigen::VectorXd impulses() const requires(!is_compliant && record_type::has_tangent) {
    Eigen::VectorXd r(Eigen::Index(3 * records_.size()));
    for (std::size_t k = 0; k < records_.size(); ++k)
      r.template segment<3>(Eigen::Index(3 * k)) = records_[k].impulse.template cast<double>();
    return r;
  }

  /// Angular momentum of body `slot` about its centre, world frame: L = R I Rᵀ ω [kg m²/s].
  [[nodiscard]] vec3<scalar> angular_momentum(std::size_t slot) const noexcept
    requires has_rotation
  {
    if constexpr (has_polyhedra) {
      const quat<scalar>& q = bodies_.orientation[slot];
      return q * vec3<scalar>(bodies_.principal_inertia[slot].cwiseProduct(q.conjugate() * bodies_.angular_velocity[slot]));
    } else {
      return bodies_.angular_velocity[slot] / bodies_.inverse_inertia[slot];
    }
  }

  /// Σ ½ m v² (+ ½ ω·J ω) [J].
  [[nodiscard]] double kinetic_energy() const noexcept {
    double e = 0;
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      e += 0.5 * double(bodies_.velocity[i].squaredNorm() / bodies_.inverse_mass[i]);
      if constexpr (has_polyhedra)
        e += 0.5 * double(bodies_.angular_velocity[i].dot(angular_momentum(i)));
      else if constexpr (has_rotation)
        e += 0.5 * double(bodies_.angular_velocity[i].squaredNorm() / bodies_.inverse_inertia[i]);
    }
    return e;
  }
  /// Σ −m g·x, zero at the origin [J].
  [[nodiscard]] double potential_energy() const noexcept {
    double e = 0;
    for (std::size_t i = 0; i < bodies_.size(); ++i)
      e -= double(def_.gravity.dot(bodies_.position[i]) / bodies_.inverse_mass[i]);
    return e;
  }

 private:
  static constexpr std::uint8_t sphere_kind = std::uint8_t(index_of_v<sphere_type, shape_list>);
  static constexpr std::uint8_t polyhedron_kind =
      has_polyhedra ? std::uint8_t(index_of_v<polyhedron_type, shape_list>) : std::uint8_t(0xff);
  using impulse_type = typename record_type::impulse_type;

  // What a contact remembers from one step to the next: the impulse and tangent (warm start),
  // or the tangential history of a compliant law; a manifold point also its place on body a.
  struct nonsmooth_memory {
    impulse_type impulse;
    MOREAU_NO_UNIQUE_ADDRESS present_if<record_type::has_tangent, vec3<scalar>, contact::detail::tangent_tag> t;
  };
  struct compliant_memory {
    vec3<double> tangential_history;
  };
  struct point_memory {
    vec3<scalar> anchor;   // contact point − x_a, in a's body frame at q_m
    vec3<scalar> impulse;  // (n, t, s)
    vec3<scalar> t;        // first tangent, world
  };
  using contact_memory = contact::contact_set<std::conditional_t<
      has_polyhedra, point_memory, std::conditional_t<is_compliant, compliant_memory, nonsmooth_memory>>>;
  using previous_contact = typename contact_memory::entry;

  // What the narrow phase leaves for assemble(): a sphere pair's one point (gap, normal, levers),
  // or one point of a polyhedral manifold.
  struct detected_contact {
    std::uint32_t a;
    std::uint32_t partner;
    contact::contact_geometry<scalar> geometry;
  };
  struct detected_point {
    std::uint32_t a;
    std::uint32_t partner;
    vec3<scalar> normal;
    vec3<scalar> point;
    scalar gap;
    std::uint8_t points_in_manifold;  // 0: one of a wall's per-vertex contacts
  };
  using detected_type = std::conditional_t<has_polyhedra, detected_point, detected_contact>;

  void require_material(std::uint32_t m) const { materials_.check_index(m); }

  void check_state_input(const body_state<scalar>& s, std::string_view where) const {
    require(math::all_finite(s.position), where, "position must be finite", s.position);
    require(math::all_finite(s.velocity), where, "velocity must be finite", s.velocity);
    require(math::all_finite(s.angular_velocity), where, "angular_velocity must be finite", s.angular_velocity);
    require(std::isfinite(double(s.orientation.norm())) && std::abs(double(s.orientation.norm()) - 1.0) < 1e-6,
            where, "orientation must be a unit quaternion", s.orientation.norm());
    require_material(s.material);
  }

  // The radius of the largest ball about the centre inside body `slot` (a sphere's radius).
  [[nodiscard]] scalar inscribed_radius(std::size_t slot) const noexcept {
    if constexpr (has_polyhedra)
      return bodies_.inscribed_radius[slot];
    else
      return bodies_.shape[slot].radius;
  }

  static void check_fits(const cylinder_type& c, const vec3<scalar>& x, scalar inscribed) {
    if (c.within_extent(x) && c.radial_distance(x) < c.radius)
      require(inscribed < c.radius, "moreau::world",
              has_polyhedra ? "body must be thinner than the cylinder it is in"
                            : "sphere radius must be smaller than the radius of the cylinder it is in",
              inscribed);
  }

  void push_rigid_body(const body_state<scalar>& s, scalar mass, const vec3<scalar>& inertia, std::uint8_t kind,
                       std::uint32_t index, scalar bounding, scalar inscribed, std::uint64_t identity) {
    bodies_.position.push_back(s.position);
    bodies_.orientation.push_back(s.orientation.normalized());
    bodies_.velocity.push_back(s.velocity);
    bodies_.angular_velocity.push_back(s.angular_velocity);
    bodies_.inverse_mass.push_back(1 / mass);
    bodies_.principal_inertia.push_back(inertia);
    bodies_.material.push_back(s.material);
    bodies_.id.push_back(identity);
    bodies_.shape_type.push_back(kind);
    bodies_.shape_index.push_back(index);
    bodies_.bounding_radius.push_back(bounding);
    bodies_.inscribed_radius.push_back(inscribed);
  }

  // H_α restricted to one end of contact c (sign +1 for a, −1 for b): 3×6 from (v, ω) to
  // (u_n, u_t, u_s), [Gᵀ, −Gᵀ[ℓ]×] on a and [−Gᵀ, Gᵀ[ℓ]×] on b.
  [[nodiscard]] static Eigen::Matrix<double, 3, 6> contact_operator(const record_type& c, double sign) {
    Eigen::Matrix<double, 3, 6> h = Eigen::Matrix<double, 3, 6>::Zero();
    if constexpr (has_polyhedra) {
      const Eigen::Matrix3d gt = c.frame.template cast<double>().transpose();
      const vec3<double> l = (sign > 0 ? c.lever_a : c.lever_b).template cast<double>();
      Eigen::Matrix3d cross;
      cross << 0, -l.z(), l.y(), l.z(), 0, -l.x(), -l.y(), l.x(), 0;
      h.template leftCols<3>() = sign * gt;
      h.template rightCols<3>() = -sign * gt * cross;
    } else {
      const vec3<double> nn = c.normal.template cast<double>(), t = c.tangent.t.template cast<double>(),
                         s_ = c.second_tangent().template cast<double>();
      h.template block<1, 3>(0, 0) = sign * nn.transpose();
      h.template block<1, 3>(1, 0) = sign * t.transpose();
      h.template block<1, 3>(2, 0) = sign * s_.transpose();
      if constexpr (record_type::has_levers) {
        const double lever = sign > 0 ? double(c.levers.lever_a) : double(c.levers.lever_b);
        h.template block<1, 3>(1, 3) = -lever * s_.transpose();
        h.template block<1, 3>(2, 3) = lever * t.transpose();
      }
    }
    return h;
  }

  // M⁻¹ of body `slot` over (v, ω): 1/m and the world inverse inertia of the last step.
  [[nodiscard]] Eigen::Matrix<double, 6, 6> body_inverse_mass(std::size_t slot) const {
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    m.template topLeftCorner<3, 3>().diagonal().setConstant(double(bodies_.inverse_mass[slot]));
    if constexpr (has_polyhedra)
      m.template bottomRightCorner<3, 3>() = rigid_.inverse_inertia[slot].template cast<double>();
    else if constexpr (record_type::has_levers)
      m.template bottomRightCorner<3, 3>().diagonal().setConstant(double(bodies_.inverse_inertia[slot]));
    return m;
  }

  using clock = std::chrono::steady_clock;
  static double seconds_since(clock::time_point t0) {
    return std::chrono::duration<double>(clock::now() - t0).count();
  }

  struct state_extent {
    scalar max_speed;  // largest speed of a surface point (spheres: of a centre) [m/s]
    scalar min_size;   // smallest inscribed radius [m]
  };
  // Validates the state (no NaN/inf) and the step guard.
  state_extent check_state(scalar dt) const {
    constexpr std::string_view where = "moreau::world::step";
    scalar speed = 0;
    scalar size = std::numeric_limits<scalar>::infinity();
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const auto fail = [&](const char* what, const auto& value) {
        throw error(where, std::string(what) + " of body id " + std::to_string(bodies_.id[i]) + " is not finite",
                    detail::to_text(value));
      };
      if (!math::all_finite(bodies_.position[i])) fail("position", bodies_.position[i]);
      if (!math::all_finite(bodies_.velocity[i])) fail("velocity", bodies_.velocity[i]);
      if constexpr (has_rotation)
        if (!math::all_finite(bodies_.angular_velocity[i])) fail("angular velocity", bodies_.angular_velocity[i]);
      if constexpr (has_polyhedra) {
        if (!std::isfinite(double(bodies_.orientation[i].norm()))) fail("orientation", bodies_.orientation[i].norm());
        speed = std::max(speed, bodies_.velocity[i].norm() + bodies_.angular_velocity[i].norm() * bodies_.bounding_radius[i]);
      } else {
        speed = std::max(speed, bodies_.velocity[i].norm());
      }
      size = std::min(size, inscribed_radius(i));
    }
    const double ratio = bodies_.empty() ? 0.0 : double(speed * dt / size);
    if (ratio > def_.integrator.max_displacement_ratio)
      throw error(where,
                  std::string(has_polyhedra ? "time step too large: max (|v| + |omega| r_bound) dt / (smallest "
                                              "inscribed radius) exceeds "
                                            : "time step too large: max |v| dt / r_min exceeds ") +
                      "integrator.max_displacement_ratio = " + detail::to_text(def_.integrator.max_displacement_ratio) +
                      "; reduce dt",
                  detail::to_text(ratio));
    return {speed, bodies_.empty() ? scalar(0) : size};
  }

  // ---- Moreau–Jean: the stages integrators::moreau_jean::step drives -----------------

  // Interpenetration at the end of the step, g_end ≈ g_m + θΔt u_n,i+1 (the first-order gap)
  // relative to the local size: its largest value and its sum over the contacts.
  struct interpenetration_sums {
    double max_ratio = 0;
    double sum_ratio = 0;
  };

  class implicit_stages {
   public:
    explicit implicit_stages(world& w) : w_(w) {}
    [[nodiscard]] scalar theta() const noexcept { return scalar(w_.def_.integrator.theta); }

    void predict(scalar dt, scalar theta) {
      t_ = clock::now();
      dt_ = dt;
      const state_extent extent = w_.check_state(dt);
      alert_ = scalar(w_.def_.alert_distance) + scalar(w_.def_.alert_fraction) * extent.min_size +
               2 * (extent.max_speed + w_.def_.gravity.norm() * dt) * dt;
      if constexpr (has_polyhedra)
        w_.rigid_predict(dt, theta);
      else
        integrator_type::predict(w_.bodies_.position, w_.bodies_.velocity, dt, theta, w_.predicted_);
    }
    void detect() {
      if constexpr (has_polyhedra)
        w_.rigid_detect(alert_);
      else
        w_.detect(w_.predicted_, alert_);
    }
    // The contact order of this step (a fresh shuffle from the solver seed and the step count;
    // for spheres tiled by body), then last step's contacts indexed by body for the warm start.
    void match() {
      if constexpr (solver_type::order::is_shuffled) {
        split_mix64 rng = w_.order_rng();
        if constexpr (has_polyhedra)
          moreau::shuffle(w_.detected_.begin(), w_.detected_.size(), rng);
        else
          w_.shuffle_contacts_(w_.detected_, w_.bodies_.size(), [](const detected_type& d) { return d.a; }, rng);
      }
      if constexpr (is_coloured) {
        split_mix64 rng = w_.order_rng();
        const auto& d = w_.detected_;
        w_.colouring_(d.size(), w_.bodies_.size(), [&](std::size_t k, std::uint32_t& a, std::uint32_t& b) {
          a = d[k].a;
          b = (d[k].partner & wall_bit) != 0 ? solvers::order::contact_colouring::no_body : d[k].partner;
        }, rng);
      }
      w_.index_previous();
      w_.report_.detection_seconds = seconds_since(t_);
    }
    void free_velocity(scalar dt) {
      t_ = clock::now();
      if constexpr (has_polyhedra)
        w_.rigid_free_velocity(dt);
      else
        w_.free_velocity(dt);
    }
    void assemble(scalar dt) {
      if constexpr (has_polyhedra)
        w_.rigid_assemble(dt);
      else
        w_.assemble(dt);
      w_.report_.free_velocity_seconds = seconds_since(t_);
    }
    // A solver whose checks visit the contacts (nonlinear_gauss_seidel::no_visit) hands over
    // the solved local velocities at its last check: for spheres the interpenetration and the
    // memory for the next step are taken there (so inside the solve time), not in one more pass
    // over the records (store_contacts). The velocities are the same, so are the results.
    void solve() {
      t_ = clock::now();
      const problem_type problem = w_.problem();
      if constexpr (checks_visit) {
        w_.lay_out_memory();
        auto at_check = [&](std::size_t k, const impulse_type& u) {
          if (k == 0) sums_ = {};  // a new check: only the last one counts
          if constexpr (record_type::has_tangent)
            w_.measure_and_remember(k, u[0], dt_, theta(), sums_);
          else
            w_.measure_and_remember(k, u, dt_, theta(), sums_);
        };
        w_.report_.solver = w_.solver_.solve(problem, w_.def_.solver, at_check);
      } else {
        if constexpr (!has_polyhedra) w_.lay_out_memory();
        w_.report_.solver = w_.solver_.solve(problem, w_.def_.solver);
      }
      w_.report_.solve_seconds = seconds_since(t_);
    }
    void update(scalar dt, scalar theta) {
      t_ = clock::now();
      auto& b = w_.bodies_;
      if constexpr (has_polyhedra) {
        w_.rigid_update(dt, theta);
      } else {
        integrator_type::update_positions(w_.predicted_, w_.velocity_.data(), dt, theta, b.position);
        std::copy_n(w_.velocity_.begin(), b.size(), b.velocity.begin());
        if constexpr (has_rotation) {
          if constexpr (record_type::has_levers)
            integrator_type::update_orientations(b.orientation, b.angular_velocity, w_.spin_.data(), dt, theta);
          else
            integrator_type::update_orientations(b.orientation, b.angular_velocity, b.angular_velocity.data(), dt,
                                                 theta);
        }
      }
    }
    void store_contacts(scalar dt, scalar theta) {
      if constexpr (has_polyhedra) {
        const problem_type problem = w_.problem();
        for (std::size_t k = 0; k < w_.records_.size(); ++k) {
          const scalar g_end = w_.info_[k].gap + theta * dt * problem.local_velocity(w_.records_[k])[0];
          w_.add_interpenetration(g_end, w_.info_[k].local_size, sums_);
        }
        w_.rigid_remember_contacts();
      } else if constexpr (is_coloured) {
        // On all threads: fixed chunks, their sums added in order (the same for any thread count).
        const problem_type problem = w_.problem();
        const std::size_t m = w_.records_.size(), chunks = chunk_count(m);
        std::vector<interpenetration_sums>& part = w_.chunk_interpenetration_;
        part.assign(chunks, {});
        MOREAU_OMP(parallel for schedule(static) if (m > parallel_minimum))
        for (std::size_t ch = 0; ch < chunks; ++ch) {
          const auto [first, last] = chunk_of(ch, m);
          for (std::size_t k = first; k < last; ++k)
            w_.measure_and_remember(k, problem.normal_velocity(w_.records_[k]), dt, theta, part[ch]);
        }
        for (const interpenetration_sums& p : part) {
          sums_.max_ratio = std::max(sums_.max_ratio, p.max_ratio);
          sums_.sum_ratio += p.sum_ratio;
        }
      } else if constexpr (!checks_visit) {
        const problem_type problem = w_.problem();
        for (std::size_t k = 0; k < w_.records_.size(); ++k)
          w_.measure_and_remember(k, problem.normal_velocity(w_.records_[k]), dt, theta, sums_);
      }
      auto& r = w_.report_;
      r.max_interpenetration = sums_.max_ratio;
      r.mean_interpenetration = w_.records_.empty() ? 0.0 : sums_.sum_ratio / double(w_.records_.size());
      w_.last_dt_ = dt;
      r.bodies = w_.bodies_.size();
      r.contacts = w_.records_.size();
      r.update_seconds = seconds_since(t_);
    }

   private:
    world& w_;
    clock::time_point t_{};
    scalar alert_ = 0;
    scalar dt_ = 0;
    interpenetration_sums sums_{};
  };

  using problem_type =
      std::conditional_t<has_polyhedra, contact::rigid_contact_problem<scalar>, contact::contact_problem<record_type>>;
  static constexpr bool checks_visit =
      !has_polyhedra && !is_coloured &&
      requires(solver_type& s, const problem_type& p, const typename solver_type::parameters& prm) {
        s.solve(p, prm, [](std::size_t, const impulse_type&) {});
      };
  // The step's local problem over the records and the velocity accumulators (matrix-free).
  [[nodiscard]] problem_type problem() noexcept {
    if constexpr (has_polyhedra) {
      return {records_, rigid_.free_local, velocity_, spin_, rigid_.inverse_inertia};
    } else {
      problem_type p{records_, {}, velocity_, {}};
      if constexpr (record_type::has_levers) p.spin = spin_;
      p.free_velocity_squared_sum = free_velocity_squared_sum_;
      if constexpr (is_coloured) p.group_start = group_start_;
      return p;
    }
  }

  void step_moreau_jean(scalar dt) {
    report_ = {};
    implicit_stages stages(*this);
    integrator_type::step(stages, dt);
  }

  static void add_interpenetration(scalar g_end, scalar size, interpenetration_sums& sums) noexcept {
    const double ratio = double(std::max(scalar(0), -g_end) / size);
    sums.max_ratio = std::max(sums.max_ratio, ratio);
    sums.sum_ratio += ratio;
  }

  // After new_slot_ changed the slots (removal or reordering): the remembered contacts follow
  // their bodies, those of removed bodies are dropped, this step's records are stale.
  void renumber_contacts() {
    bodies_changed();
    memory_.renumber(new_slot_, removed_slot, wall_bit, [](previous_contact& p) { seen_from_partner(p); });
    records_.clear();
    info_.clear();
  }

  // The memory of a pair contact seen from its other body. The normal and the first tangent
  // reverse and s = n × t stays, so the impulse (p_n, p_t, p_s) on a becomes (p_n, p_t, −p_s)
  // on b; a compliant spring history reverses. A world with polyhedra only compacts in order, so
  // its pairs never turn.
  static void seen_from_partner(previous_contact& p) noexcept {
    if constexpr (has_polyhedra) {
      MOREAU_ASSERT(false);
    } else {
      std::swap(p.a, p.partner);
      if constexpr (is_compliant) {
        p.memory.tangential_history = -p.memory.tangential_history;
      } else if constexpr (record_type::has_tangent) {
        p.memory.impulse[2] = -p.memory.impulse[2];
        p.memory.t = -p.memory.t;
      }
    }
  }

  // The random stream of this step's contact order: from the solver seed and the step count, so a
  // restart draws the same order without any state of its own.
  [[nodiscard]] split_mix64 order_rng() const noexcept {
    return split_mix64(def_.solver.seed ^ (0x9E3779B97F4A7C15ull * (step_count_ + 1)));
  }

  // Last step's contacts indexed by body a for this step's lookup (contact/contact_set.hpp).
  void index_previous() {
    memory_.index(bodies_.size());
    if constexpr (has_polyhedra) rigid_.previous_used.assign(memory_.size(), false);
  }

  // Keep last step's tangent, re-orthogonalised to the new normal: the frame and so the
  // warm-start impulse stay continuous for a persistent contact.
  [[nodiscard]] static vec3<scalar> continued_tangent(const previous_contact* prev, const vec3<scalar>& normal) {
    vec3<scalar> t = prev ? vec3<scalar>(prev->memory.t - prev->memory.t.dot(normal) * normal) : vec3<scalar>::Zero();
    const scalar tn = t.norm();
    return tn > scalar(1e-6) ? vec3<scalar>(t / tn) : math::any_orthogonal_unit(normal);
  }

  // ---- spheres: isotropic bodies, one point per pair ----------------------------------

  // Broad + narrow phase at the configuration x (q_m for Moreau–Jean, q for explicit steps).
  void detect(const std::vector<vec3<scalar>>& x, scalar alert) {
    detected_.clear();
    const std::size_t n = bodies_.size();
    radii_.resize(n);
    for (std::size_t i = 0; i < n; ++i) radii_[i] = bodies_.shape[i].radius;
    broad_phase_.rebuild(std::span<const vec3<scalar>>(x), std::span<const scalar>(radii_), alert);
    if constexpr (has_openmp && requires { broad_phase_.pairs(); }) {
      detect_in_chunks(x, alert);
      return;
    }
    broad_phase_.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
      if (auto g = contact::collide_spheres(x[i], radii_[i], x[j], radii_[j], alert)) detected_.push_back({i, j, *g});
    });
    for (std::uint32_t i = 0; i < n; ++i) detect_walls(x, i, alert, detected_);
  }

  void detect_walls(const std::vector<vec3<scalar>>& x, std::uint32_t i, scalar alert,
                    std::vector<detected_contact>& out) const {
    for (std::uint32_t w = 0; w < walls_.planes.size(); ++w)
      if (walls_.plane_enabled[w])
        if (auto g = contact::collide_sphere_wall(x[i], radii_[i], walls_.planes[w], alert))
          out.push_back({i, wall_bit | w, *g});
    for (std::uint32_t w = 0; w < walls_.cylinders.size(); ++w)
      if (walls_.cylinder_enabled[w])
        if (auto g = contact::collide_sphere_wall(x[i], radii_[i], walls_.cylinders[w], alert))
          out.push_back({i, wall_bit | cylinder_bit | w, *g});
  }

  // The narrow phase of a broad phase that lists its pairs (contact::verlet_list) on all
  // threads: fixed chunks of the list, then of the bodies (walls), each into its own buffer,
  // joined in chunk order, so detected_ is the one-thread loop's, entry for entry.
  void detect_in_chunks(const std::vector<vec3<scalar>>& x, scalar alert) {
    const auto pairs = broad_phase_.pairs();
    const std::size_t n = bodies_.size();
    const std::size_t pair_chunks = chunk_count(pairs.size()), chunks = pair_chunks + chunk_count(n);
    chunk_detected_.resize(chunks);
    MOREAU_OMP(parallel for schedule(static) if (pairs.size() > parallel_minimum))
    for (std::size_t ch = 0; ch < chunks; ++ch) {
      auto& out = chunk_detected_[ch];
      out.clear();
      if (ch < pair_chunks) {
        const auto [first, last] = chunk_of(ch, pairs.size());
        for (std::size_t k = first; k < last; ++k) {
          const auto [i, j] = pairs[k];
          if (auto g = contact::collide_spheres(x[i], radii_[i], x[j], radii_[j], alert)) out.push_back({i, j, *g});
        }
      } else {
        const auto [first, last] = chunk_of(ch - pair_chunks, n);
        for (std::size_t i = first; i < last; ++i) detect_walls(x, static_cast<std::uint32_t>(i), alert, out);
      }
    }
    std::vector<std::size_t>& offset = chunk_offset_;
    offset.assign(chunks + 1, 0);
    for (std::size_t ch = 0; ch < chunks; ++ch) offset[ch + 1] = offset[ch] + chunk_detected_[ch].size();
    detected_.resize(offset[chunks]);
    MOREAU_OMP(parallel for schedule(static) if (pairs.size() > parallel_minimum))
    for (std::size_t ch = 0; ch < chunks; ++ch)
      std::copy(chunk_detected_[ch].begin(), chunk_detected_[ch].end(), detected_.begin() + std::ptrdiff_t(offset[ch]));
  }

  // The memory of contact (a, partner); `rank` its place among a's contacts of this step.
  [[nodiscard]] const previous_contact* find_previous(std::uint32_t a, std::uint32_t partner,
                                                      std::uint32_t rank = 0) const noexcept {
    return memory_.find(a, partner, rank);
  }

  // v_free = D(v) + Δt g into the accumulators, D the drag model's exact one-step update
  // (operator splitting; absent without drag). Slot N is the static wall body.
  void free_velocity(scalar dt) {
    const std::size_t n = bodies_.size();
    velocity_.resize(n + 1);
    const vec3<scalar> dv = dt * def_.gravity;
    if constexpr (drag_type::enabled) {
      MOREAU_OMP(parallel for schedule(static) if (n > parallel_minimum))
      for (std::size_t i = 0; i < n; ++i) {
        const vec3<double> v = drag_type::velocity_after(
            bodies_.velocity[i].template cast<double>(), bodies_.position[i].template cast<double>(),
            double(bodies_.shape[i].radius), double(1 / bodies_.inverse_mass[i]), double(dt), def_.drag);
        velocity_[i] = v.template cast<scalar>() + dv;
      }
    } else {
      MOREAU_OMP(parallel for schedule(static) if (n > parallel_minimum))
      for (std::size_t i = 0; i < n; ++i) velocity_[i] = bodies_.velocity[i] + dv;
    }
    velocity_[n].setZero();
    // assemble() applies the warm start while it computes q from these free values.
    free_body_velocity_.assign(velocity_.begin(), velocity_.end());
    if constexpr (record_type::has_levers) {
      spin_.resize(n + 1);
      std::copy_n(bodies_.angular_velocity.begin(), n, spin_.begin());
      spin_[n].setZero();
      free_spin_.assign(spin_.begin(), spin_.end());
    }
  }

  // What an assembly starts from, with no record yet: the static slot of the walls, 1/Δt, and
  // the warm-start scale (a persistent force gives an impulse ∝ Δt: rescaled when Δt changes).
  struct assembly_start {
    std::uint32_t wall_body;
    double inv_dt;
    scalar warm_scale;
  };
  assembly_start start_assembly(scalar dt, bool clear_records = true) {
    if (clear_records) {
      records_.clear();
      info_.clear();
    }
    return {static_cast<std::uint32_t>(bodies_.size()), 1.0 / double(dt), last_dt_ > 0 ? dt / last_dt_ : scalar(1)};
  }

  void assemble(scalar dt) {
    if constexpr (is_coloured) {
      assemble_coloured(dt);
      return;
    }
    const auto [wall_body, inv_dt, warm_scale] = start_assembly(dt);
    free_velocity_squared_sum_ = 0;
    // Two views of the bodies: `free_view` (the velocities before any impulse) gives q_α, and
    // `problem` (the accumulators) takes each warm-start impulse as its record is made, in
    // record order: the same sums as a separate pass over the records, bit for bit, without
    // reading them again (at 1e5 bodies that pass was 1e6 cache lines from memory a step).
    // Only their body spans are used here (records_ grows below): no contact span to go stale.
    contact::contact_problem<record_type> problem{{}, {}, velocity_, {}};
    const contact::contact_problem<record_type> free_view = free_velocity_view();
    if constexpr (record_type::has_levers) problem.spin = spin_;
    // Past one tile the shuffle sorted the contacts by body: each record leaves its memory at its
    // slot in that order (lay_out_memory), a slot the law leaves out is marked empty, and
    // detected_ stays in place, read through the shuffle's order at random places of a tile,
    // prefetched two distances ahead (the entry, then the memory of its body, named in the entry).
    memory_slot_.clear();
    unused_slots_.clear();
    std::span<const std::uint32_t> body_slot, body_start, order;
    if constexpr (solver_type::order::is_shuffled)
      if (shuffle_contacts_.sorted_by_body()) {
        body_slot = shuffle_contacts_.body_slot();
        body_start = shuffle_contacts_.body_start();
        order = shuffle_contacts_.order();
      }
    const std::size_t detected = detected_.size();
    for (std::size_t i = 0; i < detected; ++i) {
      if (!order.empty() && i + 2 * prefetch_ahead < detected) {
        const detected_contact* ahead = detected_.data() + order[i + 2 * prefetch_ahead];
        prefetch_for_read(ahead);
        prefetch_for_read(reinterpret_cast<const char*>(ahead) + sizeof(detected_contact) - 1);
      }
      // The memory is prefetched at the entry find_previous tries first (see there): in a bed at
      // rest that is the contact's own, so the scan that follows it rarely runs.
      if (memory_.laid_out_by_body() && i + prefetch_ahead < detected && !memory_.empty_set()) {
        const std::size_t j = order.empty() ? i + prefetch_ahead : order[i + prefetch_ahead];
        const std::uint32_t a_j = detected_[j].a;
        const std::uint32_t rank_j = body_slot.empty() ? 0 : body_slot[i + prefetch_ahead] - body_start[a_j];
        const previous_contact* next =
            memory_.data() + std::min<std::size_t>(memory_.first_slot(a_j) + rank_j, memory_.size() - 1);
        prefetch_for_read(next);
        prefetch_for_read(reinterpret_cast<const char*>(next) + sizeof(previous_contact) - 1);
      }
      const detected_contact& d = order.empty() ? detected_[i] : detected_[order[i]];
      const std::uint32_t rank = body_slot.empty() ? 0 : body_slot[i] - body_start[d.a];
      record_type c{};
      info_type info{};
      double q2 = 0;
      if (!make_record(d, rank, {wall_body, inv_dt, warm_scale}, free_view, c, info, q2)) {
        if (!body_slot.empty()) unused_slots_.push_back(body_slot[i]);
        continue;
      }
      records_.push_back(c);
      if (!body_slot.empty()) memory_slot_.push_back(body_slot[i]);
      info_.push_back(info);
      free_velocity_squared_sum_ += q2;
      problem.apply_impulse(c, c.impulse);  // warm start into the accumulators
    }
  }

  // The view of the free velocities (before any impulse) that q_α is computed from.
  [[nodiscard]] contact::contact_problem<record_type> free_velocity_view() noexcept {
    contact::contact_problem<record_type> free_view{{}, {}, free_body_velocity_, {}};
    if constexpr (record_type::has_levers) free_view.spin = free_spin_;
    return free_view;
  }

  // Record and info of detected contact d, `rank` its place among its body's contacts this step
  // (for the memory lookup), and ‖q_α‖² (q_α = H_αᵀ v_free + bias e_N, from the velocities
  // before any impulse): false when the law leaves the contact out. Reads only.
  MOREAU_FORCE_INLINE bool make_record(const detected_contact& d, std::uint32_t rank, const assembly_start& start,
                   const contact::contact_problem<record_type>& free_view, record_type& c, info_type& info,
                   double& q2) const {
    const bool is_wall = (d.partner & wall_bit) != 0;
    const std::uint32_t a = d.a;
    const std::uint32_t b = is_wall ? start.wall_body : d.partner;
    const auto& g = d.geometry;
    const auto& pair = material_pair_of(d);
    double bias = 0;
    if (!normal_bias_of(d, pair, start, bias)) return false;

    c.a = a;  // every field of c is set below
    c.b = b;
    c.normal = g.normal;
    c.inverse_mass_a = bodies_.inverse_mass[a];
    c.inverse_mass_b = is_wall ? scalar(0) : bodies_.inverse_mass[b];
    const scalar w_n = c.inverse_mass_a + c.inverse_mass_b;
    c.inverse_w_n = scalar(1) / w_n;
    c.bias = scalar(bias);
    const previous_contact* prev = find_previous(a, d.partner, rank);
    const scalar warm_scale = start.warm_scale;
    if constexpr (record_type::has_tangent) {
      c.tangent.t = continued_tangent(prev, g.normal);
      c.tangent.friction = scalar(law::friction_of(pair));
      scalar w_t = w_n;
      if constexpr (record_type::has_levers) {
        const scalar ia = bodies_.inverse_inertia[a];
        const scalar ib = is_wall ? scalar(0) : bodies_.inverse_inertia[b];
        c.levers = {g.lever_a, g.lever_b, ia * g.lever_a, ib * g.lever_b};
        w_t += g.lever_a * g.lever_a * ia + g.lever_b * g.lever_b * ib;
      }
      c.tangent.inverse_w_t = scalar(1) / w_t;
      c.impulse = prev ? impulse_type(warm_scale * prev->memory.impulse) : impulse_type::Zero();
    } else {
      c.impulse = prev ? warm_scale * prev->memory.impulse : scalar(0);
    }
    const scalar r_local = is_wall ? radii_[a] : std::min(radii_[a], radii_[b]);
    info = {a, d.partner, g.gap, r_local};
    impulse_type q = free_view.local_velocity(c);
    if constexpr (record_type::has_tangent) q[0] += c.bias; else q += c.bias;
    // Only Σ‖q_α‖² is kept (the checks' scale of the natural map), not q_α: that array was one
    // more stream written here and read by every check.
    if constexpr (record_type::has_tangent)
      q2 = double(q.squaredNorm());
    else
      q2 = double(q * q);
    return true;
  }

  // The material pair of detected contact d.
  [[nodiscard]] const auto& material_pair_of(const detected_contact& d) const {
    const bool is_wall = (d.partner & wall_bit) != 0;
    return materials_.pair(bodies_.material[d.a], is_wall ? walls_.material_of(d.partner) : bodies_.material[d.partner]);
  }
  // Whether the law keeps detected contact d this step, and its Signorini bias.
  template <class Pair>
  bool normal_bias_of(const detected_contact& d, const Pair& pair, const assembly_start& start, double& bias) const {
    const bool is_wall = (d.partner & wall_bit) != 0;
    // Relative normal velocity at the start of the step (for Newton restitution).
    const vec3<scalar> vb = is_wall ? vec3<scalar>::Zero() : bodies_.velocity[d.partner];
    const double u_n_begin = double((bodies_.velocity[d.a] - vb).dot(d.geometry.normal));
    return law::normal_bias(pair, def_.contact_law, double(d.geometry.gap), u_n_begin, start.inv_dt, bias);
  }
  bool kept_by_law(const detected_contact& d, const assembly_start& start) const {
    double bias = 0;
    return normal_bias_of(d, material_pair_of(d), start, bias);
  }

  // The coloured order's assembly, in parallel and the same for any thread count: over fixed
  // chunks of the colouring's order, first which contacts the law keeps (kept_) and how many
  // per chunk, then each chunk's records made in place (make_record reads only), Σ‖q_α‖² added
  // chunk by chunk in order, and the warm start applied colour by colour (a colour's contacts
  // share no body but the static slot). Read in colour order, each thread writes one range of
  // records (read in detection order and written at their colour places, the threads' records
  // share cache lines: benchmarks/README.md, "Threads").
  void assemble_coloured(scalar dt) {
    // The records are overwritten in place: a resize from 0 would first zero them all, on one
    // thread.
    const assembly_start start = start_assembly(dt, false);
    const contact::contact_problem<record_type> free_view = free_velocity_view();
    const std::span<const std::uint32_t> order = colouring_.order();
    const std::span<const std::uint32_t> groups = colouring_.group_start();
    const std::size_t m = order.size(), chunks = chunk_count(m);
    kept_.resize(m);
    std::vector<std::size_t>& offset = chunk_offset_;
    std::vector<double>& chunk_q2 = chunk_sum_;
    offset.assign(chunks + 1, 0);
    chunk_q2.assign(chunks, 0.0);
    MOREAU_OMP(parallel if (m > parallel_minimum))
    {
      MOREAU_OMP(for schedule(static))
      for (std::size_t ch = 0; ch < chunks; ++ch) {
        std::size_t count = 0;
        const auto [first, last] = chunk_of(ch, m);
        for (std::size_t i = first; i < last; ++i) {
          kept_[i] = kept_by_law(detected_[order[i]], start);
          count += kept_[i];
        }
        offset[ch + 1] = count;
      }
      MOREAU_OMP(single)
      {
        for (std::size_t ch = 0; ch < chunks; ++ch) offset[ch + 1] += offset[ch];
        records_.resize(offset[chunks]);
        info_.resize(offset[chunks]);
      }
      MOREAU_OMP(for schedule(static))
      for (std::size_t ch = 0; ch < chunks; ++ch) {
        std::size_t k = offset[ch];
        double q2_sum = 0;
        const auto [first, last] = chunk_of(ch, m);
        for (std::size_t i = first; i < last; ++i) {
          if (!kept_[i]) continue;
          double q2 = 0;
          make_record(detected_[order[i]], 0, start, free_view, records_[k], info_[k], q2);
          q2_sum += q2;
          ++k;
        }
        chunk_q2[ch] = q2_sum;
      }
    }
    free_velocity_squared_sum_ = 0;
    for (const double q2 : chunk_q2) free_velocity_squared_sum_ += q2;
    // Each group's first record: the records kept before its first position in the order.
    group_start_.clear();
    std::size_t kept_before = 0, position = 0;
    for (std::size_t g = 0; g + 1 < groups.size(); ++g) {
      for (; position < groups[g]; ++position) kept_before += kept_[position];
      group_start_.push_back(static_cast<std::uint32_t>(kept_before));
    }
    group_start_.push_back(static_cast<std::uint32_t>(records_.size()));
    // The memory for the next step in body order (lay_out_memory): record k leaves it at slot
    // memory_slot_[k], so the next lookups read a body's few entries side by side instead of one
    // random entry of the whole memory each (at 1e5 bodies, a cache miss per contact).
    memory_body_start_.assign(bodies_.size() + 1, 0);
    for (const record_type& c : records_) ++memory_body_start_[c.a + 1];
    for (std::size_t i = 1; i <= bodies_.size(); ++i) memory_body_start_[i] += memory_body_start_[i - 1];
    memory_slot_.resize(records_.size());
    {
      std::vector<std::uint32_t>& next = memory_next_slot_;
      next.assign(memory_body_start_.begin(), memory_body_start_.end() - 1);
      for (std::size_t k = 0; k < records_.size(); ++k) memory_slot_[k] = next[records_[k].a]++;
    }
    // The warm start into the accumulators, colour by colour; the serial group last, in order.
    contact::contact_problem<record_type> problem{records_, {}, velocity_, {}};
    if constexpr (record_type::has_levers) problem.spin = spin_;
    for (std::size_t g = 0; g + 1 < group_start_.size(); ++g) {
      const std::size_t first = group_start_[g], last = group_start_[g + 1];
      if (g + 2 == group_start_.size()) {
        for (std::size_t k = first; k < last; ++k) problem.apply_impulse(records_[k], records_[k].impulse);
      } else {
        MOREAU_OMP(parallel for schedule(static) if (m > parallel_minimum && last - first > 1024))
        for (std::size_t k = first; k < last; ++k) problem.template apply_impulse<true>(records_[k], records_[k].impulse);
      }
    }
  }

  // Where this step's records leave their memory for the next one, once assemble() has read
  // last step's. In body order when the shuffle sorted the contacts by body: record k writes
  // slot memory_slot_[k], so the next step finds a body's contacts side by side, and the writes
  // of one shuffled tile stay within that tile's range. In record order otherwise (up to
  // `shuffle_tile` contacts, or a fixed order), indexed by index_previous() at the next step.
  // In body order the lookup reads neighbouring entries, not a random one of the whole memory.
  void lay_out_memory() {
    if constexpr (is_coloured) {
      memory_.lay_out_by_body(memory_body_start_, records_.size(), {});
      return;
    }
    if constexpr (solver_type::order::is_shuffled) {
      if (shuffle_contacts_.sorted_by_body()) {
        memory_.lay_out_by_body(shuffle_contacts_.body_start(), detected_.size(), unused_slots_);
        return;
      }
    }
    memory_.lay_out_in_order(records_.size());
  }

  // Contact k after the solve, u_n its normal velocity at the end of the step: its
  // interpenetration, and its memory for the next step.
  void measure_and_remember(std::size_t k, scalar u_n, scalar dt, scalar theta, interpenetration_sums& sums) {
    add_interpenetration(info_[k].gap + theta * dt * u_n, info_[k].local_radius, sums);
    remember_contact(k);
  }

  // ---- polyhedra (with spheres beside them): full inertia, manifolds --------------------

  // x_m = x + (1−θ)Δt v; (R_m, L): the torque-free rotation over (1−θ)Δt from (R, L = J ω),
  // which keeps L; J_m⁻¹ = R_m I⁻¹ R_mᵀ (wall slot: 0).
  void rigid_predict(scalar dt, scalar theta) {
    const std::size_t n = bodies_.size();
    const scalar h = (1 - theta) * dt;
    predicted_.resize(n);
    rigid_.predicted_orientation.resize(n);
    rigid_.inverse_inertia.resize(n + 1);
    rigid_.momentum.resize(n);
    integrator_type::predict(bodies_.position, bodies_.velocity, dt, theta, predicted_);
    for (std::size_t i = 0; i < n; ++i) {
      rigid_.momentum[i] = angular_momentum(i);
      rigid_.predicted_orientation[i] = free_rotation(bodies_.orientation[i], rigid_.momentum[i], bodies_.principal_inertia[i], h);
      const mat3<scalar> r = rigid_.predicted_orientation[i].toRotationMatrix();
      rigid_.inverse_inertia[i] = r * bodies_.principal_inertia[i].cwiseInverse().asDiagonal() * r.transpose();
    }
    rigid_.inverse_inertia[n].setZero();
  }

  // Orientation after a torque-free rotation over h from R with world angular momentum L.
  static quat<scalar> free_rotation(const quat<scalar>& r, const vec3<scalar>& momentum, const vec3<scalar>& inertia,
                                    scalar h) {
    integrators::rigid_rotation_state<scalar> s{r, r.conjugate() * momentum};
    if (h > 0 && s.body_momentum.squaredNorm() > 0) integrators::rotate_rigid_body(s, inertia, h);
    return s.orientation;
  }

  [[nodiscard]] contact::rigid_pose<scalar> pose(std::uint32_t i) const noexcept {
    return {predicted_[i], rigid_.predicted_orientation[i]};
  }

  void push_manifold(std::uint32_t a, std::uint32_t partner, const contact::contact_manifold<scalar>& m) {
    for (int k = 0; k < m.point_count; ++k)
      detected_.push_back({a, partner, m.normal, m.points[std::size_t(k)].position, m.points[std::size_t(k)].gap,
                           std::uint8_t(m.point_count)});
  }
  void push_sphere_point(std::uint32_t a, std::uint32_t partner, const contact::contact_geometry<scalar>& g) {
    const vec3<scalar> point = predicted_[a] - g.lever_a * g.normal;
    detected_.push_back({a, partner, g.normal, point, g.gap, 1});
  }

  // Broad phase over the bounding spheres at q_m, then the pair kernel of the two shape types.
  void rigid_detect(scalar alert) {
    detected_.clear();
    const std::size_t n = bodies_.size();
    broad_phase_.rebuild(std::span<const vec3<scalar>>(predicted_), std::span<const scalar>(bodies_.bounding_radius),
                         alert);
    broad_phase_.for_each_candidate_pair([&](std::uint32_t i, std::uint32_t j) {
      const bool poly_i = bodies_.shape_type[i] == polyhedron_kind, poly_j = bodies_.shape_type[j] == polyhedron_kind;
      if (poly_i && poly_j) {
        if (auto m = contact::collide_polyhedra(polyhedron(i), pose(i), polyhedron(j), pose(j), alert))
          push_manifold(i, j, *m);
      } else if constexpr (has_spheres) {
        const auto radius = [&](std::uint32_t k) { return rigid_.spheres[bodies_.shape_index[k]].radius; };
        if (poly_i) {
          if (auto m = contact::collide_polyhedron_sphere(polyhedron(i), pose(i), predicted_[j], radius(j), alert))
            push_manifold(i, j, *m);
        } else if (poly_j) {
          if (auto m = contact::collide_sphere_polyhedron(predicted_[i], radius(i), polyhedron(j), pose(j), alert))
            push_manifold(i, j, *m);
        } else if (auto g = contact::collide_spheres(predicted_[i], radius(i), predicted_[j], radius(j), alert)) {
          push_sphere_point(i, j, *g);
        }
      }
    });
    for (std::uint32_t i = 0; i < n; ++i) {
      const bool poly = bodies_.shape_type[i] == polyhedron_kind;
      for (std::uint32_t w = 0; w < walls_.planes.size(); ++w) {
        if (!walls_.plane_enabled[w]) continue;
        if (poly) {
          if (auto m = contact::collide_polyhedron_plane(polyhedron(i), pose(i), walls_.planes[w], alert))
            push_manifold(i, wall_bit | w, *m);
        } else if constexpr (has_spheres) {
          if (auto g = contact::collide_sphere_wall(predicted_[i], rigid_.spheres[bodies_.shape_index[i]].radius, walls_.planes[w],
                                                    alert))
            push_sphere_point(i, wall_bit | w, *g);
        }
      }
      for (std::uint32_t w = 0; w < walls_.cylinders.size(); ++w) {
        if (!walls_.cylinder_enabled[w]) continue;
        if (poly) {
          contact::for_each_vertex_in_tube(polyhedron(i), pose(i), walls_.cylinders[w], alert,
                                           [&](const vec3<scalar>& normal, const vec3<scalar>& point, scalar gap) {
                                             detected_.push_back({i, wall_bit | cylinder_bit | w, normal, point, gap, 0});
                                           });
        } else if constexpr (has_spheres) {
          if (auto g = contact::collide_sphere_wall(predicted_[i], rigid_.spheres[bodies_.shape_index[i]].radius,
                                                    walls_.cylinders[w], alert))
            push_sphere_point(i, wall_bit | cylinder_bit | w, *g);
        }
      }
    }
  }

  // Last step's point of the same pair nearest to `anchor` (a's body frame), unused so far.
  [[nodiscard]] const previous_contact* find_previous_point(const detected_point& d, const vec3<scalar>& anchor) {
    std::uint32_t best = std::numeric_limits<std::uint32_t>::max(), same_pair = 0, only = 0;
    scalar best_d2 = std::numeric_limits<scalar>::infinity();
    memory_.for_each_of_body(d.a, [&](std::uint32_t idx, const previous_contact& p) {
      if (p.partner != d.partner) return;
      ++same_pair;
      only = idx;
      if (rigid_.previous_used[idx]) return;
      const scalar d2 = (p.memory.anchor - anchor).squaredNorm();
      if (d2 < best_d2) best_d2 = d2, best = idx;
    });
    if (same_pair == 1 && d.points_in_manifold == 1 && !rigid_.previous_used[only]) best = only;
    else if (best == std::numeric_limits<std::uint32_t>::max() ||
             best_d2 > square(scalar(0.3) * bodies_.inscribed_radius[d.a]))
      return nullptr;
    rigid_.previous_used[best] = true;
    return &memory_[best];
  }
  static scalar square(scalar x) noexcept { return x * x; }

  // v_free = D(v) + Δt g; ω_free = J_m⁻¹ L with L = R I Rᵀ ω (slot N: the static wall body).
  void rigid_free_velocity(scalar dt) {
    const std::size_t n = bodies_.size();
    velocity_.resize(n + 1);
    spin_.resize(n + 1);
    const vec3<scalar> dv = dt * def_.gravity;
    for (std::size_t i = 0; i < n; ++i) {
      if constexpr (drag_type::enabled) {
        const scalar r_eq = bodies_.shape_type[i] == polyhedron_kind ? rigid_.drag_radius[bodies_.shape_index[i]]
                                                                      : bodies_.bounding_radius[i];
        const vec3<double> v = drag_type::velocity_after(
            bodies_.velocity[i].template cast<double>(), bodies_.position[i].template cast<double>(), double(r_eq),
            double(1 / bodies_.inverse_mass[i]), double(dt), def_.drag);
        velocity_[i] = v.template cast<scalar>() + dv;
      } else {
        velocity_[i] = bodies_.velocity[i] + dv;
      }
      spin_[i] = rigid_.inverse_inertia[i] * rigid_.momentum[i];
    }
    velocity_[n].setZero();
    spin_[n].setZero();
  }

  void rigid_assemble(scalar dt) {
    const auto [wall_body, inv_dt, warm_scale] = start_assembly(dt);
    rigid_.free_local.clear();
    for (const detected_point& d : detected_) {
      const bool is_wall = (d.partner & wall_bit) != 0;
      const std::uint32_t a = d.a;
      const std::uint32_t b = is_wall ? wall_body : d.partner;
      const std::uint32_t mat_b = is_wall ? walls_.material_of(d.partner) : bodies_.material[b];
      const auto& pair = materials_.pair(bodies_.material[a], mat_b);
      record_type c{};
      c.a = a;
      c.b = b;
      c.lever_a = d.point - predicted_[a];
      c.lever_b = is_wall ? vec3<scalar>::Zero() : vec3<scalar>(d.point - predicted_[b]);
      // Relative normal velocity of the contact point at the start of the step (restitution).
      vec3<scalar> du = bodies_.velocity[a] + bodies_.angular_velocity[a].cross(c.lever_a);
      if (!is_wall) du -= bodies_.velocity[b] + bodies_.angular_velocity[b].cross(c.lever_b);
      double bias = 0;
      if (!law::normal_bias(pair, def_.contact_law, double(d.gap), double(du.dot(d.normal)), inv_dt, bias)) continue;

      const vec3<scalar> anchor = rigid_.predicted_orientation[a].conjugate() * c.lever_a;
      const previous_contact* prev = find_previous_point(d, anchor);
      const vec3<scalar> t = continued_tangent(prev, d.normal);
      c.frame.col(0) = d.normal;
      c.frame.col(1) = t;
      c.frame.col(2) = d.normal.cross(t);
      c.inverse_mass_a = bodies_.inverse_mass[a];
      c.inverse_mass_b = is_wall ? scalar(0) : bodies_.inverse_mass[b];
      c.delassus = contact::rigid_delassus(c.frame, c.lever_a, c.lever_b, c.inverse_mass_a, c.inverse_mass_b,
                                           rigid_.inverse_inertia[a], rigid_.inverse_inertia[b]);
      c.isotropic = solvers::detail::is_diagonal_isotropic(c.delassus.template cast<double>());
      if (c.isotropic) {
        c.inverse_w_n = scalar(1 / double(c.delassus(0, 0)));
        c.inverse_w_t = scalar(1 / double(c.delassus(1, 1)));
      }
      c.bias = scalar(bias);
      if constexpr (law::has_friction) c.friction = scalar(law::friction_of(pair)); else c.friction = 0;
      c.impulse = prev ? vec3<scalar>(warm_scale * prev->memory.impulse) : vec3<scalar>::Zero();
      records_.push_back(c);
      const scalar size_b = is_wall ? bodies_.inscribed_radius[a] : bodies_.inscribed_radius[b];
      info_.push_back({a, d.partner, d.gap, std::min(bodies_.inscribed_radius[a], size_b), d.point});
    }
    const contact::rigid_contact_problem<scalar> problem{records_, {}, velocity_, spin_, rigid_.inverse_inertia};
    for (const record_type& c : records_) {
      vec3<scalar> q = problem.local_velocity(c);
      q[0] += c.bias;
      rigid_.free_local.push_back(q);
    }
    for (const record_type& c : records_) problem.apply_impulse(c, c.impulse);
  }

  // x ← x_m + θΔt v_{i+1}. Rotation: the contact impulses kick L at R_m, L⁺ = L + J_m(ω − ω_free)
  // = J_m ω, then the torque-free rotation over θΔt from (R_m, L⁺); ω_{i+1} = R I⁻¹ Rᵀ L⁺.
  void rigid_update(scalar dt, scalar theta) {
    const std::size_t n = bodies_.size();
    integrator_type::update_positions(predicted_, velocity_.data(), dt, theta, bodies_.position);
    for (std::size_t i = 0; i < n; ++i) {
      bodies_.velocity[i] = velocity_[i];
      const quat<scalar>& qm = rigid_.predicted_orientation[i];
      const vec3<scalar>& inertia = bodies_.principal_inertia[i];
      const vec3<scalar> momentum = qm * vec3<scalar>(inertia.cwiseProduct(qm.conjugate() * spin_[i]));
      const quat<scalar> q = free_rotation(qm, momentum, inertia, theta * dt);
      bodies_.orientation[i] = q;
      bodies_.angular_velocity[i] = q * vec3<scalar>((q.conjugate() * momentum).cwiseQuotient(inertia));
    }
  }

  void rigid_remember_contacts() {
    memory_.clear();
    for (std::size_t k = 0; k < records_.size(); ++k) {
      const record_type& c = records_[k];
      memory_.push_back(
          {info_[k].a, info_[k].partner, {rigid_.predicted_orientation[c.a].conjugate() * c.lever_a, c.impulse, c.frame.col(1)}});
    }
  }

  // ---- explicit integrators with a compliant law ------------------------------------

  // The stages an explicit integrator drives (integrators/explicit_integrators.hpp).
  class explicit_stages {
   public:
    explicit explicit_stages(world& w, scalar dt, scalar alert) : w_(w), dt_(dt), alert_(alert) {}
    [[nodiscard]] bool forces_valid() const noexcept { return w_.forces_valid_; }
    void compute_forces() { w_.compute_forces(dt_, alert_); }
    void kick(scalar h) {
      auto& b = w_.bodies_;
      for (std::size_t i = 0; i < b.size(); ++i) {
        b.velocity[i] += (h * b.inverse_mass[i]) * w_.force_[i];
        if constexpr (has_rotation) b.angular_velocity[i] += (h * b.inverse_inertia[i]) * w_.torque_[i];
      }
    }
    void drift(scalar h) {
      auto& b = w_.bodies_;
      for (std::size_t i = 0; i < b.size(); ++i) b.position[i] += h * b.velocity[i];
      if constexpr (has_rotation)
        for (std::size_t i = 0; i < b.size(); ++i)
          if (b.angular_velocity[i].squaredNorm() > 0)  // a body at rest in rotation keeps its quaternion as is
            b.orientation[i] = (math::exp_map<scalar>(h * b.angular_velocity[i]) * b.orientation[i]).normalized();
      w_.forces_valid_ = false;
    }

   private:
    world& w_;
    scalar dt_;
    scalar alert_;
  };

  void step_explicit(scalar dt) {
    const auto t0 = clock::now();
    const state_extent extent = check_state(dt);
    const scalar alert = scalar(def_.alert_distance) + scalar(def_.alert_fraction) * extent.min_size +
                         2 * (extent.max_speed + def_.gravity.norm() * dt) * dt;
    report_ = {};
    if (!energy_reference_set_) {
      energy_reference_ = kinetic_energy() + potential_energy();
      energy_reference_set_ = true;
    }
    critical_step_ = a_priori_critical_step();
    explicit_stages stages(*this, dt, alert);
    integrator_type::step(stages, dt);
    report_.critical_time_step = double(critical_step_);
    const double allowed = def_.integrator.critical_fraction * double(critical_step_);
    if (double(dt) > allowed) {
      report_.above_critical_step = true;
      if (def_.integrator.above_critical == integrators::on_critical_step::refuse)
        throw error("moreau::world::step",
                    "dt exceeds the critical step of the explicit integrator (" + detail::to_text(allowed) +
                        " s, stiffest contact and smallest mass); reduce dt or use moreau_jean",
                    detail::to_text(double(dt)));
    }
    watch_energy(dt);
    last_dt_ = dt;
    report_.bodies = bodies_.size();
    report_.contacts = records_.size();
    report_.free_velocity_seconds = seconds_since(t0) - report_.detection_seconds;
  }

  // A priori bound of the law for the smallest body (Rayleigh time for Hertz).
  [[nodiscard]] scalar a_priori_critical_step() const {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      const double r = double(bodies_.shape[i].radius), m = 1.0 / double(bodies_.inverse_mass[i]);
      const double density = m / double(bodies_.shape[i].volume());
      best = std::min(best, law::critical_time_step(def_.contact_law, m / 2, r, density));
    }
    return scalar(best);
  }

  // Energy monitor: compliant contacts, drag and gravity cannot raise kinetic + potential
  // energy above its value when the bodies last changed; a rise means the explicit step is
  // unstable. Stops with a clear error instead of running on to NaN.
  void watch_energy(scalar dt) {
    const double kinetic = kinetic_energy();
    const double e = kinetic + potential_energy();
    const double scale = std::max(std::abs(energy_reference_), kinetic) + 1e-300;
    if (!(e <= energy_reference_ + 1e-3 * scale))
      throw error("moreau::world::step",
                  "energy blow-up: kinetic + potential energy grew from " + detail::to_text(energy_reference_) +
                      " J; the explicit step dt = " + detail::to_text(double(dt)) +
                      " s is unstable (critical " + detail::to_text(double(critical_step_)) + " s)",
                  detail::to_text(e));
  }

  void compute_forces(scalar dt, scalar alert) {
    const auto t_detect = clock::now();
    detect(bodies_.position, alert);
    index_previous();
    report_.detection_seconds += seconds_since(t_detect);
    const std::size_t n = bodies_.size();
    force_.resize(n);
    if constexpr (has_rotation) {
      torque_.assign(n, vec3<scalar>::Zero());
    }
    for (std::size_t i = 0; i < n; ++i) {
      const scalar m = 1 / bodies_.inverse_mass[i];
      force_[i] = m * def_.gravity;
      if constexpr (drag_type::enabled)
        force_[i] += drag_type::force(bodies_.velocity[i].template cast<double>(),
                                      bodies_.position[i].template cast<double>(), double(bodies_.shape[i].radius),
                                      double(m), def_.drag)
                         .template cast<scalar>();
    }
    records_.clear();
    info_.clear();
    for (const detected_contact& d : detected_) {
      if (!(d.geometry.gap < 0)) continue;  // a compliant law acts only on overlaps
      const bool is_wall = (d.partner & wall_bit) != 0;
      const std::uint32_t a = d.a, b = is_wall ? static_cast<std::uint32_t>(n) : d.partner;
      const auto& g = d.geometry;
      const std::uint32_t mat_b = is_wall ? walls_.material_of(d.partner) : bodies_.material[b];
      const auto& pair = materials_.pair(bodies_.material[a], mat_b);
      const vec3<double> normal = g.normal.template cast<double>();
      // Relative velocity of a's contact point w.r.t. b's (lever arms from the centres).
      vec3<double> u = bodies_.velocity[a].template cast<double>();
      if (!is_wall) u -= bodies_.velocity[b].template cast<double>();
      if constexpr (has_rotation) {
        u += double(g.lever_a) * normal.cross(bodies_.angular_velocity[a].template cast<double>());
        if (!is_wall) u += double(g.lever_b) * normal.cross(bodies_.angular_velocity[b].template cast<double>());
      }
      const double u_n = u.dot(normal);
      const vec3<double> u_t = u - u_n * normal;
      const double im = double(bodies_.inverse_mass[a]) + (is_wall ? 0.0 : double(bodies_.inverse_mass[b]));
      const double r_eff = is_wall ? double(radii_[a])
                                   : double(radii_[a] * radii_[b] / (radii_[a] + radii_[b]));
      const previous_contact* prev = find_previous(a, d.partner);
      vec3<double> xi = prev ? prev->memory.tangential_history : vec3<double>::Zero();
      contact::detail::rotate_history(xi, normal);
      const auto f = law::force(pair, def_.contact_law, -double(g.gap), -u_n, u_t, xi, r_eff, 1.0 / im, double(dt));
      const vec3<scalar> F = (f.normal * normal + f.tangential).template cast<scalar>();
      force_[a] += F;
      if (!is_wall) force_[b] -= F;
      if constexpr (has_rotation) {
        const vec3<scalar> nxF = g.normal.cross(F);
        torque_[a] -= g.lever_a * nxF;
        if (!is_wall) torque_[b] -= g.lever_b * nxF;
      }
      critical_step_ = std::min(critical_step_, scalar(2 * std::sqrt(1.0 / (im * f.stiffness))));
      records_.push_back({a, b, g.normal, g.lever_a, g.lever_b, F, xi});
      const scalar r_local = is_wall ? radii_[a] : std::min(radii_[a], radii_[b]);
      info_.push_back({a, d.partner, g.gap, r_local});
    }
    remember_contacts();
    double max_ratio = 0, sum_ratio = 0;
    for (const auto& i : info_) {
      const double ratio = double(-i.gap / i.local_radius);
      max_ratio = std::max(max_ratio, ratio);
      sum_ratio += ratio;
    }
    report_.max_interpenetration = max_ratio;
    report_.mean_interpenetration = info_.empty() ? 0.0 : sum_ratio / double(info_.size());
    forces_valid_ = true;
  }

  void remember_contacts() {
    memory_.lay_out_in_order(records_.size());
    for (std::size_t k = 0; k < records_.size(); ++k) remember_contact(k);
  }
  void remember_contact(std::size_t k) {
    const bool by_body = memory_.laid_out_by_body();
    if (by_body && k + prefetch_ahead < memory_slot_.size())
      prefetch_for_write(memory_.data() + memory_slot_[k + prefetch_ahead]);
    previous_contact& p = memory_[by_body ? memory_slot_[k] : k];
    p.a = info_[k].a;
    p.partner = info_[k].partner;
    if constexpr (is_compliant) {
      p.memory.tangential_history = records_[k].tangential_history;
    } else {
      p.memory.impulse = records_[k].impulse;
      if constexpr (record_type::has_tangent) p.memory.t = records_[k].tangent.t;
    }
  }

  definition def_;
  contact::material_table<law> materials_;
  store_type bodies_;
  wall_set<scalar> walls_;
  MOREAU_NO_UNIQUE_ADDRESS solver_type solver_{};
  broad_phase_type broad_phase_{};

  // Step work arrays, reused: no allocation per step once warmed up.
  std::vector<vec3<scalar>> predicted_;
  std::vector<scalar> radii_;
  std::vector<detected_type> detected_;
  struct shuffle_tag {};
  MOREAU_NO_UNIQUE_ADDRESS present_if<solver_type::order::is_shuffled && !has_polyhedra,
                                      solvers::order::tiled_shuffle<detected_type>, shuffle_tag>
      shuffle_contacts_;
  struct colouring_tag {};
  MOREAU_NO_UNIQUE_ADDRESS present_if<is_coloured, solvers::order::contact_colouring, colouring_tag> colouring_;
  MOREAU_NO_UNIQUE_ADDRESS present_if<is_coloured, std::vector<std::uint32_t>, colouring_tag> group_start_;
  // Which positions of the colouring's order the law keeps (the coloured assembly).
  MOREAU_NO_UNIQUE_ADDRESS present_if<is_coloured, std::vector<std::uint8_t>, colouring_tag> kept_;
  // The coloured world's memory layout by body: each body's first slot, and the next free one.
  MOREAU_NO_UNIQUE_ADDRESS present_if<is_coloured, std::vector<std::uint32_t>, colouring_tag> memory_body_start_;
  MOREAU_NO_UNIQUE_ADDRESS present_if<is_coloured, std::vector<std::uint32_t>, colouring_tag> memory_next_slot_;
  std::vector<record_type> records_;
  std::vector<info_type> info_;
  // Per-chunk scratch of the parallel phases (core/parallel.hpp), kept from step to step.
  std::vector<std::vector<detected_type>> chunk_detected_;
  std::vector<std::size_t> chunk_offset_;
  std::vector<double> chunk_sum_;
  std::vector<interpenetration_sums> chunk_interpenetration_;
  double free_velocity_squared_sum_ = 0;  // Σ_α ‖q_α‖² of the last assembly
  std::vector<vec3<scalar>> velocity_;
  std::vector<vec3<scalar>> spin_;
  std::vector<vec3<scalar>> free_body_velocity_;  // velocity_ and spin_ before the warm start
  std::vector<vec3<scalar>> free_spin_;
  contact_memory memory_;                     // last step's contacts, for this step (contact_set.hpp)
  std::vector<std::uint32_t> memory_slot_;    // record k's slot in memory_ when in body order
  std::vector<std::uint32_t> unused_slots_;   // detected contacts the law left out, those slots
  std::vector<std::uint32_t> new_slot_;

  // Explicit integrators: forces and torques of the current state.
  std::vector<vec3<scalar>> force_;
  std::vector<vec3<scalar>> torque_;
  bool forces_valid_ = false;
  scalar critical_step_ = 0;
  double energy_reference_ = 0;
  bool energy_reference_set_ = false;

  step_report report_{};
  scalar last_dt_ = 0;
  double time_ = 0;
  std::uint64_t step_count_ = 0;
  std::uint64_t next_id_ = 0;

  // What only a shape set with polyhedra stores: the shapes by type, and the step's rotation
  // state (R_m, J_m⁻¹, L), free local velocities and matched memory entries.
  struct rigid_arrays {
    std::vector<sphere_type> spheres;
    std::vector<polyhedron_type> polyhedra;
    std::vector<scalar> drag_radius;  // volume-equivalent radius of each polyhedron (drag) [m]
    std::vector<quat<scalar>> predicted_orientation;
    std::vector<mat3<scalar>> inverse_inertia;  // N + 1 entries, the wall slot 0
    std::vector<vec3<scalar>> momentum;
    std::vector<vec3<scalar>> free_local;
    std::vector<bool> previous_used;  // memory_ entries matched this step
  };
  struct rigid_tag {};
  MOREAU_NO_UNIQUE_ADDRESS present_if<has_polyhedra, rigid_arrays, rigid_tag> rigid_;
};

}  // namespace moreau
