// SPDX-License-Identifier: MIT
// Particle shapes: the Shape contract and its models.
#pragma once

#include <moreau/shapes/concepts.hpp>
#include <moreau/shapes/convex_polyhedron.hpp>
#include <moreau/shapes/sphere.hpp>
