// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <moreau/io/vtk.hpp>
#include <moreau/moreau.hpp>

using namespace moreau;

// The VTK observer writes one legacy polydata file every n steps, with one point per body
// and its radius, material and velocity.
TEST_CASE("the VTK writer writes every n-th step with all bodies", "[io][vtk]") {
  world<defaults<double>> w;
  const auto m = w.add_material({.density = 1000});
  w.add_body({0.01}, {.position = {0, 0, 1}, .material = m});
  w.add_body({0.02}, {.position = {1, 0, 1}, .velocity = {0, 2, 0}, .material = m});
  const auto prefix = (std::filesystem::temp_directory_path() / "moreau_vtk_test").string();
  io::vtk_writer vtk({.prefix = prefix, .every_n_steps = 5});
  integrate(w, 1e-3, 1.2e-2, vtk);  // 12 steps: files after steps 1, 6, 11
  CHECK(vtk.files_written() == 3);
  std::ifstream in(prefix + "_000002.vtk");
  std::stringstream text;
  text << in.rdbuf();
  CHECK_THAT(text.str(), Catch::Matchers::Contains("POINTS 2 double"));
  CHECK_THAT(text.str(), Catch::Matchers::Contains("SCALARS radius double 1"));
  CHECK_THAT(text.str(), Catch::Matchers::Contains("VECTORS velocity double"));
  for (int k = 0; k < 3; ++k) std::filesystem::remove(prefix + "_00000" + std::to_string(k) + ".vtk");
}
