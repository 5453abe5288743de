// SPDX-License-Identifier: MIT
// Observers are called after each accepted step with read-only access to the world and the
// step's report: obs(const World&, const step_report&). `null_observer` is the empty model;
// moreau::integrate runs a loop with no callback bookkeeping when given none (STYLE.md §5.4).
#pragma once

#include <concepts>

#include <moreau/report/step_report.hpp>

namespace moreau {

template <class O, class World>
concept Observer = requires(O& o, const World& w, const step_report& r) { o(w, r); };

struct null_observer {
  template <class World> constexpr void operator()(const World&, const step_report&) const noexcept {}
};

}  // namespace moreau
