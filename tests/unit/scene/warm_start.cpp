// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include <moreau/moreau.hpp>

using namespace moreau;

namespace {
struct fixed_order : defaults<double> {
  using solver = solvers::nonlinear_gauss_seidel<solvers::criteria::qm16, solvers::order::fixed>;
};

// World impulse of every contact on the body of smaller id, keyed by the pair of ids (a wall:
// the complement of its key), so that it survives renumbering.
template <class W> std::map<std::pair<std::uint64_t, std::uint64_t>, vec3<double>> impulses_by_ids(const W& w) {
  std::map<std::pair<std::uint64_t, std::uint64_t>, vec3<double>> out;
  for (std::size_t k = 0; k < w.contacts().size(); ++k) {
    const auto& info = w.contact_infos()[k];
    const vec3<double> p = W::world_impulse(w.contacts()[k]);
    const std::uint64_t ia = w.bodies().id[info.a];
    const bool wall = (info.partner & W::wall_bit) != 0;
    const std::uint64_t ib = wall ? ~std::uint64_t(info.partner) : w.bodies().id[info.partner];
    if (ia < ib) out[{ia, ib}] = p; else out[{ib, ia}] = -p;
  }
  return out;
}
}  // namespace

// A persistent contact starts from last step's impulse: a resting sphere needs one check
// block at most once warm, and the tangent frame of a sliding contact stays the same.
TEST_CASE("persistent contacts are warm-started with a continuous frame", "[scene][warm_start]") {
  world<fixed_order> w{{.contact_law = {.friction = 0.1}, .solver = {.tolerance = 1e-10, .sweeps_per_check = 1}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  w.add_body({0.01}, {.position = {0, 0, 0.01}, .velocity = {0.3, 0.1, 0}, .material = m});
  w.step(1e-4);
  REQUIRE(w.contacts().size() == 1);
  const vec3<double> t0 = w.contacts()[0].tangent.t;
  const double pn0 = w.contacts()[0].impulse[0];
  for (int k = 0; k < 20; ++k) {
    const auto& rep = w.step(1e-4);
    REQUIRE(rep.contacts == 1);
    CHECK(rep.solver.iterations == 1);  // warm start is already the answer
    CHECK((w.contacts()[0].tangent.t - t0).norm() < 1e-15);
    CHECK(w.contacts()[0].impulse[0] == Approx(pn0).epsilon(1e-12));
  }
}

// Removing bodies keeps the others' warm start: the remaining contacts of a column stay
// converged from the first sweep, and identities survive.
TEST_CASE("removing bodies keeps the warm start of the others", "[scene][warm_start]") {
  world<fixed_order> w{{.solver = {.tolerance = 1e-9, .sweeps_per_check = 1, .max_checks = 10000}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  const double r = 0.01;
  std::vector<std::uint64_t> ids;
  for (int i = 0; i < 6; ++i) ids.push_back(w.add_body({r}, {.position = {0.05 * i, 0, r}, .material = m}));
  for (int k = 0; k < 5; ++k) w.step(1e-3);
  const std::size_t removed = w.remove_bodies_if_not([&](std::size_t slot) { return slot % 2 == 0; });
  CHECK(removed == 3);
  REQUIRE(w.body_count() == 3);
  CHECK(w.bodies().id[1] == ids[2]);
  const auto& rep = w.step(1e-3);
  CHECK(rep.contacts == 3);
  CHECK(rep.solver.iterations == 1);
}

// Reproducibility: the shuffled order is drawn from the seed, so the same run twice gives
// bitwise-identical states, and another seed gives another (still valid) order.
TEST_CASE("runs are reproducible from the solver seed", "[scene][determinism]") {
  const auto run = [](std::uint64_t seed) {
    world<defaults<double>> w{{.solver = {.tolerance = 1e-3, .sweeps_per_check = 2, .seed = seed}}};
    const auto m = w.add_material({.density = 1000});
    w.add(boundaries::plane<double>{}, m);
    split_mix64 rng(1);
    for (int i = 0; i < 60; ++i)
      w.add_body({0.01}, {.position = {0.1 * rng.uniform(), 0.1 * rng.uniform(), 0.01 + 0.05 * rng.uniform()},
                          .material = m});
    for (int k = 0; k < 200; ++k) w.step(5e-4);
    return w.bodies().position;
  };
  const auto a = run(1), b = run(1), c = run(2);
  CHECK(a == b);
  CHECK(a != c);  // the seed is used: a solver that ignored it would give c == a
}

// Sorting the slots along a Morton curve keeps every body's state and the warm start of its
// contacts, also for pairs whose slots change order (their memory is then seen from the
// other body: (p_n, p_t, −p_s) with t reversed). A frictional arch of three spheres, the top
// one on two bottom ones that only floor friction and rolling resistance at the top keep
// apart, carries tangential impulses on every contact: after the sort the first step is
// still converged at 1e-10 in one sweep, with the same impulses.
TEST_CASE("sorting the bodies in space keeps states and warm start", "[scene][warm_start]") {
  world<fixed_order> w{{.contact_law = {.friction = 0.9},
                        .solver = {.tolerance = 1e-10, .sweeps_per_check = 1, .max_checks = 100000}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  const double r = 0.01, half_span = 1.25 * r;  // bottom spheres 0.5 r apart
  const double top_z = r + std::sqrt(4 * r * r - half_span * half_span);
  // The arch stands in a vertical plane at 35° to x, so that the tangential impulses have
  // components along both tangents of the frame.
  const vec3<double> along = half_span * vec3<double>(std::cos(0.61), std::sin(0.61), 0);
  const auto right = w.add_body({r}, {.position = along + vec3<double>(0, 0, r), .material = m});
  const auto top = w.add_body({r}, {.position = {0, 0, top_z}, .material = m});
  const auto left = w.add_body({r}, {.position = -along + vec3<double>(0, 0, r), .material = m});
  const double dt = 1e-4;
  int settled = 0;
  for (int k = 0; k < 5000 && settled < 5; ++k) settled = w.step(dt).solver.iterations == 1 ? settled + 1 : 0;
  REQUIRE(settled == 5);
  REQUIRE(w.contacts().size() == 4);

  const auto before = impulses_by_ids(w);
  for (const auto& [pair, p] : before) CHECK(p.norm() > 0);
  for (const auto& c : w.contacts()) CHECK(std::min(std::abs(c.impulse[1]), std::abs(c.impulse[2])) > 1e-3 * c.impulse[0]);
  std::map<std::uint64_t, vec3<double>> position;
  for (std::size_t i = 0; i < 3; ++i) position[w.bodies().id[i]] = w.bodies().position[i];

  w.sort_bodies_spatially();
  // Cells of 2r from the lowest corner: left and top in cell 0 (they keep their relative
  // order), right in cell (1, 0, 0). Right moves from slot 0 to slot 2, so the right–top pair,
  // listed as (right, top) before, is (top, right) now and its memory is flipped.
  CHECK(w.bodies().id[0] == top);
  CHECK(w.bodies().id[1] == left);
  CHECK(w.bodies().id[2] == right);
  for (std::size_t i = 0; i < 3; ++i) CHECK(w.bodies().position[i] == position[w.bodies().id[i]]);

  const auto& rep = w.step(dt);
  CHECK(rep.contacts == 4);
  CHECK(rep.solver.iterations == 1);
  const auto after = impulses_by_ids(w);
  REQUIRE(after.size() == before.size());
  for (const auto& [pair, p] : before) CHECK((after.at(pair) - p).norm() < 1e-9 * p.norm());
}

namespace {
// The step report's interpenetration, recomputed from the solved contacts: g_end = g_m + θΔt u_n
// with u_n from the bodies' velocities at the end of the step, relative to the local radius.
template <class W> void check_interpenetration_report(const W& w, double dt) {
  const step_report& rep = w.last_report();
  const double theta = w.parameters().integrator.theta;
  double max_ratio = 0, sum_ratio = 0;
  for (std::size_t k = 0; k < w.contacts().size(); ++k) {
    const auto& c = w.contacts()[k];
    const auto& info = w.contact_infos()[k];
    const bool wall = (info.partner & W::wall_bit) != 0;
    const vec3<double> vb = wall ? vec3<double>::Zero() : w.bodies().velocity[info.partner];
    const double g_end = info.gap + theta * dt * (w.bodies().velocity[info.a] - vb).dot(c.normal);
    const double ratio = std::max(0.0, -g_end) / info.local_radius;
    max_ratio = std::max(max_ratio, ratio);
    sum_ratio += ratio;
  }
  REQUIRE(rep.contacts == w.contacts().size());
  CHECK(max_ratio > 0);
  CHECK(rep.max_interpenetration == Approx(max_ratio).epsilon(1e-12));
  CHECK(rep.mean_interpenetration == Approx(sum_ratio / double(rep.contacts)).epsilon(1e-12));
}
}  // namespace

// The solver's checks hand the world each contact's local velocity, and only the last check
// sees the solved state: the warm-start memory and the interpenetration of the report must come
// from it, not from an earlier check. A pile of spheres lands on a plane, solved to 1e-12 with
// a check after every sweep, so that a landing step takes many checks and the impulses change
// from one to the next. The report's interpenetration is recomputed from the solved contacts;
// the next step, relaxed by ω = 1e-9 and cut to one sweep, leaves each impulse where its warm
// start put it, so it shows the memory: the impulses of the last check. A twin run cut to its
// first check at that step solves to other impulses, so the comparison can tell them apart.
TEST_CASE("warm start and interpenetration come from the solver's last check", "[scene][warm_start]") {
  using W = world<fixed_order>;
  const auto make = [] {
    W w{{.contact_law = {.friction = 0.4},
         .solver = {.tolerance = 1e-12, .sweeps_per_check = 1, .max_checks = 100000}}};
    const auto m = w.add_material({.density = 1000});
    w.add(boundaries::plane<double>{}, m);
    split_mix64 rng(7);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        for (int l = 0; l < 3; ++l)
          w.add_body({0.01 * (0.8 + 0.4 * rng.uniform())},
                     {.position = {0.025 * i + 0.004 * rng.uniform(), 0.025 * j + 0.004 * rng.uniform(),
                                   0.013 + 0.025 * l},
                      .material = m});
    return w;
  };
  using key = std::pair<std::uint32_t, std::uint32_t>;
  const auto impulses = [](const W& w) {
    std::map<key, vec3<double>> out;
    for (std::size_t k = 0; k < w.contacts().size(); ++k)
      out[{w.contact_infos()[k].a, w.contact_infos()[k].partner}] = w.contacts()[k].impulse;
    return out;
  };
  const double dt = 1e-3;  // coarse: the landings take many checks (the test is about bookkeeping)
  W w = make(), first_check_only = make();
  // Once the pile has formed, a step that needs many checks and leaves a contact interpenetrating.
  int steps = 0;
  for (; steps < 300; ++steps) {
    const auto& rep = w.step(dt);
    if (steps >= 50 && rep.solver.checks >= 5 && rep.contacts >= 20 && rep.max_interpenetration > 0) break;
    first_check_only.step(dt);
  }
  REQUIRE(steps < 300);

  check_interpenetration_report(w, dt);

  const auto solved = impulses(w);
  first_check_only.parameters().solver.max_checks = 1;
  first_check_only.step(dt);
  const auto at_first_check = impulses(first_check_only);
  double largest_difference = 0;
  double largest_impulse = 0;
  for (const auto& [pair, p] : solved) largest_impulse = std::max(largest_impulse, p.norm());
  for (const auto& [pair, p] : solved)
    if (at_first_check.count(pair) && p.norm() > 1e-3 * largest_impulse)
      largest_difference = std::max(largest_difference, (at_first_check.at(pair) - p).norm() / p.norm());
  CHECK(largest_difference > 1e-4);

  w.parameters().solver.relaxation = 1e-9;
  w.parameters().solver.max_checks = 1;
  w.step(dt);
  const auto warm = impulses(w);
  int persistent = 0;
  for (const auto& [pair, p] : solved) {
    if (!warm.count(pair) || p.norm() == 0) continue;
    ++persistent;
    CHECK((warm.at(pair) - p).norm() < 1e-7 * p.norm() + 1e-12 * largest_impulse);
  }
  CHECK(persistent >= 10);
}

// A solver whose checks do not visit the contacts (projected Jacobi) gets the separate pass
// after the solve instead: the same report, from the same solved velocities.
TEST_CASE("interpenetration is reported without a visiting solver too", "[scene][warm_start]") {
  struct jacobi_config : defaults<double> {
    using solver = solvers::projected_jacobi<>;
  };
  world<jacobi_config> w{
      {.solver = {.tolerance = 1e-6, .sweeps_per_check = 10, .max_checks = 1000, .relaxation = 0.5}}};
  const auto m = w.add_material({.density = 1000});
  w.add(boundaries::plane<double>{}, m);
  for (int i = 0; i < 5; ++i)
    w.add_body({0.01}, {.position = {0.03 * i, 0, 0.0099}, .velocity = {0, 0, -0.5}, .material = m});
  const double dt = 1e-3;
  const auto& rep = w.step(dt);
  REQUIRE(rep.contacts == 5);
  check_interpenetration_report(w, dt);
}

// Past `solvers::order::shuffle_tile` detected contacts the shuffle sorts them by body, and
// the world lays the memory out in that order instead of the records' (one slot per detected
// contact; a slot the law leaves out is marked empty). Every persistent contact must still
// find its own impulse, after a removal (which renumbers the memory) and after an addition
// (a body the memory does not know). A square layer of 40 × 40 spheres on a floor, pushed
// against a wall by gravity tilted along x: the chains along x carry growing impulses, and
// the rows along y stand 2 % of r apart, inside the alert distance, so Newton's law leaves
// those 1 560 detected pairs out: 4 760 detected contacts, 3 200 in the problem.
TEST_CASE("the warm start laid out in body order finds every contact's impulse", "[scene][warm_start]") {
  using W = world<defaults<double>>;
  // The contacts start closed by 1e-6 r, so that none opens by round-off (Newton's law would
  // then leave it out of the step); the law does not push overlaps apart.
  const double r = 0.01, overlap = 1e-8;
  W w{{.gravity = {-2.0, 0.0, -9.81},
       .contact_law = {.friction = 0.3, .form = contact::impact::newton},
       .solver = {.tolerance = 1e-8, .sweeps_per_check = 10, .max_checks = 1000}}};
  const auto m = w.add_material({.density = 1000});
  const auto floor = w.add(boundaries::plane<double>{}, m);
  w.add(boundaries::plane<double>{.point = {-r, 0, 0}, .normal = {1, 0, 0}}, m);
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      w.add_body({r}, {.position = {(2 * r - overlap) * i - overlap, 2.02 * r * j, r - overlap}, .material = m});
  const double dt = 1e-4;
  for (int k = 0; k < 20; ++k) w.step(dt);
  REQUIRE(w.last_report().contacts == 3200);

  // One sweep relaxed by ω = 1e-9 leaves each impulse where its warm start put it.
  const auto relaxed_step = [&] {
    auto& s = w.parameters().solver;
    const auto solved = s;
    s.relaxation = 1e-9;
    s.sweeps_per_check = 1;
    s.max_checks = 1;
    w.step(dt);
    s = solved;
  };
  const auto check_kept = [](const auto& before, const auto& after) {
    double largest = 0;
    for (const auto& [pair, p] : before) largest = std::max(largest, p.norm());
    int kept = 0;
    for (const auto& [pair, p] : after) {
      const auto it = before.find(pair);
      if (it == before.end()) continue;
      ++kept;
      CHECK((p - it->second).norm() < 1e-7 * it->second.norm() + 1e-12 * largest);
    }
    return kept;
  };
  const auto solved = impulses_by_ids(w);
  double chain_max = 0;  // the chains along x are loaded
  for (const auto& [pair, p] : solved) chain_max = std::max(chain_max, std::abs(p.x()));
  CHECK(chain_max > 0.1 * 2.0 * (1000 * 4.0 / 3.0 * math::pi<double> * r * r * r) * dt);
  relaxed_step();
  CHECK(check_kept(solved, impulses_by_ids(w)) == 3200);

  // A contact that opens leaves the problem, and its slot is marked empty: closed again two
  // steps later, it starts from zero, not from the impulse its slot held before it opened.
  const std::uint32_t a = 20 * 40 + 20, b = 21 * 40 + 20;  // neighbours along x, mid-chain
  const auto normal_impulse_ab = [&]() -> std::optional<double> {
    for (std::size_t k = 0; k < w.contacts().size(); ++k)
      if (w.contact_infos()[k].a == a && w.contact_infos()[k].partner == b) return w.contacts()[k].impulse[0];
    return std::nullopt;
  };
  const auto quench = [&] {
    for (auto& v : w.bodies().velocity) v.setZero();
    for (auto& v : w.bodies().angular_velocity) v.setZero();
    w.bodies_changed();
  };
  w.step(dt);
  const auto loaded = normal_impulse_ab();
  REQUIRE(loaded);
  REQUIRE(*loaded > 0);
  const vec3<double> home = w.bodies().position[b];
  w.bodies().position[b].x() += 0.01 * r;  // a gap of 1 % of r, inside the alert distance
  quench();
  w.step(dt);
  CHECK(!normal_impulse_ab());
  w.bodies().position[b] = home;
  quench();
  relaxed_step();
  const auto reclosed = normal_impulse_ab();
  REQUIRE(reclosed);
  CHECK(std::abs(*reclosed) < 1e-6 * *loaded);

  // A new contact listed among a body's others: a sphere set on top of a body is a candidate of
  // the cell above, which the grid visits before any neighbour in a later cell, and the floor
  // comes after all pairs. Those contacts move one place down the body's list: the entry at
  // their old place (tried first) is another contact's, and they must be found past it.
  w.step(dt);
  const auto before_top = impulses_by_ids(w);
  // The body with the most loaded contacts listed under it (a chain at +x and the floor).
  const auto loaded_under = [&](std::size_t body) {
    int n = 0;
    for (std::size_t k = 0; k < w.contacts().size(); ++k)
      if (w.contact_infos()[k].a == body && w.contacts()[k].impulse.norm() > 1e-6 * chain_max) ++n;
    return n;
  };
  std::size_t centre = 0;
  for (std::size_t i = 1; i < w.body_count(); ++i)
    if (loaded_under(i) > loaded_under(centre)) centre = i;
  const int loaded_before = loaded_under(centre);
  REQUIRE(loaded_before >= 2);
  w.add_body({r}, {.position = w.bodies().position[centre] + vec3<double>{0, 0, 2 * r - overlap}, .material = m});
  relaxed_step();
  CHECK(check_kept(before_top, impulses_by_ids(w)) == int(before_top.size()));
  CHECK(loaded_under(centre) == loaded_before);  // the new contact starts from zero

  // Removal: one body in twenty, and its contacts with it (the 4 5xx detected contacts left
  // still fill more than one shuffle tile, so the memory is laid out by body again after it).
  w.step(dt);
  const auto before_removal = impulses_by_ids(w);
  const std::size_t removed = w.remove_bodies_if_not([](std::size_t slot) { return slot % 20 != 3; });
  REQUIRE(removed == 80);
  w.step(dt);  // from the memory in record order, then laid out by body again
  const auto after_removal = impulses_by_ids(w);
  relaxed_step();
  CHECK(check_kept(after_removal, impulses_by_ids(w)) > int(0.95 * double(after_removal.size())));
  int persistent = 0;
  for (const auto& [pair, p] : after_removal) persistent += before_removal.count(pair) ? 1 : 0;
  CHECK(persistent > 2500);

  // Addition: a sphere on the floor away from the layer, in a slot the memory has no start for.
  w.step(dt);
  const auto before_addition = impulses_by_ids(w);
  w.add_body({r}, {.position = {20 * r, 2.02 * r * 45, r}, .material = m});
  const std::uint32_t added = static_cast<std::uint32_t>(w.body_count() - 1);
  relaxed_step();
  CHECK(check_kept(before_addition, impulses_by_ids(w)) == int(before_addition.size()));
  int on_floor = 0;
  for (std::size_t k = 0; k < w.contacts().size(); ++k) {
    if (w.contact_infos()[k].a != added) continue;
    REQUIRE(w.touches(k, floor));
    ++on_floor;
    CHECK(std::abs(w.contacts()[k].impulse[0]) < 1e-6 * 9.81 * dt / w.bodies().inverse_mass[added]);  // no warm start
  }
  CHECK(on_floor == 1);
}
