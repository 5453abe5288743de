// SPDX-License-Identifier: MIT
// No fluid: the null drag model. The drag pass does not exist in the compiled step.
#pragma once

#include <moreau/drag/concepts.hpp>

namespace moreau::drag {

struct none {
  static constexpr bool enabled = false;
  struct parameters {};
};

static_assert(DragModel<none>);

}  // namespace moreau::drag
