// The built plugin library loads through the host's loader (symbol, ABI and
// fingerprint checks) and registers what Registration.cpp declares.
#include "plugins/PluginLoader.hpp"
#include <catch2/catch.hpp>

TEST_CASE("the built walls plugin loads through the host", "[walls]") {
  vedo::Registry registry;
  vedo::host::PluginLoader loader(registry);
  loader.addSearchDir(VEDO_BUILD_PLUGIN_DIR);
  const vedo::host::LoadedPlugin& p = loader.load("walls", vedo::SourceLoc{});
  CHECK(p.name == "walls");
  CHECK(p.version == "1.0.0");
  CHECK(registry.shapes.find("cylinder") != nullptr);
  for (const char* s : {"plate", "plane", "cylinder", "rounded-plate", "plate-with-hole"})
    CHECK(registry.detectorFor("sphere", s) != nullptr);
}
