// The host refuses broken plugins with a message naming the file and the
// reason, survives them, and keeps its registry exactly as it was: a refused
// plugin must leave no names behind (their code would be unloaded with it).
#include "Process.hpp"
#include "plugins/PluginLoader.hpp"
#include "vedo/Assembler.hpp"
#include "vedo/Plugin.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace vedo;
using vedo::host::PluginError;
using vedo::host::PluginLoader;

namespace {

const std::string kFaultDir = VEDO_FAULT_PLUGIN_DIR;
const std::string kPluginDir = std::string(VEDO_BINARY_DIR) + "/lib/vedo/plugins";

std::string faultPlugin(const std::string& name) {
  return kFaultDir + "/vedo-" + name + ".so";
}

// Every registered name with its family and owner, so that any addition,
// removal or change of owner shows up as a difference.
std::set<std::string> snapshot(const Registry& r) {
  std::set<std::string> s;
  auto add = [&](const auto& list, const char* family) {
    for (const auto& kv : list.all())
      s.insert(std::string(family) + " " + kv.first + " @" + kv.second.plugin);
  };
  add(r.shapes, "shape");
  add(r.motions, "behavior");
  add(r.detectors, "detector");
  add(r.solvers, "solver");
  add(r.mediators, "mediator");
  for (const auto& kv : r.detectorForPair) s.insert("pair " + kv.first + " -> " + kv.second);
  return s;
}

// A registry with the kernel built-ins and the three shipped plugins.
struct Loaded {
  Registry reg;
  PluginLoader loader{reg};
  Loaded() {
    registerBuiltins(reg);
    loader.addSearchDir(kPluginDir);
    for (const char* p : {"spheres", "walls", "contact-laws"})
      loader.load(p, SourceLoc{"test", 0, 0});
  }
};

// Loads a bad plugin, expects a PluginError naming it, and checks that the
// registry and the list of loaded plugins are untouched. Returns the message.
std::string refuse(Loaded& l, const std::string& path) {
  const auto before = snapshot(l.reg);
  const auto loadedBefore = l.loader.loaded().size();
  std::string message;
  try {
    l.loader.load(path, SourceLoc{"test", 0, 0});
    FAIL("the plugin " << path << " was accepted");
  } catch (const PluginError& e) {
    message = e.what();
  }
  INFO("message: " << message);
  CHECK(message.find(path) != std::string::npos);
  CHECK(snapshot(l.reg) == before);
  CHECK(l.loader.loaded().size() == loadedBefore);
  // The same file is refused again for the same reason (not "already loaded").
  CHECK_THROWS_WITH(l.loader.load(path, SourceLoc{"test", 0, 0}), message);
  return message;
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

} // namespace

TEST_CASE("a plugin built for another plugin ABI is refused before it registers") {
  Loaded l;
  const std::string m = refuse(l, faultPlugin("bad-abi"));
  INFO(m);
  CHECK(has(m, "plugin ABI " + std::to_string(VEDO_PLUGIN_ABI + 1)));
  CHECK(has(m, "this vedo-sim has ABI " + std::to_string(VEDO_PLUGIN_ABI)));
  CHECK(l.reg.solvers.find("bad-abi-law") == nullptr);
}

TEST_CASE("a plugin with another build fingerprint is refused and both fingerprints are shown") {
  Loaded l;
  const std::string m = refuse(l, faultPlugin("bad-fingerprint"));
  INFO(m);
  CHECK(has(m, "different C++ toolchain"));
  CHECK(has(m, "plugin: gcc-1;cxx11abi=0;"));
  CHECK(has(m, std::string("host: ") + VEDO_BUILD_FINGERPRINT));
  CHECK(l.reg.solvers.find("bad-fingerprint-law") == nullptr);
}

TEST_CASE("a plugin whose registration throws is refused with the exception's text") {
  Loaded l;
  const std::string m = refuse(l, faultPlugin("throws"));
  INFO(m);
  CHECK(has(m, "plugin 'throws' failed while registering"));
  CHECK(has(m, "deliberate failure"));
  // Registered before the throw, so only the scratch registry may have seen it.
  CHECK(l.reg.solvers.find("throws-law") == nullptr);
}

TEST_CASE("a library without the vedo_plugin entry is refused") {
  Loaded l;
  const std::string m = refuse(l, faultPlugin("no-entry"));
  INFO(m);
  CHECK(has(m, "not a VEDO plugin"));
  CHECK(has(m, "vedo_plugin"));
}

TEST_CASE("a file that is not a shared library is refused") {
  Loaded l;
  const std::string m = refuse(l, faultPlugin("garbage"));
  INFO(m);
  CHECK(has(m, "cannot load the library"));
}

TEST_CASE("a plugin registering a taken name is refused and none of its names are added") {
  Loaded l;
  const std::string m = refuse(l, faultPlugin("duplicate"));
  INFO(m);
  CHECK(has(m, "'hertz-mindlin'"));
  CHECK(has(m, "plugin 'duplicate'"));
  CHECK(has(m, "already registered by plugin 'contact-laws'"));
  // The clash is in the solvers; the behavior and the other solver come
  // before it and must not have been merged either.
  CHECK(l.reg.motions.find("dup-frozen") == nullptr);
  CHECK(l.reg.solvers.find("dup-extra-law") == nullptr);
  REQUIRE(l.reg.solvers.find("hertz-mindlin") != nullptr);
  CHECK(l.reg.solvers.find("hertz-mindlin")->plugin == "contact-laws");
}

TEST_CASE("after refused plugins the loader still loads good ones") {
  Registry reg;
  registerBuiltins(reg);
  PluginLoader loader(reg);
  loader.addSearchDir(kPluginDir);
  for (const char* bad : {"bad-abi", "bad-fingerprint", "throws", "no-entry", "garbage"})
    CHECK_THROWS_AS(loader.load(faultPlugin(bad), SourceLoc{"test", 0, 0}), PluginError);
  CHECK(loader.loaded().empty());
  for (const char* p : {"spheres", "walls", "contact-laws"})
    loader.load(p, SourceLoc{"test", 0, 0});
  CHECK(loader.loaded().size() == 3);
  CHECK(reg.solvers.find("hertz-mindlin") != nullptr);
  CHECK(reg.shapes.find("sphere") != nullptr);
}

TEST_CASE("vedo-sim reports each refused plugin of a scenario and exits 1 without crashing") {
  test::TempDir dir("vedo-faults");
  for (const char* bad :
       {"bad-abi", "bad-fingerprint", "throws", "no-entry", "garbage", "duplicate"}) {
    const std::string path = faultPlugin(bad);
    const std::string scenario = dir.write(std::string(bad) + ".yaml", R"(vedo: 1
plugins: [spheres, walls, contact-laws, ")" + path + R"("]
system: {dt: 1.0e-5, end_time: 1.0e-4}
models:
  bead: {shape: sphere, radius: 1.0e-3, density: 2500, behavior: mobile, group: beads}
objects:
  - {model: bead, position: [0, 0, 0]}
)");
    for (const char* command : {"check", "run"}) {
      // check loads a library named by path only when asked (Trust model).
      const auto r = test::vedoSim({command, "--quiet", "--allow-plugin-paths", scenario},
                                   dir.path().string());
      INFO(bad << " / " << command << ": " << r.all());
      CHECK(r.signal == 0);
      CHECK(r.code == 1);
      // Reported at the scenario's plugin entry (line 2), naming the library.
      CHECK(has(r.err, std::string(bad) + ".yaml:2:"));
      CHECK(has(r.err, path + ": "));
    }
  }
}

TEST_CASE("vedo-sim plugins with a folder of broken plugins names one and does not crash") {
  test::TempDir dir("vedo-faults");
  const auto r = test::vedoSim({"plugins", "--plugin-path", kFaultDir}, dir.path().string());
  INFO(r.all());
  CHECK(r.signal == 0);
  CHECK(r.code == 1);
  CHECK(has(r.err, kFaultDir + "/vedo-"));
}
