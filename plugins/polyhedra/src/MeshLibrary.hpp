// The meshes of every polyhedron model, shared by the shape (which fills it
// at assembly) and the detectors (which only see a shape row). A shape row
// has a fixed stride and detectors receive no pointer to the shape object,
// so the row stores an index into this process-wide, append-only library.
// Identical meshes share one entry, so re-assembling a scenario (tests,
// `check` then `run`) does not grow it.
#pragma once

#include "ConvexMesh.hpp"

namespace vedo::poly {

class MeshLibrary {
public:
  static MeshLibrary& instance();
  // Thread-safe; returns the index of an identical mesh if there is one.
  std::size_t add(const ConvexMesh& m);
  // Lock-free: entries never move or die once added.
  const ConvexMesh& get(std::size_t index) const;
  std::size_t size() const;
};

} // namespace vedo::poly
