// `system:` -> SystemParameter.
#include "scenario/Sections.hpp"

#include <cstdio>
#include <filesystem>
#include <limits>

namespace vedo::host::scenario {

namespace {

std::string shortNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

FieldSpec readField(const Entry& item) {
  const MapView m(item, {"type", "g", "a"}, "a field {type: gravity, g: [x, y, z]}");
  FieldSpec f;
  f.loc = item.loc;
  const Entry& type = m.require("type", "gravity or acceleration");
  f.type = text(type, "a field type (gravity or acceleration)");
  // Each type has its own key so that a file reads like the physics.
  std::string key, other;
  if (f.type == "gravity") {
    key = "g", other = "a";
  } else if (f.type == "acceleration") {
    key = "a", other = "g";
  } else {
    fail(type.loc,
         "unknown field type '" + f.type + "'; " + suggest(f.type, {"gravity", "acceleration"}));
  }
  if (const Entry* wrong = m.find(other))
    fail(wrong->keyLoc,
         item.path + ": a " + f.type + " field takes '" + key + "', not '" + other + "'");
  f.acceleration = vector3(m.require(key, "the acceleration vector in m/s^2"));
  return f;
}

void readOutput(SystemParameter& s, const Entry& e) {
  const MapView m(e, {"file", "every", "contacts", "checkpoint"},
                  "{file: name.h5, every: seconds, contacts: true|false, checkpoint: true|false}");
  s.outputLoc = e.loc;
  if (const Entry* f = m.find("file")) s.outputFile = text(*f, "a file name");
  if (const Entry* ev = m.find("every")) s.outputEvery = positive(*ev, "simulated seconds");
  const auto flag = [](const Entry& c) {
    const std::string v = text(c, "true or false");
    if (v != "true" && v != "false") expected(c, "true or false");
    return v == "true";
  };
  if (const Entry* c = m.find("contacts")) s.outputContacts = flag(*c);
  if (const Entry* c = m.find("checkpoint")) s.outputCheckpoint = flag(*c);
}

void readMediator(Context& c, const Entry& e) {
  SystemParameter& s = c.world.system;
  // The name's entry is used inside the MapView's scope (it lives there).
  if (e.node.IsMap()) {
    const MapView m(e, {"name", "params"});
    const Entry& name = m.require("name", "the mediator's name");
    s.mediator = text(name, "a mediator name");
    if (const Entry* p = m.find("params")) s.mediatorParams = rawParams(MapView(*p, {}));
    c.registry.mediator(s.mediator, name.loc);
  } else {
    s.mediator = text(e, "a mediator name or {name: ..., params: {...}}");
    c.registry.mediator(s.mediator, e.loc);
  }
}

void readPeriodic(SystemParameter& s, const Entry& e) {
  const MapView m(e, {"axes", "lo", "hi"}, "{axes: [x, y], lo: [x, y, z], hi: [x, y, z]}");
  s.periodicLoc = e.loc;
  const Entry& axes = m.require("axes", "a list of periodic axes among x, y, z");
  for (const Entry& a : listItems(axes, "axis names (x, y, z)")) {
    const std::string n = text(a, "an axis name (x, y or z)");
    const int k = n == "x" ? 0 : n == "y" ? 1 : n == "z" ? 2 : -1;
    if (k < 0) fail(a.loc, "unknown axis '" + n + "'; " + suggest(n, {"x", "y", "z"}));
    if (s.periodic[std::size_t(k)]) fail(a.loc, "axis '" + n + "' is listed twice");
    s.periodic[std::size_t(k)] = true;
  }
  s.boxLo = vector3(m.require("lo", "the cell's lower corner [x, y, z] in m"));
  const Entry& hi = m.require("hi", "the cell's upper corner [x, y, z] in m");
  s.boxHi = vector3(hi);
  for (int k = 0; k < 3; ++k)
    if (s.periodic[std::size_t(k)] && !(s.boxHi[k] > s.boxLo[k]))
      fail(hi.loc,
           "periodic cell: hi must exceed lo along the periodic axis " + std::string(1, "xyz"[k]));
}

void readZone(SystemParameter& s, const Entry& e) {
  const MapView m(e, {"lo", "hi"}, "{lo: [x, y, z], hi: [x, y, z]} in m");
  s.zone = true;
  s.zoneLoc = e.loc;
  s.zoneLo = vector3(m.require("lo", "the zone's lower corner [x, y, z] in m"));
  const Entry& hi = m.require("hi", "the zone's upper corner [x, y, z] in m");
  s.zoneHi = vector3(hi);
  if (!(s.zoneHi.array() > s.zoneLo.array()).all())
    fail(hi.loc, hi.path + ": the zone of interest needs hi > lo on every axis");
}

void readRelax(SystemParameter& s, const Entry& e) {
  const MapView m(e, {"steps", "overlap"},
                  "{steps: at most this many relaxation steps, overlap: stop when the largest "
                  "overlap / smaller radius is at most this}");
  s.relaxLoc = e.loc;
  s.relaxSteps = 10000;
  if (const Entry* n = m.find("steps")) s.relaxSteps = std::uint64_t(integer(*n, 1, 100000000));
  if (const Entry* o = m.find("overlap")) s.relaxOverlap = nonNegative(*o, "- (of the radius)");
}

} // namespace

void readSystem(Context& c, const Entry& e) {
  const MapView m(e,
                  {"dt", "end_time", "output", "fields", "mediator", "skin", "seed",
                   "max_overlap_ratio", "sort_every", "periodic", "zone", "relax", "max_bodies"},
                  "a map {dt: ..., end_time: ..., ...}");
  SystemParameter& s = c.world.system;
  s.loc = e.keyLoc;
  const Entry& dt = m.require("dt", "time step in s, > 0");
  s.dt = positive(dt, "s");
  s.dtLoc = dt.loc;
  const Entry& end = m.require("end_time", "simulated time in s, > 0");
  s.endTime = positive(end, "s");
  s.endLoc = end.loc;
  // The step count, in floating point: end_time / dt cast to an integer
  // unchecked ran 9.2e18 steps, or none when dt > end_time.
  if (s.dt > s.endTime)
    fail(dt.loc, "system.dt = " + shortNumber(s.dt) +
                     " s is longer than end_time = " + shortNumber(s.endTime) +
                     " s: the run would make no step; allowed: dt <= "
                     "end_time");
  const double steps = s.endTime / s.dt;
  if (!(steps <= kMaxSteps))
    fail(end.loc, "end_time / dt = " + shortNumber(steps) + " steps; allowed: 1 to " +
                      shortNumber(kMaxSteps) + " steps (raise dt or lower end_time)");
  s.outputLoc = e.keyLoc;
  if (const Entry* o = m.find("output")) readOutput(s, *o);
  if (s.outputEvery == 0) s.outputEvery = s.endTime / 100;
  if (s.outputFile.empty()) // next to where the run starts, named after the scenario
    s.outputFile = std::filesystem::path(c.file).stem().string() + ".h5";
  if (const Entry* f = m.find("fields"))
    for (const Entry& item : listItems(*f, "fields ({type: gravity, g: [x, y, z]})"))
      s.fields.push_back(readField(item));
  if (const Entry* med = m.find("mediator")) readMediator(c, *med);
  if (const Entry* sk = m.find("skin")) s.skin = positive(*sk, "m");
  if (const Entry* sd = m.find("seed")) s.seed = unsigned64(*sd);
  if (const Entry* r = m.find("max_overlap_ratio")) s.maxOverlapRatio = positive(*r, "-");
  if (const Entry* se = m.find("sort_every"))
    s.sortEvery = int(integer(*se, 0, std::numeric_limits<int>::max()));
  if (const Entry* p = m.find("periodic")) readPeriodic(s, *p);
  if (const Entry* z = m.find("zone")) readZone(s, *z);
  if (const Entry* r = m.find("relax")) readRelax(s, *r);
  if (const Entry* mb = m.find("max_bodies"))
    s.maxBodies = std::uint64_t(integer(*mb, 1, (long long)kMaxMaxBodies));
}

} // namespace vedo::host::scenario
