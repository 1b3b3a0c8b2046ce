// The readers of the scenario's top-level sections, each in its own file.
// They fill one DOWorld in order: system, models, objects, interactions,
// measurements
// (later sections refer to names the earlier ones define).
#pragma once

#include "scenario/Materials.hpp"
#include "scenario/ModelShapes.hpp"
#include "scenario/YamlInput.hpp"
#include "vedo/DOWorld.hpp"
#include "vedo/Error.hpp"
#include "vedo/Registry.hpp"

namespace vedo::host::scenario {

struct Context {
  const Registry& registry;
  std::string file;    // scenario name for messages
  std::string baseDir; // data files are relative to it
  DOWorld& world;
  ModelShapes shapes;
  Materials materials;
  std::map<std::string, std::string> modelMaterial; // model name -> its `material:`
};

std::vector<std::string> readPlugins(const Entry& plugins);
void readSystem(Context& c, const Entry& system);
void readMaterials(Context& c, const Entry& materials);
void readModels(Context& c, const Entry& models);
void readObjects(Context& c, const Entry& objects);
void readInteractions(Context& c, const Entry& interactions);
// Adds the law parameters the groups' materials give and `im` does not.
void applyMaterials(const Context& c, IactModel& im, const SourceLoc& betweenLoc);
void readMeasurements(Context& c, const Entry& measurements);
void readInserts(Context& c, const Entry& insert); // InsertSection.cpp

} // namespace vedo::host::scenario
