// The state of every body, as contiguous arrays (structure of arrays). This is
// the paper's DOContainer; a DiscreteObject is a view into it (index + kind),
// never a heap object holding the state. Arrays are reordered in space
// (Morton order) at neighbour rebuilds, so code holds BodyIds, not Indexes,
// across steps.
#pragma once

#include "vedo/Types.hpp"
#include <vector>

namespace vedo {

struct BodyStore {
  // Kinematic state.
  std::vector<Vec3> x; // centre of mass position
  std::vector<Vec3> v; // velocity
  std::vector<Quat> q; // orientation, body -> world, unit quaternion
  std::vector<Vec3> w; // angular velocity, world frame
  // Impacts accumulated during a step.
  std::vector<Vec3> f; // force
  std::vector<Vec3> t; // torque about the centre of mass
  // Mass properties.
  std::vector<Scalar> mass;     // 0 for bodies of infinite mass
  std::vector<Scalar> invMass;  // 0 for fixed / prescribed bodies
  std::vector<Vec3> inertia;    // principal moments, body frame
  std::vector<Vec3> invInertia; // 0 for bodies that do not rotate freely
  std::vector<Scalar> radius;   // bounding radius (the sphere's radius for spheres)
  // Identity and classification.
  std::vector<BodyId> id;
  std::vector<std::uint32_t> model;  // DOModel index
  std::vector<std::uint32_t> group;  // group index
  std::vector<std::uint32_t> shape;  // shape kind index (registry order in this run)
  std::vector<std::uint32_t> motion; // motion law index
  std::vector<Index> shapeRow;       // row in the shape kind's parameter table
  // Position and time reference for prescribed motion laws.
  std::vector<Vec3> x0;
  // External loads set by a coupling (Simulation::setExternalLoad): what a
  // step's impacts start from. Empty when none was ever set; a body beyond
  // their end (added since) has none.
  std::vector<Vec3> fExt, tExt;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Reorders every array so that new position k holds old body perm[k]; a
  // shorter perm keeps only the bodies it lists.
  void permute(const std::vector<Index>& perm);
  // Appends body k of `from` (every array).
  void append(const BodyStore& from, Index k);
};

// Per-shape parameter table (the DOModel's shape attributes per body). Rows
// are stable (they do not move when bodies are re-sorted): a body refers to
// its row through BodyStore::shapeRow.
struct ShapeTable {
  std::size_t stride = 0; // number of doubles per row
  std::vector<Scalar> data;
  const Scalar* row(Index r) const { return data.data() + std::size_t(r) * stride; }
  Scalar* row(Index r) { return data.data() + std::size_t(r) * stride; }
  Index addRow(const std::vector<Scalar>& values);
  std::size_t rows() const { return stride ? data.size() / stride : 0; }
};

// A view of one body: what the paper calls a DiscreteObject.
class DiscreteObject {
public:
  DiscreteObject(const BodyStore& store, Index i) : s_(&store), i_(i) {}
  Index index() const { return i_; }
  BodyId id() const { return s_->id[i_]; }
  const Vec3& position() const { return s_->x[i_]; }
  const Vec3& velocity() const { return s_->v[i_]; }
  const Quat& orientation() const { return s_->q[i_]; }
  const Vec3& angularVelocity() const { return s_->w[i_]; }
  Scalar radius() const { return s_->radius[i_]; }
  Scalar mass() const { return s_->mass[i_]; }
  std::uint32_t shape() const { return s_->shape[i_]; }
  std::uint32_t group() const { return s_->group[i_]; }
  Index shapeRow() const { return s_->shapeRow[i_]; }

private:
  const BodyStore* s_;
  Index i_;
};

} // namespace vedo
