// SPDX-License-Identifier: MIT
// Bodies: kinematics policies, struct-of-arrays storage, and sample generation (size
// distributions, geometric deposit).
#pragma once

#include <moreau/particles/body_store.hpp>
#include <moreau/particles/concepts.hpp>
#include <moreau/particles/generation/deposit.hpp>
#include <moreau/particles/generation/size_distributions.hpp>
#include <moreau/particles/kinematics.hpp>
