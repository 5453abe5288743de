// SPDX-License-Identifier: MIT
// world<Config>, whatever the shape set: the primary template for spheres (sphere_world.hpp) and
// its partial specialization for shape sets with convex polyhedra (polyhedral_world.hpp). Both
// have the same public interface and the same stage list (docs/architecture.md).
#pragma once

#include <moreau/scene/polyhedral_world.hpp>
#include <moreau/scene/sphere_world.hpp>
