// SPDX-License-Identifier: MIT
// The README's first example, compiled so it cannot rot: one garnet bead dropped into a tube.
#include <iostream>
#include <moreau/moreau.hpp>

struct garnet_pile : moreau::defaults<double> {               // override only what differs
  using contact_law = moreau::contact::signorini_coulomb;      // Signorini + Coulomb, IQS or Newton
  using drag        = moreau::drag::quadratic;                 // per-bead drag length (MODEL.md §3)
};

int main() {
  moreau::world<garnet_pile> w{{.contact_law = {.friction = 0.4},
                                .solver = {.tolerance = 1.666e-4}}};   // QM/16, like LMGC90
  const auto garnet = w.add_material({.density = 4100});
  w.add(moreau::boundaries::plane<double>{});                          // floor z = 0
  w.add(moreau::boundaries::cylinder<double>{.axis = {0, 0, 1}, .radius = 2e-3, .length = 0.02});
  w.add_body({90e-6}, {.position = {0, 0, 1e-3}, .material = garnet});
  const auto totals = moreau::integrate(w, /*dt=*/1e-5, /*t_end=*/0.05);
  moreau::print_table(std::cout, totals);                              // cost per phase + accuracy
}
