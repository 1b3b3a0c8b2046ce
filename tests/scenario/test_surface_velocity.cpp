// The `surface_velocity` law: a conveyor belt that stays in place while its
// surface moves at u. A sphere set down at rest on it slides with the
// friction acceleration mu g while its spin grows at -(5/2) mu g / R, until
// its contact point moves with the belt at t* = 2 u / (7 mu g); from then on
// it rolls at v = 2 u / 7 and w = -5 u / (7 R) (the bowling-ball problem in
// the belt's frame, exact for a rigid sphere under Coulomb friction).
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>

using namespace vedo;

namespace {

constexpr double kR = 0.005, kRho = 2500, kKn = 1e4, kMu = 0.4, kU = 0.5, kG = 9.81, kDt = 1e-5;

struct Belt {
  std::string shape; // the belt's model line, after "belt: {"
  double top;        // height of its surface
};

void beltRun(const Belt& belt) {
  const double m = kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;
  const double z0 = belt.top + kR - m * kG / kKn; // at the static overlap: no bounce
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: " << kDt << ", end_time: 1, fields: [{type: gravity, g: [0, 0, " << -kG
    << "]}]}\n"
    << "models:\n"
    << "  belt: {" << belt.shape << ", behavior: {law: surface_velocity, velocity: [" << kU
    << ", 0, 0]}}\n"
    << "  grain: {shape: sphere, radius: " << kR << ", density: " << kRho << "}\n"
    << "objects:\n  - {model: belt, position: [0, 0, 0]}\n"
    << "  - {model: grain, position: [0, 0, " << z0 << "]}\n"
    << "interactions:\n  - between: [grain, belt]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: " << kKn << ", restitution: 0.5, friction: " << kMu << "}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  const Index b = s.indexOf(1), g = s.indexOf(2); // ids count from 1
  const Energies e0 = s.energies();
  const Vec3 beltAt = s.bodies.x[b];
  const double tStar = 2 * kU / (7 * kMu * kG);
  // Sliding: at t*/2 the sphere has v = mu g t and w = -(5/2) mu g t / R.
  const auto half = std::uint64_t(std::llround(0.5 * tStar / kDt));
  s.advance(half);
  const double t = double(half) * kDt;
  INFO("t* = " << tStar << " s; at " << t << " s: v " << s.bodies.v[g].transpose() << ", w "
               << s.bodies.w[g].transpose());
  CHECK(std::abs(s.bodies.v[g].x() - kMu * kG * t) < 1e-3 * kMu * kG * t);
  CHECK(std::abs(s.bodies.w[g].y() + 2.5 * kMu * kG * t / kR) < 1e-3 * 2.5 * kMu * kG * t / kR);
  // Rolling with the belt long after t*: the mean over the last stretch (the
  // tangential spring rings a little after it engages, damped).
  s.advance(std::uint64_t(std::llround(3 * tStar / kDt)) - half);
  double vMean = 0, wMean = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    s.step();
    vMean += s.bodies.v[g].x() / n;
    wMean += s.bodies.w[g].y() / n;
  }
  INFO("rolling: v " << vMean << " (2u/7 = " << 2 * kU / 7 << "), w " << wMean
                     << " (-5u/7R = " << -5 * kU / (7 * kR) << ")");
  CHECK(std::abs(vMean - 2 * kU / 7) < 2e-3 * (2 * kU / 7));
  CHECK(std::abs(wMean + 5 * kU / (7 * kR)) < 2e-3 * (5 * kU / (7 * kR)));
  // Nothing sideways, and the belt itself never moved.
  CHECK(std::abs(s.bodies.v[g].y()) + std::abs(s.bodies.w[g].x()) + std::abs(s.bodies.w[g].z()) <
        1e-12);
  CHECK(s.bodies.x[b] == beltAt);
  // The belt's work is booked as exchanged: kinetic + elastic + dissipated -
  // exchanged keeps its start value. The belt worked mu m g u t* = 2 m u^2 / 7:
  // half of it is the sphere's kinetic energy (1/2 m v^2 + 1/2 I w^2 =
  // m u^2 / 7), half was dissipated by slip.
  const Energies e = s.energies();
  const double exchanged = e.exchanged - e0.exchanged;
  const double balance =
      (e.total() + e.dissipated - e.exchanged) - (e0.total() + e0.dissipated - e0.exchanged);
  const double slip = e.dissipated - e0.dissipated;
  INFO("dissipated " << slip << " J, kinetic " << e.kineticTranslational + e.kineticRotational
                     << " J");
  INFO("exchanged " << exchanged << " J (2 m u^2 / 7 = " << 2 * m * kU * kU / 7
                    << " J), balance error " << balance << " J");
  CHECK(std::abs(exchanged - 2 * m * kU * kU / 7) < 2e-3 * 2 * m * kU * kU / 7);
  CHECK(std::abs(slip - m * kU * kU / 7) < 2e-3 * m * kU * kU / 7);
  CHECK(std::abs(balance) < 1e-3 * exchanged);
  CHECK((s.bodies.v[b] - Vec3(kU, 0, 0)).norm() == 0.0);
}

} // namespace

TEST_CASE("surface_velocity: a sphere on a plane belt slides at mu g, then rolls at 2u/7") {
  beltRun({"shape: plane", 0.0});
}

TEST_CASE("surface_velocity: the same on a plate belt") {
  beltRun(
      {"shape: plate, half_length_x: 1, half_length_y: 0.05, thickness: 0.01, density: 0", 0.005});
}

TEST_CASE("surface_velocity: a fixed wall's surface is at rest (u = 0 gives no drift)") {
  // The law with no velocity is a fixed wall: a sphere set down stays put.
  std::ostringstream y;
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: 1e-5, end_time: 1, fields: [{type: gravity, g: [0, 0, -9.81]}]}\n"
    << "models:\n  belt: {shape: plane, behavior: {law: surface_velocity}}\n"
    << "  grain: {shape: sphere, radius: 0.005, density: 2500}\n"
    << "objects:\n  - {model: belt, position: [0, 0, 0]}\n"
    << "  - {model: grain, position: [0, 0, 0.005]}\n"
    << "interactions:\n  - between: [grain, belt]\n    solver: spring-dashpot-friction\n"
    << "    params: {kn: 1e4, restitution: 0.5, friction: 0.4}\n";
  Assembly a = test::harness().assemble(y.str());
  Simulation& s = *a.simulation;
  s.advance(5000);
  const Index g = s.indexOf(2);
  CHECK(std::abs(s.bodies.x[g].x()) + std::abs(s.bodies.x[g].y()) == 0.0);
}
