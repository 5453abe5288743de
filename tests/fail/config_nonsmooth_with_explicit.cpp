// SPDX-License-Identifier: MIT
// A non-smooth (impulse) law cannot be stepped by an explicit force integrator.
#include <moreau/moreau.hpp>

struct explicit_signorini : moreau::defaults<double> {
  using integrator = moreau::integrators::velocity_verlet;
};

int main() { moreau::world<explicit_signorini> w; }
