// A motion law that sends the process SIGINT (as Ctrl-C would) once, while
// taking a chosen step, and otherwise leaves its bodies where they are: an
// interrupt that lands at a known step, for the tests of the stop flag.
#include "FaultLaws.hpp"
#include "vedo/Plugin.hpp"

#include <atomic>
#include <csignal>

namespace {

class InterruptAt final : public vedo::MotionLaw {
public:
  explicit InterruptAt(const vedo::Params& p) : step_(std::uint64_t(p.scalar("step"))) {}
  bool respondsToForces() const override { return false; }
  vedo::Scalar kickDrift(const vedo::MotionContext& c, vedo::BodyStore&, const vedo::Index*,
                         std::size_t) const override {
    if (c.step == step_ && !sent_.exchange(true)) std::raise(SIGINT);
    return 0;
  }
  vedo::Scalar kick(const vedo::MotionContext&, vedo::BodyStore&, const vedo::Index*,
                    std::size_t) const override {
    return 0;
  }

private:
  std::uint64_t step_;
  mutable std::atomic<bool> sent_{false};
};

void registerAll(vedo::Registrar& r) {
  r.addMotionLaw(vedo::makeFactory<InterruptAt, vedo::MotionLaw>(
      "interrupt-at", "never moves; raises SIGINT while taking step `step` (fault test)",
      {vedo::scalarParam("step", "-", 0, 0, 1e12, "the step (0-based) that raises SIGINT")}));
}

} // namespace

VEDO_PLUGIN("interrupt", "1.0.0", registerAll)
