// The motion laws through the real kernel: free spheres reach equipartition,
// diffuse with the Stokes-Einstein coefficient, settle at the Stokes velocity
// under 3000 g, and the bath work closes the energy balance. Each statistical
// check allows 3 standard errors of the estimate.
#include "ColloidTestKit.hpp"
#include "Normals.hpp"
#include "Physics.hpp"

#include <catch2/catch.hpp>
#include <sstream>

using namespace vedo;
using colloids::kBoltzmann;
using colloids::kPi;

namespace {
constexpr double kA = 0.225e-6, kRho = 3970, kMu = 8.9e-4, kT = 298.15;
const double kMass = 4.0 / 3.0 * kPi * kA * kA * kA * kRho;
const double kZeta = 6 * kPi * kMu * kA;
const double kTau = kMass / kZeta;         // momentum relaxation time
const double kD = kBoltzmann * kT / kZeta; // Stokes-Einstein

// Free spheres on a lattice far apart; no interactions are declared.
std::string freeSpheres(const std::string& law, double dt, int nx, int ny, int nz,
                        const std::string& extra = "", const std::string& field = "",
                        double temperature = kT) {
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, colloids]\n"
    << "system: {dt: " << dt << ", end_time: 1, seed: 7" << field << "}\n"
    << "models:\n  p: {shape: sphere, radius: " << kA << ", density: " << kRho
    << ", behavior: {law: " << law << ", viscosity: " << kMu << ", temperature: " << temperature
    << extra << "}}\n"
    << "objects:\n  - lattice: {model: p, type: sc, origin: [0, 0, 0], spacing: 1.0e-5, count: ["
    << nx << ", " << ny << ", " << nz << "]}\n";
  return y.str();
}
} // namespace

TEST_CASE("langevin: free spheres reach equipartition, 1/2 m <vx^2> = 1/2 kT", "[langevin]") {
  // dt = tau/2: GJF gives the exact Maxwell variance at any dt.
  Assembly a = coltest::kernel().assemble(freeSpheres("langevin", 0.5 * kTau, 8, 8, 8));
  Simulation& s = *a.simulation;
  for (int k = 0; k < 100; ++k) s.step(); // 50 tau: forget v = 0
  std::vector<double> e[3];
  for (int sample = 0; sample < 100; ++sample) {
    for (int k = 0; k < 10; ++k) s.step(); // 5 tau apart: independent
    for (std::size_t i = 0; i < s.bodies.size(); ++i)
      for (int d = 0; d < 3; ++d)
        e[d].push_back(0.5 * s.bodies.mass[i] * s.bodies.v[i][d] * s.bodies.v[i][d]);
  }
  const double half = 0.5 * kBoltzmann * kT;
  for (int d = 0; d < 3; ++d) {
    const auto st = coltest::stats(e[d]);
    INFO("axis " << d << ": " << st.mean / half << " +- " << st.se / half << " of kT/2");
    CHECK(std::abs(st.mean - half) < 3 * st.se);
  }
}

TEST_CASE("langevin and brownian: MSD grows as 2 d D t with Stokes-Einstein D", "[langevin]") {
  for (std::string law : {"langevin", "brownian"}) {
    // In the xy plane (d = 2), as in the paper; dt = tau for langevin (exact
    // diffusion for any dt) and 20 tau for the overdamped law.
    const double dt = law == "langevin" ? kTau : 20 * kTau;
    Assembly a = coltest::kernel().assemble(freeSpheres(law, dt, 32, 32, 1, ", plane: xy"));
    Simulation& s = *a.simulation;
    for (int k = 0; k < 50; ++k) s.step();
    std::vector<Vec3> x0(s.bodies.size());
    for (std::size_t i = 0; i < x0.size(); ++i) x0[i] = s.bodies.x[i];
    const double t0 = s.time();
    for (double span : {100 * kTau, 400 * kTau}) {
      while (s.time() - t0 < span * (1 - 1e-9)) s.step();
      const double t = s.time() - t0;
      std::vector<double> r2;
      for (std::size_t i = 0; i < x0.size(); ++i) {
        const Vec3 d = s.bodies.x[i] - x0[i];
        CHECK(d.z() == 0);
        r2.push_back(d.squaredNorm());
      }
      // Langevin from equilibrium: 2dD (t - tau (1 - e^-t/tau)); overdamped: 2dDt.
      const double expected =
          2 * 2 * kD * (law == "langevin" ? t - kTau * (1 - std::exp(-t / kTau)) : t);
      const auto st = coltest::stats(r2);
      INFO(law << ", t = " << t / kTau << " tau: MSD / expected " << st.mean / expected << " +- "
               << st.se / expected);
      CHECK(std::abs(st.mean - expected) < 3 * st.se);
    }
  }
}

TEST_CASE("langevin and brownian: spheres under 3000 g settle at the Stokes velocity",
          "[langevin]") {
  const double g = 3000 * 9.81, rhoF = 997;
  const double vs = 2 * (kRho - rhoF) * g * kA * kA / (9 * kMu); // buoyant Stokes velocity
  for (std::string law : {"langevin", "brownian"}) {
    const double dt = law == "langevin" ? 2 * kTau : 20 * kTau;
    Assembly a = coltest::kernel().assemble(
        freeSpheres(law, dt, 8, 8, 8, ", fluid_density: 997",
                    ", fields: [{type: acceleration, a: [-29430, 0, 0]}]"));
    Simulation& s = *a.simulation;
    std::vector<Vec3> x0(s.bodies.size());
    for (std::size_t i = 0; i < x0.size(); ++i) x0[i] = s.bodies.x[i];
    while (s.time() < 1e-4 * (1 - 1e-9)) s.step();
    const double t = s.time();
    // From rest, the inertial lag is vs tau (langevin); none when overdamped.
    const double lag = law == "langevin" ? kTau * (1 - std::exp(-t / kTau)) : 0;
    std::vector<double> vx;
    for (std::size_t i = 0; i < x0.size(); ++i)
      vx.push_back(-(s.bodies.x[i].x() - x0[i].x()) / (t - lag));
    const auto st = coltest::stats(vx);
    INFO(law << ": v / v_Stokes = " << st.mean / vs << " +- " << st.se / vs);
    CHECK(std::abs(st.mean - vs) < 3 * st.se);
    CHECK(st.se < 0.02 * vs); // the test has power
  }
}

TEST_CASE("langevin and brownian: bath work closes the energy balance", "[langevin]") {
  for (std::string law : {"langevin", "brownian"}) {
    const double dt = law == "langevin" ? kTau : 20 * kTau;
    Assembly a = coltest::kernel().assemble(
        freeSpheres(law, dt, 4, 4, 4, ", fluid_density: 997",
                    ", fields: [{type: acceleration, a: [-29430, 0, -9.81]}]"));
    Simulation& s = *a.simulation;
    const Energies e0 = s.energies();
    for (int k = 0; k < 200; ++k) s.step();
    const Energies e1 = s.energies();
    const double change = e1.total() + e1.dissipated - e0.total() - e0.dissipated;
    INFO(law << ": energy change " << change << " J, bath work " << e1.exchanged << " J");
    CHECK(change == Approx(e1.exchanged - e0.exchanged).epsilon(1e-3));
  }
}

TEST_CASE("langevin: a run is reproducible and depends on the seed", "[langevin]") {
  auto run = [](const std::string& y) {
    Assembly a = coltest::kernel().assemble(y);
    for (int k = 0; k < 20; ++k) a.simulation->step();
    return a.simulation->bodies.x;
  };
  const std::string y = freeSpheres("langevin", kTau, 4, 4, 4);
  CHECK(run(y) == run(y));
  std::string other = y;
  other.replace(other.find("seed: 7"), 7, "seed: 8");
  CHECK(run(other) != run(y));
}

TEST_CASE("polar-method normals: mean 0, variance 1, fourth moment 3", "[langevin]") {
  std::vector<double> z1, z2, z4;
  for (std::uint64_t k = 0; k < 200000; ++k) {
    std::uint64_t st = hashKeys(11, k, 3);
    double z[3];
    colloids::normals(st, z, 3);
    for (double v : z) {
      z1.push_back(v);
      z2.push_back(v * v);
      z4.push_back(v * v * v * v);
    }
  }
  const auto m1 = coltest::stats(z1), m2 = coltest::stats(z2), m4 = coltest::stats(z4);
  INFO("mean " << m1.mean << " +- " << m1.se << ", <z^2> " << m2.mean << " +- " << m2.se
               << ", <z^4> " << m4.mean << " +- " << m4.se);
  CHECK(std::abs(m1.mean) < 3 * m1.se);
  CHECK(std::abs(m2.mean - 1) < 3 * m2.se);
  CHECK(std::abs(m4.mean - 3) < 3 * m4.se);
}
