// SPDX-License-Identifier: MIT
// Polyhedra are solved by the matrix-free NLGS (general W_αα) only: projected Jacobi is refused.
#include <moreau/moreau.hpp>

struct jacobi_grains : moreau::defaults<double> {
  using shapes = moreau::shape_set<moreau::shapes::convex_polyhedron<double>>;
  using solver = moreau::solvers::projected_jacobi<>;
};

int main() { moreau::world<jacobi_grains> w; }
