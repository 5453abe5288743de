// SPDX-License-Identifier: MIT
// Configurations shared by the polyhedral-world physics tests.
#pragma once

#include <moreau/moreau.hpp>

#include "../nscd/support.hpp"

namespace moreau::test {

/// Convex polyhedra only.
struct polyhedra_config : defaults<double> {
  using shapes = shape_set<moreau::shapes::convex_polyhedron<double>>;
};
/// Spheres beside polyhedra.
struct mixed_config : defaults<double> {
  using shapes = shape_set<moreau::shapes::sphere<double>, moreau::shapes::convex_polyhedron<double>>;
};

}  // namespace moreau::test
