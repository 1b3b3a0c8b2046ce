// What the scenario describes (the paper's DOWorld and its four parts). Plain
// data with source locations: the host reads it from YAML, the Assembler
// turns it into a Simulation through the registries.
#pragma once

#include "vedo/Params.hpp"
#include <array>
#include <string>
#include <vector>

namespace vedo {

struct FieldSpec {
  std::string type; // "gravity" or "acceleration" (any uniform field: centrifugal, ...)
  Vec3 acceleration = Vec3::Zero();
  SourceLoc loc;
};

// The most steps a run may make: end_time / dt beyond it is a typo (a dt in
// the wrong unit), not a simulation anyone can wait for.
constexpr double kMaxSteps = 1e12;
// Bodies a scenario may make unless system.max_bodies raises it, and the
// most it may be raised to. A body costs about kBytesPerBody of memory in
// the reader and the BodyStore together (a rough figure for messages).
constexpr std::uint64_t kDefaultMaxBodies = 10000000;
constexpr std::uint64_t kMaxMaxBodies = 2000000000;
constexpr double kBytesPerBody = 1000;

struct SystemParameter {
  Scalar dt = 0;
  Scalar endTime = 0;
  std::string outputFile;
  Scalar outputEvery = 0;        // simulated seconds between outputs
  bool outputContacts = false;   // write the contact network at every output
  bool outputCheckpoint = false; // every output is a restart point
  std::vector<FieldSpec> fields;
  std::string mediator = "explicit";
  RawParams mediatorParams;
  Scalar skin = -1;             // neighbour skin; < 0: 0.2 x smallest radius
  std::uint64_t seed = 1;       // for stochastic motion laws and generators
  Scalar maxOverlapRatio = 0.5; // stop when overlap / radius exceeds this
  // The most bodies the objects may make (system.max_bodies): checked by the
  // reader before any generator allocates them.
  std::uint64_t maxBodies = kDefaultMaxBodies;
  std::array<bool, 3> periodic{false, false, false};
  Vec3 boxLo = Vec3::Zero(), boxHi = Vec3::Zero(); // the periodic cell
  // Morton re-sort every k-th neighbour rebuild (0: never). Between two sorts a
  // body drifts at most k half-skins from its place in the order; LAMMPS and
  // LIGGGHTS sort every 1000 steps, about 10 rebuilds of the settle benchmark.
  int sortEvery = 10;
  // Zone of interest: bodies that leave the box are removed.
  bool zone = false;
  Vec3 zoneLo = Vec3::Zero(), zoneHi = Vec3::Zero();
  // Overlap relaxation before the run: at most relaxSteps steps, until the
  // largest overlap is at most relaxOverlap x the smaller radius.
  std::uint64_t relaxSteps = 0; // 0: no relaxation
  Scalar relaxOverlap = 0.01;
  SourceLoc loc, dtLoc, endLoc, outputLoc, periodicLoc, zoneLoc, relaxLoc;
};

struct DOModel {
  std::string name;
  std::string shape;
  RawParams shapeParams;
  Scalar density = 0;
  // Mass scaling: the inertia (mass and moments) is density_factor times the
  // real one, the fields still pull the real mass, so static loads stay true
  // while the dynamics slow down by sqrt(density_factor).
  Scalar densityFactor = 1;
  std::string behavior = "mobile";
  RawParams behaviorParams;
  std::string group;
  SourceLoc loc, shapeLoc, densityLoc, behaviorLoc, groupLoc, densityFactorLoc;
};

struct DOStatus {
  std::uint32_t model = 0;
  BodyId id = 0; // 0: assigned in order
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  Quat orientation = Quat::Identity();
  Vec3 angularVelocity = Vec3::Zero();
  // > 0: this body's diameter, in m (a size distribution): the shape's
  // `radius` parameter is size / 2 instead of the model's.
  Scalar size = 0;
  // >= 0: the body enters during the run by DOWorld::inserts[insert];
  // until then it is not in the simulation (its position is unused).
  int insert = -1;
  SourceLoc loc;
};

// One `insert:` entry: bodies that enter during the run, drawn in advance
// (sizes, ids) as DOStatus entries with `insert` set, placed at run time
// without overlap (Insertion.cpp).
struct InsertSpec {
  enum class Region { Box, Cylinder, Rectangle, Disc } region = Region::Box;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(); // Box
  // Cylinder: base centre, unit axis, radius, height. Rectangle and Disc (a
  // face): centre, unit normal (axis), in-plane unit directions ex, ey, half
  // lengths hx, hy (Rectangle) or radius (Disc); centres are placed on it.
  Vec3 centre = Vec3::Zero(), axis = Vec3::UnitZ(), ex = Vec3::UnitX(), ey = Vec3::UnitY();
  Scalar radius = 0, height = 0, hx = 0, hy = 0;
  Scalar start = 0, end = 0; // s: the bodies are due in [start, end]
  // > 0: due at this rate (bodies/s, or kg/s when byMass) from start;
  // 0: all due at start, retried at each insertion step until end.
  Scalar rate = 0;
  bool byMass = false;
  Scalar every = 0; // s between insertion steps (0: one step)
  Vec3 velocity = Vec3::Zero();
  std::uint64_t seed = 1;
  int attempts = 100;               // random positions tried per body per insertion step
  Scalar gap = 0;                   // clearance to everything else, m
  std::size_t first = 0, count = 0; // its bodies: DOWorld::bodies[first, first + count)
  Scalar totalMass = 0;             // of those bodies, kg
  std::string model;
  SourceLoc loc;
};

struct BondRule {
  enum class Kind { None, InitialNeighbours, List } kind = Kind::None;
  Scalar tolerance = 0;                         // InitialNeighbours: gap below which a bond is made
  std::vector<std::pair<BodyId, BodyId>> pairs; // List
  SourceLoc loc;
};

struct IactModel {
  std::string groupA, groupB;
  std::string solver;
  RawParams params;
  std::string detector; // empty: the registered default for each shape pair
  BondRule bonds;
  SourceLoc loc, solverLoc, paramsLoc, detectorLoc;
};

// One entry of the scenario's `measurements:` map.
struct MeasurementSpec {
  std::string name; // the key: names the output group and the printed line
  std::string type; // the registered measurement
  RawParams params;
  SourceLoc loc, typeLoc;
};

struct DOWorld {
  std::string file; // scenario path, for messages
  std::string text; // the whole scenario, embedded in the output
  std::vector<std::string> plugins;
  SystemParameter system;
  std::vector<DOModel> models;
  std::vector<DOStatus> bodies;
  std::vector<IactModel> interactions;
  std::vector<MeasurementSpec> measurements;
  std::vector<InsertSpec> inserts;
  // Group names in order of first use by a model.
  std::vector<std::string> groups() const;
  int modelIndex(const std::string& name) const; // -1 if absent
};

} // namespace vedo
