// Test harness: loads the built plugins once, assembles scenarios from YAML
// text, and steps them in-process so tests can watch every step.
#pragma once

#include "plugins/PluginLoader.hpp"
#include "scenario/ScenarioReader.hpp"
#include "vedo/Assembler.hpp"

#include <memory>
#include <string>

namespace vedo::test {

class Harness {
public:
  Harness() : loader_(reg_) {
    registerBuiltins(reg_);
    loader_.addSearchDir(std::string(VEDO_BINARY_DIR) + "/lib/vedo/plugins");
    for (const char* p : {"spheres", "walls", "contact-laws"})
      loader_.load(p, SourceLoc{"test", 0, 0});
  }
  Registry& registry() { return reg_; }
  host::PluginLoader& loader() { return loader_; }
  DOWorld read(const std::string& yaml) {
    return host::readScenarioText(yaml, "test.yaml", VEDO_SOURCE_DIR, reg_);
  }
  Assembly assemble(const std::string& yaml) { return vedo::assemble(read(yaml), reg_); }

private:
  Registry reg_;
  host::PluginLoader loader_;
};

// One harness per test process: plugins load once and are never unloaded.
inline Harness& harness() {
  static Harness h;
  return h;
}

} // namespace vedo::test
