// The packing geometry behind colloid-sediment and colloid-clusters, on
// configurations whose answers are known by construction.
#include "Structure.hpp"

#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace vedo::colloids;

namespace {
constexpr double kR = 0.2e-6, kGap = 4e-9;
}

TEST_CASE("clusters: a straight chain is all chain, a hexagon is compact", "[structure]") {
  std::vector<Vec3> x;
  std::vector<Scalar> r;
  // Chain of 5 spheres at a 1 nm gap, plus one far away.
  for (int k = 0; k < 5; ++k) x.push_back(Vec3(k * (2 * kR + 1e-9), 0, 0));
  x.push_back(Vec3(0, 10e-6, 0));
  r.assign(x.size(), kR);
  auto c = structure::clusters(x, r, kGap);
  CHECK(c.largest == 5);
  CHECK(c.count == 1);
  CHECK(c.meanCoordination == Approx(2.0 * 4 / 6));
  CHECK(c.chainFraction == 1.0);

  // A centre and its 6 hexagonal neighbours, touching: the outer ones touch
  // the centre and 2 neighbours (3 contacts), the centre 6.
  x.assign(1, Vec3::Zero());
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3;
    x.push_back(2 * kR * Vec3(std::cos(a), std::sin(a), 0));
  }
  r.assign(x.size(), kR);
  c = structure::clusters(x, r, kGap);
  CHECK(c.largest == 7);
  CHECK(c.meanCoordination == Approx((6 + 6 * 3) / 7.0));
  CHECK(c.chainFraction == 0.0);

  // Gaps just beyond the contact gap: no contacts, no clusters.
  x = {Vec3::Zero(), Vec3(2 * kR + 1.01 * kGap, 0, 0)};
  r.assign(2, kR);
  c = structure::clusters(x, r, kGap);
  CHECK(c.largest == 1);
  CHECK(c.count == 0);
  CHECK(std::isnan(c.chainFraction));
}

TEST_CASE("sediment: spheres linked to the wall count, a floating cluster does not",
          "[structure]") {
  const double link = 30e-9;
  std::vector<Vec3> x;
  // A row from the wall at x = 0 with 20 nm gaps (linked), and three spheres
  // touching each other 2 um away from the row's end (not linked).
  for (int k = 0; k < 4; ++k) x.push_back(Vec3(kR + 10e-9 + k * (2 * kR + 20e-9), 1e-6, 0));
  for (int k = 0; k < 3; ++k) x.push_back(Vec3(6e-6 + k * 2 * kR, 1e-6, 0));
  const std::vector<Scalar> r(x.size(), kR);
  const auto in = structure::sediment(x, r, Vec3::Zero(), Vec3(-1, 0, 0), link);
  for (int k = 0; k < 4; ++k) CHECK(in[std::size_t(k)] == 1);
  for (int k = 4; k < 7; ++k) CHECK(in[std::size_t(k)] == 0);
  // The same row with 40 nm gaps is only its first sphere.
  for (int k = 0; k < 4; ++k) x[std::size_t(k)].x() = kR + 10e-9 + k * (2 * kR + 40e-9);
  const auto in2 = structure::sediment(x, r, Vec3::Zero(), Vec3(-1, 0, 0), link);
  CHECK(in2[0] == 1);
  CHECK(in2[1] == 0);
}

TEST_CASE("neighbour pairs through the grid equal the brute-force pairs", "[structure]") {
  std::vector<Vec3> x;
  std::vector<Scalar> r;
  std::uint64_t s = 12345;
  auto u = [&] {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return double(s >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < 300; ++k) {
    x.push_back(Vec3(u() * 8e-6, u() * 8e-6, 0));
    r.push_back((0.15 + 0.15 * u()) * 1e-6);
  }
  const double gap = 50e-9;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> brute;
  for (std::uint32_t a = 0; a < x.size(); ++a)
    for (std::uint32_t b = a + 1; b < x.size(); ++b)
      if ((x[a] - x[b]).norm() - r[a] - r[b] < gap) brute.emplace_back(a, b);
  CHECK(structure::neighbourPairs(x, r, gap) == brute);
  CHECK(brute.size() > 100); // the configuration is dense enough to test something
}
