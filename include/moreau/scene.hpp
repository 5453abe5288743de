// SPDX-License-Identifier: MIT
// The composition root: configuration checks, defaults, the world, observers, the driver.
#pragma once

#include <moreau/scene/concepts.hpp>
#include <moreau/scene/defaults.hpp>
#include <moreau/scene/integrate.hpp>
#include <moreau/scene/observers.hpp>
#include <moreau/scene/world.hpp>
