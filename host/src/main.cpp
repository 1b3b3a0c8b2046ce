// vedo-sim: run, check or document scenarios. The physics comes from plugins.
#include "plugins/PluginLoader.hpp"
#include "run/Commands.hpp"

#include "vedo/Error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <limits>
#include <new>
#include <set>
#include <string>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

const char* kUsage =
    "usage: vedo-sim run [options] SCENARIO.yaml     simulate; writes HDF5 + XDMF\n"
    "       vedo-sim run [options] --restart FILE.h5 continue a run from its last checkpoint\n"
    "       vedo-sim check [options] SCENARIO.yaml   validate a scenario without running it\n"
    "       vedo-sim plugins [options] [NAME]        list plugins (or plugin NAME), what they\n"
    "                                                register, parameters\n"
    "       vedo-sim view [options] RESULT.h5        a self-contained HTML page of a result\n"
    "                                                (three.js; for a look without ParaView)\n"
    "options (--opt=value works too; each at most once, but --plugin-path):\n"
    "  --plugin-path DIR     look for plugins in DIR first (repeatable)\n"
    "  -o, --output FILE     result file (overrides system.output.file); view: the page\n"
    "                        (default RESULT.html)\n"
    "  --overwrite           replace an existing result file and its .xmf sidecars\n"
    "                        (without it, run and check refuse an existing output)\n"
    "  --allow-plugin-paths  check: load plugins the scenario names by path (that runs\n"
    "                        their code; run always loads them and says so first)\n"
    "  --progress MODE       auto (default: a live line on a terminal), always, never\n"
    "  -q, --quiet           no progress, no banner\n"
    "  --plugin-order A,B,C  load plugins in this order instead of the scenario's\n"
    "  --restart FILE        continue the run of FILE (written with output: {checkpoint: true});\n"
    "                        the output defaults to <FILE>-restart.h5\n"
    "  --restart-frame K     restart from frame K of FILE instead of its last restart point\n"
    "  --colour FIELD        view: colour the bodies by speed (default), radius or group\n"
    "  --frames N            view: at most N frames, spread over the run (default 200)\n"
    "environment: VEDO_PLUGIN_PATH (colon-separated folders), OMP_NUM_THREADS\n";

// The kernel remakes its body, pair and history arrays at every neighbour
// rebuild. glibc would map arrays above its threshold afresh and return freed
// memory at the top of the heap to the system, so that every rebuild faults
// its pages in again (on a virtual machine, 2x the rebuild time with every
// such array mapped). Freed memory stays in the process instead: the arrays
// of one rebuild are about the size of the last, so the peak grows little
// (settle 100k, 2 threads: 91 -> 97 MB).
void keepFreedMemory() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20); // glibc's upper limit on 64-bit systems
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
}

// `text` as a whole number in [lo, hi], all of it (no sign games, no tail).
bool wholeNumber(const std::string& text, long long lo, long long hi, long long& out) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0' || v < lo || v > hi) return false;
  out = v;
  return true;
}

int usage(const std::string& why) {
  std::fprintf(stderr, "vedo-sim: %s\n%s", why.c_str(), kUsage);
  return vedo::host::kExitUsage;
}

} // namespace

int main(int argc, char** argv) {
  using namespace vedo::host;
  keepFreedMemory();
  Options o;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return usage("no command given");
  std::set<std::string> seen; // options given so far: a repeated one is an error
  for (std::size_t k = 0; k < args.size(); ++k) {
    // "--output=x.h5" is "--output x.h5"; "-o" and "-q" are short for
    // --output and --quiet.
    std::string a = args[k];
    std::string inlineValue;
    bool hasInline = false;
    if (a.rfind("--", 0) == 0) {
      if (const auto eq = a.find('='); eq != std::string::npos) {
        inlineValue = a.substr(eq + 1);
        a = a.substr(0, eq);
        hasInline = true;
      }
    } else if (a == "-o") {
      a = "--output";
    } else if (a == "-q") {
      a = "--quiet";
    }
    if (a == "--color") a = "--colour";
    auto value = [&](const char* what) -> std::string {
      if (hasInline) {
        if (inlineValue.empty()) throw std::runtime_error(a + "= needs " + what);
        return inlineValue;
      }
      if (k + 1 >= args.size()) throw std::runtime_error(std::string(a) + " needs " + what);
      return args[++k];
    };
    static const std::set<std::string> kFlags{"--overwrite", "--allow-plugin-paths", "--quiet",
                                              "--help", "--version"};
    if (hasInline && kFlags.count(a)) return usage(a + " takes no value");
    if (a.size() > 1 && a[0] == '-' && a != "--plugin-path" && !seen.insert(a).second)
      return usage(a + " is given twice; give it once");
    try {
      if (a == "-h" || a == "--help") {
        std::printf("%s", kUsage);
        return kExitOk;
      } else if (a == "--version") {
        std::printf("vedo-sim %s\n", VEDO_VERSION);
        return kExitOk;
      } else if (a == "--plugin-path") {
        o.pluginDirs.push_back(value("a folder"));
      } else if (a == "--output") {
        o.output = value("a file name");
      } else if (a == "--progress") {
        o.progress = value("auto, always or never");
        if (o.progress != "auto" && o.progress != "always" && o.progress != "never")
          return usage("--progress takes auto, always or never, not '" + o.progress + "'");
      } else if (a == "--plugin-order") {
        const std::string list = value("a comma-separated list");
        std::size_t p = 0;
        while (p <= list.size()) {
          const std::size_t c = std::min(list.find(',', p), list.size());
          if (c > p) o.pluginOrder.push_back(list.substr(p, c - p));
          p = c + 1;
        }
      } else if (a == "--restart") {
        o.restart = value("a result file");
      } else if (a == "--restart-frame") {
        const std::string frame = value("a frame number");
        if (!wholeNumber(frame, 0, std::numeric_limits<long long>::max(), o.restartFrame))
          return usage("--restart-frame takes a frame number >= 0, not '" + frame + "'");
      } else if (a == "--colour") {
        o.colour = value("speed, radius or group");
      } else if (a == "--frames") {
        const std::string n = value("a number of frames");
        if (!wholeNumber(n, 1, 100000, o.frames))
          return usage("--frames takes a number of frames from 1 to 100000, not '" + n + "'");
      } else if (a == "--overwrite") {
        o.overwrite = true;
      } else if (a == "--allow-plugin-paths") {
        o.allowPluginPaths = true;
      } else if (a == "--quiet") {
        o.quiet = true;
      } else if (!a.empty() && a[0] == '-') {
        return usage("unknown option '" + a + "'");
      } else if (o.command.empty()) {
        o.command = a;
      } else if (o.scenario.empty()) {
        o.scenario = a;
      } else {
        return usage("unexpected argument '" + a + "'");
      }
    } catch (const std::exception& e) {
      return usage(e.what());
    }
  }
  try {
    if (o.command == "plugins") return pluginsCommand(o);
    if (o.command == "view") {
      if (o.scenario.empty()) return usage("view needs a result file (RESULT.h5)");
      if (!o.restart.empty()) return usage("--restart goes with run, not view");
      return viewCommand(o);
    }
    if (seen.count("--colour") || seen.count("--frames"))
      return usage("--colour and --frames go with view");
    if (o.command != "run" && o.command != "check")
      return usage("unknown command '" + o.command + "'; " +
                   vedo::suggest(o.command, {"run", "check", "plugins", "view"}));
    if (!o.restart.empty() && (o.command != "run" || !o.scenario.empty()))
      return usage("--restart goes with run and no scenario file (the file holds its scenario)");
    if (o.restart.empty() && o.restartFrame >= 0) return usage("--restart-frame needs --restart");
    if (o.scenario.empty() && o.restart.empty()) return usage(o.command + " needs a scenario file");
    return o.command == "run" ? runCommand(o) : checkCommand(o);
  } catch (const vedo::InputError& e) {
    std::fprintf(stderr, "vedo-sim: error: %s\n", e.what());
    return kExitInput;
  } catch (const PluginError& e) {
    std::fprintf(stderr, "vedo-sim: plugin error: %s\n", e.what());
    return kExitInput;
  } catch (const vedo::SimulationFault& e) {
    std::fprintf(stderr, "vedo-sim: simulation stopped: %s\n", e.what());
    return kExitFault;
  } catch (const std::bad_alloc&) {
    // Every size read from an input is bounded before allocating; this is
    // what is left: a scenario or file that is too large for this machine.
    std::fprintf(stderr, "vedo-sim: error: out of memory (the scenario or file asks for more "
                         "than this machine has)\n");
    return kExitInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vedo-sim: error: %s\n", e.what());
    return kExitInput;
  }
}
