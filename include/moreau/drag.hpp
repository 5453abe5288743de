// SPDX-License-Identifier: MIT
// Fluid → particle forces.
#pragma once

#include <moreau/drag/concepts.hpp>
#include <moreau/drag/none.hpp>
