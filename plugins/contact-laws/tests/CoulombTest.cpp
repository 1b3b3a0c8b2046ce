// Exact Coulomb friction: spin cases against the rigid-body impulse solution
// in the sliding regime (the contact slides from the first to the last step,
// so the tangential impulse is mu times the normal impulse), and the bound
// |F_t| <= mu max(F_n, 0) on every contact record of every step.
#include "HertzMindlin.hpp"
#include "LawTestKit.hpp"
#include "SpringDashpotFriction.hpp"
#include <catch2/catch.hpp>

using namespace lawtest;
using vedo::laws::HertzMindlin;
using vedo::laws::SpringDashpotFriction;

namespace {

constexpr double kMu = 0.3, kVn = 0.01, kW0 = 100; // w0 R = 0.1 > 7/2 mu (1 + e) vn

HertzMindlin hertz(const std::string& rule, const std::string& noTension = "true") {
  return make<HertzMindlin>({{"youngs_modulus", num(kE)},
                             {"poisson_ratio", num(kNu)},
                             {"restitution", num(0.5)},
                             {"friction", num(kMu)},
                             {"tangential", text(rule)},
                             {"no_tension", text(noTension)}});
}

// Largest |F_t| / (mu max(F_n, 0)) over the contacts of this step (0 / 0 = 0).
double worstRatio(const MiniWorld& w) {
  double worst = 0;
  for (const auto& c : w.contacts) {
    const double fn = c.force.dot(c.n);
    const double ft = (c.force - fn * c.n).norm();
    const double cap = kMu * std::max(fn, 0.0);
    if (ft > 0) worst = std::max(worst, cap > 0 ? ft / cap : INFINITY);
  }
  return worst;
}

// Runs until the spheres have separated; returns the worst ratio seen.
double runImpact(MiniWorld& w) {
  double worst = 0;
  bool touched = false;
  for (int s = 0; s < 100000; ++s) {
    w.step();
    worst = std::max(worst, worstRatio(w));
    touched = touched || !w.contacts.empty();
    if (touched && w.contacts.empty()) break;
  }
  REQUIRE(touched);
  REQUIRE(w.contacts.empty());
  return worst;
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// A sphere spinning at w0 about y meets the floor at normal speed vn. Its
// surface slides at -w0 R along x, so friction pushes it to +x: with the
// normal impulse P_n = m dv_z, v_x' = mu P_n / m, w' = w0 - mu P_n R / I.
void spherePlane(const vedo::ImpactSolver& law, double maxRatio) {
  MiniWorld w(law, 1e-6);
  const Index s = w.addSphere(Vec3(0, 0, kR + 1e-7), Vec3(0, 0, -kVn));
  w.b.w[s] = Vec3(0, kW0, 0);
  w.addFloor();
  w.finalize();
  const double worst = runImpact(w);
  const double m = sphereMass(), I = 0.4 * m * kR * kR;
  const double Pn = m * (w.b.v[s].z() + kVn);
  INFO("P_n = " << Pn << ", e = " << w.b.v[s].z() / kVn << ", worst |F_t|/(mu F_n) = " << worst);
  CHECK(worst <= maxRatio);
  CHECK(rel(w.b.v[s].x(), kMu * Pn / m) < 5e-3);
  CHECK(rel(w.b.w[s].y(), kW0 - kMu * Pn * kR / I) < 5e-3);
  CHECK(std::abs(w.b.v[s].y()) + std::abs(w.b.w[s].x()) + std::abs(w.b.w[s].z()) < 1e-12);
}

} // namespace

TEST_CASE("coulomb: hertz-mindlin sphere spinning onto a plane, rigid-body impulse solution") {
  spherePlane(hertz("exact"), 1 + 1e-12);
}

TEST_CASE("coulomb: spring-dashpot-friction sphere spinning onto a plane") {
  const auto law = make<SpringDashpotFriction>({{"kn", num(100.0)},
                                                {"restitution", num(0.5)},
                                                {"friction", num(kMu)},
                                                {"no_tension", text("true")}});
  spherePlane(law, 1 + 1e-12);
}

TEST_CASE("coulomb: two identical spheres, same spin vector (surfaces slide oppositely)") {
  // A at -x moving +x, B at +x moving -x, both spinning at w0 about z: at the
  // contact (A's +x side) A's surface moves at +w0 R y, B's at -w0 R y, so
  // the slip is 2 w0 R along y and friction on A points to -y. Both torques
  // are -mu F_n R z: w' = w0 - mu P_n R / I for each, v_Ay' = -mu P_n / m.
  const HertzMindlin law = hertz("exact");
  MiniWorld w(law, 1e-6);
  const double gap = 1e-7;
  const Index a = w.addSphere(Vec3(-kR - gap, 0, 0), Vec3(kVn / 2, 0, 0));
  const Index b = w.addSphere(Vec3(kR + gap, 0, 0), Vec3(-kVn / 2, 0, 0));
  w.b.w[a] = w.b.w[b] = Vec3(0, 0, kW0);
  w.finalize();
  const double worst = runImpact(w);
  const double m = sphereMass(), I = 0.4 * m * kR * kR;
  const double Pn = m * (kVn / 2 - w.b.v[a].x());
  INFO("P_n = " << Pn << ", worst |F_t|/(mu F_n) = " << worst);
  CHECK(worst <= 1 + 1e-12);
  CHECK(rel(w.b.v[a].y(), -kMu * Pn / m) < 5e-3);
  CHECK(rel(w.b.v[b].y(), kMu * Pn / m) < 5e-3);
  CHECK(rel(w.b.w[a].z(), kW0 - kMu * Pn * kR / I) < 5e-3);
  CHECK(rel(w.b.w[b].z(), kW0 - kMu * Pn * kR / I) < 5e-3);
}

TEST_CASE("coulomb: the liggghts rule exceeds the bound (the issue's finding)") {
  // The dashpot is added uncapped while the spring alone sticks: far above
  // mu F_n at the first and last steps of the contact.
  const HertzMindlin law = hertz("liggghts", "false");
  MiniWorld w(law, 1e-6);
  const Index s = w.addSphere(Vec3(0, 0, kR + 1e-7), Vec3(0, 0, -kVn));
  w.b.w[s] = Vec3(0, kW0, 0);
  w.addFloor();
  w.finalize();
  CHECK(runImpact(w) > 2);
}

TEST_CASE("coulomb: sliding rescales the spring to hold the capped force") {
  const double kt = 300, dt = 1e-6, delta = 1e-5;
  const auto law = make<SpringDashpotFriction>(
      {{"kn", num(1000.0)}, {"kt", num(kt)}, {"damping_ratio", num(0.2)}, {"friction", num(kMu)}});
  MiniWorld w(law, dt);
  w.addSphere(Vec3(0, 0, kR - delta), Vec3(0.01, 0, -0.02));
  w.addFloor();
  w.pairs.emplace_back(0, 1);
  w.state = {-1e-4, 2e-5, 0};
  vedo::Contact c = w.geometry(0);
  vedo::SolveTotals tot;
  law.solve(w.ctx(), &c, 1, w.state.data(), tot);
  const double fn = c.force.z();
  const Vec3 ft(c.force.x(), c.force.y(), 0);
  const Vec3 xi(w.state[0], w.state[1], w.state[2]);
  CHECK(rel(ft.norm(), kMu * fn) < 1e-12);
  CHECK((-kt * xi - ft).norm() < 1e-12 * ft.norm());
  CHECK(tot.dissipated > 0);
}
