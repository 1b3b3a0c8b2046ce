// The paper's Assembler: builds the kernel instances of a Simulation from a
// DOWorld through the registries (shapes, motion laws, detectors, solvers),
// validating every name and parameter against what plugins declared.
#pragma once

#include "vedo/DOWorld.hpp"
#include "vedo/Measurement.hpp"
#include "vedo/Registry.hpp"
#include "vedo/SimMediator.hpp"
#include "vedo/Simulation.hpp"
#include <memory>

namespace vedo {

struct NamedMeasurement {
  std::string name, type;
  std::unique_ptr<Measurement> measurement;
};

struct Assembly {
  std::unique_ptr<Simulation> simulation;
  std::unique_ptr<SimMediator> mediator;
  std::vector<NamedMeasurement> measurements; // in scenario order
};

// Throws InputError naming the scenario location on any invalid input.
Assembly assemble(const DOWorld& world, const Registry& registry);

// Every check `assemble` makes (`vedo-sim check`): names, parameters, the
// bodies and their ids, the first neighbour search (a periodic cell against
// the search cells); no relaxation, no step.
void validate(const DOWorld& world, const Registry& registry);

// Registers the kernel's own motion laws (mobile, fixed, prescribed), the
// explicit mediator and the generic measurements. Called by the host before
// loading plugins.
void registerBuiltins(Registry& registry);

} // namespace vedo
