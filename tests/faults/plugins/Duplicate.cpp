// A plugin that registers new names and one taken name ("hertz-mindlin",
// from contact-laws). The motion law comes first on purpose: families merge
// in order shapes, behaviors, detectors, solvers, so a merge that adds as it
// goes would leave "dup-frozen" behind before it meets the clash.
#include "FaultLaws.hpp"
#include "vedo/Plugin.hpp"

static void registerAll(vedo::Registrar& r) {
  r.addMotionLaw(vedo::makeFactory<vedo::faults::Frozen, vedo::MotionLaw>(
      "dup-frozen", "never moves (fault test)", {}));
  r.addSolver(vedo::faults::nullLaw("dup-extra-law"));
  r.addSolver(vedo::faults::nullLaw("hertz-mindlin"));
}

VEDO_PLUGIN("duplicate", "1.0.0", registerAll)
