// SPDX-License-Identifier: MIT
// Contact laws: contracts, the non-smooth models and the material table.
#pragma once

#include <moreau/contact/laws/compliant_force.hpp>
#include <moreau/contact/laws/concepts.hpp>
#include <moreau/contact/laws/frictionless.hpp>
#include <moreau/contact/laws/hertz_mindlin.hpp>
#include <moreau/contact/laws/impact.hpp>
#include <moreau/contact/laws/linear_spring_dashpot.hpp>
#include <moreau/contact/laws/material_table.hpp>
#include <moreau/contact/laws/signorini_coulomb.hpp>
