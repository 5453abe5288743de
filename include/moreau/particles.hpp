// SPDX-License-Identifier: MIT
// Bodies: kinematics policies and struct-of-arrays storage.
#pragma once

#include <moreau/particles/body_store.hpp>
#include <moreau/particles/concepts.hpp>
#include <moreau/particles/kinematics.hpp>
