// The plain record between a ContactDetector and an ImpactSolver (YADE's
// Ig2 -> Law2 split): geometry in, force out. Detectors fill records for one
// cache-sized chunk of candidate pairs; the solver consumes the chunk at once.
#pragma once

#include "vedo/Types.hpp"

namespace vedo {

// A candidate pair from the broad phase (or an explicit bond). i has the
// kind's first shape. `image` selects a periodic shift applied to j.
struct PairRef {
  Index i;
  Index j;
  std::uint32_t image;
};

struct Contact {
  Index i, j;     // body indices
  Index slot;     // history slot: pair * maxPoints + point
  Index pair;     // index of the pair in the kind's list
  Vec3 n;         // unit normal, from j towards i
  Scalar overlap; // > 0 penetration depth, < 0 gap
  Scalar radius;  // effective radius of curvature R* (Hertz); infinity for flat-flat
  Vec3 ri;        // from the centre of i to the contact point
  Vec3 rj;        // from the (image-shifted) centre of j to the contact point
  // Filled by the solver.
  Vec3 force;  // on i at the contact point; j gets -force
  Vec3 couple; // pure moment on i (rolling resistance); j gets -couple
};

// Storage the kernel owns; a detector writes the next record in place and
// commits it only if the pair is within range.
class ContactBuffer {
public:
  ContactBuffer(Contact* data, std::size_t capacity) : data_(data), cap_(capacity) {}
  Contact& slot() { return data_[size_]; }
  void commit() { ++size_; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return cap_; }
  Contact* data() { return data_; }
  void clear() { size_ = 0; }

private:
  Contact* data_;
  std::size_t cap_;
  std::size_t size_ = 0;
};

} // namespace vedo
