#include "run/TimeStepCheck.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace vedo::host {

namespace {

Scalar expectedSpeed(const Simulation& sim, const DOWorld& world) {
  Vec3 g = Vec3::Zero();
  for (const auto& f : world.system.fields) g += f.acceleration;
  const BodyStore& b = sim.bodies;
  Scalar vmax = 0, lo = std::numeric_limits<Scalar>::infinity(), hi = -lo;
  const Scalar gn = g.norm();
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (!(b.mass[i] > 0)) continue;
    vmax = std::max(vmax, b.v[i].norm());
    if (gn > 0) {
      const Scalar h = b.x[i].dot(g) / gn;
      lo = std::min(lo, h - b.radius[i]);
      hi = std::max(hi, h + b.radius[i]);
    }
  }
  const Scalar fall = gn > 0 && hi > lo ? std::sqrt(2 * gn * (hi - lo)) : 0;
  return 2 * (vmax + fall);
}

} // namespace

bool StabilityReport::anyExceeded() const {
  for (const auto& f : steps)
    if (f.exceeded()) return true;
  for (const auto& f : overlaps)
    if (f.exceeded()) return true;
  return false;
}

StabilityReport stabilityReport(const Simulation& sim, const DOWorld& world) {
  StabilityReport out;
  const Scalar speed = expectedSpeed(sim, world);
  const BodyStore& b = sim.bodies;
  for (const auto& g : sim.groups) {
    if (!g.solver || g.iactModel >= world.interactions.size()) continue;
    const IactModel& im = world.interactions[g.iactModel];
    TimeStepBasis basis;
    basis.speed = speed;
    basis.mass = std::numeric_limits<Scalar>::infinity();
    basis.radius = std::numeric_limits<Scalar>::infinity();
    for (std::size_t i = 0; i < b.size(); ++i) {
      const std::string& name = sim.groupNames[b.group[i]];
      if (name != im.groupA && name != im.groupB) continue;
      if (!(b.mass[i] > 0)) continue; // walls: infinite mass, radius of no meaning
      basis.mass = std::min(basis.mass, b.mass[i]);
      basis.radius = std::min(basis.radius, b.radius[i]);
    }
    if (!std::isfinite(basis.mass)) continue;
    for (const auto& e : g.solver->criticalTimeSteps(basis))
      out.steps.push_back({g.name, e, sim.dt()});
    if (const Scalar d = g.solver->peakOverlap(basis); d > 0)
      out.overlaps.push_back({g.name, speed, d, basis.radius, world.system.maxOverlapRatio});
  }
  return out;
}

int printStabilityReport(const StabilityReport& r, std::FILE* to) {
  int exceeded = 0;
  for (const auto& x : r.steps) {
    const Scalar safe = x.estimate.safeFraction * x.estimate.time;
    if (x.exceeded()) {
      ++exceeded;
      std::fprintf(to, "warning: dt = %.4g s is above %.3g x the %s %.4g s = %.4g s of %s (%s)\n",
                   double(x.dt), double(x.estimate.safeFraction), x.estimate.what.c_str(),
                   double(x.estimate.time), double(safe), x.group.c_str(), x.estimate.why.c_str());
    } else {
      std::fprintf(to,
                   "  time step: %s %.4g s of %s; dt = %.4g s is %.3g of it (safe up to %.3g)\n",
                   x.estimate.what.c_str(), double(x.estimate.time), x.group.c_str(), double(x.dt),
                   double(x.dt / x.estimate.time), double(x.estimate.safeFraction));
    }
  }
  for (const auto& o : r.overlaps) {
    if (o.exceeded()) {
      ++exceeded;
      std::fprintf(to,
                   "warning: at %.4g m/s the peak overlap of %s is %.4g m, %.3g of the smallest "
                   "radius, above max_overlap_ratio = %.3g: the law is too soft for these "
                   "speeds, whatever the time step\n",
                   double(o.speed), o.group.c_str(), double(o.overlap),
                   double(o.overlap / o.radius), double(o.limit));
    } else {
      std::fprintf(to,
                   "  overlap: at %.4g m/s the peak overlap of %s is %.3g of the smallest "
                   "radius (limit %.3g)\n",
                   double(o.speed), o.group.c_str(), double(o.overlap / o.radius), double(o.limit));
    }
  }
  return exceeded;
}

} // namespace vedo::host
