// The built plugin library loads through the host's loader (symbol, ABI and
// fingerprint checks) and registers what Registration.cpp declares.
#include "plugins/PluginLoader.hpp"
#include <catch2/catch.hpp>

TEST_CASE("the built spheres plugin loads through the host", "[spheres]") {
  vedo::Registry registry;
  vedo::host::PluginLoader loader(registry);
  loader.addSearchDir(VEDO_BUILD_PLUGIN_DIR);
  const vedo::host::LoadedPlugin& p = loader.load("spheres", vedo::SourceLoc{});
  CHECK(p.name == "spheres");
  CHECK(p.version == "1.0.0");
  CHECK(registry.shapes.find("sphere") != nullptr);
  CHECK(registry.detectorFor("sphere", "sphere") != nullptr);
}
