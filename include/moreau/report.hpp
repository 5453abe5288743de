// SPDX-License-Identifier: MIT
// Run reports: per-step cost and accuracy.
#pragma once

#include <moreau/report/run_report.hpp>
#include <moreau/report/solve_report.hpp>
#include <moreau/report/step_report.hpp>
