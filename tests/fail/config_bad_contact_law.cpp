// SPDX-License-Identifier: MIT
// A type that is not a contact law in the contact_law slot: our sentence, not template noise.
#include <moreau/moreau.hpp>

struct not_a_law {};
struct bad_config : moreau::defaults<double> {
  using contact_law = not_a_law;
};

int main() { moreau::world<bad_config> w; }
