#include "vedo/Generators.hpp"

#include <catch2/catch.hpp>

using namespace vedo;

TEST_CASE("lattices have the right count and nearest-neighbour distance") {
  for (auto type : {LatticeType::SimpleCubic, LatticeType::FCC, LatticeType::HCP}) {
    const auto sites = latticeSites(type, Vec3::Zero(), 0.3, {4, 4, 4});
    const std::size_t expect = type == LatticeType::FCC ? 256 : 64;
    REQUIRE(sites.size() == expect);
    double dmin = 1e9;
    for (std::size_t a = 0; a < sites.size(); ++a)
      for (std::size_t b = a + 1; b < sites.size(); ++b)
        dmin = std::min(dmin, (sites[a] - sites[b]).norm());
    CHECK(dmin == Approx(0.3).epsilon(1e-12));
  }
}

TEST_CASE("random fill is deterministic and overlap-free") {
  std::vector<Scalar> radii(300, 0.01);
  for (std::size_t k = 0; k < 100; ++k) radii[k] = 0.02;
  const Vec3 lo(0, 0, 0), hi(0.5, 0.5, 0.5);
  const auto a = randomFill(lo, hi, radii, 42, 0.001);
  const auto b = randomFill(lo, hi, radii, 42, 0.001);
  REQUIRE(a.size() == radii.size());
  for (std::size_t k = 0; k < a.size(); ++k) CHECK(a[k] == b[k]);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (int d = 0; d < 3; ++d) {
      CHECK(a[i][d] >= lo[d] + radii[i]);
      CHECK(a[i][d] <= hi[d] - radii[i]);
    }
    for (std::size_t j = i + 1; j < a.size(); ++j)
      CHECK((a[i] - a[j]).norm() >= radii[i] + radii[j] + 0.001 - 1e-12);
  }
  const auto c = randomFill(lo, hi, radii, 43, 0.001);
  CHECK(c[0] != a[0]);
  // A box that cannot hold them is an error, not an endless loop.
  CHECK_THROWS(randomFill(lo, Vec3(0.05, 0.05, 0.05), radii, 1, 0));
}

TEST_CASE("a flat axis gives a 2D fill") {
  std::vector<Scalar> radii(50, 0.01);
  const auto p = randomFill(Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), radii, 7, 0);
  for (const auto& x : p) CHECK(x.z() == 0);
}
