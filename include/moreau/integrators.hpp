// SPDX-License-Identifier: MIT
// Time integrators.
#pragma once

#include <moreau/integrators/concepts.hpp>
#include <moreau/integrators/explicit_integrators.hpp>
#include <moreau/integrators/moreau_jean.hpp>
