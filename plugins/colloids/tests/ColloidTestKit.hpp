// Shared test scaffolding: parameters for the laws, and the real kernel
// (tests/support/Harness.hpp) with this plugin loaded once per process.
#pragma once

#include "Harness.hpp"
#include "vedo/Params.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace coltest {

inline vedo::RawParam num(double x) {
  vedo::RawParam r;
  r.kind = vedo::ParamKind::Scalar;
  r.scalar = x;
  return r;
}

template <class Law> Law make(const vedo::RawParams& raw) {
  return Law(vedo::Params::validate(Law::specs(), raw, vedo::SourceLoc{"test.yaml", 1, 1}, "law"));
}

// The scenario's material (scenarios/colloids.yaml documents the sources).
inline vedo::RawParams alumina(double zeta) {
  return {{"hamaker", num(3.67e-20)},    {"zeta_potential", num(zeta)},
          {"ionic_strength", num(1e-3)}, {"youngs_modulus", num(380e9)},
          {"poisson_ratio", num(0.22)},  {"work_of_adhesion", num(0.036)},
          {"cutoff_gap", num(4e-9)},     {"range", num(60e-9)}};
}

inline vedo::test::Harness& kernel() {
  static bool loaded = [] {
    vedo::test::harness().loader().load("colloids", vedo::SourceLoc{"test", 0, 0});
    return true;
  }();
  (void)loaded;
  return vedo::test::harness();
}

struct Stats {
  double mean = 0, se = 0;
};
inline Stats stats(const std::vector<double>& x) {
  double s = 0, s2 = 0;
  for (double v : x) s += v;
  const double m = s / double(x.size());
  for (double v : x) s2 += (v - m) * (v - m);
  return {m, std::sqrt(s2 / double(x.size() - 1) / double(x.size()))};
}

} // namespace coltest
