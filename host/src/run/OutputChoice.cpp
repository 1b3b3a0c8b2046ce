#include "run/OutputChoice.hpp"

#include "scenario/YamlInput.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace fs = std::filesystem;

namespace vedo::host {

namespace {

// The scenario's text if it is a regular file of a sane size; the reader
// reports every other case itself.
bool readSmallText(const std::string& path, std::string& text) {
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0 || !S_ISREG(s.st_mode) || s.st_size > (64 << 20)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream b;
  b << in.rdbuf();
  text = b.str();
  return true;
}

} // namespace

OutputTarget chooseOutput(const Options& o) {
  OutputTarget t;
  t.overwrite = o.overwrite;
  t.inputs = {o.scenario, o.restart};
  if (!o.output.empty()) {
    t.path = o.output;
    t.where = SourceLoc{"--output", 0, 0};
    return t;
  }
  if (!o.restart.empty()) {
    const fs::path p(o.restart);
    t.path = (p.parent_path() / (p.stem().string() + "-restart.h5")).string();
    t.where = SourceLoc{"--restart " + o.restart + " (its default output; or give --output)", 0, 0};
    return t;
  }
  // As the scenario reader names it (SystemSection.cpp): next to where the
  // run starts, after the scenario, unless system.output.file says.
  t.path = fs::path(o.scenario).stem().string() + ".h5";
  t.where = SourceLoc{o.scenario, 0, 0};
  std::string text;
  if (!readSmallText(o.scenario, text)) return t;
  const YAML::Node root =
      scenario::parseYaml(text, o.scenario); // a syntax error is the first error
  try {
    if (!root.IsMap()) return t;
    const YAML::Node system = root["system"];
    if (!system || !system.IsMap()) return t;
    t.where = scenario::locOf(o.scenario, system.Mark());
    const YAML::Node output = system["output"];
    if (!output || !output.IsMap()) return t;
    const YAML::Node file = output["file"];
    if (!file || !file.IsScalar()) return t;
    t.path = file.Scalar();
    t.where = scenario::locOf(o.scenario, file.Mark());
  } catch (const YAML::Exception&) {
    // Left to the scenario reader, which locates it.
  }
  return t;
}

} // namespace vedo::host
