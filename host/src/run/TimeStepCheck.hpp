// The critical time step of a run, from its laws' estimates (Rayleigh time,
// contact time at the largest expected impact speed): printed by `check`,
// and consulted by `run` when a simulation blows up to say which estimate
// the step exceeded (or that it exceeded none).
#pragma once

#include "vedo/DOWorld.hpp"
#include "vedo/Simulation.hpp"
#include <cstdio>
#include <string>
#include <vector>

namespace vedo::host {

struct TimeStepFinding {
  std::string group; // the interaction group's name
  TimeStepEstimate estimate;
  Scalar dt = 0;
  bool exceeded() const { return dt > estimate.safeFraction * estimate.time; }
};

// A law too soft for the expected speed: its peak overlap over the smallest
// radius exceeds max_overlap_ratio, whatever the step.
struct OverlapFinding {
  std::string group;
  Scalar speed = 0, overlap = 0, radius = 0, limit = 0;
  bool exceeded() const { return overlap > limit * radius; }
};

struct StabilityReport {
  std::vector<TimeStepFinding> steps;
  std::vector<OverlapFinding> overlaps;
  bool anyExceeded() const;
};

// The expected impact speed: twice (the largest initial speed + sqrt(2 g H)),
// H the bodies' extent along the field: two bodies meeting head-on.
StabilityReport stabilityReport(const Simulation& sim, const DOWorld& world);

// One line per estimate; "warning:" lines for those exceeded. Returns how
// many were exceeded.
int printStabilityReport(const StabilityReport& r, std::FILE* to);

} // namespace vedo::host
