// Naming a library runs it (README, "Trust model"; issue 17, point 2): check
// runs no library a scenario names by path unless asked, run says what it
// loads first, a restart never loads a path taken out of a result file, and
// a missing plugin folder is warned about. vedo-marker.so writes the file
// named by VEDO_TEST_MARKER when loaded, so its absence proves it never ran.
#include "Process.hpp"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using vedo::test::has;
using vedo::test::resultFrames;
using vedo::test::TempDir;
using vedo::test::vedoSim;

namespace {

const std::string kMarkerLib = std::string(VEDO_FAULT_PLUGIN_DIR) + "/vedo-marker.so";
const std::string kPluginDir = std::string(VEDO_BINARY_DIR) + "/lib/vedo/plugins";

std::string scenario(const std::string& plugins, bool checkpoint = false) {
  return vedo::test::beadOverFloor("2.0e-4",
                                   std::string("{file: out.h5, every: 1.0e-4, checkpoint: ") +
                                       (checkpoint ? "true" : "false") + "}",
                                   plugins);
}

// VEDO_TEST_MARKER for the children of this test.
struct Marker {
  std::string path;
  explicit Marker(const TempDir& dir) : path(dir.file("marker")) {
    ::setenv("VEDO_TEST_MARKER", path.c_str(), 1);
  }
  ~Marker() { ::unsetenv("VEDO_TEST_MARKER"); }
  bool loaded() const { return fs::exists(path); }
};

} // namespace

TEST_CASE("check runs no library a scenario names by path unless --allow-plugin-paths") {
  TempDir dir("vedo-trust");
  Marker marker(dir);
  const auto f = dir.write("s.yaml", scenario("spheres, walls, contact-laws, " + kMarkerLib));
  const auto r = vedoSim({"check", "--plugin-path", kPluginDir, f}, dir.path().string());
  INFO(r.all());
  CHECK(r.code == 1);
  CHECK(has(r.err, "s.yaml:2:41: plugin '" + kMarkerLib + "' is named by path"));
  CHECK(has(r.err, "--allow-plugin-paths"));
  CHECK(!marker.loaded());
  // Asked for: loaded (and then refused: it is no VEDO plugin).
  const auto a = vedoSim({"check", "--allow-plugin-paths", "--plugin-path", kPluginDir, f},
                         dir.path().string());
  INFO(a.all());
  CHECK(a.code == 1);
  CHECK(has(a.err, "loading plugin library " + kMarkerLib));
  CHECK(marker.loaded());
}

TEST_CASE("run says which library it loads by path before loading it") {
  TempDir dir("vedo-trust");
  Marker marker(dir);
  // A relative path, resolved against the scenario's folder.
  fs::copy_file(kMarkerLib, dir.file("vedo-marker.so"));
  const auto f = dir.write("s.yaml", scenario("spheres, walls, contact-laws, ./vedo-marker.so"));
  const auto r = vedoSim({"run", "--quiet", f}, "/");
  INFO(r.all());
  CHECK(r.code == 1);
  const auto says = r.err.find("vedo-sim: loading plugin library " + dir.file("vedo-marker.so") +
                               " (named by path at " + f + ":2:41)");
  CHECK(says != std::string::npos);
  CHECK(says < r.err.find("not a VEDO plugin"));
  CHECK(marker.loaded());
}

TEST_CASE("a restart loads the result file's plugins by name from the plugin path only") {
  TempDir dir("vedo-trust");
  Marker marker(dir);
  // The run had spheres from a folder of its own, named by path...
  fs::create_directories(dir.file("theirs"));
  const std::string theirs = dir.file("theirs/vedo-spheres.so");
  fs::copy_file(kPluginDir + "/vedo-spheres.so", theirs);
  const auto f = dir.write("s.yaml", scenario(theirs + ", walls, contact-laws", true));
  const auto first = vedoSim({"run", "--quiet", f}, dir.path().string());
  INFO(first.all());
  REQUIRE(first.code == 0);
  CHECK(!marker.loaded());
  // ...and that path now holds someone's code: the restart must not run it.
  fs::copy_file(kMarkerLib, theirs, fs::copy_options::overwrite_existing);
  const auto r =
      vedoSim({"run", "--quiet", "--restart", dir.file("out.h5"), "--restart-frame", "1"},
              dir.path().string());
  INFO(r.all());
  CHECK(r.code == 0);
  CHECK(has(r.err, "the result file names plugin '" + theirs +
                       "' by path; a restart loads "
                       "'spheres' from the plugin path"));
  CHECK(!marker.loaded());
  CHECK(resultFrames(dir.file("out-restart.h5")) == 1); // t = 2e-4 s
}

TEST_CASE("a plugin folder that does not exist is warned about") {
  TempDir dir("vedo-trust");
  const auto r = vedoSim({"plugins", "--plugin-path", "/nonexistent/vedo"}, dir.path().string());
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(has(r.err, "vedo-sim: warning: plugin folder '/nonexistent/vedo' does not exist"));
  const auto f = dir.write("s.yaml", scenario("spheres, walls, contact-laws"));
  const auto c = vedoSim({"check", "--plugin-path", "/nonexistent/vedo", f}, dir.path().string());
  CHECK(c.code == 0);
  CHECK(has(c.err, "warning: plugin folder '/nonexistent/vedo' does not exist"));
}
