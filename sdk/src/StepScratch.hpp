// The kernel's per-thread working memory and the split of a step's work
// between threads (Stepping.cpp). Internal to the SDK: not installed.
#pragma once

#include "vedo/Simulation.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <vector>

namespace vedo {

// The contact phase's own loop starts a page of code: after an unrelated edit
// moved it within its page, the kernel's part of the contact phase (history
// walk, impact sums; detectors and solvers excluded) took 0.086 s instead of
// 0.070 s on settle 10k, 1 thread, for bit-identical runs.
#if defined(__GNUC__)
#define VEDO_PAGE_ALIGNED __attribute__((aligned(4096)))
#else
#define VEDO_PAGE_ALIGNED
#endif

using StepClock = std::chrono::steady_clock;
inline double secondsSince(StepClock::time_point t0) {
  return std::chrono::duration<double>(StepClock::now() - t0).count();
}

// What the bodies of a model feel: the fields on their unscaled mass plus the
// model's own constant force (see MotionKind).
inline Vec3 modelAcceleration(const MotionKind& m, const Vec3& field) {
  return m.fieldScale * field + m.ownAcceleration;
}

// Aligned so that two threads' scratch never share a cache line.
struct alignas(128) Simulation::ThreadScratch {
  std::vector<Contact> contacts;
  std::vector<std::uint8_t> wasLive;
  // Impacts on bodies another thread owns, applied by the owner after a barrier.
  struct Remote {
    Index k;
    Vec3 f, t;
  };
  std::vector<Remote> remote;
  std::vector<SolveTotals> totals;
  std::vector<std::uint64_t> records;
  std::vector<ContactSample> captured;  // this step's contacts, when captured
  double detectTime = 0, solveTime = 0; // seconds inside detectors / solvers this step
  Scalar worst = 0;
  Index worstI = kNoIndex, worstJ = kNoIndex;
  Scalar exchanged = 0; // returned by the motion laws on this thread's bodies
  // This thread's seconds in each phase of the last fused loop (Stepping.cpp).
  double timeMotion = 0, timeContact = 0, timeWatch = 0;
  std::exception_ptr error;
  bool movedInner = false; // one of this thread's inner bodies moved far: a rebuild is due
  // What this thread tells the others in the fused loop (Stepping.cpp), on a
  // line of its own that the others poll while this thread works: how many
  // contact phases (the arrival half of a split barrier) and rounds of motion
  // it has finished, and the flags that go with them, written before the
  // counter's release store and read after the acquire load that sees it. One
  // line, so that a wait costs the others one transfer between cores.
  alignas(128) std::atomic<std::uint64_t> contactsDone{0};
  std::atomic<std::uint64_t> motionDone{0};
  bool stopX = false, stopY = false, movedY = false;
  bool stopAsked = false; // the master's reading of the stop flag, for all threads alike
  bool anyRemote = false; // remote is not empty: its owners must read it
  char padding[128 - 2 * sizeof(std::atomic<std::uint64_t>) - 4 * sizeof(bool)];
};

// Thread t owns the bodies [bodyLo[t], bodyLo[t+1]) and, in each searched
// group, the pairs whose first body it owns (contiguous in the list: sorted by
// i when built, then only renumbered within each range by groupOuterBodies);
// bonded groups are split evenly by bond. Its "outer" bodies are those another
// thread reads or pushes during the contact phase; the others are "inner".
struct Simulation::Partition {
  int nt = 1;
  std::size_t bodies = 0;                       // body count it was made for
  std::vector<Index> bodyLo;                    // [nt + 1]
  std::vector<std::vector<std::size_t>> pairLo; // [group][nt + 1]
  std::vector<std::size_t> pairCount;           // [group], to notice a stale split
  // [thread][motion kind]: the thread's inner and outer bodies of that kind.
  std::vector<std::vector<std::vector<Index>>> inner, outer;
  std::vector<std::uint8_t> isOuter; // [body]: 1 for an outer body (nt > 1)
  // [thread]: the bodies [bodyLo[t], innerEnd[t]) are all inner (after grouping,
  // all the inner ones): the fused loop checks their displacement early.
  std::vector<Index> innerEnd;
};

} // namespace vedo
