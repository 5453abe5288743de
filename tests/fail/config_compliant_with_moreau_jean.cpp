// SPDX-License-Identifier: MIT
// A compliant (penalty) law cannot be stepped by the event-capturing Moreau–Jean scheme.
#include <moreau/moreau.hpp>

struct soft_nscd : moreau::defaults<double> {
  using contact_law = moreau::contact::hertz_mindlin;
};

int main() { moreau::world<soft_nscd> w; }
