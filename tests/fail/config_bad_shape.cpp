// SPDX-License-Identifier: MIT
// A shape without a support map does not model moreau::Shape.
#include <moreau/moreau.hpp>

struct blob {
  using scalar_type = double;
  double bounding_radius() const { return 1; }
  double volume() const { return 1; }
  moreau::mat3<double> unit_inertia() const { return moreau::mat3<double>::Identity(); }
};
struct bad_config : moreau::defaults<double> {
  using shapes = moreau::shape_set<blob>;
};

int main() { moreau::world<bad_config> w; }
