// SPDX-License-Identifier: MIT
// Polyhedra are stepped by Moreau–Jean only in this version: a compliant law is refused.
#include <moreau/moreau.hpp>

struct soft_grains : moreau::defaults<double> {
  using shapes = moreau::shape_set<moreau::shapes::convex_polyhedron<double>>;
  using contact_law = moreau::contact::hertz_mindlin;
  using integrator = moreau::integrators::velocity_verlet;
};

int main() { moreau::world<soft_grains> w; }
