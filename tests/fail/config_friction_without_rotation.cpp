// SPDX-License-Identifier: MIT
// Coulomb friction on spheres that cannot rotate is refused unless the config opts in.
#include <moreau/moreau.hpp>

struct sliding_spheres : moreau::defaults<double> {
  using kinematics = moreau::translation_only;
};

int main() { moreau::world<sliding_spheres> w; }
