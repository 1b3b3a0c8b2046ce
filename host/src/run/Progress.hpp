// Progress of a run on stderr: one redrawn line with an ETA on a terminal,
// plain periodic lines otherwise (never a carriage return into a log).
#pragma once

#include "vedo/SimMediator.hpp"

#include <chrono>

namespace vedo::host {

enum class ProgressMode { Auto, Always, Never };

class Progress {
public:
  explicit Progress(ProgressMode mode);
  void start(const Simulation& sim);
  void update(const Simulation& sim); // cheap: throttled inside
  void finish(const Simulation& sim);
  double wallSeconds() const;

private:
  void draw(const Simulation& sim, bool final);
  bool tty_ = false, enabled_ = true;
  std::chrono::steady_clock::time_point start_, last_;
  std::uint64_t startStep_ = 0;
  bool drawn_ = false;
  unsigned countdown_ = 0;
};

} // namespace vedo::host
