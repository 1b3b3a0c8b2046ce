// The result does not depend on the order in which plugins are listed.
#include "Harness.hpp"

#include <catch2/catch.hpp>
#include <fstream>
#include <sstream>

using namespace vedo;

namespace {
std::string readFile(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<Vec3> runWith(const std::vector<std::string>& order, const std::string& yaml) {
  Registry reg;
  registerBuiltins(reg);
  host::PluginLoader loader(reg);
  loader.addSearchDir(std::string(VEDO_BINARY_DIR) + "/lib/vedo/plugins");
  for (const auto& p : order) loader.load(p, SourceLoc{"test", 0, 0});
  Assembly a = assemble(host::readScenarioText(yaml, "order.yaml", VEDO_SOURCE_DIR, reg), reg);
  Simulation& s = *a.simulation;
  for (int k = 0; k < 1500; ++k) s.step();
  std::vector<Vec3> x(s.bodies.size());
  for (std::size_t i = 0; i < s.bodies.size(); ++i) x[s.bodies.id[i] - 1] = s.bodies.x[i];
  return x;
}
} // namespace

TEST_CASE("plugin load order does not change the result") {
  const std::string yaml = readFile(std::string(VEDO_SOURCE_DIR) + "/scenarios/quickstart.yaml");
  const auto a = runWith({"spheres", "walls", "contact-laws"}, yaml);
  const auto b = runWith({"contact-laws", "walls", "spheres"}, yaml);
  REQUIRE(a.size() == b.size());
  for (std::size_t k = 0; k < a.size(); ++k) CHECK(a[k] == b[k]);
}
