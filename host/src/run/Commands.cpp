#include "run/Commands.hpp"

#include "output/ResultWriter.hpp"
#include "plugins/PluginLoader.hpp"
#include "run/Progress.hpp"
#include "run/Restart.hpp"
#include "run/TimeStepCheck.hpp"
#include "scenario/ScenarioReader.hpp"

#include "vedo/Assembler.hpp"
#include "vedo/Error.hpp"

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace fs = std::filesystem;

namespace vedo::host {

namespace {

std::atomic<int> gInterrupt{0};
extern "C" void onSignal(int) {
  gInterrupt.store(1);
}

// Loads the scenario's plugins (in its order) after the kernel built-ins;
// `text` is the scenario's text when it does not come from o.scenario (a restart).
void loadScenarioPlugins(const Options& o, Registry& reg, PluginLoader& loader,
                         const std::string& scenarioPath, const std::string* text = nullptr) {
  registerBuiltins(reg);
  for (const auto& d : o.pluginDirs) loader.addSearchDir(d);
  std::vector<PluginEntry> entries =
      text ? readPluginEntriesText(*text, scenarioPath) : readPluginEntries(scenarioPath);
  if (!o.pluginOrder.empty()) {
    entries.clear();
    for (const auto& n : o.pluginOrder) entries.push_back({n, SourceLoc{"--plugin-order", 0, 0}});
  }
  const std::string base = fs::path(scenarioPath).parent_path().string();
  for (const auto& e : entries) {
    try {
      loader.load(e.name, e.loc, base);
    } catch (const PluginError& err) {
      // A library that exists but is refused is reported at its entry too.
      throw InputError(e.loc, err.what());
    }
  }
}

class Observer : public RunObserver {
public:
  Observer(ResultWriter& w, Progress& p) : w_(w), p_(p) {}
  void sample(const Simulation& s) override {
    const auto t0 = std::chrono::steady_clock::now();
    w_.write(s);
    lastFrameTime = s.time();
    anyFrame = true;
    outputSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  void progress(const Simulation& s) override { p_.update(s); }
  bool stopRequested() const override { return gInterrupt.load() != 0; }
  double outputSeconds = 0;
  double lastFrameTime = 0;
  bool anyFrame = false;

private:
  ResultWriter& w_;
  Progress& p_;
};

// "  measurement discharged: mass = 1.2 kg, time_to_fraction = 3.4 s"
void printMeasurements(const std::vector<NamedMeasurement>& ms) {
  for (const auto& m : ms) {
    std::printf("  measurement %s (%s):", m.name.c_str(), m.type.c_str());
    const char* sep = " ";
    for (const SummaryValue& v : m.measurement->summary()) {
      const bool unitless = v.unit.empty() || v.unit == "-";
      if (std::isnan(v.value))
        std::printf("%s%s = none", sep, v.name.c_str());
      else
        std::printf("%s%s = %.6g%s%s", sep, v.name.c_str(), v.value, unitless ? "" : " ",
                    unitless ? "" : v.unit.c_str());
      sep = ", ";
    }
    std::printf("\n");
  }
}

std::string defaultOutput(const Options& o, const DOWorld& w) {
  if (!o.output.empty()) return o.output;
  if (!o.restart.empty()) {
    const fs::path p(o.restart);
    return (p.parent_path() / (p.stem().string() + "-restart.h5")).string();
  }
  if (!w.system.outputFile.empty()) return w.system.outputFile;
  return fs::path(o.scenario).stem().string() + ".h5";
}

} // namespace

int runCommand(const Options& o) {
  Registry reg;
  PluginLoader loader(reg);
  DOWorld world;
  RestartSource restart;
  if (o.restart.empty()) {
    loadScenarioPlugins(o, reg, loader, o.scenario);
    world = readScenario(o.scenario, reg);
  } else {
    // The scenario as the run had it (embedded in the file); data files it
    // names are relative to where it was read from.
    restart = readRestartSource(o.restart);
    loadScenarioPlugins(o, reg, loader, restart.scenarioFile, &restart.scenarioText);
    const std::string dir = fs::path(restart.scenarioFile).parent_path().string();
    world =
        readScenarioText(restart.scenarioText, restart.scenarioFile, dir.empty() ? "." : dir, reg);
  }
  Assembly a = assemble(world, reg);
  std::vector<DOStatus>().swap(world.bodies); // the BodyStore holds them now
  Simulation& sim = *a.simulation;
  // From the initial state: what a blow-up is checked against.
  const StabilityReport stability = stabilityReport(sim, world);
  if (!o.restart.empty()) {
    const std::uint64_t frame = restoreCheckpoint(sim, o.restart, o.restartFrame);
    if (!o.quiet)
      std::fprintf(stderr, "vedo-sim: restarting from frame %llu of %s (step %llu, t = %g s)\n",
                   (unsigned long long)frame, o.restart.c_str(),
                   (unsigned long long)sim.stepIndex(), double(sim.time()));
  }
  const std::string out = defaultOutput(o, world);
  if (!o.restart.empty() && fs::exists(out) && fs::equivalent(out, o.restart))
    throw InputError(SourceLoc{o.restart, 0, 0},
                     "a restart cannot write into the file it restarts from; give --output");
  ResultWriter writer(out, sim, loader.describe());
  for (auto& m : a.measurements) writer.addMeasurement(m.name, m.type, *m.measurement);
  Progress progress(o.quiet                  ? ProgressMode::Never
                    : o.progress == "always" ? ProgressMode::Always
                    : o.progress == "never"  ? ProgressMode::Never
                                             : ProgressMode::Auto);
  Observer obs(writer, progress);
  if (!o.quiet)
    std::fprintf(
        stderr,
        "vedo-sim: %zu bodies, %zu interaction groups, %llu steps of %g s, %d threads -> %s\n",
        sim.bodies.size(), sim.groups.size(), (unsigned long long)sim.totalSteps(),
        double(sim.dt()), sim.threads(), out.c_str());
  auto prevInt = std::signal(SIGINT, onSignal);
  auto prevTerm = std::signal(SIGTERM, onSignal);
  const std::uint64_t step0 = sim.stepIndex();
  progress.start(sim);
  int code = kExitOk;
  try {
    a.mediator->run(sim, obs);
  } catch (const SimulationFault& e) {
    progress.finish(sim);
    writer.close();
    if (obs.anyFrame)
      std::fprintf(stderr,
                   "vedo-sim: simulation stopped: %s\nvedo-sim: the frames written up to t = %g s "
                   "are kept in %s\n",
                   e.what(), obs.lastFrameTime, out.c_str());
    else
      std::fprintf(stderr, "vedo-sim: simulation stopped: %s\n", e.what());
    // Which estimate, if any, the run exceeds: the step or the overlap.
    const StabilityReport& report = stability;
    if (report.anyExceeded())
      printStabilityReport(report, stderr);
    else if (!report.steps.empty())
      std::fprintf(stderr,
                   "vedo-sim: dt = %g s is within every law's critical time step "
                   "estimate and the expected overlaps are within max_overlap_ratio "
                   "(vedo-sim check lists them); look for impacts faster than the "
                   "expected 2 (max |v0| + sqrt(2 g H)), initial overlaps or "
                   "stiffness\n",
                   double(sim.dt()));
    code = kExitFault;
  }
  std::signal(SIGINT, prevInt);
  std::signal(SIGTERM, prevTerm);
  if (code != kExitOk) return code;
  const bool interrupted = gInterrupt.load() != 0;
  if (interrupted) obs.sample(sim); // keep the state reached
  progress.finish(sim);
  writer.close();
  const double wall = progress.wallSeconds();
  const std::uint64_t steps = sim.stepIndex() - step0;
  const double pss = wall > 0 ? double(steps) * double(sim.bodies.size()) / wall : 0;
  const auto& tm = sim.timers();
  const Energies e = sim.energies();
  std::printf("%s: %llu steps, t = %.6g s, wall %.3f s, %.4g particle-steps/s\n",
              interrupted ? "interrupted" : "done", (unsigned long long)steps, double(sim.time()),
              wall, pss);
  std::printf("  bodies %zu, contacts %llu, interaction instances %llu, neighbour rebuilds %llu, "
              "threads %d\n",
              sim.bodies.size(), (unsigned long long)sim.contactCount(),
              (unsigned long long)sim.pairCount(), (unsigned long long)sim.rebuilds(),
              sim.threads());
  for (const auto& g : sim.groups)
    std::printf("    %-60s contacts %llu, pairs %zu\n", g.name.c_str(),
                (unsigned long long)g.contactsNow, g.pairs.size());
  if (const RelaxReport& r = sim.relaxation(); r.ran)
    std::printf("  relaxation before the run: %llu steps, largest overlap %.4g -> %.4g of the "
                "smaller radius (target %.4g%s)\n",
                (unsigned long long)r.steps, double(r.initialOverlap), double(r.finalOverlap),
                double(r.target), r.finalOverlap > r.target ? ", not reached" : "");
  if (sim.hasZone())
    std::printf("  zone of interest [%g, %g, %g] - [%g, %g, %g]: %llu bodies removed\n",
                double(sim.zoneLo().x()), double(sim.zoneLo().y()), double(sim.zoneLo().z()),
                double(sim.zoneHi().x()), double(sim.zoneHi().y()), double(sim.zoneHi().z()),
                (unsigned long long)sim.removedCount());
  std::printf("  time: contacts %.6f s (detection %.6f s, impact solving %.6f s), motion %.6f s, "
              "neighbours %.6f s, output %.6f s\n",
              tm.detectSolve, tm.detect, tm.solve, tm.motion, tm.neighbours, obs.outputSeconds);
  std::printf("  energy: kinetic %.6g J (rotational %.6g J), potential %.6g J, elastic %.6g J, "
              "dissipated %.6g J\n",
              double(e.kineticTranslational), double(e.kineticRotational), double(e.potential),
              double(e.elastic), double(e.dissipated));
  printMeasurements(a.measurements);
  std::printf("  output: %s\n", out.c_str());
  return interrupted ? kExitInterrupted : kExitOk;
}

int checkCommand(const Options& o) {
  Registry reg;
  PluginLoader loader(reg);
  loadScenarioPlugins(o, reg, loader, o.scenario);
  DOWorld world = readScenario(o.scenario, reg);
  validate(world, reg);
  std::printf("%s: ok (%zu models, %zu bodies, %zu interactions; plugins: %s)\n",
              o.scenario.c_str(), world.models.size(), world.bodies.size(),
              world.interactions.size(), loader.describe().c_str());
  // The critical time steps need the bodies' masses: assemble (no run, and
  // no overlap relaxation: masses and initial speeds are what counts).
  world.system.relaxSteps = 0;
  Assembly a = assemble(world, reg);
  printStabilityReport(stabilityReport(*a.simulation, world), stdout);
  return kExitOk;
}

namespace {
void printSpecs(const ParamSpecs& specs) {
  for (const auto& s : specs) {
    std::string def;
    std::ostringstream d;
    if (s.required)
      d << "required";
    else if (s.kind == ParamKind::Scalar)
      d << "default " << s.defaultValue;
    else if (s.kind == ParamKind::Vector)
      d << "default [" << s.defaultVector.x() << ", " << s.defaultVector.y() << ", "
        << s.defaultVector.z() << "]";
    else
      d << "default '" << s.defaultText << "'";
    std::printf("      %-20s %-8s %-28s %-22s %s\n", s.name.c_str(), s.unit.c_str(),
                d.str().c_str(), s.rangeText().c_str(), s.description.c_str());
  }
}
template <class L> void printFamily(const L& list, const std::string& plugin, const char* what) {
  for (const auto& kv : list.all()) {
    if (kv.second.plugin != plugin) continue;
    std::printf("    %s %s: %s\n", what, kv.first.c_str(), kv.second.description.c_str());
    printSpecs(kv.second.params);
  }
}
} // namespace

int pluginsCommand(const Options& o) {
  Registry reg;
  registerBuiltins(reg);
  PluginLoader loader(reg);
  for (const auto& d : o.pluginDirs) loader.addSearchDir(d);
  loader.loadAll();
  std::printf("plugin search path:\n");
  for (const auto& d : loader.searchDirs()) std::printf("  %s\n", d.c_str());
  std::vector<std::pair<std::string, std::string>> owners{{"kernel", "(built into libvedo-sdk)"}};
  for (const auto& l : loader.loaded()) owners.push_back({l.name, l.version + "  " + l.path});
  for (const auto& [name, where] : owners) {
    std::printf("\n%s  %s\n", name.c_str(), where.c_str());
    printFamily(reg.shapes, name, "shape");
    printFamily(reg.motions, name, "behavior");
    for (const auto& kv : reg.detectors.all()) {
      if (kv.second.plugin != name) continue;
      std::printf("    detector %s (%s|%s): %s\n", kv.first.c_str(), kv.second.shapeA.c_str(),
                  kv.second.shapeB.c_str(), kv.second.description.c_str());
      printSpecs(kv.second.params);
    }
    printFamily(reg.solvers, name, "solver");
    printFamily(reg.mediators, name, "mediator");
    printFamily(reg.measurements, name, "measurement");
  }
  for (const auto& r : loader.refused())
    std::fprintf(stderr, "vedo-sim: refused plugin: %s\n", r.c_str());
  return loader.refused().empty() ? kExitOk : kExitInput;
}

} // namespace vedo::host
