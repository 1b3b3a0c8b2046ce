// `models:` -> DOModel, in the order written.
#include "scenario/Sections.hpp"

#include <algorithm>

namespace vedo::host::scenario {

namespace {

const std::vector<std::string> kModelKeys{"shape",    "density", "density_factor",
                                          "behavior", "group",   "material"};

void readBehavior(Context& c, DOModel& model, const Entry& e) {
  // The law's entry is used inside the MapView's scope (it lives there), and
  // never assigned: assigning a YAML::Node rebinds the node it refers to, and
  // would rewrite a behaviour shared through an anchor.
  const auto setLaw = [&](const Entry& law) {
    model.behavior = text(law, "a motion law name or {law: name, <parameters>}");
    model.behaviorLoc = law.loc;
    c.registry.motion(model.behavior, law.loc);
  };
  if (!e.node.IsMap()) return setLaw(e);
  const MapView m(e, {}); // the law's parameters: checked against its specs later
  model.behaviorParams = rawParams(m, {"law"});
  setLaw(m.require("law", "the motion law's name, e.g. prescribed"));
}

DOModel readModel(Context& c, const Entry& e) {
  DOModel model;
  model.name = e.key;
  model.loc = e.keyLoc;
  // Keys: the fixed ones plus the shape's parameters.
  const MapView m(e, {}, "a model {shape: ..., density: ..., ...}");
  const Entry& shape = m.require("shape", "the shape's name");
  model.shape = text(shape, "a shape name");
  model.shapeLoc = shape.loc;
  const auto& factory = c.registry.shape(model.shape, shape.loc);
  // Checked here, not by the Assembler, so that a misspelt fixed key
  // ("desnity") gets the suggestion it needs.
  std::vector<std::string> allowed = kModelKeys;
  for (const auto& spec : factory.params) allowed.push_back(spec.name);
  for (const Entry& k : m.entries())
    if (std::find(allowed.begin(), allowed.end(), k.key) == allowed.end())
      fail(k.keyLoc, "unknown key '" + k.key + "' in " + e.path + " (shape '" + model.shape +
                         "'); " + suggest(k.key, allowed));
  model.shapeParams = rawParams(m, kModelKeys);

  model.densityLoc = model.loc;
  const Material* material = nullptr;
  if (const Entry* mat = m.find("material")) {
    const std::string name = text(*mat, "a material name");
    material = c.materials.find(name);
    if (!material)
      fail(mat->loc, "unknown material '" + name +
                         "' (materials are those of the materials: "
                         "section); " +
                         suggest(name, c.materials.names()));
    c.modelMaterial[model.name] = name;
    // The material's density, unless the model gives its own.
    if (material->density) {
      model.density = *material->density;
      model.densityLoc = material->densityLoc;
    }
  }
  if (const Entry* d = m.find("density")) {
    model.density = nonNegative(*d, "kg/m^3");
    model.densityLoc = d->loc;
  }
  model.densityFactorLoc = model.loc;
  if (const Entry* f = m.find("density_factor")) {
    model.densityFactor = positive(*f, "- (inertia / real mass)");
    model.densityFactorLoc = f->loc;
  }
  model.behaviorLoc = model.loc;
  if (const Entry* b = m.find("behavior")) readBehavior(c, model, *b);
  model.group = model.name;
  model.groupLoc = model.loc;
  if (const Entry* g = m.find("group")) {
    model.group = text(*g, "a group name");
    model.groupLoc = g->loc;
  }
  // Massless shapes (unbounded walls) may omit it; anything else would
  // silently get zero mass.
  if (!m.find("density") && !(material && material->density) && c.shapes.of(model).finite)
    fail(model.loc, e.path + ": missing required key 'density' (kg/m^3, >= 0), in the model or "
                             "its material; only shapes without finite mass may omit it");
  return model;
}

} // namespace

void readModels(Context& c, const Entry& e) {
  const std::string what = "at least one model (name: {shape: ..., ...})";
  const MapView m(e, {}, what);
  if (m.entries().empty()) expected(e, what);
  for (const Entry& me : m.entries()) c.world.models.push_back(readModel(c, me));
}

} // namespace vedo::host::scenario
