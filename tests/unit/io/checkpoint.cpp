// SPDX-License-Identifier: MIT
// Checkpoint files (io/checkpoint.hpp): a restart in this process continues the run bit for bit;
// a truncated file, any flipped byte, another Config or a world built otherwise is refused with
// an error naming the file, before the world changes. (Across processes: tests/restart/.)
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

#include <moreau/io/checkpoint.hpp>
#include <moreau/io/state_hash.hpp>
#include <moreau/moreau.hpp>

using namespace moreau;
using Catch::Matchers::Contains;

namespace {
struct frictionless_points : defaults<double> {
  using kinematics = translation_only;
  using contact_law = contact::frictionless;
};

template <class World> void build(World& w, double radius_scale = 1.0) {
  const auto m = w.add_material({.density = 2500});
  w.add(boundaries::plane<double>{}, m);
  split_mix64 rng(5);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        w.add_body(shapes::sphere<double>{radius_scale * (0.8e-3 + 0.2e-3 * rng.uniform())},
                   {.position = {2.2e-3 * i, 2.2e-3 * j, 1.1e-3 + 2.2e-3 * k}, .material = m});
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
void write_file(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(bytes.data(), std::streamsize(bytes.size()));
}

// A Verlet list keeps its pairs from step to step; the restored world builds a new one.
struct verlet_spheres : defaults<double> {
  using broad_phase = contact::verlet_list<>;
};

template <class Config = defaults<double>> struct checkpointed_run {
  std::string file = "moreau_test_checkpoint.bin";
  std::uint64_t continued_hash = 0;
  checkpointed_run() {
    world<Config> w;
    build(w);
    for (int k = 0; k < 30; ++k) w.step(1e-4);
    w.remove_bodies_if_not([&](std::size_t slot) { return w.bodies().id[slot] != 5; });
    for (int k = 0; k < 30; ++k) w.step(1e-4);
    io::write_checkpoint(w, file);
    for (int k = 0; k < 40; ++k) w.step(1e-4);
    continued_hash = io::state_hash(w);
  }
  ~checkpointed_run() { std::remove(file.c_str()); }
};
}  // namespace

TEST_CASE("a world restored from its checkpoint continues as the run did, bit for bit", "[io][checkpoint]") {
  const checkpointed_run<> run;
  world<defaults<double>> w;
  build(w);
  io::read_checkpoint(w, run.file);
  CHECK(w.body_count() == 63);  // body id 5 was removed before the checkpoint
  CHECK(w.step_count() == 60);
  CHECK(w.time() == Approx(60e-4));
  for (int k = 0; k < 40; ++k) w.step(1e-4);
  CHECK(io::state_hash(w) == run.continued_hash);
}

// A cloud drifting as a block at 2 m/s (no gravity) with a random spread of 0.2 m/s: the list
// outlives many steps while the bodies cross grid cells, so the pairs of the list built before
// the checkpoint come from the grid in another order than a fresh list's after the restart.
template <class World> void build_drifting_cloud(World& w) {
  const auto m = w.add_material({.density = 2500});
  split_mix64 rng(9);
  for (int k = 0; k < 4; ++k)
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) {
        const vec3<double> spread{rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5};
        w.add_body(shapes::sphere<double>{0.9e-3 + 0.1e-3 * rng.uniform()},
                   {.position = {2.05e-3 * i, 2.05e-3 * j, 2.05e-3 * k}, .velocity = vec3<double>(2, 1, 0) + 0.4 * spread,
                    .material = m});
      }
}

TEST_CASE("a world with a Verlet list restored from its checkpoint continues as the run did, bit for bit",
          "[io][checkpoint]") {
  const std::string file = "moreau_test_checkpoint_verlet.bin";
  world<verlet_spheres>::definition def;
  def.gravity = {0, 0, 0};
  std::uint64_t continued_hash = 0;
  std::size_t contacts = 0;
  {
    world<verlet_spheres> w(def);
    build_drifting_cloud(w);
    for (int k = 0; k < 60; ++k) w.step(1e-4);
    io::write_checkpoint(w, file);
    for (int k = 0; k < 60; ++k) contacts += w.step(1e-4).contacts;
    continued_hash = io::state_hash(w);
    CHECK(w.broad_phase().builds() < 30);  // the list was reused between builds
  }
  world<verlet_spheres> w(def);
  build_drifting_cloud(w);
  io::read_checkpoint(w, file);
  for (int k = 0; k < 60; ++k) w.step(1e-4);
  std::remove(file.c_str());
  CHECK(contacts > 600);  // the bodies collide: the contact order matters
  CHECK(io::state_hash(w) == continued_hash);
}

TEST_CASE("a checkpoint that is truncated or has any byte flipped is refused, the world untouched", "[io][checkpoint][bad_input]") {
  const checkpointed_run<> run;
  const std::string good = read_file(run.file);
  REQUIRE(good.size() > 1000);
  world<defaults<double>> w;
  build(w);
  const std::uint64_t before = io::state_hash(w);
  const std::string bad = "moreau_test_checkpoint_bad.bin";
  int refused = 0, cases = 0;
  const auto attempt = [&](const std::string& bytes) {
    ++cases;
    write_file(bad, bytes);
    try {
      io::read_checkpoint(w, bad);
    } catch (const moreau::error& e) {
      if (std::string(e.what()).find(bad) != std::string::npos) ++refused;
    }
  };
  // Every truncation length in the header and the first arrays, then every 97th.
  for (std::size_t n = 0; n < good.size(); n += n < 400 ? 1 : 97) attempt(good.substr(0, n));
  // 1 000 single-byte flips at random places (any bit pattern), and bytes appended.
  split_mix64 rng(17);
  for (int k = 0; k < 1000; ++k) {
    std::string bytes = good;
    const std::size_t at = std::size_t(rng() % bytes.size());
    bytes[at] = char(bytes[at] ^ char(1 + rng() % 255));
    attempt(bytes);
  }
  attempt(good + "x");
  std::remove(bad.c_str());
  CHECK(refused == cases);
  CHECK(io::state_hash(w) == before);
  CHECK(w.step_count() == 0);
}

TEST_CASE("a checkpoint of another Config, or of a world built otherwise, is refused with the reason", "[io][checkpoint][bad_input]") {
  const checkpointed_run<> run;
  world<frictionless_points> other;
  build(other);
  CHECK_THROWS_WITH(io::read_checkpoint(other, run.file), Contains("written by another Config") && Contains(run.file));
  world<defaults<double>> larger;
  build(larger, 1.01);
  CHECK_THROWS_WITH(io::read_checkpoint(larger, run.file), Contains("is not the checkpoint's"));
  world<defaults<double>> fewer;
  build(fewer);
  fewer.remove_bodies_if_not([](std::size_t slot) { return slot != 0; });
  CHECK_THROWS_WITH(io::read_checkpoint(fewer, run.file), Contains("holds 62 of the checkpoint's bodies"));
  world<defaults<double>> w;
  CHECK_THROWS_WITH(io::read_checkpoint(w, "no/such/checkpoint.bin"), Contains("cannot open the file"));
}
