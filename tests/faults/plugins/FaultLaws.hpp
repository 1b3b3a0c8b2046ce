// Trivial factories for the fault plugins: each bad plugin registers real
// names, so a test can tell whether anything of a refused plugin leaked
// into the host's registry.
#pragma once

#include "vedo/ImpactSolver.hpp"
#include "vedo/MotionLaw.hpp"
#include "vedo/Registry.hpp"

namespace vedo::faults {

class NullLaw final : public ImpactSolver {
public:
  explicit NullLaw(const Params&) {}
  void solve(const InteractionContext&, Contact* contacts, std::size_t n, Scalar*,
             SolveTotals&) const override {
    for (std::size_t k = 0; k < n; ++k) {
      contacts[k].force.setZero();
      contacts[k].couple.setZero();
    }
  }
};

class Frozen final : public MotionLaw {
public:
  explicit Frozen(const Params&) {}
  bool respondsToForces() const override { return false; }
  Scalar kickDrift(const MotionContext&, BodyStore&, const Index*, std::size_t) const override {
    return 0;
  }
  Scalar kick(const MotionContext&, BodyStore&, const Index*, std::size_t) const override {
    return 0;
  }
};

inline Factory<ImpactSolver> nullLaw(const std::string& name) {
  return makeFactory<NullLaw, ImpactSolver>(name, "does nothing (fault test)", {});
}

} // namespace vedo::faults
