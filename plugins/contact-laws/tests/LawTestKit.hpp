// Shared test scaffolding: parameter construction, the CASE.md material and a
// tiny explicit world (spheres and a floor plane z = 0) that drives a solver
// the way the kernel does, with LIGGGHTS' velocity Verlet (nve/sphere).
#pragma once

#include "vedo/Contact.hpp"
#include "vedo/ImpactSolver.hpp"
#include "vedo/Params.hpp"
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace lawtest {

using vedo::Index;
using vedo::Scalar;
using vedo::Vec3;

constexpr double kPi = 3.14159265358979323846;

inline vedo::RawParam num(double x) {
  vedo::RawParam r;
  r.kind = vedo::ParamKind::Scalar;
  r.scalar = x;
  return r;
}
inline vedo::RawParam text(std::string s) {
  vedo::RawParam r;
  r.kind = vedo::ParamKind::Text;
  r.text = std::move(s);
  return r;
}

template <class Law> Law make(const vedo::RawParams& raw) {
  return Law(vedo::Params::validate(Law::specs(), raw, vedo::SourceLoc{"test.yaml", 1, 1}, "law"));
}

// CASE.md section 1.
constexpr double kR = 1.0e-3;
constexpr double kRho = 2500;
constexpr double kE = 5.0e6;
constexpr double kNu = 0.3;
inline double sphereMass(double r = kR) {
  return 4.0 / 3.0 * kPi * r * r * r * kRho;
}

struct MiniWorld {
  explicit MiniWorld(const vedo::ImpactSolver& l, double step) : law(l), dt(step) {}

  const vedo::ImpactSolver& law;
  double dt;
  vedo::BodyStore b;
  std::vector<double> inertia; // scalar moment of inertia; 0 = does not rotate
  std::vector<bool> isFloor;
  std::vector<std::pair<Index, Index>> pairs; // slot = position in this list
  std::vector<Scalar> state;
  std::vector<char> live;
  std::vector<vedo::Contact> contacts; // of the last force evaluation
  vedo::SolveTotals last;
  double dissipatedTotal = 0;
  double t = 0;
  Vec3 gravity = Vec3::Zero();

  Index add(const Vec3& x, const Vec3& v, double r, double m, bool floor = false) {
    const Index i = Index(b.size());
    b.x.push_back(x);
    b.v.push_back(v);
    b.q.push_back(vedo::Quat::Identity());
    b.w.push_back(Vec3::Zero());
    b.f.push_back(Vec3::Zero());
    b.t.push_back(Vec3::Zero());
    b.mass.push_back(floor ? 0 : m);
    b.invMass.push_back(floor ? 0 : 1 / m);
    b.inertia.push_back(Vec3::Zero());
    b.invInertia.push_back(Vec3::Zero());
    b.radius.push_back(r);
    b.id.push_back(i + 1);
    inertia.push_back(floor ? 0 : 0.4 * m * r * r);
    isFloor.push_back(floor);
    return i;
  }
  Index addSphere(const Vec3& x, const Vec3& v, double r = kR, double m = sphereMass()) {
    return add(x, v, r, m);
  }
  Index addFloor() { return add(Vec3::Zero(), Vec3::Zero(), 1.0, 0, true); }

  // Every sphere pair and every sphere-floor pair is a candidate (or a bond).
  void finalize() {
    for (Index i = 0; i < b.size(); ++i)
      for (Index j = i + 1; j < b.size(); ++j) {
        if (isFloor[i] && isFloor[j]) continue;
        pairs.emplace_back(isFloor[i] ? j : i, isFloor[i] ? i : j);
      }
    state.assign(pairs.size() * law.stateSize(), 0);
    live.assign(pairs.size(), 0);
    computeForces();
  }

  vedo::InteractionContext ctx() const {
    vedo::InteractionContext c;
    c.bodies = &b;
    c.dt = dt;
    c.t = t;
    return c;
  }

  // Geometry as the sphere detectors give it: ri, rj to the middle of the
  // overlap, n from j to i.
  vedo::Contact geometry(Index p) const {
    const auto [i, j] = pairs[p];
    vedo::Contact c{};
    c.i = i;
    c.j = j;
    c.slot = p;
    c.pair = p;
    if (isFloor[j]) {
      c.n = Vec3(0, 0, 1);
      c.overlap = b.radius[i] - b.x[i].z();
      c.radius = b.radius[i];
      c.ri = -(b.radius[i] - 0.5 * c.overlap) * c.n;
      c.rj = b.x[i] + c.ri - b.x[j];
    } else {
      const Vec3 d = b.x[i] - b.x[j];
      const double dist = d.norm();
      c.n = d / dist;
      c.overlap = b.radius[i] + b.radius[j] - dist;
      c.radius = b.radius[i] * b.radius[j] / (b.radius[i] + b.radius[j]);
      c.ri = -(b.radius[i] - 0.5 * c.overlap) * c.n;
      c.rj = (b.radius[j] - 0.5 * c.overlap) * c.n;
    }
    c.force = Vec3::Constant(std::nan(""));
    c.couple = Vec3::Constant(std::nan(""));
    return c;
  }

  void computeForces() {
    for (Index i = 0; i < b.size(); ++i) {
      b.f[i] = b.mass[i] * gravity;
      b.t[i].setZero();
    }
    contacts.clear();
    const unsigned ss = law.stateSize();
    const vedo::InteractionContext cx = ctx();
    for (Index p = 0; p < pairs.size(); ++p) {
      vedo::Contact c = geometry(p);
      if (!law.bonded() && !(c.overlap > 0)) {
        live[p] = 0;
        continue;
      }
      if (!live[p]) {
        for (unsigned s = 0; s < ss; ++s) state[p * ss + s] = 0;
        law.onCreate(cx, c, state.data() + p * ss);
        live[p] = 1;
      }
      contacts.push_back(c);
    }
    last = vedo::SolveTotals{};
    law.solve(cx, contacts.data(), contacts.size(), state.data(), last);
    dissipatedTotal += last.dissipated;
    for (const auto& c : contacts) {
      b.f[c.i] += c.force;
      b.f[c.j] -= c.force;
      b.t[c.i] += c.ri.cross(c.force) + c.couple;
      b.t[c.j] -= c.rj.cross(c.force) + c.couple;
    }
  }

  void kick() {
    for (Index i = 0; i < b.size(); ++i) {
      b.v[i] += 0.5 * dt * b.invMass[i] * b.f[i];
      if (inertia[i] > 0) b.w[i] += 0.5 * dt / inertia[i] * b.t[i];
    }
  }

  void step() {
    kick();
    for (Index i = 0; i < b.size(); ++i) b.x[i] += dt * b.v[i];
    t += dt;
    computeForces();
    kick();
  }

  double kinetic() const {
    double k = 0;
    for (Index i = 0; i < b.size(); ++i)
      k += 0.5 * b.mass[i] * b.v[i].squaredNorm() + 0.5 * inertia[i] * b.w[i].squaredNorm();
    return k;
  }
};

} // namespace lawtest
