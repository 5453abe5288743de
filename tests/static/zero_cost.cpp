// SPDX-License-Identifier: MIT
// What a configuration does not use weighs nothing (STYLE.md §5.4): absent arrays and
// empty policies take no bytes, and a frictionless contact is smaller than a Coulomb one.
#include <vector>

#include <moreau/moreau.hpp>

using namespace moreau;

using column = std::vector<vec3<double>>;
using scalars = std::vector<double>;
using indices = std::vector<std::uint32_t>;
using ids = std::vector<std::uint64_t>;
using spheres = std::vector<shapes::sphere<double>>;

// translation_only: shape, position, velocity, inverse mass, material, id — no orientation,
// angular velocity or inverse inertia arrays at all.
static_assert(sizeof(body_store<shapes::sphere<double>, translation_only>) ==
              sizeof(spheres) + 2 * sizeof(column) + sizeof(scalars) + sizeof(indices) + sizeof(ids));
// rigid_body adds exactly the three rotation arrays.
static_assert(sizeof(body_store<shapes::sphere<double>, rigid_body>) ==
              sizeof(body_store<shapes::sphere<double>, translation_only>) + sizeof(std::vector<quat<double>>) +
                  sizeof(column) + sizeof(scalars));

// Distinct absent tags overlap under [[no_unique_address]]; each is empty.
static_assert(std::is_empty_v<absent<detail::orientation_tag>>);
static_assert(std::is_empty_v<drag::none> && std::is_empty_v<null_observer>);
static_assert(std::is_empty_v<solvers::nonlinear_gauss_seidel<>> && std::is_empty_v<integrators::moreau_jean>);

// Frictionless contacts store one impulse and no tangent frame or lever arms.
static_assert(sizeof(contact::contact_record<double, 1, true>) == sizeof(contact::contact_record<double, 1, false>));
static_assert(sizeof(contact::contact_record<double, 1, true>) < sizeof(contact::contact_record<double, 3, false>));
static_assert(sizeof(contact::contact_record<double, 3, false>) < sizeof(contact::contact_record<double, 3, true>));
static_assert(std::is_same_v<contact::contact_record<double, 1, true>::impulse_type, double>);

// A world without friction, rotation or drag holds less than the default one: no angular
// velocity or inertia arrays, 1-D contact records and memory, no spin accumulators.
namespace zero_cost_world {
struct minimal : defaults<double> {
  using contact_law = contact::frictionless;
  using kinematics = translation_only;
};
static_assert(sizeof(world<minimal>) < sizeof(world<defaults<double>>));
static_assert(sizeof(world<minimal>::record_type) < sizeof(world<defaults<double>>::record_type));
}  // namespace zero_cost_world
