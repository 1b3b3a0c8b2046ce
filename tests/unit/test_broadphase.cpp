#include "TestKinds.hpp"

#include <catch2/catch.hpp>
#include <random>
#include <set>

using namespace vedo;
using namespace vedo::test;

namespace {
Registry& reg() {
  static Registry r;
  static bool once = false;
  if (!once) {
    registerTestKinds(r);
    once = true;
  }
  return r;
}

std::set<std::pair<BodyId, BodyId>> listed(const Simulation& s) {
  std::set<std::pair<BodyId, BodyId>> out;
  for (const auto& g : s.groups)
    for (const auto& p : g.pairs) {
      const BodyId a = s.bodies.id[p.i], b = s.bodies.id[p.j];
      out.insert({std::min(a, b), std::max(a, b)});
    }
  return out;
}

// Balls 1 and 2 at a and b (overlapping), 50 bystanders in a row at height y,
// under the counting law without force: the pair keeps overlapping and its
// history counts the steps it has been in contact.
Assembly touchingPair(const Vec3& a, const Vec3& b, double y) {
  std::vector<Vec3> x{a, b};
  for (int k = 0; k < 50; ++k) x.push_back(Vec3(0.1 + 0.05 * k, y, 0));
  DOWorld w = ballWorld(x, 0.01, 1e-4, 1.0);
  w.system.skin = 0.002;
  w.interactions[0].params["k"] = rawNumber(0.0);
  return assemble(w, reg());
}
} // namespace

TEST_CASE("linked cells find exactly the pairs within reach (against brute force)") {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> x;
  for (int k = 0; k < 1500; ++k) x.push_back(Vec3(u(rng), u(rng), 0.3 * u(rng)));
  DOWorld w = ballWorld(x, 0.01, 1e-5, 1e-4);
  w.system.skin = 0.004;
  Assembly a = assemble(w, reg());
  const Simulation& s = *a.simulation;
  std::set<std::pair<BodyId, BodyId>> brute;
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    for (std::size_t j = i + 1; j < s.bodies.size(); ++j)
      if ((s.bodies.x[i] - s.bodies.x[j]).norm() < 0.02 + 0.004) {
        const BodyId p = s.bodies.id[i], q = s.bodies.id[j];
        brute.insert({std::min(p, q), std::max(p, q)});
      }
  CHECK(brute.size() > 100);
  CHECK(listed(s) == brute);
}

TEST_CASE("periodic boundaries: pairs across the cell are found with the right image") {
  // A row of touching balls spanning a periodic x extent: the last touches the first.
  std::vector<Vec3> x;
  const int n = 20;
  const double L = 1.0, r = 0.5 * L / n * 1.001; // slightly overlapping neighbours
  for (int k = 0; k < n; ++k) x.push_back(Vec3((k + 0.5) * L / n, 0.5, 0.5));
  DOWorld w = ballWorld(x, r, 1e-5, 1e-3);
  w.system.periodic = {true, true, true};
  w.system.boxLo = Vec3::Zero();
  w.system.boxHi = Vec3(L, 0.3, 0.3 + 0.0);
  w.system.boxHi = Vec3(L, 1, 1);
  w.system.skin = 0.001;
  Assembly a = assemble(w, reg());
  Simulation& s = *a.simulation;
  CHECK(s.contactCount() == std::uint64_t(n)); // n - 1 inside + 1 across the boundary
  // The ring is in equilibrium: every ball feels two equal and opposite pushes.
  for (std::size_t k = 0; k < s.bodies.size(); ++k) CHECK(s.bodies.f[k].norm() < 1e-9);
  // A ball moved across the boundary is wrapped back at the next rebuild.
  s.bodies.v[s.indexOf(1)] = Vec3(-1.0, 0, 0);
  for (int k = 0; k < 200; ++k) s.step();
  for (std::size_t k = 0; k < s.bodies.size(); ++k) {
    CHECK(s.bodies.x[k].x() >= -0.01);
    CHECK(s.bodies.x[k].x() <= L + 0.01);
  }
}

TEST_CASE("a periodic cell much larger than its bodies fill gets a coarser grid, not a hang") {
  // Periodic in x and y only, 400 x 400 search cells for 40 balls: the grid
  // used to be coarsened along z alone, so the loop never ended (found by
  // fuzz-scenario on its own seed). Pairs across the boundary still count.
  std::vector<Vec3> x;
  const double L = 1.0, r = 0.001;
  for (int k = 0; k < 38; ++k) x.push_back(Vec3(0.3 + 0.01 * k, 0.5, 0.01));
  x.push_back(Vec3(r * 0.999, 0.2, 0.01)); // touches its neighbour across x = 0
  x.push_back(Vec3(L - r * 0.999, 0.2, 0.01));
  DOWorld w = ballWorld(x, r, 1e-5, 1e-3);
  w.system.periodic = {true, true, false};
  w.system.boxLo = Vec3::Zero();
  w.system.boxHi = Vec3(L, L, 1);
  w.system.skin = 0.0005;
  Assembly a = assemble(w, reg());
  const Simulation& s = *a.simulation;
  CHECK(s.contactCount() == 1);
  CHECK(listed(s).count({39, 40}) == 1);
}

TEST_CASE("bodies 1e300 apart give a coarse grid, without overflowing its cell counts") {
  // Restored from a hostile result file (found by fuzz-restart): the cell
  // count along x was (2e300 / cut) converted to an integer, undefined
  // behaviour; UBSan in the sanitizer tree checks this case.
  DOWorld w = ballWorld({Vec3(-1e300, 0, 0), Vec3(1e300, 0, 0), Vec3(0, 0, 0), Vec3(0.0019, 0, 0)},
                        0.001, 1e-5, 1e-3);
  w.system.skin = 0.0005;
  Assembly a = assemble(w, reg());
  const Simulation& s = *a.simulation;
  CHECK(s.contactCount() == 1);
  CHECK(listed(s) == std::set<std::pair<BodyId, BodyId>>{{3, 4}});
}

TEST_CASE("contact history survives neighbour rebuilds and spatial re-sorting") {
  // Two overlapping balls drifting together through many rebuilds: the
  // counting law's history must equal the number of steps in contact.
  Assembly a = touchingPair(Vec3(0, 0, 0), Vec3(0.0199, 0, 0), 0.3);
  Simulation& s = *a.simulation;
  for (std::size_t k = 0; k < s.bodies.size(); ++k) s.bodies.v[k] = Vec3(0.37, 0.11, 0);
  const int steps = 300;
  for (int k = 0; k < steps; ++k) s.step();
  CHECK(s.rebuilds() > 10);
  const Index i = s.indexOf(1), j = s.indexOf(2);
  double found = -1;
  for (const auto& g : s.groups)
    for (std::size_t p = 0; p < g.pairs.size(); ++p)
      if ((g.pairs[p].i == i && g.pairs[p].j == j) || (g.pairs[p].i == j && g.pairs[p].j == i))
        found = g.state[p];
  CHECK(found == steps + 1); // + the evaluation at t0
}

TEST_CASE("blow-ups stop the run with a message naming the bodies and the time") {
  std::vector<Vec3> x{Vec3(0, 0, 0), Vec3(0.015, 0, 0)};
  DOWorld w = ballWorld(x, 0.01, 1e-4, 1.0);
  w.interactions[0].params["k"] = rawNumber(0.0);
  w.system.maxOverlapRatio = 0.4;
  Assembly a = assemble(w, reg());
  Simulation& s = *a.simulation;
  s.bodies.v[s.indexOf(1)] = Vec3(10, 0, 0);
  CHECK_THROWS_WITH(
      [&] {
        for (int k = 0; k < 100; ++k) s.step();
      }(),
      Catch::Contains("bodies") && Catch::Contains("overlap") && Catch::Contains("t = "));
}

TEST_CASE("contact history survives a pair turning around (orientation set by ids)") {
  // Ball 2 orbits ball 1 while overlapping it: the pair's cells and its
  // bodies' Morton order swap back and forth, so a pair oriented by index or
  // by cell would come out reversed at some rebuild and lose its history.
  const double d = 0.0199;
  Assembly a = touchingPair(Vec3(0.5, 0.5, 0), Vec3(0.5 + d, 0.5, 0), 0.9);
  Simulation& s = *a.simulation;
  const int steps = 600;
  const Vec3 c = s.bodies.x[s.indexOf(1)];
  int reversed = 0; // rebuilds after which the pair's first body is not ball 1's index
  for (int k = 0; k < steps; ++k) {
    const double th = 4 * M_PI * (k + 1) / steps; // two turns
    s.bodies.x[s.indexOf(2)] = c + d * Vec3(std::cos(th), std::sin(th), 0);
    s.step();
    for (const auto& g : s.groups)
      for (const auto& p : g.pairs)
        if (s.bodies.id[p.i] == 2 && s.bodies.id[p.j] == 1) ++reversed;
  }
  CHECK(s.rebuilds() > 50);
  CHECK(reversed == 0);
  const Index i = s.indexOf(1), j = s.indexOf(2);
  double found = -1;
  for (const auto& g : s.groups)
    for (std::size_t p = 0; p < g.pairs.size(); ++p)
      if (g.pairs[p].i == i && g.pairs[p].j == j) found = g.state[p];
  CHECK(found == steps + 1); // + the evaluation at t0
}

TEST_CASE("Morton order depends on positions and ids alone; unbounded bodies last, ties by id") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> x;
  for (int k = 0; k < 3000; ++k) x.push_back(Vec3(u(rng), u(rng), 0.5 * u(rng)));
  for (int k = 0; k < 5; ++k) x.push_back(Vec3(0.25, 0.25, 0.25)); // one Morton cell
  Assembly a = assemble(ballWorld(x, 0.005, 1e-5, 1e-4), reg());
  Simulation& s = *a.simulation;
  BodyStore& b = s.bodies;
  const BodyId stacked0 = BodyId(3000), unbounded0 = BodyId(17), unbounded1 = BodyId(2000);
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.id[k] == unbounded0 || b.id[k] == unbounded1)
      b.radius[k] = std::numeric_limits<Scalar>::infinity();
  const auto idsInOrder = [&]() {
    const std::vector<Index> perm = s.broadPhase().mortonOrder(b);
    REQUIRE(perm.size() == b.size());
    std::vector<BodyId> ids;
    std::vector<char> seen(b.size(), 0);
    for (Index k : perm) {
      REQUIRE(k < b.size());
      CHECK(!seen[k]);
      seen[k] = 1;
      ids.push_back(b.id[k]);
    }
    return ids;
  };
  const std::vector<BodyId> first = idsInOrder();
  // Any order before gives the same order after.
  std::vector<Index> shuffle(b.size());
  for (std::size_t k = 0; k < shuffle.size(); ++k) shuffle[k] = Index(k);
  std::shuffle(shuffle.begin(), shuffle.end(), rng);
  b.permute(shuffle);
  CHECK(idsInOrder() == first);
  // The unbounded bodies go last, by id.
  REQUIRE(first.size() == x.size());
  CHECK(first[first.size() - 2] == unbounded0);
  CHECK(first.back() == unbounded1);
  // The bodies of one cell are together, by id (1-based ids: 3001 .. 3005).
  const auto at = std::find(first.begin(), first.end(), stacked0 + 1);
  REQUIRE(first.end() - at >= 5);
  for (int k = 0; k < 5; ++k) CHECK(at[k] == stacked0 + 1 + BodyId(k));
  // Neighbours in the order are neighbours in space: consecutive bodies are
  // far closer than in a random order (mean gap 0.5 in the unit box).
  std::vector<Index> byId(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) byId[std::size_t(b.id[k] - 1)] = Index(k);
  double gap = 0;
  for (std::size_t k = 1; k + 2 < first.size(); ++k)
    gap += (b.x[byId[std::size_t(first[k] - 1)]] - b.x[byId[std::size_t(first[k - 1] - 1)]]).norm();
  gap /= double(first.size() - 3);
  CHECK(gap < 0.08);
}
