// Scenario reader: a full scenario into the expected DOWorld, and each kind
// of wrong input reported at its exact file:line:column.
#include "scenario/ScenarioReader.hpp"
#include "vedo/Error.hpp"
#include "vedo/Registry.hpp"
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

using Catch::Matchers::Contains;
namespace fs = std::filesystem;

namespace {

// Minimal shapes: a sphere (bounded) and a plane (massless, unbounded).
class TestSphere : public vedo::DiscreteObjectType {
public:
  std::vector<vedo::Scalar> shapeRow(const vedo::Params& p) const override {
    return {p.scalar("radius")};
  }
  vedo::MassProperties massProperties(const vedo::Scalar* row) const override {
    vedo::MassProperties m;
    m.volume = 4.0 / 3.0 * 3.14159265358979 * row[0] * row[0] * row[0];
    m.inertiaPerMass = vedo::Vec3::Constant(0.4 * row[0] * row[0]);
    m.boundingRadius = row[0];
    return m;
  }
  vedo::Scalar surfaceDistance(const vedo::BodyStore& b, vedo::Index i, const vedo::Scalar* row,
                               const vedo::Vec3& p) const override {
    return (p - b.x[i]).norm() - row[0];
  }
  std::vector<std::string> rowNames() const override { return {"radius"}; }
};

class TestPlane : public vedo::DiscreteObjectType {
public:
  std::vector<vedo::Scalar> shapeRow(const vedo::Params&) const override { return {0}; }
  vedo::MassProperties massProperties(const vedo::Scalar*) const override {
    vedo::MassProperties m;
    m.boundingRadius = std::numeric_limits<vedo::Scalar>::infinity();
    m.finite = false;
    return m;
  }
  vedo::Scalar surfaceDistance(const vedo::BodyStore& b, vedo::Index i, const vedo::Scalar*,
                               const vedo::Vec3& p) const override {
    return p.z() - b.x[i].z();
  }
  std::vector<std::string> rowNames() const override { return {"unused"}; }
};

template <class T> vedo::Factory<T> named(const std::string& name, vedo::ParamSpecs specs = {}) {
  vedo::Factory<T> f;
  f.name = name;
  f.params = std::move(specs);
  return f;
}

const vedo::Registry& registry() {
  static const vedo::Registry r = [] {
    vedo::Registry reg;
    vedo::Registrar add(reg, "test");
    auto sphere = named<vedo::DiscreteObjectType>(
        "sphere", {vedo::requiredScalar("radius", "m", 0, 1e9, "radius")});
    sphere.make = [](const vedo::Params&) { return std::make_unique<TestSphere>(); };
    add.addShape(sphere);
    auto plane = named<vedo::DiscreteObjectType>("plane");
    plane.make = [](const vedo::Params&) { return std::make_unique<TestPlane>(); };
    add.addShape(plane);
    // Lookups only need the names: no instances are made from these.
    add.addMotionLaw(named<vedo::MotionLaw>("mobile"));
    add.addMotionLaw(named<vedo::MotionLaw>("fixed"));
    add.addMotionLaw(named<vedo::MotionLaw>("prescribed"));
    add.addSolver(named<vedo::ImpactSolver>("hertz-mindlin"));
    add.addSolver(named<vedo::ImpactSolver>("linear-spring"));
    add.addMediator(named<vedo::SimMediator>("explicit"));
    vedo::DetectorFactory d;
    d.name = "sphere-sphere";
    d.shapeA = d.shapeB = "sphere";
    add.addDetector(d);
    return reg;
  }();
  return r;
}

// A folder of its own with the body file the scenario refers to.
const fs::path& dataDir() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("vedo-test-scenario-" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / "bodies.txt") << "# id x y z radius\n"
                                       "200 1 1 1 0.1\n"
                                       "\n"
                                       "201, 1.5, 1, 1, 0.1   # comma separated\n";
    std::ofstream(d / "bad.txt") << "# id x y z radius\n"
                                    "200 1 1 1 0.1\n"
                                    "201, 1.5, x, 1, 0.1\n";
    std::ofstream(d / "radius.txt") << "300 1 1 1 0.1\n"
                                       "301 2 1 1 0.12\n";
    return d;
  }();
  return dir;
}

// Line numbers below are those of this text (1-based).
const std::string kScenario = R"(vedo: 1
plugins: [spheres, ./libwalls.so]
system:
  dt: 1.0e-4
  end_time: 2.0
  output: {file: run.h5, every: 0.01}
  fields: [{type: gravity, g: [0, 0, -9.81]}]
  mediator: explicit
  seed: 5
  periodic: {axes: [x, y], lo: [0, 0, 0], hi: [1, 1, 1]}
models:
  ball:
    shape: sphere
    radius: 0.1
    density: 1000
    group: grains
  wall: {shape: plane, behavior: fixed, group: walls}
  piston: {shape: sphere, radius: 0.5, density: 0, behavior: {law: prescribed, velocity: [0, 0, -0.1]}, group: walls}
objects:
  - {model: ball, position: [0, 0, 1.5], velocity: [0, 0, -3], id: 100}
  - {model: wall, position: [0, 0, 0], axis: [1, 0, 0]}
  - lattice: {model: ball, type: sc, origin: [0, 0, 0], spacing: 0.5, count: [2, 2, 1]}
  - random_fill: {model: ball, count: 5, box: {lo: [2, 2, 2], hi: [4, 4, 4]}, seed: 3}
  - file: {path: bodies.txt, model: ball, columns: [id, x, y, z, radius]}
interactions:
  - between: [grains, grains]
    solver: hertz-mindlin
    params: {youngs_modulus: 5e6, poisson_ratio: 0.3}
  - between: [grains, walls]
    solver: hertz-mindlin
    detector: sphere-sphere
    bonds: {list: [[100, 3]]}
)";

vedo::DOWorld read(const std::string& text) {
  return vedo::host::readScenarioText(text, "s.yaml", dataDir().string(), registry());
}

// Replaces line `n` (1-based) of the scenario; an empty replacement deletes it.
std::string withLine(int n, const std::string& line, std::string text = kScenario) {
  std::size_t begin = 0;
  for (int k = 1; k < n; ++k) begin = text.find('\n', begin) + 1;
  const std::size_t end = text.find('\n', begin);
  return text.replace(begin, end - begin + 1, line.empty() ? "" : line + "\n");
}

// The error reading `text` gives; fails the test if there is none.
vedo::InputError errorOf(const std::string& text) {
  try {
    read(text);
  } catch (const vedo::InputError& e) {
    return e;
  }
  FAIL("no InputError for:\n" << text);
  throw std::logic_error("unreachable");
}

void requireAt(const vedo::InputError& e, const std::string& file, int line, int column) {
  INFO(e.what());
  CHECK(e.where().file == file);
  CHECK(e.where().line == line);
  CHECK(e.where().column == column);
}

} // namespace

TEST_CASE("scenario: a full scenario reads into the expected DOWorld") {
  const vedo::DOWorld w = read(kScenario);
  CHECK(w.file == "s.yaml");
  CHECK(w.text == kScenario);
  CHECK(w.plugins == std::vector<std::string>{"spheres", "./libwalls.so"});

  const auto& s = w.system;
  CHECK(s.dt == Approx(1e-4));
  CHECK(s.endTime == 2.0);
  CHECK(s.outputFile == "run.h5");
  CHECK(s.outputEvery == 0.01);
  REQUIRE(s.fields.size() == 1);
  CHECK(s.fields[0].type == "gravity");
  CHECK(s.fields[0].acceleration.isApprox(vedo::Vec3(0, 0, -9.81)));
  CHECK(s.seed == 5);
  CHECK(s.periodic == std::array<bool, 3>{true, true, false});
  CHECK(s.boxHi == vedo::Vec3(1, 1, 1));
  CHECK(s.dtLoc.line == 4);
  CHECK(s.dtLoc.column == 7);

  REQUIRE(w.models.size() == 3);
  CHECK(w.models[0].name == "ball");
  CHECK(w.models[0].group == "grains");
  CHECK(w.models[0].density == 1000);
  CHECK(w.models[0].behavior == "mobile");
  REQUIRE(w.models[0].shapeParams.count("radius") == 1);
  const vedo::RawParam& r = w.models[0].shapeParams.at("radius");
  CHECK(r.kind == vedo::ParamKind::Scalar);
  CHECK(r.scalar == 0.1);
  CHECK(r.loc.str() == "s.yaml:14:13"); // later parameter errors point here
  CHECK(w.models[1].name == "wall");
  CHECK(w.models[1].shapeParams.empty());
  CHECK(w.models[1].behavior == "fixed");
  CHECK(w.models[2].behavior == "prescribed");
  REQUIRE(w.models[2].behaviorParams.count("velocity") == 1);
  CHECK(w.models[2].behaviorParams.at("velocity").kind == vedo::ParamKind::Vector);
  CHECK(w.models[2].behaviorParams.at("velocity").vector == vedo::Vec3(0, 0, -0.1));
  CHECK(w.groups() == std::vector<std::string>{"grains", "walls"});

  // 1 ball, 1 wall, 2x2x1 lattice, 5 random, 2 from the file.
  REQUIRE(w.bodies.size() == 13);
  CHECK(w.bodies[0].id == 100);
  CHECK(w.bodies[0].velocity == vedo::Vec3(0, 0, -3));
  CHECK(w.bodies[1].id == 2);
  CHECK(w.bodies[1].model == 1);
  // axis [1, 0, 0]: the body's local +z points along world x.
  CHECK((w.bodies[1].orientation * vedo::Vec3::UnitZ()).isApprox(vedo::Vec3::UnitX()));
  const std::vector<vedo::Vec3> sites{{0, 0, 0}, {0.5, 0, 0}, {0, 0.5, 0}, {0.5, 0.5, 0}};
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(w.bodies[2 + k].id == 3 + k);
    CHECK(w.bodies[2 + k].position.isApprox(sites[k]));
    CHECK(w.bodies[2 + k].loc.line == 22);
  }
  for (std::size_t k = 6; k < 11; ++k) {
    CHECK(w.bodies[k].id == k + 1);
    CHECK((w.bodies[k].position.array() >= 2.1 - 1e-12).all());
    CHECK((w.bodies[k].position.array() <= 3.9 + 1e-12).all());
  }
  CHECK(w.bodies[11].id == 200);
  CHECK(w.bodies[12].id == 201);
  CHECK(w.bodies[12].position == vedo::Vec3(1.5, 1, 1));
  CHECK(w.bodies[12].loc.line == 4); // line in bodies.txt
  CHECK(w.bodies[12].loc.file == (dataDir() / "bodies.txt").string());

  REQUIRE(w.interactions.size() == 2);
  const auto& i0 = w.interactions[0];
  CHECK(i0.groupA == "grains");
  CHECK(i0.solver == "hertz-mindlin");
  CHECK(i0.params.at("youngs_modulus").scalar == 5e6);
  CHECK(i0.params.at("poisson_ratio").loc.str() == "s.yaml:28:50");
  CHECK(i0.bonds.kind == vedo::BondRule::Kind::None);
  const auto& i1 = w.interactions[1];
  CHECK(i1.groupB == "walls");
  CHECK(i1.detector == "sphere-sphere");
  CHECK(i1.bonds.kind == vedo::BondRule::Kind::List);
  CHECK(i1.bonds.pairs == std::vector<std::pair<vedo::BodyId, vedo::BodyId>>{{100, 3}});
}

TEST_CASE("scenario: defaults and other accepted forms") {
  std::string t = withLine(6, "");                                          // no output: defaults
  t = withLine(7, "  mediator: {name: explicit, params: {threads: 2}}", t); // replaces mediator
  t = withLine(19, "  - {model: ball, position: [0, 0, 1.5], orientation: [2, 0, 0, 0]}", t);
  t = withLine(31, "    bonds: {initial-neighbours: {tolerance: 0.01}}", t); // line 32 before
  const vedo::DOWorld w =
      vedo::host::readScenarioText(t, "dir/run-7.yaml", dataDir().string(), registry());
  CHECK(w.system.outputFile == "run-7.h5");
  CHECK(w.system.outputEvery == Approx(0.02));
  CHECK(w.system.mediatorParams.at("threads").scalar == 2);
  CHECK(w.bodies[0].orientation.isApprox(vedo::Quat::Identity()));
  CHECK(w.bodies[0].id == 1);
  CHECK(w.interactions[1].bonds.kind == vedo::BondRule::Kind::InitialNeighbours);
  CHECK(w.interactions[1].bonds.tolerance == 0.01);
}

TEST_CASE("scenario: readPluginList reads only the plugin list") {
  const fs::path p = dataDir() / "plugins.yaml";
  std::ofstream(p) << "vedo: 1\nplugins: [spheres, /opt/x/libwalls.so]\nsystem: {nonsense: 1}\n";
  CHECK(vedo::host::readPluginList(p.string()) ==
        std::vector<std::string>{"spheres", "/opt/x/libwalls.so"});
  std::ofstream(p) << "vedo: 1\nplugins: [spheres, [a]]\n";
  try {
    vedo::host::readPluginList(p.string());
    FAIL("no error");
  } catch (const vedo::InputError& e) {
    requireAt(e, p.string(), 2, 20);
  }
}

TEST_CASE("scenario: readScenario reads a file and resolves data files next to it") {
  const fs::path p = dataDir() / "full.yaml";
  std::ofstream(p) << kScenario;
  const vedo::DOWorld w = vedo::host::readScenario(p.string(), registry());
  CHECK(w.file == p.string());
  CHECK(w.bodies.size() == 13);
  CHECK(w.system.dtLoc.file == p.string());
}

TEST_CASE("scenario: misspelt key names the key and the closest one") {
  const auto e = errorOf(withLine(4, "  dtt: 1.0e-4"));
  requireAt(e, "s.yaml", 4, 3);
  CHECK_THAT(e.message(), Contains("unknown key 'dtt'") && Contains("did you mean 'dt'"));
}

TEST_CASE("scenario: misspelt key of a model suggests among fixed keys and shape parameters") {
  const auto e = errorOf(withLine(15, "    desnity: 1000"));
  requireAt(e, "s.yaml", 15, 5);
  CHECK_THAT(e.message(), Contains("did you mean 'density'"));
}

TEST_CASE("scenario: unknown shape suggests the registered one") {
  const auto e = errorOf(withLine(13, "    shape: shpere"));
  requireAt(e, "s.yaml", 13, 12);
  CHECK_THAT(e.message(), Contains("shpere") && Contains("'sphere'"));
}

TEST_CASE("scenario: a word where a number belongs") {
  const auto e = errorOf(withLine(5, "  end_time: ten"));
  requireAt(e, "s.yaml", 5, 13);
  CHECK_THAT(e.message(),
             Contains("system.end_time") && Contains("expected a number") && Contains("got 'ten'"));
}

TEST_CASE("scenario: a YAML 1.1 boolean where a number belongs") {
  const auto e = errorOf(withLine(9, "  seed: yes"));
  requireAt(e, "s.yaml", 9, 9);
  CHECK_THAT(e.message(), Contains("got 'yes' (a YAML boolean)"));
}

TEST_CASE("scenario: a quoted number is text, not a number") {
  const auto e = errorOf(withLine(4, "  dt: \"1e-4\""));
  requireAt(e, "s.yaml", 4, 7);
  CHECK_THAT(e.message(), Contains("quoted"));
}

TEST_CASE("scenario: a vector needs exactly 3 numbers") {
  const auto e = errorOf(withLine(20, "  - {model: ball, position: [0, 0], id: 100}"));
  requireAt(e, "s.yaml", 20, 29);
  CHECK_THAT(e.message(),
             Contains("objects[0].position") && Contains("3 numbers") && Contains("a list of 2"));
}

TEST_CASE("scenario: duplicate key names both places") {
  std::string t = kScenario;
  t.insert(t.find("  end_time"), "  dt: 2.0e-4\n");
  const auto e = errorOf(t);
  requireAt(e, "s.yaml", 5, 3);
  CHECK_THAT(e.message(), Contains("duplicate key 'dt'") && Contains("s.yaml:4:3"));
}

TEST_CASE("scenario: malformed YAML reports the parser's place") {
  const auto e = errorOf(withLine(7, "  fields: [{type: gravity, g: [0, 0, -9.81]}"));
  requireAt(e, "s.yaml", 8, 3);
  CHECK_THAT(e.message(), Contains("malformed YAML"));
}

TEST_CASE("scenario: missing dt is reported at its section") {
  const auto e = errorOf(withLine(4, ""));
  requireAt(e, "s.yaml", 3, 1);
  CHECK_THAT(e.message(), Contains("missing required key 'dt'"));
}

TEST_CASE("scenario: unknown group in between suggests among the models' groups") {
  const auto e = errorOf(withLine(26, "  - between: [grains, grians]"));
  requireAt(e, "s.yaml", 26, 23);
  CHECK_THAT(e.message(), Contains("unknown group 'grians'") && Contains("'grains'"));
}

TEST_CASE("scenario: unknown solver, model and motion law") {
  auto e = errorOf(withLine(27, "    solver: hertz-mindlim"));
  requireAt(e, "s.yaml", 27, 13);
  CHECK_THAT(e.message(), Contains("'hertz-mindlin'"));
  e = errorOf(withLine(20, "  - {model: bal, position: [0, 0, 1.5]}"));
  requireAt(e, "s.yaml", 20, 13);
  CHECK_THAT(e.message(), Contains("unknown model 'bal'") && Contains("'ball'"));
  e = errorOf(withLine(17, "  wall: {shape: plane, behavior: fixd, group: walls}"));
  requireAt(e, "s.yaml", 17, 34);
  CHECK_THAT(e.message(), Contains("'fixed'"));
}

TEST_CASE("scenario: a data file's bad value names that file and line") {
  const auto e = errorOf(
      withLine(24, "  - file: {path: bad.txt, model: ball, columns: [id, x, y, z, radius]}"));
  requireAt(e, (dataDir() / "bad.txt").string(), 3, 11);
  CHECK_THAT(e.message(), Contains("column 'y'") && Contains("got 'x'"));
}

TEST_CASE("scenario: a data file's radius must be the model's") {
  const auto e = errorOf(
      withLine(24, "  - file: {path: radius.txt, model: ball, columns: [id, x, y, z, radius]}"));
  requireAt(e, (dataDir() / "radius.txt").string(), 2, 11);
  CHECK_THAT(e.message(), Contains("model 'ball'"));
}

TEST_CASE("scenario: a missing data file is reported at its path") {
  const auto e = errorOf(withLine(24, "  - file: {path: none.txt, model: ball}"));
  requireAt(e, "s.yaml", 24, 18);
  CHECK_THAT(e.message(), Contains("none.txt"));
}

TEST_CASE("scenario: a given id that clashes with a position id") {
  // Body 1 takes id 3, which the first lattice site (body 3) gets by position.
  const auto e = errorOf(withLine(20, "  - {model: ball, position: [0, 0, 1.5], id: 3}"));
  requireAt(e, "s.yaml", 22, 14);
  CHECK_THAT(e.message(), Contains("duplicate body id 3") && Contains("s.yaml:20:5"));
}

TEST_CASE("scenario: a bond to a body that does not exist") {
  const auto e = errorOf(withLine(32, "    bonds: {list: [[100, 99]]}"));
  requireAt(e, "s.yaml", 32, 26);
  CHECK_THAT(e.message(), Contains("expected the id of a body"));
}

TEST_CASE("scenario: a bounded shape needs a density; an unbounded one does not") {
  const auto e = errorOf(withLine(15, ""));
  requireAt(e, "s.yaml", 12, 3);
  CHECK_THAT(e.message(), Contains("missing required key 'density'"));
  // The wall (a plane) already has none: the full scenario reads.
  CHECK(read(kScenario).models[1].density == 0);
}

TEST_CASE("scenario: orientation and axis exclude each other; zero ones are rejected") {
  auto e = errorOf(withLine(
      21, "  - {model: wall, position: [0, 0, 0], axis: [1, 0, 0], orientation: [1, 0, 0, 0]}"));
  requireAt(e, "s.yaml", 21, 57);
  CHECK_THAT(e.message(), Contains("not both") && Contains("'axis' at s.yaml:21:40"));
  e = errorOf(withLine(21, "  - {model: wall, position: [0, 0, 0], orientation: [0, 0, 0, 0]}"));
  requireAt(e, "s.yaml", 21, 53);
}

TEST_CASE("scenario: generator entries hold only their key") {
  const auto e = errorOf(withLine(22, "  - lattice: {model: ball, type: sc, origin: [0, 0, 0], "
                                      "spacing: 0.5, count: [2, 2, 1]}\n    model: ball"));
  requireAt(e, "s.yaml", 23, 5);
  CHECK_THAT(e.message(), Contains("'lattice'"));
}

TEST_CASE("scenario: unknown lattice type and top-level key") {
  auto e = errorOf(withLine(
      22,
      "  - lattice: {model: ball, type: fcx, origin: [0, 0, 0], spacing: 0.5, count: [2, 2, 1]}"));
  requireAt(e, "s.yaml", 22, 34);
  CHECK_THAT(e.message(), Contains("'fcc'"));
  e = errorOf(kScenario + "interaction: []\n");
  requireAt(e, "s.yaml", 33, 1);
  CHECK_THAT(e.message(), Contains("did you mean 'interactions'"));
}

TEST_CASE("scenario: an empty document and an unsupported version") {
  auto e = errorOf("");
  requireAt(e, "s.yaml", 1, 1);
  CHECK_THAT(e.message(), Contains("expected a map"));
  e = errorOf(withLine(1, "vedo: 2"));
  requireAt(e, "s.yaml", 1, 7);
  CHECK_THAT(e.message(), Contains("version 1"));
}
