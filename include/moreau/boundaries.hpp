// SPDX-License-Identifier: MIT
// Fixed walls: the Boundary contract, planes and inner tube walls.
#pragma once

#include <moreau/boundaries/concepts.hpp>
#include <moreau/boundaries/cylinder.hpp>
#include <moreau/boundaries/plane.hpp>
