// Reads a scenario file (YAML) into a DOWorld. Every fault in the input is
// an InputError naming file:line:column, what was expected and what is
// allowed; the first fault found is reported.
#pragma once

#include "vedo/DOWorld.hpp"
#include "vedo/Registry.hpp"
#include <cstdint>
#include <string>
#include <vector>

namespace vedo::host {

// Only the `plugins:` list (names or .so paths), so that the host can load
// them before the full read needs their registrations.
std::vector<std::string> readPluginList(const std::string& path);

// The same with where each entry stands, so a plugin that cannot be found or
// loaded is reported at its line and column.
struct PluginEntry {
  std::string name;
  SourceLoc loc;
};
std::vector<PluginEntry> readPluginEntries(const std::string& path);
// The same from a scenario's text (a result file embeds it), named `path` in messages.
std::vector<PluginEntry> readPluginEntriesText(const std::string& text, const std::string& path);

DOWorld readScenario(const std::string& path, const Registry& registry);

// The same from text. `nameForMessages` is used in locations and for the
// default output name; data files are looked up relative to `baseDir`.
// `bodyCap` > 0 lowers system.max_bodies to at most that (the fuzz targets).
DOWorld readScenarioText(const std::string& text, const std::string& nameForMessages,
                         const std::string& baseDir, const Registry& registry,
                         std::uint64_t bodyCap = 0);

} // namespace vedo::host
