// The paper's ...cFactoryDecorator: one object per family that holds the
// factories registered by plugins and answers "make me the thing called X".
// Names map to factories, as in LAMMPS' style registry: adding a style
// touches no core file.
#pragma once

#include "vedo/ContactDetector.hpp"
#include "vedo/DiscreteObjectType.hpp"
#include "vedo/Error.hpp"
#include "vedo/ImpactSolver.hpp"
#include "vedo/Measurement.hpp"
#include "vedo/MotionLaw.hpp"
#include "vedo/Params.hpp"
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace vedo {

class SimMediator;

template <class T> struct Factory {
  std::string name;
  std::string description;
  ParamSpecs params;
  std::function<std::unique_ptr<T>(const Params&)> make;
  std::string plugin; // who registered it
};

struct DetectorFactory : Factory<ContactDetector> {
  std::string shapeA, shapeB; // the pair it serves
};

// Unordered pair key: "plate|sphere" and "sphere|plate" are the same.
std::string shapePairKey(const std::string& a, const std::string& b);

template <class T> class FactoryList {
public:
  void add(T f) {
    const std::string key = f.name;
    if (auto it = map_.find(key); it != map_.end())
      throw Error("name '" + key + "' is already registered by plugin '" + it->second.plugin + "'");
    map_.emplace(key, std::move(f));
  }
  const T* find(const std::string& name) const {
    auto it = map_.find(name);
    return it == map_.end() ? nullptr : &it->second;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (auto& kv : map_) n.push_back(kv.first);
    return n;
  }
  const std::map<std::string, T>& all() const { return map_; }

private:
  std::map<std::string, T> map_;
};

struct Registry {
  FactoryList<Factory<DiscreteObjectType>> shapes;
  FactoryList<Factory<MotionLaw>> motions;
  FactoryList<DetectorFactory> detectors; // keyed by detector name
  FactoryList<Factory<ImpactSolver>> solvers;
  FactoryList<Factory<SimMediator>> mediators;
  FactoryList<Factory<Measurement>> measurements;
  // Default detector per unordered shape pair.
  std::map<std::string, std::string> detectorForPair;

  // Lookups that throw InputError with suggestions.
  const Factory<DiscreteObjectType>& shape(const std::string& n, const SourceLoc& at) const;
  const Factory<MotionLaw>& motion(const std::string& n, const SourceLoc& at) const;
  const Factory<ImpactSolver>& solver(const std::string& n, const SourceLoc& at) const;
  const Factory<SimMediator>& mediator(const std::string& n, const SourceLoc& at) const;
  const DetectorFactory& detector(const std::string& n, const SourceLoc& at) const;
  const Factory<Measurement>& measurement(const std::string& n, const SourceLoc& at) const;
  const DetectorFactory* detectorFor(const std::string& shapeA, const std::string& shapeB) const;
};

// What a plugin's entry receives: it registers through this, never through
// static constructors, so that load order cannot matter and failures are seen.
class Registrar {
public:
  Registrar(Registry& r, std::string plugin) : r_(r), plugin_(std::move(plugin)) {}
  void addShape(Factory<DiscreteObjectType> f);
  void addMotionLaw(Factory<MotionLaw> f);
  // Registers a detector and makes it the default for its shape pair.
  void addDetector(DetectorFactory f);
  void addSolver(Factory<ImpactSolver> f);
  void addMediator(Factory<SimMediator> f);
  void addMeasurement(Factory<Measurement> f);
  const std::string& plugin() const { return plugin_; }
  std::vector<std::string> registered() const { return names_; }

private:
  Registry& r_;
  std::string plugin_;
  std::vector<std::string> names_;
};

// Helper so that a factory for a type with a constructor taking Params reads
// in one line: makeFactory<MyLaw, ImpactSolver>("name", "desc", MyLaw::specs()).
template <class Impl, class Base>
Factory<Base> makeFactory(std::string name, std::string description, ParamSpecs params) {
  Factory<Base> f;
  f.name = std::move(name);
  f.description = std::move(description);
  f.params = std::move(params);
  f.make = [](const Params& p) -> std::unique_ptr<Base> { return std::make_unique<Impl>(p); };
  return f;
}

} // namespace vedo
