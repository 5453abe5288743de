// SPDX-License-Identifier: MIT
// A drag slot that does not declare `enabled` and `parameters`.
#include <moreau/moreau.hpp>

struct wind {};
struct bad_config : moreau::defaults<double> {
  using drag = wind;
};

int main() { moreau::world<bad_config> w; }
