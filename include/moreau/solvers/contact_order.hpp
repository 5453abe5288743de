// SPDX-License-Identifier: MIT
// Contact order policies of Gauss–Seidel sweeps. A random order each step (LMGC90 "quick
// scramble") avoids the bias of a fixed sweep direction in dense packings; the order is
// drawn from the solver's seed and the step index, so runs are reproducible.
#pragma once

namespace moreau::solvers::order {

/// Contacts in detection order (grid order): deterministic, cache friendly.
struct fixed {
  static constexpr bool is_shuffled = false;
};

/// A fresh Fisher–Yates permutation every step, from the solver's seed.
struct shuffled {
  static constexpr bool is_shuffled = true;
};

}  // namespace moreau::solvers::order
