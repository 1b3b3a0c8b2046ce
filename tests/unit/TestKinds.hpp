// Minimal shape, detector and law defined inside the tests, so that kernel
// tests do not depend on any plugin.
#pragma once

#include "vedo/Assembler.hpp"
#include "vedo/Registry.hpp"

#include <cmath>

namespace vedo::test {

class Ball : public DiscreteObjectType {
public:
  explicit Ball(const Params&) {}
  std::vector<Scalar> shapeRow(const Params& p) const override { return {p.scalar("radius")}; }
  MassProperties massProperties(const Scalar* row) const override {
    MassProperties m;
    m.volume = 4.0 / 3.0 * M_PI * row[0] * row[0] * row[0];
    m.inertiaPerMass = Vec3::Constant(0.4 * row[0] * row[0]);
    m.boundingRadius = row[0];
    return m;
  }
  Scalar surfaceDistance(const BodyStore& b, Index i, const Scalar* row,
                         const Vec3& p) const override {
    return (p - b.x[i]).norm() - row[0];
  }
  std::vector<std::string> rowNames() const override { return {"radius"}; }
};

class BallBall : public ContactDetector {
public:
  explicit BallBall(const Params&) {}
  void detect(const InteractionContext& c, const PairRef* p, Index first, std::size_t n,
              ContactBuffer& out) const override {
    const BodyStore& b = *c.bodies;
    for (std::size_t k = 0; k < n; ++k) {
      const Vec3 d = b.x[p[k].i] - (b.x[p[k].j] + c.images[p[k].image]);
      const Scalar dist = d.norm(), ri = b.radius[p[k].i], rj = b.radius[p[k].j];
      Contact& r = out.slot();
      r.i = p[k].i;
      r.j = p[k].j;
      r.pair = r.slot = first + Index(k);
      r.overlap = ri + rj - dist;
      r.n = d / dist;
      r.radius = ri * rj / (ri + rj);
      r.ri = -(ri - r.overlap / 2) * r.n;
      r.rj = (rj - r.overlap / 2) * r.n;
      if (-r.overlap < c.maxGap) out.commit();
    }
  }
};

// Linear repulsion with a history slot counting the steps of each contact,
// so that tests can see whether history survives neighbour rebuilds.
class Counting : public ImpactSolver {
public:
  explicit Counting(const Params& p) : k_(p.scalar("k")) {}
  unsigned stateSize() const override { return 1; }
  void solve(const InteractionContext&, Contact* c, std::size_t n, Scalar* state,
             SolveTotals& t) const override {
    for (std::size_t q = 0; q < n; ++q) {
      state[c[q].slot] += 1;
      c[q].force = k_ * std::max<Scalar>(0, c[q].overlap) * c[q].n;
      c[q].couple.setZero();
      t.elasticEnergy += 0.5 * k_ * c[q].overlap * c[q].overlap;
      ++t.active;
    }
  }

private:
  Scalar k_;
};

inline void registerTestKinds(Registry& reg) {
  registerBuiltins(reg);
  Registrar r(reg, "test");
  r.addShape(makeFactory<Ball, DiscreteObjectType>(
      "ball", "test sphere", {requiredScalar("radius", "m", 0, 1e9, "radius")}));
  DetectorFactory d;
  d.name = "ball-ball";
  d.shapeA = d.shapeB = "ball";
  d.make = [](const Params& p) { return std::make_unique<BallBall>(p); };
  r.addDetector(d);
  r.addSolver(makeFactory<Counting, ImpactSolver>(
      "counting", "test law", {scalarParam("k", "N/m", 1000, 0, 1e12, "stiffness")}));
}

inline RawParam rawNumber(double v) {
  RawParam r;
  r.scalar = v;
  return r;
}

// A world of balls at the given positions, all in one group with the test law.
inline DOWorld ballWorld(const std::vector<Vec3>& x, Scalar radius, Scalar dt, Scalar end) {
  DOWorld w;
  w.file = "unit";
  w.system.dt = dt;
  w.system.endTime = end;
  DOModel m;
  m.name = "ball";
  m.shape = "ball";
  m.shapeParams["radius"] = rawNumber(radius);
  m.density = 1000;
  m.group = "g";
  w.models.push_back(m);
  for (const auto& p : x) {
    DOStatus s;
    s.position = p;
    w.bodies.push_back(s);
  }
  IactModel im;
  im.groupA = im.groupB = "g";
  im.solver = "counting";
  w.interactions.push_back(im);
  return w;
}

} // namespace vedo::test
