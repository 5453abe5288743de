// SPDX-License-Identifier: MIT
// The smallest Moreau user: include the core module, raise and catch moreau::error, print the version.
#include <moreau/core.hpp>

#include <iostream>

int main() {
  try {
    moreau::require_positive(-1.0, "moreau_consumer::main", "radius");
    std::cerr << "moreau::require_positive accepted -1\n";
    return 1;
  } catch (const moreau::error& e) {
    std::cout << "caught moreau::error: " << e.what() << '\n';
  }
  const moreau::vec3<double> v(1.0, 2.0, 2.0);
  if (v.norm() != 3.0) return 1;
  std::cout << "moreau " << MOREAU_VERSION_STRING << '\n';
  return 0;
}
