// A two-body world that drives the law the way the kernel does: a record
// exists while the gap is below maxGap(), its history is zeroed when it
// appears and dropped when it goes; velocity Verlet with external forces.
// Body 1 is a sphere or a fixed floor (z = 0, infinite mass).
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"
#include <cmath>
#include <vector>

namespace kit {

using vedo::Scalar;
using vedo::Vec3;

constexpr double kPi = 3.14159265358979323846;
constexpr double kR = 4.0e-3; // the mortar radius of the scenarios
constexpr double kRho = 2300;
inline double sphereMass(double r = kR) {
  return 4.0 / 3.0 * kPi * r * r * r * kRho;
}

inline vedo::RawParam num(double x) {
  vedo::RawParam r;
  r.kind = vedo::ParamKind::Scalar;
  r.scalar = x;
  return r;
}

template <class Law> Law make(const vedo::RawParams& raw) {
  return Law(vedo::Params::validate(Law::specs(), raw, vedo::SourceLoc{"test.yaml", 1, 1}, "law"));
}

struct TwoBodies {
  TwoBodies(const vedo::ImpactSolver& l, double step, bool floor)
      : law(l), dt(step), onFloor(floor) {
    const double m = sphereMass();
    for (int k = 0; k < 2; ++k) {
      const bool fixed = floor && k == 1;
      b.x.push_back(Vec3::Zero());
      b.v.push_back(Vec3::Zero());
      b.q.push_back(vedo::Quat::Identity());
      b.w.push_back(Vec3::Zero());
      b.f.push_back(Vec3::Zero());
      b.t.push_back(Vec3::Zero());
      b.mass.push_back(fixed ? 0 : m);
      b.invMass.push_back(fixed ? 0 : 1 / m);
      b.inertia.push_back(Vec3::Zero());
      b.invInertia.push_back(Vec3::Zero());
      b.radius.push_back(kR);
      b.id.push_back(vedo::Index(k + 1));
    }
    state.assign(law.stateSize(), 0);
  }

  const vedo::ImpactSolver& law;
  double dt;
  bool onFloor;
  vedo::BodyStore b;
  Vec3 external[2] = {Vec3::Zero(), Vec3::Zero()};
  std::vector<Scalar> state;
  bool live = false;
  vedo::Contact last{};
  vedo::SolveTotals totals;
  double dissipated = 0, t = 0;

  double inertia(int k) const { return 0.4 * b.mass[std::size_t(k)] * kR * kR; }

  vedo::Contact geometry() const {
    vedo::Contact c{};
    c.i = 0;
    c.j = 1;
    if (onFloor) {
      c.n = Vec3(0, 0, 1);
      c.overlap = kR - b.x[0].z();
      c.rj = b.x[0] - c.n * (kR - 0.5 * c.overlap) - b.x[1];
    } else {
      const Vec3 d = b.x[0] - b.x[1];
      c.n = d.normalized();
      c.overlap = 2 * kR - d.norm();
      c.rj = (kR - 0.5 * c.overlap) * c.n;
    }
    c.ri = -(kR - 0.5 * c.overlap) * c.n;
    return c;
  }

  double gap() const { return -geometry().overlap; }

  void forces() {
    for (int k = 0; k < 2; ++k) {
      b.f[std::size_t(k)] = external[k];
      b.t[std::size_t(k)].setZero();
    }
    vedo::Contact c = geometry();
    totals = vedo::SolveTotals{};
    if (!(-c.overlap < law.maxGap() || c.overlap > 0)) {
      live = false;
      std::fill(state.begin(), state.end(), 0.0);
      return;
    }
    vedo::InteractionContext cx;
    cx.bodies = &b;
    cx.dt = dt;
    cx.t = t;
    if (!live) {
      std::fill(state.begin(), state.end(), 0.0);
      law.onCreate(cx, c, state.data());
      live = true;
    }
    law.solve(cx, &c, 1, state.data(), totals);
    dissipated += totals.dissipated;
    last = c;
    b.f[0] += c.force;
    b.f[1] -= c.force;
    b.t[0] += c.ri.cross(c.force);
    b.t[1] -= c.rj.cross(c.force);
  }

  void kick() {
    for (std::size_t k = 0; k < 2; ++k) {
      b.v[k] += 0.5 * dt * b.invMass[k] * b.f[k];
      if (b.invMass[k] > 0) b.w[k] += 0.5 * dt / inertia(int(k)) * b.t[k];
    }
  }

  void step() {
    kick();
    for (std::size_t k = 0; k < 2; ++k) b.x[k] += dt * b.v[k];
    t += dt;
    forces();
    kick();
  }

  double kinetic() const {
    double e = 0;
    for (std::size_t k = 0; k < 2; ++k)
      e += 0.5 * b.mass[k] * b.v[k].squaredNorm() + 0.5 * inertia(int(k)) * b.w[k].squaredNorm();
    return e;
  }
};

} // namespace kit
