// SPDX-License-Identifier: MIT
// One-step contact solvers and their convergence criteria.
#pragma once

#include <moreau/solvers/accelerated_gauss_seidel.hpp>
#include <moreau/solvers/admm.hpp>
#include <moreau/solvers/automatic.hpp>
#include <moreau/solvers/concepts.hpp>
#include <moreau/solvers/contact_order.hpp>
#include <moreau/solvers/block_gauss_seidel.hpp>
#include <moreau/solvers/convergence.hpp>
#include <moreau/solvers/delassus_operator.hpp>
#include <moreau/solvers/local_problem.hpp>
#include <moreau/solvers/local_solve.hpp>
#include <moreau/solvers/nonlinear_gauss_seidel.hpp>
#include <moreau/solvers/projected_jacobi.hpp>
