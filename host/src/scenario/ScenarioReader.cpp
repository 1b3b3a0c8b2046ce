#include "scenario/ScenarioReader.hpp"

#include "scenario/Sections.hpp"
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vedo::host {

using namespace scenario;

namespace {

const std::vector<std::string> kTopKeys{"vedo",         "plugins",      "system",
                                        "materials",    "models",       "objects",
                                        "interactions", "measurements", "insert"};

// A scenario is a text file someone wrote: a device (/dev/zero) or a file
// of gigabytes would be read without end, so both are refused up front.
constexpr std::uintmax_t kMaxScenarioBytes = 256u << 20;

std::string readText(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!ec && fs::exists(st) && !fs::is_regular_file(st))
    throw InputError(SourceLoc{path, 0, 0}, "the scenario is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path, 0, 0}, "cannot open the scenario file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxScenarioBytes)
    throw InputError(SourceLoc{path, 0, 0},
                     "the scenario file is " + std::to_string(size) + " bytes; allowed: at most " +
                         std::to_string(kMaxScenarioBytes) +
                         " (put long body lists in a body file: objects: [{file: ...}])");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string folderOf(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

const Entry& topLevel(const YAML::Node& root, const Entry& rootE) {
  if (!root.IsMap()) expected(rootE, "a map with keys " + join(kTopKeys));
  return rootE;
}

} // namespace

namespace scenario {
std::vector<PluginEntry> readPluginItems(const Entry& e) {
  std::vector<PluginEntry> out;
  for (const Entry& item : listItems(e, "plugin names or paths"))
    out.push_back({text(item, "a plugin name or path"), item.loc});
  return out;
}
std::vector<std::string> readPlugins(const Entry& e) {
  std::vector<std::string> out;
  for (auto& p : readPluginItems(e)) out.push_back(p.name);
  return out;
}
} // namespace scenario

std::vector<PluginEntry> readPluginEntries(const std::string& path) {
  return readPluginEntriesText(readText(path), path);
}

std::vector<PluginEntry> readPluginEntriesText(const std::string& text, const std::string& path) {
  const YAML::Node root = parseYaml(text, path);
  const Entry rootE = rootEntry(root, path);
  const MapView top(topLevel(root, rootE), {}); // other keys: checked by the full read
  if (const Entry* p = top.find("plugins")) return readPluginItems(*p);
  return {};
}

std::vector<std::string> readPluginList(const std::string& path) {
  std::vector<std::string> out;
  for (auto& p : readPluginEntries(path)) out.push_back(p.name);
  return out;
}

DOWorld readScenario(const std::string& path, const Registry& registry) {
  return readScenarioText(readText(path), path, folderOf(path), registry);
}

DOWorld readScenarioText(const std::string& text, const std::string& nameForMessages,
                         const std::string& baseDir, const Registry& registry,
                         std::uint64_t bodyCap) {
  const YAML::Node root = parseYaml(text, nameForMessages);
  const Entry rootE = rootEntry(root, nameForMessages);
  const MapView top(topLevel(root, rootE), kTopKeys);
  DOWorld world;
  world.file = nameForMessages;
  world.text = text;
  Context c{registry, nameForMessages, baseDir, world, ModelShapes(registry), {}, {}};

  const Entry& version = top.require("vedo", "the scenario format version: 1");
  if (integer(version, 0, 1000000) != 1)
    fail(version.loc, "vedo: scenario format version " + version.node.Scalar() +
                          " is not supported; this build reads version 1");
  if (const Entry* p = top.find("plugins")) world.plugins = readPlugins(*p);
  readSystem(c, top.require("system", "dt, end_time, ..."));
  if (bodyCap > 0) world.system.maxBodies = std::min(world.system.maxBodies, bodyCap);
  if (const Entry* m = top.find("materials")) readMaterials(c, *m);
  readModels(c, top.require("models", "a map of model name -> {shape: ..., ...}"));
  readObjects(c, top.require("objects", "a list of bodies and generators"));
  if (const Entry* i = top.find("insert")) readInserts(c, *i);
  if (const Entry* i = top.find("interactions")) readInteractions(c, *i);
  if (const Entry* m = top.find("measurements")) readMeasurements(c, *m);
  return world;
}

} // namespace vedo::host
