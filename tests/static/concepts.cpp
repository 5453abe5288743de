// SPDX-License-Identifier: MIT
// Compile-time proof that every model satisfies its concept, and that the wrong ones do not.
#include <moreau/moreau.hpp>

using namespace moreau;

static_assert(Shape<shapes::sphere<double>> && Shape<shapes::sphere<float>>);
static_assert(is_isotropic_v<shapes::sphere<double>>);
static_assert(!Shape<int>);
static_assert(Boundary<boundaries::plane<double>> && Boundary<boundaries::cylinder<double>>);
static_assert(!Boundary<shapes::sphere<double>>);
static_assert(Kinematics<rigid_body> && Kinematics<translation_only>);
static_assert(rigid_body::has_rotation && !translation_only::has_rotation);
static_assert(NonSmoothLaw<contact::signorini_coulomb> && NonSmoothLaw<contact::frictionless>);
static_assert(!CompliantLaw<contact::signorini_coulomb>);
static_assert(ContactLaw<contact::frictionless> && contact::frictionless::impulse_dim == 1);
static_assert(contact::signorini_coulomb::impulse_dim == 3 && contact::signorini_coulomb::has_friction);
static_assert(BroadPhase<contact::uniform_grid>);
static_assert(DragModel<drag::none> && !drag::none::enabled);
static_assert(Integrator<integrators::moreau_jean>);
static_assert(integrators::moreau_jean::category == integrator_category::event_capturing);
static_assert(ContactSolver<solvers::nonlinear_gauss_seidel<>>);
static_assert(detail::check_config<defaults<double>>());
static_assert(contains_v<shapes::sphere<double>, defaults<double>::shapes>);
