// SPDX-License-Identifier: MIT
// Contacts: laws, detection, the local problem.
#pragma once

#include <moreau/contact/contact_problem.hpp>
#include <moreau/contact/contact_record.hpp>
#include <moreau/contact/detection.hpp>
#include <moreau/contact/laws.hpp>
#include <moreau/contact/local_problem.hpp>
#include <moreau/contact/rigid_contact_problem.hpp>
#include <moreau/contact/step_assembly.hpp>
