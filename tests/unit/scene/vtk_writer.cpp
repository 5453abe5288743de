// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <moreau/io/vtk.hpp>
#include <moreau/io/vtk_rings.hpp>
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
  // The values, read back: after step 11 (t = 11 ms) body 1 has moved 2 m/s · 11 ms along y,
  // which gravity does not touch, and still moves at 2 m/s; the radii are the bodies'.
  const auto numbers_after = [&](const std::string& key, std::size_t count) {
    std::istringstream at(text.str().substr(text.str().find(key) + key.size()));
    std::string skip;
    if (key.rfind("SCALARS", 0) == 0) at >> skip >> skip;  // LOOKUP_TABLE default
    std::vector<double> v(count);
    for (double& x : v) at >> x;
    return v;
  };
  const auto points = numbers_after("POINTS 2 double", 6);
  CHECK(points[0] == 0.0);
  CHECK(points[3] == 1.0);
  CHECK(points[4] == Approx(2 * 11e-3).epsilon(1e-8));  // 9 digits written
  CHECK(points[5] < 1.0);  // falling
  const auto radius = numbers_after("SCALARS radius double 1", 2);
  CHECK(radius[0] == 0.01);
  CHECK(radius[1] == 0.02);
  const auto velocity = numbers_after("VECTORS velocity double", 6);
  CHECK(velocity[4] == Approx(2.0).epsilon(1e-12));
  CHECK(velocity[5] == Approx(-9.81 * 11e-3).epsilon(1e-6));
  for (int k = 0; k < 3; ++k) std::filesystem::remove(prefix + "_00000" + std::to_string(k) + ".vtk");
}

// The target pressure field: a disc of ring cells (triangles around the axis, quads outside)
// on the target plane, each cell carrying its ring's pressure. Read back, the polygons tile
// the regular 8-gon of the outer radius (to the 9 digits written) and carry the ring values in ring order.
TEST_CASE("the ring field VTK tiles the disc and carries each ring's pressure", "[io][vtk]") {
  post::ring_pressure_profile profile;
  profile.inner_radius = {0.0, 1e-4, 2e-4};
  profile.outer_radius = {1e-4, 2e-4, 3e-4};
  profile.mean_pressure = {5e6, 3e6, 1e6};
  const std::vector<double> model = {4e6, 2.5e6, 0.5e6};
  const auto path = (std::filesystem::temp_directory_path() / "moreau_rings_test.vtk").string();
  constexpr int sectors = 8;
  io::write_ring_field_vtk(path, profile, model, {.centre = {0, 0, -0.01}, .sectors = sectors});

  std::ifstream in(path);
  std::string word;
  std::vector<vec3<double>> points;
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<double> pressure, fit;
  while (in >> word) {
    if (word == "POINTS") {
      std::size_t n;
      in >> n >> word;
      points.resize(n);
      for (auto& p : points) in >> p.x() >> p.y() >> p.z();
    } else if (word == "POLYGONS") {
      std::size_t n, size;
      in >> n >> size;
      polygons.resize(n);
      for (auto& polygon : polygons) {
        std::size_t k;
        in >> k;
        polygon.resize(k);
        for (auto& i : polygon) in >> i;
      }
    } else if (word == "SCALARS") {
      std::string name, type, lookup, table;
      int components;
      in >> name >> type >> components >> lookup >> table;
      std::vector<double>* target = name == "pressure_mpa" ? &pressure : name == "gaussian_fit_mpa" ? &fit : nullptr;
      for (std::size_t c = 0; c < polygons.size(); ++c) {
        double v;
        in >> v;
        if (target) target->push_back(v);
      }
    }
  }
  REQUIRE(points.size() == 1 + 3 * sectors);
  REQUIRE(polygons.size() == 3 * sectors);
  REQUIRE(pressure.size() == polygons.size());
  REQUIRE(fit.size() == polygons.size());
  double area = 0;
  for (const auto& polygon : polygons) {
    for (const std::size_t i : polygon) CHECK(points[i].z() == -0.01);
    for (std::size_t k = 0; k < polygon.size(); ++k) {  // shoelace, counter-clockwise → positive
      const auto& a = points[polygon[k]];
      const auto& b = points[polygon[(k + 1) % polygon.size()]];
      area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
  }
  const double octagon = 0.5 * sectors * 3e-4 * 3e-4 * std::sin(2 * math::pi<double> / sectors);
  CHECK(area == Approx(octagon).epsilon(1e-8));  // coordinates are written to 9 digits
  for (std::size_t c = 0; c < polygons.size(); ++c) {
    const std::size_t ring = c / sectors;
    CHECK(polygons[c].size() == (ring == 0 ? 3u : 4u));
    CHECK(pressure[c] == Approx(profile.mean_pressure[ring] * 1e-6));
    CHECK(fit[c] == Approx(model[ring] * 1e-6));
  }
  std::filesystem::remove(path);
}
