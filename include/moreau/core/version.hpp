// SPDX-License-Identifier: MIT
// Library version, kept equal to project(VERSION) in CMakeLists.txt (a test checks it).
#pragma once

#define MOREAU_VERSION_MAJOR 0
#define MOREAU_VERSION_MINOR 1
#define MOREAU_VERSION_PATCH 0
#define MOREAU_VERSION_STRING "0.1.0"

namespace moreau {
inline constexpr int version_major = MOREAU_VERSION_MAJOR;
inline constexpr int version_minor = MOREAU_VERSION_MINOR;
inline constexpr int version_patch = MOREAU_VERSION_PATCH;
}  // namespace moreau
