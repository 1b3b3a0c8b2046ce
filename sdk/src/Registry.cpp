#include "vedo/Registry.hpp"

#include "vedo/Error.hpp"
#include "vedo/SimMediator.hpp"

namespace vedo {

std::string shapePairKey(const std::string& a, const std::string& b) {
  return a < b ? a + "|" + b : b + "|" + a;
}

namespace {
template <class L>
const auto& lookup(const L& list, const std::string& n, const SourceLoc& at, const char* what) {
  if (const auto* f = list.find(n)) return *f;
  throw InputError(at,
                   std::string("unknown ") + what + " '" + n + "'; " + suggest(n, list.names()));
}
} // namespace

const Factory<DiscreteObjectType>& Registry::shape(const std::string& n,
                                                   const SourceLoc& at) const {
  return lookup(shapes, n, at, "shape");
}
const Factory<MotionLaw>& Registry::motion(const std::string& n, const SourceLoc& at) const {
  return lookup(motions, n, at, "behavior (motion law)");
}
const Factory<ImpactSolver>& Registry::solver(const std::string& n, const SourceLoc& at) const {
  return lookup(solvers, n, at, "solver (interaction law)");
}
const Factory<SimMediator>& Registry::mediator(const std::string& n, const SourceLoc& at) const {
  return lookup(mediators, n, at, "mediator (simulation procedure)");
}
const DetectorFactory& Registry::detector(const std::string& n, const SourceLoc& at) const {
  return lookup(detectors, n, at, "contact detector");
}
const Factory<Measurement>& Registry::measurement(const std::string& n,
                                                  const SourceLoc& at) const {
  return lookup(measurements, n, at, "measurement");
}
const DetectorFactory* Registry::detectorFor(const std::string& a, const std::string& b) const {
  auto it = detectorForPair.find(shapePairKey(a, b));
  return it == detectorForPair.end() ? nullptr : detectors.find(it->second);
}

void Registrar::addShape(Factory<DiscreteObjectType> f) {
  f.plugin = plugin_;
  names_.push_back("shape " + f.name);
  r_.shapes.add(std::move(f));
}
void Registrar::addMotionLaw(Factory<MotionLaw> f) {
  f.plugin = plugin_;
  names_.push_back("behavior " + f.name);
  r_.motions.add(std::move(f));
}
void Registrar::addDetector(DetectorFactory f) {
  f.plugin = plugin_;
  const std::string key = shapePairKey(f.shapeA, f.shapeB);
  if (auto it = r_.detectorForPair.find(key); it != r_.detectorForPair.end())
    throw Error("shape pair '" + key + "' already has detector '" + it->second + "'");
  const std::string name = f.name;
  names_.push_back("detector " + name + " (" + key + ")");
  r_.detectors.add(std::move(f));
  r_.detectorForPair[key] = name;
}
void Registrar::addSolver(Factory<ImpactSolver> f) {
  f.plugin = plugin_;
  names_.push_back("solver " + f.name);
  r_.solvers.add(std::move(f));
}
void Registrar::addMediator(Factory<SimMediator> f) {
  f.plugin = plugin_;
  names_.push_back("mediator " + f.name);
  r_.mediators.add(std::move(f));
}

void Registrar::addMeasurement(Factory<Measurement> f) {
  f.plugin = plugin_;
  names_.push_back("measurement " + f.name);
  r_.measurements.add(std::move(f));
}

} // namespace vedo
