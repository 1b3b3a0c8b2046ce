#include "plugins/PluginLoader.hpp"

#include "vedo/Error.hpp"
#include "vedo/Plugin.hpp"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>

namespace fs = std::filesystem;

namespace vedo::host {

namespace {
// The no-unload registry: libraries live until the process ends, and past
// every static destructor. A static vector would be destroyed before a
// static Registry built earlier (a fuzz target's, a test fixture's), and
// that Registry's factories would then be destroyed in unmapped code.
std::vector<std::shared_ptr<boost::dll::shared_library>>& keepAlive() {
  static auto* libs = new std::vector<std::shared_ptr<boost::dll::shared_library>>;
  return *libs;
}

template <class L>
void checkFree(const L& to, const L& from, const std::string& plugin, const char* what) {
  for (auto& kv : from.all()) {
    if (const auto* taken = to.find(kv.first))
      throw PluginError(std::string(what) + " '" + kv.first + "' registered by plugin '" + plugin +
                        "' is already registered by plugin '" + taken->plugin + "'");
  }
}
template <class L> void moveAll(L& to, L& from) {
  for (auto& kv : from.all()) to.add(kv.second);
}
} // namespace

void mergeRegistry(Registry& to, Registry& from, const std::string& plugin) {
  // Every family is checked before any is merged: a refused plugin is
  // unloaded, so a factory of it left in `to` would point into unmapped code.
  for (auto& kv : from.detectorForPair)
    if (auto it = to.detectorForPair.find(kv.first); it != to.detectorForPair.end())
      throw PluginError("plugin '" + plugin + "' registers a detector for shape pair '" + kv.first +
                        "', which already has detector '" + it->second + "'");
  checkFree(to.shapes, from.shapes, plugin, "shape");
  checkFree(to.motions, from.motions, plugin, "behavior");
  checkFree(to.detectors, from.detectors, plugin, "detector");
  checkFree(to.solvers, from.solvers, plugin, "solver");
  checkFree(to.mediators, from.mediators, plugin, "mediator");
  checkFree(to.measurements, from.measurements, plugin, "measurement");
  moveAll(to.shapes, from.shapes);
  moveAll(to.motions, from.motions);
  moveAll(to.detectors, from.detectors);
  moveAll(to.solvers, from.solvers);
  moveAll(to.mediators, from.mediators);
  moveAll(to.measurements, from.measurements);
  for (auto& kv : from.detectorForPair) to.detectorForPair[kv.first] = kv.second;
}

PluginLoader::PluginLoader(Registry& registry) : registry_(registry) {}

void PluginLoader::addSearchDir(const std::string& dir) {
  dirs_.push_back(dir);
}

std::vector<std::string> PluginLoader::userDirs() const {
  std::vector<std::string> d = dirs_;
  if (const char* env = std::getenv("VEDO_PLUGIN_PATH")) {
    std::stringstream s(env);
    std::string item;
    while (std::getline(s, item, ':'))
      if (!item.empty()) d.push_back(item);
  }
  return d;
}

std::vector<std::string> PluginLoader::searchDirs() const {
  std::vector<std::string> d = userDirs();
  // Beside the binary: <prefix>/bin/vedo-sim -> <prefix>/lib/vedo/plugins; in
  // the build tree the plugins sit in <build>/lib/vedo/plugins likewise.
  try {
    const fs::path exe = boost::dll::program_location().string();
    d.push_back((exe.parent_path().parent_path() / VEDO_INSTALL_PLUGIN_SUBDIR).string());
    d.push_back((exe.parent_path().parent_path() / "lib/vedo/plugins").string());
  } catch (const std::exception&) {
  }
  // Nothing names the build tree: an installed or moved copy looks only
  // relative to itself (/proc/self/exe). In the build tree both defaults are
  // one folder; listing it once keeps "not found" messages short.
  std::vector<std::string> unique;
  for (const auto& dir : d) {
    const std::string n = fs::path(dir).lexically_normal().string();
    if (std::find(unique.begin(), unique.end(), n) == unique.end()) unique.push_back(n);
  }
  return unique;
}

bool PluginLoader::isPath(const std::string& nameOrPath) {
  return nameOrPath.find('/') != std::string::npos ||
         (nameOrPath.size() > 3 && nameOrPath.substr(nameOrPath.size() - 3) == ".so");
}

std::string PluginLoader::nameOfPath(const std::string& path) {
  std::string f = fs::path(path).filename().string();
  if (f.size() > 3 && f.substr(f.size() - 3) == ".so") f.resize(f.size() - 3);
  for (const char* prefix : {"libvedo-", "vedo-"})
    if (f.rfind(prefix, 0) == 0) {
      f = f.substr(std::strlen(prefix));
      break;
    }
  // A name is looked up as vedo-NAME.so in the plugin folders: no path parts.
  if (f.empty() || f == "." || f == ".." || f.find('/') != std::string::npos) return "";
  return f;
}

std::string PluginLoader::resolvePath(const std::string& nameOrPath, const SourceLoc& where,
                                      const std::string& baseDir) const {
  fs::path p = nameOrPath;
  std::error_code ec;
  if (p.is_relative() && !baseDir.empty() && fs::exists(fs::path(baseDir) / p, ec))
    p = fs::path(baseDir) / p;
  if (!fs::exists(p, ec))
    throw InputError(where, "plugin file '" + nameOrPath + "' does not exist");
  if (!fs::is_regular_file(p, ec))
    throw InputError(where, "plugin file '" + nameOrPath + "' is not a regular file");
  return fs::absolute(p).lexically_normal().string();
}

const LoadedPlugin& PluginLoader::load(const std::string& nameOrPath, const SourceLoc& where,
                                       const std::string& baseDir) {
  if (isPath(nameOrPath)) return loadFile(resolvePath(nameOrPath, where, baseDir));
  for (const auto& l : loaded_)
    if (l.name == nameOrPath) return l;
  std::vector<std::string> seenNames;
  for (const auto& dir : searchDirs()) {
    for (const char* pattern : {"vedo-%.so", "%.so", "libvedo-%.so"}) {
      std::string file = pattern;
      file.replace(file.find('%'), 1, nameOrPath);
      const fs::path p = fs::path(dir) / file;
      std::error_code ec;
      if (fs::is_regular_file(p, ec)) return loadFile(fs::absolute(p).lexically_normal().string());
    }
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string f = it->path().filename().string();
      if (f.rfind("vedo-", 0) == 0 && it->path().extension() == ".so")
        seenNames.push_back(f.substr(5, f.size() - 8));
    }
  }
  std::sort(seenNames.begin(), seenNames.end());
  seenNames.erase(std::unique(seenNames.begin(), seenNames.end()), seenNames.end());
  std::string dirs;
  for (const auto& dir : searchDirs()) dirs += (dirs.empty() ? "" : ", ") + dir;
  throw InputError(where, "plugin '" + nameOrPath + "' not found in the plugin path (" + dirs +
                              "); " + suggest(nameOrPath, seenNames));
}

void PluginLoader::loadAll() {
  for (const auto& dir : searchDirs()) {
    std::error_code ec;
    std::vector<fs::path> files;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string f = it->path().filename().string();
      if (f.rfind("vedo-", 0) == 0 && it->path().extension() == ".so") files.push_back(it->path());
    }
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const std::string name = f.filename().string().substr(5, f.filename().string().size() - 8);
      bool have = false;
      for (const auto& l : loaded_) have = have || l.name == name;
      if (have) continue;
      // One broken library must not hide the others from the listing.
      try {
        loadFile(fs::absolute(f).lexically_normal().string());
      } catch (const Error& e) {
        refused_.push_back(e.what());
      }
    }
  }
}

const LoadedPlugin& PluginLoader::loadFile(const std::string& path) {
  for (const auto& l : loaded_)
    if (l.path == path) return l;
  std::shared_ptr<boost::dll::shared_library> lib;
  try {
    lib = std::make_shared<boost::dll::shared_library>(path, boost::dll::load_mode::rtld_now |
                                                                 boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    throw PluginError(path + ": cannot load the library: " + e.what());
  }
  if (!lib->has("vedo_plugin"))
    throw PluginError(path + ": not a VEDO plugin: it does not export the `vedo_plugin` entry "
                             "(define it with VEDO_PLUGIN(...) from vedo/Plugin.hpp)");
  const VedoPluginDescriptor* d = nullptr;
  try {
    d = lib->get_alias<const VedoPluginDescriptor*()>("vedo_plugin")();
  } catch (const std::exception& e) {
    throw PluginError(path + ": cannot read the plugin entry: " + e.what());
  }
  if (!d) throw PluginError(path + ": the plugin entry returned no descriptor");
  if (d->abi != VEDO_PLUGIN_ABI)
    throw PluginError(path + ": built for plugin ABI " + std::to_string(d->abi) +
                      ", but this vedo-sim has ABI " + std::to_string(VEDO_PLUGIN_ABI) +
                      "; rebuild the plugin against this SDK");
  const std::string fp = d->fingerprint ? d->fingerprint : "";
  if (fp != VEDO_BUILD_FINGERPRINT)
    throw PluginError(path +
                      ": built with a different C++ toolchain or configuration (plugin: " + fp +
                      "; host: " VEDO_BUILD_FINGERPRINT "); rebuild the plugin against this SDK");
  const std::string name = d->name ? d->name : "";
  for (const auto& l : loaded_)
    if (l.name == name)
      throw PluginError(path + ": a plugin named '" + name + "' is already loaded from " + l.path);
  Registry scratch;
  Registrar r(scratch, name);
  char err[1024] = {0};
  int rc = 0;
  try {
    rc = d->registerAll(&r, err, sizeof err);
  } catch (...) {
    rc = 1;
    std::snprintf(err, sizeof err, "an exception escaped the plugin entry");
  }
  if (rc != 0) throw PluginError(path + ": plugin '" + name + "' failed while registering: " + err);
  try {
    mergeRegistry(registry_, scratch, name);
  } catch (const PluginError& e) {
    throw PluginError(path + ": " + e.what());
  }
  keepAlive().push_back(lib);
  loaded_.push_back({name, d->version ? d->version : "", path, r.registered()});
  return loaded_.back();
}

std::string PluginLoader::describe() const {
  std::string s;
  for (const auto& l : loaded_)
    s += (s.empty() ? "" : "; ") + l.name + " " + l.version + " (" + l.path + ")";
  return s;
}

} // namespace vedo::host
