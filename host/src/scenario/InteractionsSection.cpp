// `interactions:` -> IactModel per pair of groups.
#include "scenario/Sections.hpp"

#include <algorithm>
#include <unordered_set>

namespace vedo::host::scenario {

namespace {

std::string groupRef(const Context& c, const Entry& e) {
  const std::string g = text(e, "a group name");
  const auto groups = c.world.groups();
  if (std::find(groups.begin(), groups.end(), g) == groups.end())
    fail(e.loc,
         "unknown group '" + g + "' (groups are those of the models); " + suggest(g, groups));
  return g;
}

BodyId bondEnd(const Entry& e, const std::unordered_set<BodyId>& ids) {
  const std::uint64_t id = unsigned64(e);
  if (!ids.count(id)) expected(e, "the id of a body in objects");
  return id;
}

BondRule readBonds(const Context& c, const Entry& e) {
  BondRule r;
  r.loc = e.loc;
  const std::string what = "initial-neighbours, {initial-neighbours: {tolerance: gap in m}} or "
                           "{list: [[id, id], ...]}";
  if (e.node.IsScalar()) {
    const std::string kind = text(e, what);
    if (kind != "initial-neighbours")
      fail(e.loc,
           "unknown bond rule '" + kind + "'; " + suggest(kind, {"initial-neighbours", "list"}));
    r.kind = BondRule::Kind::InitialNeighbours;
    return r;
  }
  if (!e.node.IsMap()) expected(e, what);
  const MapView m(e, {"initial-neighbours", "list"});
  if (m.entries().size() != 1) expected(e, "one bond rule: " + what);
  const Entry& rule = m.entries().front();
  if (rule.key == "initial-neighbours") {
    r.kind = BondRule::Kind::InitialNeighbours;
    if (!rule.node.IsNull()) {
      const MapView opts(rule, {"tolerance"});
      if (const Entry* t = opts.find("tolerance")) r.tolerance = nonNegative(*t, "m");
    }
    return r;
  }
  r.kind = BondRule::Kind::List;
  std::unordered_set<BodyId> ids;
  for (const auto& b : c.world.bodies) ids.insert(b.id);
  for (const Entry& pair : listItems(rule, "[id, id] pairs")) {
    if (!pair.node.IsSequence() || pair.node.size() != 2) expected(pair, "a pair [id, id]");
    const auto ends = listItems(pair, "ids");
    const BodyId a = bondEnd(ends[0], ids), b = bondEnd(ends[1], ids);
    if (a == b) fail(pair.loc, pair.path + ": a body cannot be bonded to itself");
    r.pairs.emplace_back(a, b);
  }
  return r;
}

IactModel readInteraction(const Context& c, const Entry& item) {
  const MapView m(item, {"between", "solver", "detector", "params", "bonds"});
  IactModel im;
  im.loc = item.loc;
  const Entry& between = m.require("between", "two group names [a, b]");
  if (!between.node.IsSequence() || between.node.size() != 2)
    expected(between, "two group names [a, b]");
  const auto groups = listItems(between, "group names");
  im.groupA = groupRef(c, groups[0]);
  im.groupB = groupRef(c, groups[1]);
  const Entry& solver = m.require("solver", "the interaction law's name");
  im.solver = text(solver, "a solver name");
  im.solverLoc = solver.loc;
  c.registry.solver(im.solver, solver.loc);
  im.detectorLoc = item.loc;
  if (const Entry* d = m.find("detector")) {
    im.detector = text(*d, "a contact detector name");
    im.detectorLoc = d->loc;
    c.registry.detector(im.detector, d->loc);
  }
  im.paramsLoc = item.loc;
  if (const Entry* p = m.find("params")) {
    im.params = rawParams(MapView(*p, {}));
    im.paramsLoc = p->loc;
  }
  im.bonds.loc = item.loc;
  if (const Entry* b = m.find("bonds")) im.bonds = readBonds(c, *b);
  applyMaterials(c, im, between.loc);
  return im;
}

} // namespace

void readInteractions(Context& c, const Entry& e) {
  for (const Entry& item : listItems(e, "interactions ({between: [a, b], solver: ...})"))
    c.world.interactions.push_back(readInteraction(c, item));
}

} // namespace vedo::host::scenario
