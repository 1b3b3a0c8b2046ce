// The vedo-sim sub-commands. Each returns the process exit code.
#pragma once

#include <string>
#include <vector>

namespace vedo::host {

struct Options {
  std::string command;
  std::string scenario;
  std::vector<std::string> pluginDirs;
  std::string output; // overrides system.output.file
  std::string progress = "auto";
  bool quiet = false;
  std::vector<std::string> pluginOrder; // (tests) reorder the scenario's plugin list
  std::string restart;                  // continue the run of this result file
  long long restartFrame = -1;          // its frame; -1: the last restart point
  bool overwrite = false;               // replace an existing result file and its sidecars
  bool allowPluginPaths = false;        // check: load plugins a scenario names by path
  std::string colour = "speed";         // view: the field the bodies are coloured by
  long long frames = 200;               // view: at most this many frames in the page
};

// Exit codes.
constexpr int kExitOk = 0;
constexpr int kExitInput = 1; // bad scenario, plugin or parameter
constexpr int kExitUsage = 2; // bad command line
constexpr int kExitFault = 3; // the simulation blew up
constexpr int kExitInterrupted = 130;

int runCommand(const Options& o);
int checkCommand(const Options& o);
int pluginsCommand(const Options& o);
int viewCommand(const Options& o); // run/ViewCommand.cpp

} // namespace vedo::host
