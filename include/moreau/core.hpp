// SPDX-License-Identifier: MIT
// The "Eigen/Core" of Moreau: macros, version, Eigen aliases, the error type and type lists.
#pragma once

#include <moreau/core/absent.hpp>
#include <moreau/core/config.hpp>
#include <moreau/core/cone.hpp>
#include <moreau/core/error.hpp>
#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>
#include <moreau/core/type_list.hpp>
#include <moreau/core/version.hpp>
