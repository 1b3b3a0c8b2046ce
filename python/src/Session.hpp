// One simulation driven from Python: the registry with the kernel built-ins
// and the scenario's plugins (found as vedo-sim finds them), the assembled
// Simulation, its mediator and measurements. Free of pybind11, so that the
// module's binding code (Module.cpp) only translates types and errors.
#pragma once

#include "plugins/PluginLoader.hpp"

#include "vedo/Assembler.hpp"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace vedo::python {

class Session {
public:
  // A scenario file, as `vedo-sim run FILE`; `pluginDirs` as --plugin-path.
  static std::unique_ptr<Session> fromFile(const std::string& path,
                                           const std::vector<std::string>& pluginDirs);
  // Scenario text named `name` in messages; data files and plugin paths are
  // relative to `baseDir`.
  static std::unique_ptr<Session> fromText(const std::string& text, const std::string& name,
                                           const std::string& baseDir,
                                           const std::vector<std::string>& pluginDirs);
  // The scenario embedded in a result file, continued from one of its restart
  // points (frame -1: the last), as `vedo-sim run --restart FILE`.
  static std::unique_ptr<Session> fromRestart(const std::string& resultFile, long long frame,
                                              const std::vector<std::string>& pluginDirs);

  Simulation& sim();
  const Simulation& sim() const;
  const DOWorld& world() const { return world_; }
  const std::string& scenarioText() const { return text_; }
  const std::string& scenarioName() const { return name_; }
  std::string pluginsDescription() const { return loader_.describe(); }
  const std::vector<NamedMeasurement>& measurements() const { return assembly_.measurements; }
  std::uint64_t restartFrame() const { return restartFrame_; }

  // n steps (Simulation::advance). Throws SimulationFault if the simulation
  // blows up; the session is then spent and every later call throws Error.
  void advance(std::uint64_t n);

  // What run() does at every k-th step and whether to stop.
  struct RunHooks {
    std::uint64_t every = 0;             // 0: no callback
    std::function<bool()> callback;      // false stops the run
    std::function<bool()> stopRequested; // polled between blocks (Ctrl-C)
  };
  struct RunResult {
    std::uint64_t steps = 0;
    bool stopped = false; // by the callback or a stop request
    std::string output;   // the result file written, if any
  };
  // From the current state to the end time, writing `output` (none if empty)
  // as vedo-sim does: a frame and the measurements at every output step.
  // Without a callback the scenario's mediator runs the steps; with one, the
  // explicit procedure in blocks that end at every output and callback step
  // (the same steps, bit for bit).
  RunResult run(const std::string& output, const RunHooks& hooks);

private:
  Session();
  void loadPlugins(const std::vector<std::string>& pluginDirs, const std::string& scenarioName,
                   const std::string& text, const std::string& baseDir);
  void assembleWorld();
  void checkUsable() const;

  Registry registry_;
  host::PluginLoader loader_;
  DOWorld world_;
  Assembly assembly_;
  std::string text_, name_;
  std::uint64_t restartFrame_ = 0;
  std::string fault_; // set once a step has failed
};

// Reads a whole file; InputError naming it if it cannot be read.
std::string readTextFile(const std::string& path);

} // namespace vedo::python
