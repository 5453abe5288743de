// SPDX-License-Identifier: MIT
// Contact detection: broad phase and narrow-phase kernels.
#pragma once

#include <moreau/contact/detection/concepts.hpp>
#include <moreau/contact/detection/polyhedron_contacts.hpp>
#include <moreau/contact/detection/sphere_contacts.hpp>
#include <moreau/contact/detection/uniform_grid.hpp>
#include <moreau/contact/detection/verlet_list.hpp>
