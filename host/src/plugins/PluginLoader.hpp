// Loads plugin libraries with Boost.DLL and lets them fill the registry.
// A library is checked before anything of it runs: it must export the
// `vedo_plugin` entry, be built for this host's plugin ABI and with the same
// build fingerprint. Registration goes into a scratch registry first, so a
// plugin that throws or registers a taken name leaves nothing behind.
// Libraries are never unloaded: factories, vtables and strings from them
// must outlive every kernel object (load-once per process).
#pragma once

#include "vedo/Registry.hpp"

#include <string>
#include <vector>

namespace vedo::host {

struct LoadedPlugin {
  std::string name;
  std::string version;
  std::string path;
  std::vector<std::string> registered; // "solver hertz-mindlin", ...
};

class PluginError : public Error {
public:
  using Error::Error;
};

class PluginLoader {
public:
  explicit PluginLoader(Registry& registry);
  // Search order: directories added here (--plugin-path), VEDO_PLUGIN_PATH
  // (colon-separated), then the folder beside the installed binary.
  void addSearchDir(const std::string& dir);
  std::vector<std::string> searchDirs() const;
  // The folders the user named (--plugin-path, VEDO_PLUGIN_PATH), to warn of missing ones.
  std::vector<std::string> userDirs() const;
  // An entry with a '/' or ending in ".so" names a library by path.
  static bool isPath(const std::string& nameOrPath);
  // The plugin name a path stands for: ".../vedo-walls.so" -> "walls"; "" if none.
  static std::string nameOfPath(const std::string& path);
  // The absolute path load() would open for an entry that is a path.
  std::string resolvePath(const std::string& path, const SourceLoc& where,
                          const std::string& baseDir = "") const;
  // A plugin by name ("walls" -> vedo-walls.so in the search path) or by path
  // (relative to baseDir). Throws InputError (at `where`) or PluginError.
  const LoadedPlugin& load(const std::string& nameOrPath, const SourceLoc& where,
                           const std::string& baseDir = "");
  // Every vedo-*.so in the search path (for `vedo-sim plugins`); libraries
  // that are refused are skipped and listed by refused().
  void loadAll();
  const std::vector<std::string>& refused() const { return refused_; }
  const std::vector<LoadedPlugin>& loaded() const { return loaded_; }
  // "spheres 1.0.0 (/path/vedo-spheres.so); ..." for the output file.
  std::string describe() const;

private:
  const LoadedPlugin& loadFile(const std::string& path);
  Registry& registry_;
  std::vector<std::string> dirs_;
  std::vector<LoadedPlugin> loaded_;
  std::vector<std::string> refused_;
};

// Moves every factory of `from` into `to`; throws if a name is taken.
void mergeRegistry(Registry& to, Registry& from, const std::string& plugin);

} // namespace vedo::host
