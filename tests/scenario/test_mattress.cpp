// The spring mattress of section 5.1 (scenarios/mattress.yaml), smaller: the
// same balls, spacing, springs and cylinders, an n x n lattice.
//  * the red ball bounces back and leaves; only bonds plus a few red-blue
//    candidates are held, and edge balls bond to their cylinder only;
//  * undamped, the total energy stays within velocity Verlet's bound;
//  * a longitudinal plane pulse travels at the lattice speed a sqrt(k/m).
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using namespace vedo;

namespace {

const double kA = 0.3, kRb = 0.15, kRr = 0.8, kRho = 1000, kK = 1e5, kKrb = 1e6, kDt = 1e-4;

double sphereMass(double r) {
  return 4.0 / 3.0 * M_PI * r * r * r * kRho;
}

// nx x ny blue balls at spacing a centred on the origin, a fixed cylinder one
// spacing beyond each edge, bonds to initial neighbours (no tolerance: touching
// balls must bond despite rounding); the red ball above the centre (if
// wanted), 0.05 from the mattress, falling at 3.
std::string mattress(int nx, int ny, bool ball, double endTime) {
  const double hx = 0.5 * (nx - 1) * kA, hy = 0.5 * (ny - 1) * kA;
  std::ostringstream y;
  y.precision(17);
  y << "vedo: 1\nplugins: [spheres, walls, contact-laws]\n"
    << "system: {dt: " << kDt << ", end_time: " << endTime << "}\n"
    << "models:\n"
    << "  red: {shape: sphere, radius: " << kRr << ", density: " << kRho << ", group: red}\n"
    << "  blue: {shape: sphere, radius: " << kRb << ", density: " << kRho << ", group: blue}\n"
    << "  ex: {shape: cylinder, radius: " << kRb << ", half_length: " << hx + kRb
    << ", density: 1000, behavior: fixed, group: boundary}\n"
    << "  ey: {shape: cylinder, radius: " << kRb << ", half_length: " << hy + kRb
    << ", density: 1000, behavior: fixed, group: boundary}\n"
    << "objects:\n";
  if (ball)
    y << "  - {model: red, position: [0, 0, " << kRr + kRb + 0.05 << "], velocity: [0, 0, -3]}\n";
  y << "  - lattice: {model: blue, type: sc, origin: [" << -hx << ", " << -hy
    << ", 0], spacing: " << kA << ", count: [" << nx << ", " << ny << ", 1]}\n"
    << "  - {model: ex, position: [0, " << -hy - kA << ", 0], axis: [1, 0, 0]}\n"
    << "  - {model: ex, position: [0, " << hy + kA << ", 0], axis: [1, 0, 0]}\n"
    << "  - {model: ey, position: [" << -hx - kA << ", 0, 0], axis: [0, 1, 0]}\n"
    << "  - {model: ey, position: [" << hx + kA << ", 0, 0], axis: [0, 1, 0]}\n"
    << "interactions:\n"
    << "  - {between: [blue, blue], solver: two-way-spring, params: {k: " << kK << "},\n"
    << "     bonds: initial-neighbours}\n"
    << "  - {between: [blue, boundary], solver: two-way-spring, params: {k: " << kK << "},\n"
    << "     bonds: initial-neighbours}\n";
  if (ball)
    y << "  - {between: [red, blue], solver: one-way-spring, params: {k: " << kKrb << "}}\n";
  return y.str();
}

const InteractionGroup& groupNamed(const Simulation& s, const std::string& part) {
  for (const auto& g : s.groups)
    if (g.name.find(part) != std::string::npos) return g;
  FAIL("no interaction group " << part);
  return s.groups.front();
}

} // namespace

TEST_CASE("mattress: the red ball bounces back; bonds plus few candidates; energy bound") {
  const int n = 21;
  Assembly as = test::harness().assemble(mattress(n, n, true, 4.0));
  Simulation& s = *as.simulation;
  const std::size_t bonds = 2 * n * (n - 1) + 4 * n;
  // Edge balls bond to the one cylinder beside them (corner balls to two),
  // not to every ball inside a cylinder's bounding sphere.
  REQUIRE(groupNamed(s, "(blue-boundary)").pairs.size() == std::size_t(4 * n));
  REQUIRE(groupNamed(s, "(blue-blue)").pairs.size() == std::size_t(2 * n * (n - 1)));
  // Bonds start at their rest length: no force anywhere, nothing stored.
  double fmax = 0;
  for (std::size_t i = 0; i < s.bodies.size(); ++i)
    if (std::isfinite(s.bodies.invMass[i]) && s.bodies.invMass[i] > 0)
      fmax = std::max(fmax, s.bodies.f[i].norm());
  CHECK(fmax < 1e-9);
  CHECK(s.energies().elastic == 0);

  const Index red = s.indexOf(1);
  const double mb = sphereMass(kRb), mr = sphereMass(kRr);
  const double e0 = s.energies().total();
  REQUIRE(e0 == Approx(0.5 * mr * 9).epsilon(1e-12));
  const InteractionGroup& rb = groupNamed(s, "one-way-spring");

  bool touched = false, left = false;
  double vzMin = 0, worst = 0, zMin = 1e9;
  std::size_t maxPairs = 0, maxContacts = 0;
  while (s.time() < 4.0 && !left) {
    s.step();
    const double vz = s.bodies.v[red].z();
    vzMin = std::min(vzMin, vz);
    zMin = std::min(zMin, s.bodies.x[red].z());
    maxPairs = std::max<std::size_t>(maxPairs, s.pairCount());
    maxContacts = std::max<std::size_t>(maxContacts, rb.contactsNow);
    worst = std::max(worst, std::abs(s.energies().total() - e0) / e0);
    if (rb.contactsNow > 0) touched = true;
    // Left: moving up, no contact, and above every blue ball of its footprint.
    if (touched && rb.contactsNow == 0 && vz > 0) {
      const Vec3 xr = s.bodies.x[red];
      double top = -1e9;
      for (std::size_t i = 0; i < s.bodies.size(); ++i) {
        const Vec3& x = s.bodies.x[i];
        if (s.bodies.radius[i] == kRb && std::hypot(x.x() - xr.x(), x.y() - xr.y()) < kRr + kRb)
          top = std::max(top, x.z());
      }
      left = xr.z() - kRr - kRb > top;
    }
  }
  INFO("t " << s.time() << ", lowest z " << zMin << ", vz " << s.bodies.v[red].z());
  REQUIRE(touched);
  CHECK(vzMin == Approx(-3).margin(1e-12)); // it came in at full speed
  REQUIRE(left);
  CHECK(s.bodies.v[red].z() > 0.3); // a real rebound, not a creep
  CHECK(zMin < 0.5);                // the mattress deformed to stop it

  // Interaction instances: the bonds plus only the red-blue candidates the
  // broad phase finds, a few dozen at most (the red ball's footprint).
  INFO("max instances " << maxPairs << ", max red-blue contacts " << maxContacts);
  CHECK(maxPairs >= bonds);
  CHECK(maxPairs <= bonds + 60);

  // Velocity Verlet's energy error is at most (omega_max dt)^2 / 4 relative.
  // omega_max^2 <= the largest Gershgorin row sum of M^-1/2 H M^-1/2: a
  // spring of stiffness k has a Hessian block of norm <= k at any angle (the
  // transverse term is k (1 - d0/d)), so a blue ball with four bonds gives
  // 8k/m_b (= 2 sqrt(2k/m) squared, the bound for bonds at any angle; the
  // flat lattice's in-plane modes only reach 2 sqrt(k/m)), plus the red
  // contact k_rb (1/m_b + 1/sqrt(m_b m_r)); the red ball's row is
  // n_c k_rb (1/m_r + 1/sqrt(m_r m_b)) for n_c contacts.
  const double cross = kKrb / std::sqrt(mb * mr);
  const double w2 =
      std::max(8 * kK / mb + kKrb / mb + cross, double(maxContacts) * (kKrb / mr + cross));
  const double bound = w2 * kDt * kDt / 4;
  INFO("energy: worst " << worst << ", bound " << bound);
  CHECK(worst < bound);
  CHECK(worst > 0); // the run did exchange energy; a zero here would mean nothing was measured
}

TEST_CASE("mattress: a longitudinal pulse travels at a sqrt(k/m)") {
  // A strip of the mattress (same bonds, cylinders at all edges), every row
  // kicked along x with the same smooth velocity profile. Rows move alike, so
  // the y bonds only shear (no first-order force) and each row is a chain:
  // omega = 2 sqrt(k/m) sin(q a / 2), long-wavelength speed c = a sqrt(k/m).
  // A velocity-only pulse splits into two halves moving at +-c; the peak of
  // the right-going half reaches column d at t = d a / c once the halves no
  // longer overlap (d >= 3 sigma). Width sigma = 4 spacings: the group
  // velocity c cos(q a / 2) of its spectrum falls short of c by about
  // 1 / (8 sigma^2) = 0.8 %. The edges (41 columns away) reflect too late to
  // reach the probes.
  const int nx = 81, ny = 5, mid = nx / 2;
  const double sigma = 4, v0 = 0.01; // small: strains ~ v0 / c = 4e-4, linear
  const double mb = sphereMass(kRb), c = kA * std::sqrt(kK / mb);
  const std::vector<int> dist{12, 15, 18, 21, 24, 27};
  const double tEnd = (dist.back() + 4) * kA / c;
  Assembly as = test::harness().assemble(mattress(nx, ny, false, tEnd));
  Simulation& s = *as.simulation;
  REQUIRE(groupNamed(s, "(blue-blue)").pairs.size() == std::size_t(nx * (ny - 1) + ny * (nx - 1)));
  const double x0 = -0.5 * (nx - 1) * kA;
  std::vector<Index> probe(dist.size(), kNoIndex);
  for (std::size_t i = 0; i < s.bodies.size(); ++i) {
    if (s.bodies.radius[i] != kRb) continue;
    const Vec3& x = s.bodies.x[i];
    const int col = int(std::lround((x.x() - x0) / kA));
    s.bodies.v[i] = Vec3(v0 * std::exp(-0.5 * std::pow((col - mid) / sigma, 2)), 0, 0);
    if (std::abs(x.y()) < 1e-9)
      for (std::size_t k = 0; k < dist.size(); ++k)
        if (col == mid + dist[k]) probe[k] = Index(i);
  }
  for (Index p : probe) REQUIRE(p != kNoIndex);
  s.computeImpacts();

  // Peak of v_x at each probe, refined by a parabola through the samples.
  std::vector<double> best(dist.size(), -1), tPeak(dist.size(), 0), prev1(dist.size(), 0),
      prev2(dist.size(), 0);
  while (s.time() < tEnd) {
    s.step();
    for (std::size_t k = 0; k < dist.size(); ++k) {
      const double v = s.bodies.v[probe[k]].x();
      // prev1 is a local maximum between prev2 and v.
      if (prev1[k] > best[k] && prev1[k] >= prev2[k] && prev1[k] > v) {
        best[k] = prev1[k];
        const double den = prev2[k] - 2 * prev1[k] + v;
        const double off = den != 0 ? 0.5 * (prev2[k] - v) / den : 0;
        tPeak[k] = s.time() - kDt + off * kDt;
      }
      prev2[k] = prev1[k];
      prev1[k] = v;
    }
  }
  // Least-squares t = d a / c_fit + t0.
  double sd = 0, st = 0, sdd = 0, sdt = 0;
  const double m = double(dist.size());
  for (std::size_t k = 0; k < dist.size(); ++k) {
    REQUIRE(best[k] > 0.2 * v0); // the pulse did arrive (half amplitude 0.5 v0)
    const double d = dist[k] * kA;
    sd += d;
    st += tPeak[k];
    sdd += d * d;
    sdt += d * tPeak[k];
  }
  const double slope = (m * sdt - sd * st) / (m * sdd - sd * sd);
  const double t0 = (st - slope * sd) / m;
  const double cFit = 1 / slope;
  INFO("c lattice " << c << ", fitted " << cFit << " (error " << (cFit - c) / c * 100
                    << " %), intercept " << t0 << " s");
  CHECK(cFit == Approx(c).epsilon(0.05));
  CHECK(std::abs(t0) < 2 * kA / c); // the front starts from the kicked column
}
