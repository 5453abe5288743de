// SPDX-License-Identifier: MIT
// Non-spherical particles must rotate: a polyhedron with translation_only is refused.
#include <moreau/moreau.hpp>

struct sliding_grains : moreau::defaults<double> {
  using shapes = moreau::shape_set<moreau::shapes::convex_polyhedron<double>>;
  using kinematics = moreau::translation_only;
  using contact_law = moreau::contact::frictionless;
};

int main() { moreau::world<sliding_grains> w; }
