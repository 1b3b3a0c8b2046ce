// The running world: bodies, shapes, motion laws, interaction groups, time.
// step() is the paper's Fig. 10 round: impacts, field forces, motion, contact
// status refresh. Everything plugin-specific is reached through the
// registries' products; the kernel names no concrete shape or law.
#pragma once

#include "vedo/BroadPhase.hpp"
#include "vedo/DOWorld.hpp"
#include "vedo/DiscreteObjectType.hpp"
#include "vedo/InteractionGroup.hpp"
#include "vedo/MotionLaw.hpp"
#include "vedo/SizeDistribution.hpp"
#include <atomic>
#include <memory>
#include <string>
#include <vector>

namespace vedo {

struct Energies {
  Scalar kineticTranslational = 0;
  Scalar kineticRotational = 0;
  Scalar potential = 0;  // in the uniform fields, relative to the origin
  Scalar elastic = 0;    // stored in contacts and bonds
  Scalar dissipated = 0; // by contacts since the start
  Scalar exchanged = 0;  // taken out by motion laws (drag, thermostat)
  Scalar total() const { return kineticTranslational + kineticRotational + potential + elastic; }
};

// One contact of the network at an output step (the contact network export,
// stress averages): who, where, and the force on i (j gets its opposite).
struct ContactSample {
  BodyId i, j;
  Index indexI, indexJ; // body indices at the step it was taken
  std::uint32_t group;  // interaction group
  Vec3 point, normal, force;
  Vec3 ri, rj; // from each body's centre (j: its periodic image) to the point
  Scalar overlap;
};

struct ShapeKind {
  std::string name;
  std::unique_ptr<DiscreteObjectType> type;
  ShapeTable table;
};

struct MotionKind { // one per DOModel
  std::string law;
  std::unique_ptr<MotionLaw> motion;
  std::vector<Index> bodies; // current indices of the model's bodies
  // The model's bodies feel fieldScale x (the fields) + ownAcceleration, one
  // constant per model resolved at assembly: fieldScale = 1 / density_factor
  // (the fields pull the unscaled mass), ownAcceleration = the external
  // force / the (scaled) mass. Handed to the law as fieldAcceleration.
  Scalar fieldScale = 1;
  Vec3 ownAcceleration = Vec3::Zero();
};

// What the overlap relaxation before the run did (Simulation::relax).
struct RelaxReport {
  bool ran = false;
  std::uint64_t steps = 0;
  Scalar initialOverlap = 0, finalOverlap = 0; // largest overlap / smaller radius
  Scalar target = 0;
};

// The contact history of one interaction group, by body ids, as a checkpoint
// holds it: for searched groups one row per live pair, grouped by the first
// body's id (pairKey(id_i, id_j) >> 32; a table sorted by key is one such);
// for bonded groups one row per bond, in bond order.
// A row is the pair's state block (maxPoints x stateSize) then its
// maxPoints live flags (0 or 1).
struct GroupHistory {
  std::vector<std::uint64_t> keys; // empty for bonded groups
  std::vector<Scalar> rows;
  std::size_t width = 0;
};

// What a checkpoint holds besides the body arrays (Checkpoint.cpp).
struct RunCounters {
  Scalar time = 0;
  std::uint64_t step = 0;
  Scalar dissipated = 0, exchanged = 0;
  std::uint64_t rebuilds = 0, removed = 0;
};

// One `insert:` rule at run time (Insertion.cpp). Its bodies were made at
// assembly (sizes, masses, ids firstId, firstId + 1, ...) and wait in
// Simulation::pendingBodies; they enter in that order. Everything else is
// derived from the spec, the step and the state, so that a checkpoint needs
// only `inserted` and `failedSteps` to continue bit for bit.
struct InsertionState {
  InsertSpec spec;
  std::vector<Index> rows;     // rows of pendingBodies, in the order they enter
  std::vector<Scalar> cumMass; // mass of rows[0..k] (without density_factor), kg
  BodyId firstId = 0;
  std::uint64_t firstStep = 0, lastStep = 0, everySteps = 1;
  std::uint64_t inserted = 0;    // rows[0, inserted) are in
  std::uint64_t failedSteps = 0; // insertion steps that could not place all that was due
  std::uint64_t count() const { return rows.size(); }
  Scalar insertedMass() const { return inserted ? cumMass[inserted - 1] : 0; }
};

struct StepTimers { // seconds, accumulated
  double detectSolve = 0, motion = 0, neighbours = 0;
  // Parts of detectSolve spent inside the plugins' detectors and solvers
  // (means over threads); the rest is the kernel's bookkeeping and scatter.
  double detect = 0, solve = 0;
};

class Simulation {
public:
  Simulation();
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Fig. 10: one round; the state is complete (full-step velocities) after it.
  void step();
  // n rounds at once: the second half kick of each round is fused with the
  // first half of the next (one pass over memory instead of two, identical
  // results). The state is complete at the end. When it throws a
  // SimulationFault with several threads, some bodies may already have taken
  // the first half of the next step: the state is for the message, not for
  // continuing or writing.
  void advance(std::uint64_t n);
  // A flag (set by the host's SIGINT/SIGTERM handler) read before every step
  // of advance(): once non-zero, advance() returns after the step under way,
  // with the state complete. One relaxed load per step; the steps taken are
  // the same as without the flag, so results do not change.
  void setStopFlag(const std::atomic<int>* flag) { stopFlag_ = flag; }
  bool stopRequested() const {
    return stopFlag_ && stopFlag_->load(std::memory_order_relaxed) != 0;
  }
  // Called once after assembly: neighbour lists and impacts at t0.
  void initialize();

  // State.
  BodyStore bodies;
  std::vector<ShapeKind> shapes;
  std::vector<MotionKind> motions;
  std::vector<InteractionGroup> groups;
  std::vector<std::string> groupNames, modelNames;
  DOWorld world; // the description it was made from

  Scalar time() const { return t_; }
  std::uint64_t stepIndex() const { return step_; }
  Scalar dt() const { return dt_; }
  std::uint64_t totalSteps() const { return nSteps_; }
  std::uint64_t outputInterval() const { return outEvery_; }
  // The current step is one the mediator writes: every outputInterval() steps and the last.
  bool isOutputStep() const { return isOutputStepAt(step_); }
  const Vec3& fieldAcceleration() const { return field_; }

  Energies energies() const;
  std::uint64_t contactCount() const; // records handed to solvers at the last step
  std::uint64_t pairCount() const;    // Interaction instances held (candidates + bonds)
  std::uint64_t rebuilds() const { return broad_.rebuilds(); }
  const StepTimers& timers() const { return timers_; }
  int threads() const;
  // Body index of each id (ids are dense from 1 after assembly).
  Index indexOf(BodyId id) const;

  // Set by the Assembler.
  void configure(Scalar dt, std::uint64_t nSteps, std::uint64_t outEvery, const Vec3& field,
                 std::uint64_t seed, Scalar skin, Scalar maxOverlapRatio, int sortEvery,
                 const std::array<bool, 3>& periodic, const Vec3& boxLo, const Vec3& boxHi);

  // Which interaction group serves (shape_i, shape_j, group_i, group_j); see BroadPhase.
  void setInteractionLookup(std::vector<int> lookup, std::size_t nShapes, std::size_t nGroups) {
    broad_.setLookup(std::move(lookup), nShapes, nGroups);
  }

  // Forces and impacts only (used by step and initialize).
  void computeImpacts();
  MotionContext motionContext() const;

  // Keep the contacts of every output step (every outputInterval() steps,
  // the last step, and the initial impacts computed after this call).
  void setContactCapture(bool on);
  bool capturesContacts() const { return captureContacts_; }
  // The contacts of the last captured step (capturedStep()), in a fixed order.
  const std::vector<ContactSample>& capturedContacts() const { return captured_; }
  std::uint64_t capturedStep() const { return capturedStep_; }

  // Rebuilds neighbour lists now (or only if bodies moved far enough);
  // `sort` re-sorts the bodies in Morton order whatever sort_every says.
  void refreshNeighbours(bool force, bool sort = false);

  // Checkpoints (Checkpoint.cpp). With checkpointing on, the round after
  // every output step starts with a full rebuild and Morton sort, whose
  // result depends only on positions and ids (ties go by id): a run
  // restored from an output frame (bodies, forces, history by ids, counters)
  // then takes the same steps, bit for bit, as the run that wrote it.
  void setCheckpointing(bool on) { checkpointing_ = on; }
  bool checkpointing() const { return checkpointing_; }
  bool isCheckpointStep() const { return checkpointing_ && isOutputStep(); }
  std::vector<GroupHistory> history() const;
  RunCounters counters() const;
  // Continue from a checkpoint: the body arrays (x, v, q, w, f, t, x0) are
  // already set by the caller, by id; bodies to drop (removed by the zone of
  // interest before the checkpoint) are listed. Throws Error if the history
  // does not fit the interaction groups.
  void restore(const RunCounters& c, std::vector<GroupHistory> history,
               const std::vector<BodyId>& removed);

  // Zone of interest (ZoneOfInterest.cpp): bodies that respond to forces
  // and whose centre leaves the box [lo, hi] are removed at the next
  // neighbour rebuild, with their pairs, bonds and contact history.
  void setZone(const Vec3& lo, const Vec3& hi);
  bool hasZone() const { return zone_; }
  const Vec3& zoneLo() const { return zoneLo_; }
  const Vec3& zoneHi() const { return zoneHi_; }
  std::uint64_t removedCount() const { return removed_; }
  // Sum over the steps run by this object of the bodies each step moved: the
  // work done, where the zone of interest shrinks the count (not checkpointed).
  std::uint64_t bodySteps() const { return bodySteps_; }
  // Keeps only the bodies at the listed indices (in that order); the id map,
  // the models' body lists and the bonds follow. Pair lists are rebuilt by the
  // caller (refreshNeighbours).
  void keepBodies(const std::vector<Index>& keep);

  // Overlap relaxation before the run (Relaxation.cpp): steepest-descent
  // steps on the contact forces alone (no fields, velocities projected on the
  // force and capped, no rotation) until the largest overlap is at most
  // `target` x the smaller radius or `maxSteps` are spent; then the bodies
  // get their initial velocities back and contacts start afresh at t = 0.
  const RelaxReport& relax(std::uint64_t maxSteps, Scalar target);
  const RelaxReport& relaxation() const { return relax_; }
  const BroadPhase& broadPhase() const { return broad_; }

  // Coupling (Coupling.cpp): a force and a torque per body, by id, that a
  // caller (a fluid solver, a Python script) sets between steps. They are
  // added to the body's impacts at every step until changed, and take effect
  // at once: the next half kick already feels them. Their work is not in
  // energies(). Throws Error for an id no body has.
  void setExternalLoad(BodyId id, const Vec3& force, const Vec3& torque);
  Vec3 externalForce(BodyId id) const;
  Vec3 externalTorque(BodyId id) const;
  void clearExternalLoads();
  bool hasExternalLoads() const { return !bodies.fExt.empty(); }

  // Insertion (Insertion.cpp): bodies that enter during the run. The
  // Assembler fills pendingBodies (complete rows but for the position) and
  // adds one rule per `insert:` entry. At an insertion step the bodies due by
  // then are placed at random (seeded by (seed, step, body), so the placement
  // depends only on the state) where they overlap nothing (bounding spheres
  // against small bodies, the shapes' surface distance against large ones),
  // appended, and the neighbour lists rebuilt in the same round. A body that
  // finds no room waits, with those behind it, for the next insertion step.
  BodyStore pendingBodies;
  std::vector<InsertionState> insertions;
  // `masses`: each body's mass (density x volume, without density_factor).
  void addInsertion(const InsertSpec& spec, BodyId firstId, std::vector<Index> rows,
                    const std::vector<Scalar>& masses);
  // Some rule places bodies at step s.
  bool insertionDueAt(std::uint64_t s) const;
  // The row of pendingBodies of a body still waiting to enter, or kNoIndex.
  Index pendingRow(BodyId id) const;
  std::size_t pendingCount() const;
  // Count, mass (without density_factor) and the diameters (twice the
  // shape's display size) of what rule k has inserted so far.
  SizeStatistics insertedStatistics(std::size_t k) const;
  // A restart: the first inserted[k] bodies of rule k are in, failedSteps[k]
  // as counted; their state is then set by the caller, by id.
  void restoreInsertions(const std::vector<std::uint64_t>& inserted,
                         const std::vector<std::uint64_t>& failedSteps);

private:
  enum class Half { First, Second, SecondThenFirst };
  void moveBodies(Half half);
  void round(bool fusedStart);
  // Stepping.cpp: the split of a step's work between threads and the fused
  // loop that runs rounds in one parallel region until a rebuild is due.
  struct Partition;
  // After a rebuild: a new split, the same bodies per thread (new pairs), or
  // the same bodies and pairs (only renumbered within each thread's range).
  enum class Split { Fresh, SameBodies, Same };
  void partitionWork(Split split = Split::Fresh);
  void splitWork(int nt);
  void setPairRanges();
  std::vector<double> bodyWork(const std::vector<Index>* where) const;
  std::vector<Index> balancedSplit(const std::vector<Index>* where, int nt) const;
  bool groupInOrder(std::vector<Index>& order);
  void markOuterBodies();
  void ensurePartition();
  bool groupOuterBodies();
  MotionContext contextAt(std::uint64_t step, Scalar t) const;
  bool isOutputStepAt(std::uint64_t s) const { return s % outEvery_ == 0 || s == nSteps_; }
  Scalar moveOwn(int tid, Half half, bool outerBodies, std::uint64_t step, Scalar t);
  void contactPhase(int tid, std::uint64_t step, Scalar t, bool capture);
  void applyRemote(int tid);
  void finishImpacts(int nt, bool capture, std::uint64_t step);
  std::uint64_t fusedRounds(std::uint64_t maxRounds, bool fusedStart);
  void checkOverlap(bool completeStep);
  void checkHealth();
  void rebuildIdMap();
  void keepContacts(const Contact* rec, std::size_t n, std::uint32_t group,
                    std::vector<ContactSample>& out) const;
  std::size_t removeOutsideZone();
  std::size_t insertDue(); // at step_; returns the bodies added
  bool isInsertionStep(const InsertionState& r, std::uint64_t s) const;
  std::uint64_t dueAt(const InsertionState& r, std::uint64_t s) const;
  void appendPending(const InsertionState& r, std::uint64_t seq, const Vec3& x);
  // Live contact history of searched group g, sorted by id-pair key.
  GroupHistory collectHistory(std::size_t g) const;

  BroadPhase broad_;
  Scalar t_ = 0, dt_ = 0;
  std::uint64_t step_ = 0, nSteps_ = 0, outEvery_ = 1, seed_ = 1;
  Vec3 field_ = Vec3::Zero();
  Scalar maxOverlapRatio_ = 0.5;
  int sortEvery_ = 10;
  Scalar dissipated_ = 0, exchanged_ = 0;
  Scalar worstOverlap_ = 0;
  // Smallest bounding radius of any body (set at every neighbour refresh):
  // an overlap below max_overlap_ratio / 2 of it needs no per-pair check.
  Scalar minRadius_ = 0;
  Index worstI_ = kNoIndex, worstJ_ = kNoIndex;
  std::vector<Index> idToIndex_;
  StepTimers timers_;
  bool captureContacts_ = false;
  std::vector<ContactSample> captured_;
  std::uint64_t capturedStep_ = ~std::uint64_t(0);
  bool zone_ = false;
  bool midStep_ = false; // between the first and the second half of a step
  const std::atomic<int>* stopFlag_ = nullptr;
  Vec3 zoneLo_ = Vec3::Zero(), zoneHi_ = Vec3::Zero();
  std::uint64_t removed_ = 0;
  std::uint64_t bodySteps_ = 0;
  RelaxReport relax_;
  bool checkpointing_ = false;
  // Set by restore() (one entry per group): the history the next rebuild
  // starts from instead of the (absent) pair lists; empty otherwise.
  std::vector<GroupHistory> pendingHistory_;
  struct ThreadScratch;
  std::vector<std::unique_ptr<ThreadScratch>> scratch_;
  std::unique_ptr<Partition> part_;
};

} // namespace vedo
