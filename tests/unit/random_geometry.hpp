// SPDX-License-Identifier: MIT
// Seeded random directions and rotations for the property tests of the geometry kernels.
#pragma once

#include <cmath>

#include <moreau/core/math.hpp>
#include <moreau/core/random.hpp>

namespace moreau::test {

/// Uniform on the unit sphere (Archimedes: z uniform in [−1, 1], azimuth uniform).
inline vec3<double> random_unit(split_mix64& rng) {
  const double z = 2 * rng.uniform() - 1, phi = 2 * math::pi<double> * rng.uniform();
  const double rho = std::sqrt(1 - z * z);
  return {rho * std::cos(phi), rho * std::sin(phi), z};
}

/// A rotation by an angle uniform in [0, π) about a uniform axis.
inline quat<double> random_rotation(split_mix64& rng) {
  return quat<double>(Eigen::AngleAxis<double>(math::pi<double> * rng.uniform(), random_unit(rng)));
}

}  // namespace moreau::test
