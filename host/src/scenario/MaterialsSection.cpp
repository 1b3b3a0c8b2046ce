// `materials:` -> Materials; and the materials' share of each interaction's
// law parameters.
#include "scenario/Sections.hpp"
#include "vedo/law/Mixing.hpp"

#include <algorithm>
#include <set>

namespace vedo::host::scenario {

namespace {

Material readMaterial(const Entry& e) {
  Material m;
  m.name = e.key;
  m.loc = e.keyLoc;
  const MapView v(e, {"youngs_modulus", "poisson_ratio", "density"},
                  "a material {youngs_modulus: Pa, poisson_ratio: -, density: kg/m^3}");
  const Entry& E = v.require("youngs_modulus", "Young's modulus in Pa, > 0");
  m.youngsModulus = number(E);
  if (!(m.youngsModulus > 0))
    fail(E.loc, E.path + " = " + E.node.Scalar() + " is out of range; allowed > 0 (Pa)");
  m.youngsLoc = E.loc;
  const Entry& nu = v.require("poisson_ratio", "Poisson's ratio, in (-1, 0.5]");
  m.poissonRatio = number(nu);
  if (!(m.poissonRatio > -1 && m.poissonRatio <= 0.5))
    fail(nu.loc, nu.path + " = " + nu.node.Scalar() + " is out of range; allowed (-1, 0.5]");
  m.poissonLoc = nu.loc;
  if (const Entry* d = v.find("density")) {
    m.density = nonNegative(*d, "kg/m^3");
    m.densityLoc = d->loc;
  }
  return m;
}

MaterialPair readPair(const Materials& ms, const Entry& item) {
  std::vector<std::string> allowed = pairKeys();
  allowed.push_back("between");
  const MapView v(item, allowed, "a pair {between: [a, b], restitution: ..., friction: ...}");
  MaterialPair p;
  p.loc = item.loc;
  const Entry& between = v.require("between", "two material names [a, b]");
  if (!between.node.IsSequence() || between.node.size() != 2)
    expected(between, "two material names [a, b]");
  const auto ends = listItems(between, "material names");
  for (int k = 0; k < 2; ++k) {
    const std::string n = text(ends[k], "a material name");
    if (!ms.find(n)) fail(ends[k].loc, "unknown material '" + n + "'; " + suggest(n, ms.names()));
    (k == 0 ? p.a : p.b) = n;
  }
  if (ms.pair(p.a, p.b))
    fail(between.loc, "materials.pairs: the pair [" + p.a + ", " + p.b + "] is given twice");
  for (const Entry& e : v.entries()) {
    if (e.key == "between") continue;
    const double x = number(e); // ranges: checked by the law that takes it
    (void)x;
    p.values.emplace(e.key, rawParam(e));
  }
  return p;
}

// The one material of a group (every model of it names the same one), or
// none when no model names one.
const Material* groupMaterial(const Context& c, const std::string& group, const SourceLoc& at) {
  std::set<std::string> names;
  bool without = false;
  for (const auto& m : c.world.models) {
    if (m.group != group) continue;
    auto it = c.modelMaterial.find(m.name);
    if (it == c.modelMaterial.end())
      without = true;
    else
      names.insert(it->second);
  }
  if (names.empty()) return nullptr;
  if (names.size() > 1 || without)
    fail(at, "group '" + group + "' mixes models " +
                 (without ? std::string("with and without a material")
                          : "of materials " + join({names.begin(), names.end()})) +
                 "; the law of a group pair takes one material per group: put the models in "
                 "groups of their own");
  return c.materials.find(*names.begin());
}

void put(RawParams& params, const ParamSpecs& specs, const std::string& name, double value,
         const SourceLoc& loc) {
  if (params.count(name)) return; // the interaction's own value wins
  if (std::none_of(specs.begin(), specs.end(), [&](const ParamSpec& s) { return s.name == name; }))
    return;
  RawParam r;
  r.kind = ParamKind::Scalar;
  r.scalar = value;
  r.loc = loc;
  params.emplace(name, r);
}

} // namespace

void readMaterials(Context& c, const Entry& e) {
  const std::string what = "a map of material name -> {youngs_modulus, poisson_ratio, density} "
                           "and pairs: [{between: [a, b], restitution, friction, ...}]";
  const MapView m(e, {}, what);
  const Entry* pairs = nullptr;
  for (const Entry& me : m.entries()) {
    if (me.key == "pairs")
      pairs = &me;
    else
      c.materials.list.push_back(readMaterial(me));
  }
  if (pairs)
    for (const Entry& item : listItems(*pairs, "material pairs ({between: [a, b], ...})"))
      c.materials.pairs.push_back(readPair(c.materials, item));
}

void applyMaterials(const Context& c, IactModel& im, const SourceLoc& betweenLoc) {
  const Material* a = groupMaterial(c, im.groupA, betweenLoc);
  const Material* b = groupMaterial(c, im.groupB, betweenLoc);
  if (!a && !b) return;
  // One side without a material: the interaction's own params describe it.
  if ((!a || !b) && !im.params.empty()) return;
  if (!a || !b)
    fail(betweenLoc, "group '" + (a ? im.groupB : im.groupA) + "' has no material while '" +
                         (a ? im.groupA : im.groupB) +
                         "' has; give its models a material: (one of " + join(c.materials.names()) +
                         ") or give the law's parameters in params");
  const ParamSpecs& specs = c.registry.solver(im.solver, im.solverLoc).params;
  const MaterialPair* p = c.materials.pair(a->name, b->name);
  if (!p)
    fail(betweenLoc, "materials '" + a->name + "' and '" + b->name +
                         "' have no pair entry; add to materials.pairs: - {between: [" + a->name +
                         ", " + b->name + "], " + join(pairKeys()) + " as the law needs}");
  // The interaction's own moduli (one material, or effective ones) win.
  const bool ownModuli = im.params.count("youngs_modulus") || im.params.count("poisson_ratio") ||
                         im.params.count("effective_youngs_modulus") ||
                         im.params.count("effective_shear_modulus");
  if (!ownModuli) {
    const Scalar E1 = a->youngsModulus, nu1 = a->poissonRatio;
    const Scalar E2 = b->youngsModulus, nu2 = b->poissonRatio;
    put(im.params, specs, "effective_youngs_modulus", law::effectiveYoung(E1, nu1, E2, nu2),
        a->youngsLoc);
    put(im.params, specs, "effective_shear_modulus", law::effectiveShear(E1, nu1, E2, nu2),
        a->youngsLoc);
  }
  for (const auto& [name, value] : p->values) put(im.params, specs, name, value.scalar, value.loc);
}

} // namespace vedo::host::scenario
