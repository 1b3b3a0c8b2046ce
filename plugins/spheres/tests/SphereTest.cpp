// The sphere shape: parameters, mass properties (against numerical
// integration) and surface distance (against sampling of the surface).
#include "Sphere.hpp"
#include "vedo/Error.hpp"
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

using namespace vedo;
using vedo::spheres::Sphere;

namespace {
RawParams scalarRaw(const std::string& name, double value) {
  RawParam p;
  p.kind = ParamKind::Scalar;
  p.scalar = value;
  return {{name, p}};
}
} // namespace

TEST_CASE("sphere radius is required and must be positive", "[spheres]") {
  Sphere s{Params()};
  const Params ok = Params::validate(Sphere::specs(), scalarRaw("radius", 0.25), {}, "sphere");
  REQUIRE(s.shapeRow(ok) == std::vector<Scalar>{0.25});
  CHECK_THROWS_AS(Params::validate(Sphere::specs(), scalarRaw("radius", 0.0), {}, "sphere"),
                  InputError);
  CHECK_THROWS_AS(Params::validate(Sphere::specs(), scalarRaw("radius", -1.0), {}, "sphere"),
                  InputError);
  CHECK_THROWS_AS(Params::validate(Sphere::specs(), RawParams{}, {}, "sphere"), InputError);
  // A parameter is finite unless its spec allows infinity (the radius does not).
  CHECK_THROWS_AS(Params::validate(Sphere::specs(), scalarRaw("radius", INFINITY), {}, "sphere"),
                  InputError);
  CHECK(s.rowNames() == std::vector<std::string>{"radius"});
}

TEST_CASE("sphere mass properties match numerical integration", "[spheres]") {
  Sphere s{Params()};
  const Scalar r = 0.3;
  const MassProperties m = s.massProperties(&r);
  // Midpoint rule over a grid of cells covering the ball.
  const int cells = 120;
  const Scalar h = 2 * r / cells;
  Scalar volume = 0, ixx = 0, iyy = 0, izz = 0;
  for (int a = 0; a < cells; ++a)
    for (int b = 0; b < cells; ++b)
      for (int c = 0; c < cells; ++c) {
        const Vec3 p(-r + (a + 0.5) * h, -r + (b + 0.5) * h, -r + (c + 0.5) * h);
        if (p.squaredNorm() > r * r) continue;
        const Scalar dv = h * h * h;
        volume += dv;
        ixx += (p.y() * p.y() + p.z() * p.z()) * dv;
        iyy += (p.x() * p.x() + p.z() * p.z()) * dv;
        izz += (p.x() * p.x() + p.y() * p.y()) * dv;
      }
  CHECK(m.volume == Approx(volume).epsilon(0.005));
  CHECK(m.inertiaPerMass.x() == Approx(ixx / volume).epsilon(0.01));
  CHECK(m.inertiaPerMass.y() == Approx(iyy / volume).epsilon(0.01));
  CHECK(m.inertiaPerMass.z() == Approx(izz / volume).epsilon(0.01));
  CHECK(m.boundingRadius == r);
  CHECK(m.finite);
  CHECK(s.displaySize(&r) == r);
}

TEST_CASE("sphere surface distance matches sampled surface", "[spheres][property]") {
  Sphere s{Params()};
  BodyStore b;
  b.resize(1);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<Scalar> u(-1, 1);
  // Fibonacci points cover the unit sphere evenly.
  const int samples = 4000;
  std::vector<Vec3> unit;
  for (int k = 0; k < samples; ++k) {
    const Scalar z = 1 - (k + 0.5) * 2.0 / samples;
    const Scalar phi = k * M_PI * (3 - std::sqrt(5.0));
    const Scalar rho = std::sqrt(1 - z * z);
    unit.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
  }
  for (int pose = 0; pose < 1000; ++pose) {
    const Scalar r = 0.1 + 0.9 * std::abs(u(rng));
    b.x[0] = Vec3(u(rng), u(rng), u(rng)) * 5;
    const Vec3 p = b.x[0] + Vec3(u(rng), u(rng), u(rng)) * 2 * r;
    Scalar nearest = INFINITY;
    for (const Vec3& e : unit) nearest = std::min(nearest, (b.x[0] + r * e - p).norm());
    const bool inside = (p - b.x[0]).norm() < r;
    const Scalar d = s.surfaceDistance(b, 0, &r, p);
    INFO("pose " << pose);
    CHECK((d < 0) == inside);
    // Spacing of the samples is about 3.6 r / sqrt(samples).
    CHECK(std::abs(d) <= nearest + 1e-12);
    CHECK(std::abs(d) >= nearest - 0.06 * r);
  }
}
