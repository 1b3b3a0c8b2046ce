// The meshes of every mesh model, shared by the shape (which fills it at
// assembly) and the detector (which sees only a shape row of fixed stride),
// as the polyhedra plugin does for its hulls: the row stores an index into
// this process-wide, append-only library. The same file content at the same
// scale is one entry, so re-assembling a scenario does not grow it.
#pragma once

#include "TriangleMesh.hpp"
#include <cstdint>

namespace vedo::meshes {

class MeshLibrary {
public:
  static MeshLibrary& instance();
  // Thread-safe: returns the index of the mesh read from `bytes` at `scale`,
  // building it with `make` only the first time.
  template <class Make>
  std::size_t add(std::uint64_t contentHash, std::size_t bytes, Scalar scale, Make&& make) {
    if (std::size_t k = find(contentHash, bytes, scale); k != kNone) return k;
    return insert(contentHash, bytes, scale, make());
  }
  // Lock-free: entries never move or die once added.
  const TriangleMesh& get(std::size_t index) const;

private:
  static constexpr std::size_t kNone = ~std::size_t(0);
  std::size_t find(std::uint64_t hash, std::size_t bytes, Scalar scale) const;
  std::size_t insert(std::uint64_t hash, std::size_t bytes, Scalar scale, TriangleMesh m);
};

} // namespace vedo::meshes
