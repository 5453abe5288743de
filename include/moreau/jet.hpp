// SPDX-License-Identifier: MIT
// The abrasive water-jet model (Laniel et al. 2017, MODEL.md): granulometry, deposit, phases,
// the run, the target sensor and the analysis.
#pragma once

#include <moreau/jet/abrasive_jet.hpp>
#include <moreau/jet/deposit.hpp>
#include <moreau/jet/granulometry.hpp>
#include <moreau/jet/impact_diagnostics.hpp>
#include <moreau/jet/phases.hpp>
#include <moreau/jet/polyhedral_jet.hpp>
#include <moreau/jet/target_field_vtk.hpp>
#include <moreau/jet/target_sensor.hpp>
