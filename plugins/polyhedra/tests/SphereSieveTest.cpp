// The sphere-sieve detector against the distance from the sphere's centre to
// the union of every wire box of the sieve (computed with none culled), for
// random placements of a randomly posed sieve; and the three cases that the
// shared-face rule is for: over a crossing one contact, in an opening one
// per wire it rests on, over an opening it fits through none.
#include "Sieve.hpp"
#include "SphereSieveDetector.hpp"
#include <catch2/catch.hpp>
#include <random>

using namespace vedo;
using namespace vedo::poly;

namespace {
const Scalar kOpening = 4.75e-3, kWire = 1.4e-3, kHalf = 0.02;

struct Fixture {
  ShapeTable sphereTable, sieveTable;
  BodyStore b;
  SphereSieveDetector detector{Params()};
  std::vector<Contact> store = std::vector<Contact>(16);
  Fixture() {
    sphereTable.stride = 1;
    sphereTable.addRow({1.0});
    sieveTable.stride = Sieve::RowSize;
    sieveTable.addRow({kHalf, kHalf, kOpening, kWire});
    b.resize(2);
    b.shapeRow[0] = b.shapeRow[1] = 0;
  }
  // Contacts of a sphere of radius r at `local` in the frame of a sieve at xs, qs.
  std::size_t detect(const Vec3& local, Scalar r, const Vec3& xs, const Quat& qs, Scalar gap) {
    b.x[0] = xs + qs * local, b.q[0] = Quat::Identity(), b.radius[0] = r;
    b.x[1] = xs, b.q[1] = qs;
    InteractionContext ctx;
    ctx.bodies = &b;
    ctx.shapeA = &sphereTable;
    ctx.shapeB = &sieveTable;
    ctx.maxGap = gap;
    ContactBuffer out(store.data(), store.size());
    const PairRef pair{0, 1, 0};
    detector.detect(ctx, &pair, 0, 1, out);
    return out.size();
  }
};

// Distance from p to the union of the wire boxes (p outside all of them).
Scalar distanceToScreen(const Vec3& p, Vec3& direction) {
  const Scalar hw = 0.5 * kWire;
  const WireLines lx(kHalf, kWire, kOpening), ly(kHalf, kWire, kOpening);
  Scalar best = 1e300;
  auto box = [&](const Vec3& c, const Vec3& h) {
    const Vec3 q = c + (p - c).cwiseMax(-h).cwiseMin(h);
    if ((p - q).norm() < best) best = (p - q).norm(), direction = (p - q) / best;
  };
  for (int a = 0; a < ly.count; ++a) box(Vec3(0, ly.at(a), 0), Vec3(kHalf, hw, hw));
  for (int a = 0; a < lx.count; ++a)
    for (int s = 0; s + 1 < ly.count; ++s) {
      const Scalar y0 = ly.at(s) + hw, y1 = ly.at(s + 1) - hw;
      box(Vec3(lx.at(a), 0.5 * (y0 + y1), 0), Vec3(hw, 0.5 * (y1 - y0), hw));
    }
  return best;
}
} // namespace

TEST_CASE("sphere-sieve: the deepest contact is the distance to the union of the wires",
          "[sieve]") {
  Fixture f;
  std::mt19937_64 rng(17);
  std::normal_distribution<Scalar> g;
  std::uniform_real_distribution<Scalar> u(-1, 1);
  int touching = 0, several = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Quat qs(g(rng), g(rng), g(rng), g(rng));
    qs.normalize();
    const Vec3 xs(u(rng), u(rng), u(rng));
    const Scalar r = kOpening * (0.2 + 0.8 * (trial % 11) / 10.0);
    const Vec3 local(1.1 * kHalf * u(rng), 1.1 * kHalf * u(rng), (0.5 * kWire + r) * u(rng));
    const Scalar hw = 0.5 * kWire;
    if (std::abs(local.z()) < hw) continue; // centre between the wire planes: may be inside one
    Vec3 dir = Vec3::Zero();
    const Scalar dist = distanceToScreen(local, dir);
    const Scalar gap = trial % 2 ? 1e-4 : 0.0;
    const std::size_t n = f.detect(local, r, xs, qs, gap);
    INFO("trial " << trial << " r " << r << " distance " << dist);
    if (dist - r >= gap) {
      CHECK(n == 0);
      continue;
    }
    REQUIRE(n >= 1);
    Scalar deepest = -1e300;
    std::size_t k = 0;
    for (std::size_t q = 0; q < n; ++q) {
      if (f.store[q].overlap > deepest) deepest = f.store[q].overlap, k = q;
      CHECK(f.store[q].overlap <= r - dist + 1e-15);
      CHECK(f.store[q].radius == r);
      CHECK(f.store[q].slot == Index(q));
    }
    CHECK(std::abs(deepest - (r - dist)) < 1e-15);
    CHECK(f.store[k].n.dot(qs * dir) > 1 - 1e-12);
    // The point is midway between the two surfaces, on the normal.
    const Vec3 point = f.b.x[0] + f.store[k].ri;
    CHECK((point - (f.b.x[0] - (r - 0.5 * deepest) * f.store[k].n)).norm() < 1e-15);
    ++touching;
    several += n > 1;
  }
  CHECK(touching > 300);
  CHECK(several > 30);
}

TEST_CASE("sphere-sieve: a crossing gives one contact, an opening one per wire", "[sieve]") {
  Fixture f;
  const WireLines l(kHalf, kWire, kOpening);
  const Scalar hw = 0.5 * kWire, top = hw;
  const Quat id = Quat::Identity();
  // Over a crossing, resting on its top: one contact, straight up.
  const Scalar r = 2e-3;
  REQUIRE(f.detect(Vec3(l.at(2), l.at(3), top + r - 1e-6), r, Vec3::Zero(), id, 0) == 1);
  CHECK(f.store[0].n.dot(Vec3::UnitZ()) == Approx(1.0));
  CHECK(f.store[0].overlap == Approx(1e-6).epsilon(1e-9));
  // Rolling across a segment's end onto the x wire: still one contact.
  REQUIRE(f.detect(Vec3(l.at(2) + 0.2 * hw, l.at(3) + 1.001 * hw, top + r - 1e-6), r, Vec3::Zero(),
                   id, 0) == 1);
  CHECK(f.store[0].n.dot(Vec3::UnitZ()) == Approx(1.0));
  // In an opening, larger than it: four symmetric contacts on the wires' edges.
  const Vec3 hole(0.5 * (l.at(2) + l.at(3)), 0.5 * (l.at(2) + l.at(3)), 0);
  const Scalar big = 0.75 * kOpening, h = std::sqrt(big * big - 0.25 * kOpening * kOpening);
  REQUIRE(f.detect(hole + Vec3(0, 0, top + h - 1e-6), big, Vec3::Zero(), id, 0) == 4);
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < 4; ++k) {
    sum += f.store[std::size_t(k)].n;
    CHECK(f.store[std::size_t(k)].overlap == Approx(f.store[0].overlap).epsilon(1e-9));
  }
  CHECK(std::abs(sum.x()) < 1e-12);
  CHECK(std::abs(sum.y()) < 1e-12);
  CHECK(sum.z() > 0);
  // Smaller than the opening, in it: no contact.
  CHECK(f.detect(hole, 0.45 * kOpening, Vec3::Zero(), id, 0) == 0);
}
