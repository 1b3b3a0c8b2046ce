// The shaker motion law: each axis its own sine, the velocity its derivative,
// a horizontal circle from phases 0 and pi/2; negative frequencies refused.
#include "Shaker.hpp"
#include "vedo/Error.hpp"
#include <catch2/catch.hpp>
#include <cmath>

using namespace vedo;
using namespace vedo::poly;

namespace {
Params shakerParams(const Vec3& a, const Vec3& f, const Vec3& phase) {
  RawParams raw;
  for (auto [name, v] :
       {std::pair{"amplitude", a}, std::pair{"frequency", f}, std::pair{"phase", phase}}) {
    RawParam r;
    r.kind = ParamKind::Vector;
    r.vector = v;
    raw[name] = r;
  }
  return Params::validate(Shaker::specs(), raw, SourceLoc{"test", 1, 1}, "shaker");
}
} // namespace

TEST_CASE("shaker: per-axis sines, their derivative, a circle", "[shaker]") {
  const Shaker s(shakerParams(Vec3(2e-3, 2e-3, 1.5e-3), Vec3(15, 15, 19.3), Vec3(0, M_PI / 2, 0)));
  BodyStore b;
  b.resize(1);
  b.x0[0] = Vec3(0.1, -0.2, 0.3);
  const Index id = 0;
  MotionContext c;
  c.dt = 1e-5;
  for (double t : {0.0, 0.0123, 0.5, 1.7}) {
    c.t = t;
    s.kickDrift(c, b, &id, 1);
    const double t1 = t + c.dt, w = 2 * M_PI * 15, wz = 2 * M_PI * 19.3;
    const Vec3 dx(2e-3 * std::sin(w * t1), 2e-3 * (std::cos(w * t1) - 1),
                  1.5e-3 * std::sin(wz * t1));
    CHECK((b.x[0] - b.x0[0] - dx).norm() < 1e-15);
    const Vec3 v(2e-3 * w * std::cos(w * t1), -2e-3 * w * std::sin(w * t1),
                 1.5e-3 * wz * std::cos(wz * t1));
    CHECK((b.v[0] - v).norm() < 1e-12);
    // Horizontally a circle of radius 2 mm about x0 + (0, -2 mm).
    CHECK(std::hypot(dx.x(), dx.y() + 2e-3) == Approx(2e-3).epsilon(1e-12));
    CHECK(b.w[0].norm() == 0);
  }
  CHECK_THROWS_AS(Shaker(shakerParams(Vec3(1, 1, 1), Vec3(1, -1, 1), Vec3::Zero())), InputError);
}
