// The sums a law reports for one batch, kept in locals during the loop and
// added to SolveTotals once (so that the sums do not depend on how the
// kernel splits the batches between threads).
#pragma once

#include "vedo/InteractionContext.hpp"

namespace vedo::law {

struct EnergyTally {
  Scalar elastic = 0;    // J stored in the springs now
  Scalar dissipated = 0; // J dissipated in this step (dashpots, slip, cohesion work)
  std::uint64_t active = 0;
  void addTo(SolveTotals& t) const {
    t.elasticEnergy += elastic;
    t.dissipated += dissipated;
    t.active += active;
  }
};

} // namespace vedo::law
