// SPDX-License-Identifier: MIT
// Umbrella header: everything of Moreau.
#pragma once

#include <moreau/boundaries.hpp>
#include <moreau/contact.hpp>
#include <moreau/core.hpp>
#include <moreau/drag.hpp>
#include <moreau/integrators.hpp>
#include <moreau/particles.hpp>
#include <moreau/report.hpp>
#include <moreau/scene.hpp>
#include <moreau/shapes.hpp>
#include <moreau/solvers.hpp>
