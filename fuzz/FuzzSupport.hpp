// What every fuzz target shares: a registry with the kernel built-ins and
// the plugins a fuzzed input may name (loaded once per process), and a
// scratch directory in memory when there is one.
#pragma once

#include "plugins/PluginLoader.hpp"
#include "vedo/Assembler.hpp"
#include "vedo/Registry.hpp"

#include <filesystem>
#include <string>
#include <unistd.h>

namespace vedo::fuzz {

inline Registry& registry() {
  static Registry reg;
  static host::PluginLoader loader(reg);
  static const bool once = [] {
    registerBuiltins(reg);
    loader.addSearchDir(std::string(VEDO_BINARY_DIR) + "/lib/vedo/plugins");
    for (const char* p : {"spheres", "walls", "contact-laws", "polyhedra"})
      loader.load(p, SourceLoc{"fuzz", 0, 0});
    return true;
  }();
  (void)once;
  return reg;
}

inline std::string scratchDir() {
  static const std::string dir = [] {
    const std::filesystem::path base =
        std::filesystem::exists("/dev/shm") ? "/dev/shm" : std::filesystem::temp_directory_path();
    const auto d = base / ("vedo-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

} // namespace vedo::fuzz
