#include "run/Progress.hpp"

#include "vedo/Simulation.hpp"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unistd.h>

namespace vedo::host {

namespace {
std::string duration(double s) {
  char b[64];
  if (!(s >= 0) || s > 1e8) return "?";
  if (s < 60)
    std::snprintf(b, sizeof b, "%.1fs", s);
  else if (s < 3600)
    std::snprintf(b, sizeof b, "%dm%02ds", int(s) / 60, int(s) % 60);
  else
    std::snprintf(b, sizeof b, "%dh%02dm", int(s) / 3600, (int(s) / 60) % 60);
  return b;
}
} // namespace

Progress::Progress(ProgressMode mode) {
  const char* term = std::getenv("TERM");
  const bool isTty = isatty(2) && !(term && std::strcmp(term, "dumb") == 0);
  enabled_ = mode != ProgressMode::Never;
  tty_ = mode == ProgressMode::Always || (mode == ProgressMode::Auto && isTty);
}

void Progress::start(const Simulation& sim) {
  start_ = last_ = std::chrono::steady_clock::now();
  startStep_ = sim.stepIndex();
}

double Progress::wallSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Progress::update(const Simulation& sim) {
  if (!enabled_) return;
  // Reading the clock every step is cheap, but not free for tiny systems.
  if (countdown_ > 0) {
    --countdown_;
    return;
  }
  countdown_ = 15;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_).count();
  if (since < (tty_ ? 0.2 : 10.0)) return;
  last_ = now;
  draw(sim, false);
}

void Progress::draw(const Simulation& sim, bool final) {
  const double wall = wallSeconds();
  const std::uint64_t done = sim.stepIndex() - startStep_;
  const std::uint64_t left =
      sim.totalSteps() > sim.stepIndex() ? sim.totalSteps() - sim.stepIndex() : 0;
  const double rate = wall > 0 ? double(done) / wall : 0;
  const double eta = rate > 0 ? double(left) / rate : -1;
  const double pct =
      sim.totalSteps() ? 100.0 * double(sim.stepIndex()) / double(sim.totalSteps()) : 100;
  const double pss = rate * double(sim.bodies.size());
  char line[256];
  std::snprintf(line, sizeof line,
                "step %llu/%llu  t=%.4g s  %5.1f%%  %.3g particle-steps/s  contacts %llu  ETA %s",
                (unsigned long long)sim.stepIndex(), (unsigned long long)sim.totalSteps(),
                double(sim.time()), pct, pss, (unsigned long long)sim.contactCount(),
                final ? "0s" : duration(eta).c_str());
  if (tty_)
    std::fprintf(stderr, "\r\033[2K%s%s", line, final ? "\n" : "");
  else
    std::fprintf(stderr, "%s\n", line);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish(const Simulation& sim) {
  if (enabled_ && tty_ && drawn_) draw(sim, true);
}

} // namespace vedo::host
