// SPDX-License-Identifier: MIT
#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include <moreau/contact/contact_set.hpp>

namespace {
constexpr std::uint32_t wall = 0x80000000u;
using set_type = moreau::contact::contact_set<double>;  // the memory: one number, to follow
}  // namespace

TEST_CASE("contact_set in record order: the lookup by body finds each pair's entry", "[contact][contact_set]") {
  set_type s;
  s.lay_out_in_order(5);
  s[0] = {2, 3, 0.5};
  s[1] = {0, 1, 1.5};
  s[2] = {2, wall | 0, 2.5};
  s[3] = {0, 2, 3.5};
  s[4] = {1, wall | 1, 4.5};
  s.index(4);
  REQUIRE(s.find(0, 1) != nullptr);
  CHECK(s.find(0, 1)->memory == 1.5);
  CHECK(s.find(0, 2)->memory == 3.5);
  CHECK(s.find(2, 3)->memory == 0.5);
  CHECK(s.find(2, wall | 0)->memory == 2.5);
  CHECK(s.find(1, wall | 1)->memory == 4.5);
  CHECK(s.find(1, 2) == nullptr);     // (1, 2) was not in contact
  CHECK(s.find(3, 2) == nullptr);     // a pair is kept under its first body only
  CHECK(s.find(2, wall | 1) == nullptr);
  std::vector<double> of_two;  // written order within a body
  s.for_each_of_body(2, [&](std::uint32_t, const set_type::entry& e) { of_two.push_back(e.memory); });
  CHECK(of_two == std::vector<double>{0.5, 2.5});
}

TEST_CASE("contact_set in body order: rank hint, empty slots, bodies added later", "[contact][contact_set]") {
  set_type s;
  // Bodies 0, 1, 2 own slots [0, 2), [2, 2), [2, 5); slot 3's contact was left out by the law.
  const std::vector<std::uint32_t> start{0, 2, 2, 5};
  const std::vector<std::uint32_t> unused{3};
  s.lay_out_by_body(start, 5, unused);
  s[0] = {0, 1, 1.0};
  s[1] = {0, wall, 2.0};
  s[2] = {2, 4, 3.0};
  s[4] = {2, 5, 5.0};
  s.index(6);  // three bodies added since: no entries
  CHECK(s.laid_out_by_body());
  CHECK(s.find(0, wall, 1)->memory == 2.0);  // the rank's entry
  CHECK(s.find(0, wall, 0)->memory == 2.0);  // a wrong rank: found by the scan
  CHECK(s.find(2, 5, 2)->memory == 5.0);
  CHECK(s.find(2, 4, 7)->memory == 3.0);     // rank past the body's range
  CHECK(s.find(1, 2) == nullptr);
  CHECK(s.find(5, 0) == nullptr);
}

TEST_CASE("contact_set renumbering keeps the kept bodies' entries and turns flipped pairs", "[contact][contact_set]") {
  set_type s;
  s.lay_out_in_order(5);
  s[0] = {0, 1, 1.0};
  s[1] = {1, 3, 2.0};
  s[2] = {2, wall, 3.0};
  s[3] = {0, 3, 4.0};
  s[4] = {1, set_type::empty, 9.0};  // an empty slot is dropped
  // Body 0 removed; the others renumbered 1 → 2, 2 → 0, 3 → 1 (a spatial sort after a removal).
  constexpr std::uint32_t removed = 0xFFFFFFFFu;
  const std::vector<std::uint32_t> new_slot{removed, 2, 0, 1};
  int flips = 0;
  s.renumber(new_slot, removed, wall, [&](set_type::entry& e) {
    ++flips;
    std::swap(e.a, e.partner);
    e.memory = -e.memory;
  });
  CHECK(!s.laid_out_by_body());
  REQUIRE(s.size() == 2);
  CHECK(flips == 1);  // (1, 3) became (2, 1): seen from body 1 now
  s.index(3);
  REQUIRE(s.find(1, 2) != nullptr);
  CHECK(s.find(1, 2)->memory == -2.0);
  CHECK(s.find(0, wall)->memory == 3.0);
  CHECK(s.find(2, 1) == nullptr);
}
