#include "HertzMindlin.hpp"
#include "LawTestKit.hpp"
#include "vedo/Error.hpp"
#include <catch2/catch.hpp>
#include <random>

using namespace lawtest;
using vedo::laws::HertzMindlin;

namespace {

// CASE.md's law is LIGGGHTS' tangential rule (the default is exact Coulomb).
HertzMindlin caseLaw(double e = 0.5, double mu = 0.5) {
  return make<HertzMindlin>({{"youngs_modulus", num(kE)},
                             {"poisson_ratio", num(kNu)},
                             {"restitution", num(e)},
                             {"friction", num(mu)},
                             {"tangential", text("liggghts")}});
}

double rel(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// CASE.md section 4 written out literally, for one sphere pair or a sphere
// and the floor z = 0 (wall = true, j ignored). Returns the force on i and
// updates the history.
struct RefBody {
  Vec3 x, v, w;
  double R, m;
};
Vec3 referenceForce(const RefBody& I, const RefBody& J, bool wall, double e, double mu, double dt,
                    Vec3& xi) {
  const double Ys = kE / (2 * (1 - kNu * kNu));
  const double Gs = kE / (4 * (2 - kNu) * (1 + kNu));
  const double beta = std::log(e) / std::sqrt(std::log(e) * std::log(e) + kPi * kPi);
  Vec3 n;
  double delta, Rs, ms, ci, cj = 0;
  if (wall) {
    n = Vec3(0, 0, 1);
    delta = I.R - I.x.z();
    Rs = I.R;
    ms = I.m;
  } else {
    n = (I.x - J.x).normalized();
    delta = I.R + J.R - (I.x - J.x).norm();
    Rs = I.R * J.R / (I.R + J.R);
    ms = I.m * J.m / (I.m + J.m);
    cj = J.R - delta / 2;
  }
  ci = I.R - delta / 2;
  const double Sn = 2 * Ys * std::sqrt(Rs * delta), kn = 4.0 / 3.0 * Ys * std::sqrt(Rs * delta);
  const double St = 8 * Gs * std::sqrt(Rs * delta), kt = St;
  const double gn = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(Sn * ms);
  const double gt = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(St * ms);
  const Vec3 vr = I.v - (wall ? Vec3::Zero() : J.v);
  const double vn = vr.dot(n);
  const Vec3 vt = vr - vn * n;
  const Vec3 vtr = vt + n.cross(ci * I.w + (wall ? Vec3::Zero() : Vec3(cj * J.w)));
  const double Fn = kn * delta - gn * vn;
  xi += vtr * dt;
  xi -= xi.dot(n) * n;
  Vec3 Ft = -kt * xi;
  if ((kt * xi).norm() > mu * std::abs(Fn)) {
    Ft = Ft * mu * std::abs(Fn) / (kt * xi).norm();
    xi = -Ft / kt;
  } else {
    Ft -= gt * vtr;
  }
  return Fn * n + Ft;
}

} // namespace

TEST_CASE("hertz-mindlin: static calibration forces of CASE.md section 10") {
  const HertzMindlin law = caseLaw();
  // Pair at x = -+0.000995 (overlap 1e-5), and a sphere at z = 0.00099 on the floor.
  MiniWorld w(law, 1e-6);
  const Index a = w.addSphere(Vec3(-0.000995, 0, 0.005), Vec3::Zero());
  w.addSphere(Vec3(0.000995, 0, 0.005), Vec3::Zero());
  const Index c = w.addSphere(Vec3(0.005, 0, 0.00099), Vec3::Zero());
  w.addFloor();
  w.finalize();
  REQUIRE(w.contacts.size() == 2);
  // LIGGGHTS reports fx of the left sphere: pushed to -x.
  CHECK(rel(w.b.f[a].x(), -2.590134730e-3) < 1e-9);
  CHECK(std::abs(w.b.f[a].y()) + std::abs(w.b.f[a].z()) == 0);
  CHECK(rel(w.b.f[c].z(), 3.663003663e-3) < 1e-9);
  CHECK(w.last.active == 2);
}

TEST_CASE("hertz-mindlin: constants of CASE.md section 4") {
  const HertzMindlin law = caseLaw();
  CHECK(rel(law.effectiveYoung(), 2747252.747) < 1e-9);
  CHECK(rel(law.effectiveShear(), 565610.860) < 1e-9);
  CHECK(rel(law.beta(), -0.21545376196624681) < 1e-14);
}

TEST_CASE("hertz-mindlin: elastic energy and damping coefficients") {
  const HertzMindlin law = caseLaw();
  vedo::BodyStore b;
  b.resize(2);
  const double m = sphereMass();
  b.mass = {m, m};
  b.invMass = {1 / m, 1 / m};
  b.radius = {kR, kR};
  vedo::InteractionContext ctx;
  ctx.bodies = &b;
  ctx.dt = 0; // no history increment: the tangential force is the dashpot alone
  const double delta = 2e-5, Rs = kR / 2, ms = m / 2;
  vedo::Contact c{};
  c.i = 0;
  c.j = 1;
  c.slot = 0;
  c.n = Vec3(1, 0, 0);
  c.overlap = delta;
  c.radius = Rs;
  c.ri = -(kR - delta / 2) * c.n;
  c.rj = (kR - delta / 2) * c.n;
  const double Ys = law.effectiveYoung();
  const double kn = 4.0 / 3.0 * Ys * std::sqrt(Rs * delta);

  SECTION("static: energy is 8/15 Y* sqrt(R*) delta^2.5 plus the tangential spring") {
    std::vector<double> st = {0, 2e-7, 0};
    vedo::SolveTotals tot;
    law.solve(ctx, &c, 1, st.data(), tot);
    const double kt = 8 * law.effectiveShear() * std::sqrt(Rs * delta);
    CHECK(rel(tot.elasticEnergy,
              8.0 / 15.0 * Ys * std::sqrt(Rs) * std::pow(delta, 2.5) + 0.5 * kt * 4e-14) < 1e-12);
    CHECK(rel(c.force.y(), -kt * 2e-7) < 1e-12); // F_t = -k_t xi while sticking
    CHECK(tot.dissipated == 0);
    CHECK(tot.active == 1);
    CHECK(c.couple.isZero(0));
  }
  SECTION("moving: gamma_n = 0.48176926 sqrt(m* k_n), gamma_t / gamma_n = 0.90748521") {
    const double vn = -0.01, vt = 1e-4;
    b.v = {Vec3(vn / 2, vt / 2, 0), Vec3(-vn / 2, -vt / 2, 0)};
    std::vector<double> st(3, 0);
    vedo::SolveTotals tot;
    law.solve(ctx, &c, 1, st.data(), tot);
    const double gn = (c.force.x() - kn * delta) / (-vn);
    const double gt = -c.force.y() / vt;
    CHECK(rel(gn / std::sqrt(ms * kn), 0.48176926) < 1e-7);
    CHECK(rel(gt / gn, 0.90748521) < 1e-7);
    CHECK(st[1] == 0);
    CHECK(tot.dissipated == 0); // dt = 0: nothing dissipated in this step
  }
}

TEST_CASE("hertz-mindlin: agrees with the literal reference law, sticking and sliding") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  const double e = 0.5, mu = 0.3, dt = 1e-6;
  const HertzMindlin law = caseLaw(e, mu);
  int sliding = 0, sticking = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const bool wall = trial % 2 == 1;
    const double m = sphereMass();
    RefBody I{Vec3(0, 0, 0), Vec3(u(rng), u(rng), u(rng)) * 0.3, Vec3(u(rng), u(rng), u(rng)) * 300,
              kR, m};
    RefBody J{Vec3::Zero(), Vec3(u(rng), u(rng), u(rng)) * 0.3, Vec3(u(rng), u(rng), u(rng)) * 300,
              0.8e-3, 0.7 * m};
    const double delta = 2e-5 * (1.05 + u(rng));
    if (wall) {
      I.x = Vec3(0.001 * u(rng), 0.001 * u(rng), kR - delta);
    } else {
      const Vec3 dir = Vec3(u(rng), u(rng), u(rng)).normalized();
      J.x = I.x - dir * (I.R + J.R - delta);
    }
    // Start from a random history in (roughly) the tangent plane.
    Vec3 xiRef = Vec3(u(rng), u(rng), u(rng)) * 3e-6 * (trial % 4 < 2 ? 1.0 : 0.01);

    MiniWorld w(law, dt);
    w.addSphere(I.x, I.v, I.R, I.m);
    if (wall)
      w.addFloor();
    else
      w.addSphere(J.x, J.v, J.R, J.m);
    w.b.w[0] = I.w;
    if (!wall) w.b.w[1] = J.w;
    w.pairs.emplace_back(0, 1);
    w.state = {xiRef.x(), xiRef.y(), xiRef.z()};
    vedo::Contact c = w.geometry(0);
    vedo::SolveTotals tot;
    law.solve(w.ctx(), &c, 1, w.state.data(), tot);

    const Vec3 fRef = referenceForce(I, J, wall, e, mu, dt, xiRef);
    INFO("trial " << trial);
    CHECK((c.force - fRef).norm() <= 1e-12 * fRef.norm());
    CHECK((Vec3(w.state[0], w.state[1], w.state[2]) - xiRef).norm() <= 1e-12 * xiRef.norm());
    const double fn = c.force.dot(c.n);
    const Vec3 ft = c.force - fn * c.n;
    if (ft.norm() > (1 - 1e-12) * mu * std::abs(fn))
      ++sliding;
    else
      ++sticking;
  }
  // Both branches must have been exercised for the comparison to mean anything.
  CHECK(sliding > 50);
  CHECK(sticking > 25);
}

TEST_CASE("hertz-mindlin: sliding caps the force and rescales the history") {
  const double mu = 0.5;
  const HertzMindlin law = caseLaw(0.5, mu);
  MiniWorld w(law, 1e-6);
  w.addSphere(Vec3(0, 0, kR - 1e-5), Vec3(0.2, 0, 0));
  w.addFloor();
  w.pairs.emplace_back(0, 1);
  w.state = {4e-6, 0, 0}; // far beyond the cone
  vedo::Contact c = w.geometry(0);
  vedo::SolveTotals tot;
  law.solve(w.ctx(), &c, 1, w.state.data(), tot);
  const double fn = c.force.z();
  const double kt = 8 * law.effectiveShear() * std::sqrt(kR * 1e-5);
  CHECK(rel(std::abs(c.force.x()), mu * fn) < 1e-12);
  CHECK(c.force.x() < 0); // opposes the slip
  CHECK(rel(kt * w.state[0], -c.force.x()) < 1e-12);
  // Dissipated: slip work mu Fn |slip| (no tangential damping while sliding).
  const double slip = 4e-6 + 0.2 * 1e-6 - w.state[0];
  CHECK(rel(tot.dissipated, mu * fn * slip) < 1e-9);
}

TEST_CASE("hertz-mindlin: separated contacts carry nothing and drop their history") {
  const HertzMindlin law = caseLaw();
  MiniWorld w(law, 1e-6);
  w.addSphere(Vec3(0, 0, kR + 1e-6), Vec3::Zero());
  w.addFloor();
  w.pairs.emplace_back(0, 1);
  w.state = {1, 2, 3};
  vedo::Contact c = w.geometry(0);
  vedo::SolveTotals tot;
  law.solve(w.ctx(), &c, 1, w.state.data(), tot);
  CHECK(c.force.isZero(0));
  CHECK(w.state == std::vector<double>{0, 0, 0});
  CHECK(tot.active == 0);
}

TEST_CASE("hertz-mindlin: flat-on-flat contacts are refused") {
  const HertzMindlin law = caseLaw();
  MiniWorld w(law, 1e-6);
  w.addSphere(Vec3(0, 0, kR - 1e-6), Vec3::Zero());
  w.addFloor();
  w.pairs.emplace_back(0, 1);
  w.state.assign(3, 0);
  vedo::Contact c = w.geometry(0);
  c.radius = std::numeric_limits<double>::infinity();
  vedo::SolveTotals tot;
  CHECK_THROWS_AS(law.solve(w.ctx(), &c, 1, w.state.data(), tot), vedo::SimulationFault);
}

TEST_CASE("hertz-mindlin: elastic head-on impact follows Hertz theory") {
  const HertzMindlin law = caseLaw(1.0, 0.5);
  const double v0 = 0.5, m = sphereMass(), ms = m / 2, Rs = kR / 2;
  MiniWorld w(law, 2e-8);
  w.addSphere(Vec3(-kR - 1e-7, 0, 0), Vec3(v0 / 2, 0, 0));
  w.addSphere(Vec3(kR + 1e-7, 0, 0), Vec3(-v0 / 2, 0, 0));
  w.finalize();
  const double ke0 = w.kinetic();
  double dmax = 0, fmax = 0;
  int steps = 0;
  bool touched = false;
  while (!(touched && w.contacts.empty())) {
    w.step();
    if (!w.contacts.empty()) {
      touched = true;
      ++steps;
      dmax = std::max(dmax, w.contacts[0].overlap);
      fmax = std::max(fmax, w.contacts[0].force.norm());
    }
    REQUIRE(w.t < 1e-3);
  }
  const double Ys = law.effectiveYoung();
  const double dTheory = std::pow(15 * ms * v0 * v0 / (16 * Ys * std::sqrt(Rs)), 0.4);
  const double fTheory = 4.0 / 3.0 * Ys * std::sqrt(Rs) * std::pow(dTheory, 1.5);
  const double tTheory = 2.868 * std::pow(ms * ms / (Rs * Ys * Ys * v0), 0.2);
  CHECK(rel(dmax, dTheory) < 0.01);
  CHECK(rel(fmax, fTheory) < 0.01);
  CHECK(rel(steps * w.dt, tTheory) < 0.01);
  CHECK(rel(w.kinetic(), ke0) < 1e-4);
  CHECK(w.b.v[0].x() < 0);
}

TEST_CASE("hertz-mindlin: damped impact closes the energy balance") {
  const HertzMindlin law = caseLaw(0.5, 0.5);
  MiniWorld w(law, 1e-7);
  w.addSphere(Vec3(0, 0, kR + 1e-7), Vec3(0.3, 0, -0.5));
  w.addFloor();
  w.finalize();
  const double e0 = w.kinetic();
  double worst = 0;
  for (int s = 0; s < 6000; ++s) {
    w.step();
    worst = std::max(worst, std::abs(w.kinetic() + w.last.elasticEnergy + w.dissipatedTotal - e0));
  }
  CHECK(w.contacts.empty());
  CHECK(w.dissipatedTotal > 0.5 * e0); // e = 0.5 loses 3/4 of the normal part
  CHECK(worst < 2e-3 * e0);            // about 2e-2 without the k_t(delta) term
}

TEST_CASE("hertz-mindlin: dynamic calibration of CASE.md section 10 (LIGGGHTS column)") {
  const HertzMindlin law = caseLaw();
  MiniWorld w(law, 1e-6);
  const double r = 0.001;
  w.addSphere(Vec3(-0.0011, 0.0, 0.005), Vec3(0.25, 0, 0), r);
  w.addSphere(Vec3(0.0011, 0.0, 0.005), Vec3(-0.25, 0, 0), r);
  w.addSphere(Vec3(0.005, 0.0, 0.0011), Vec3(0, 0, -0.5), r);
  w.addSphere(Vec3(-0.005, 0.005, 0.0011), Vec3(0.5, 0, -0.5), r);
  w.addSphere(Vec3(-0.005, -0.005, 0.0011), Vec3(0.05, 0, -0.5), r);
  w.addSphere(Vec3(-0.0011, -0.0004, 0.008), Vec3(0.25, 0, 0), r);
  w.addSphere(Vec3(0.0011, 0.0004, 0.008), Vec3(-0.25, 0, 0), r);
  w.addFloor();
  w.finalize();
  for (int s = 0; s < 2000; ++s) w.step();
  const auto& v = w.b.v;
  const auto& om = w.b.w;
  // Printed by LIGGGHTS with 8 significant digits.
  CHECK(rel(v[0].x(), -0.12498865) < 1e-7);
  CHECK(rel(v[2].z(), 0.25002981) < 1e-7);
  CHECK(rel(v[3].x(), 0.35487840) < 1e-7);
  CHECK(rel(om[3].y(), 358.4875) < 1e-6);
  CHECK(rel(v[4].x(), 0.03602287) < 1e-6);
  CHECK(rel(om[4].y(), 34.58035) < 1e-6);
  CHECK(rel(v[5].x(), -0.07362873) < 1e-7);
  CHECK(rel(v[5].y(), -0.11369479) < 1e-7);
  CHECK(rel(om[5].z(), 70.12104) < 1e-6);
}

TEST_CASE("hertz-mindlin: no_tension clamps the damped tensile end of a contact at zero") {
  // Separating at 0.1 m/s with a small overlap: k_n delta < gamma_n v_n.
  const auto run = [](const std::string& noTension) {
    const auto law = make<HertzMindlin>({{"youngs_modulus", num(kE)},
                                         {"poisson_ratio", num(kNu)},
                                         {"restitution", num(0.5)},
                                         {"friction", num(0.5)},
                                         {"no_tension", text(noTension)}});
    MiniWorld w(law, 1e-6);
    w.addSphere(Vec3(0, 0, kR - 1e-8), Vec3(0.05, 0, 0.1));
    w.addFloor();
    w.pairs.emplace_back(0, 1);
    w.state = {0, 0, 0};
    vedo::Contact c = w.geometry(0);
    vedo::SolveTotals tot;
    law.solve(w.ctx(), &c, 1, w.state.data(), tot);
    return c.force;
  };
  const Vec3 pulled = run("false"), clamped = run("true");
  CHECK(pulled.z() < 0);
  CHECK(pulled.x() == 0); // exact cap: mu max(F_n, 0) = 0 in tension
  CHECK(clamped.isZero(0));
}
