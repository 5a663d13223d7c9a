// core/team.hpp: the static shares, and a team's runs and barriers against a serial
// computation of the same result (every thread's writes must be complete and visible at
// each barrier and when run() returns).
#include <doctest/doctest.h>

#include <atomic>
#include <numeric>
#include <vector>

#include "shaken/core/team.hpp"

using shaken::Share;
using shaken::static_share;
using shaken::Team;

TEST_CASE("static_share: contiguous shares in thread order covering every item once") {
  for (const int nt : {1, 2, 3, 5, 8})
    for (const std::ptrdiff_t n : {0, 1, 2, 7, 12, 13, 100}) {
      CAPTURE(nt);
      CAPTURE(n);
      std::ptrdiff_t next = 0, lo = n, hi = 0;
      for (int t = 0; t < nt; ++t) {
        const Share s = static_share(n, t, nt);
        CHECK(s.begin == next);
        CHECK(s.end >= s.begin);
        lo = std::min(lo, s.end - s.begin);
        hi = std::max(hi, s.end - s.begin);
        next = s.end;
      }
      CHECK(next == n);
      CHECK(hi - lo <= 1);  // as even as possible, as OpenMP's schedule(static)
    }
  // the first n mod nt threads take one more
  CHECK(static_share(12, 0, 5).end == 3);
  CHECK(static_share(12, 4, 5).begin == 10);
}

TEST_CASE("a team's stages see each other's writes, and run() returns with all of them done") {
  for (const int threads : {1, 2, 3, 7}) {
    CAPTURE(threads);
    Team team(threads);
    CHECK(team.size() == threads);
    const std::ptrdiff_t n = 1001;
    std::vector<double> a(n), b(n), c(n);
    for (int rep = 0; rep < 50; ++rep) {  // many runs of one team: the generations wrap cleanly
      team.run(true, [&](Team::Member& m) {
        m.for_each(n, [&](std::ptrdiff_t i) { a[i] = static_cast<double>(i + rep); });
        // b reads a's neighbours, written by other threads: needs the barrier above
        m.for_each(n, [&](std::ptrdiff_t i) { b[i] = a[(i + 1) % n] + a[(i + n - 1) % n]; });
        m.single([&] { std::swap(a, b); });
        m.for_each(n, [&](std::ptrdiff_t i) { c[i] = a[(i + 7) % n]; });
      });
      for (std::ptrdiff_t i = 0; i < n; ++i) {
        const std::ptrdiff_t j = (i + 7) % n;
        REQUIRE(c[i] == static_cast<double>((j + 1) % n + rep + (j + n - 1) % n + rep));
      }
    }
  }
}

TEST_CASE("every member runs once per run with its own index, and a serial run is a team of one") {
  Team team(4);
  std::vector<std::atomic<int>> hits(4);
  for (int rep = 0; rep < 20; ++rep)
    team.run(true, [&](Team::Member& m) {
      CHECK(m.size() == 4);
      hits[static_cast<std::size_t>(m.index())].fetch_add(1);
    });
  for (auto& h : hits) CHECK(h.load() == 20);
  int calls = 0;
  team.run(false, [&](Team::Member& m) {
    CHECK(m.index() == 0);
    CHECK(m.size() == 1);
    ++calls;
  });
  CHECK(calls == 1);
  Team copy = team;  // a copy has threads of its own
  std::atomic<int> sum{0};
  copy.run(true, [&](Team::Member& m) { sum += m.index() + 1; });
  CHECK(sum.load() == 1 + 2 + 3 + 4);
}
