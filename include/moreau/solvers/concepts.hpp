// SPDX-License-Identifier: MIT
// Contract of a one-step contact solver (DESIGN.md §2) and what it reports.
//
// | Associated / expression        | Semantics                                                  |
// |--------------------------------|------------------------------------------------------------|
// | `S::parameters`                | runtime numbers (tolerance, iteration caps), an aggregate  |
// | `S::order`                     | contact order policy (`order::fixed`, `order::shuffled`)   |
// | `s.solve(problem, params)`     | → solve_report; leaves impulses satisfying the law within the tolerance of its criterion, or says it did not converge; never allocates |
#pragma once

#include <concepts>

#include <moreau/report/solve_report.hpp>

namespace moreau {

namespace detail {
template <class S> concept has_solver_parameters = requires {
  typename S::parameters;
  typename S::order;
};
}  // namespace detail

/// A solver type usable for non-smooth laws (the per-law check is in scene/concepts.hpp).
template <class S> concept ContactSolver = detail::has_solver_parameters<S>;

}  // namespace moreau
