#include "MeshLibrary.hpp"

#include "vedo/Error.hpp"
#include <array>
#include <atomic>
#include <deque>
#include <map>
#include <mutex>
#include <tuple>

namespace vedo::meshes {

namespace {
constexpr std::size_t kCapacity = 1 << 12;
using Key = std::tuple<std::uint64_t, std::size_t, Scalar>;
struct Store {
  mutable std::mutex mutex;
  std::deque<TriangleMesh> meshes; // stable addresses
  std::map<Key, std::size_t> byKey;
  std::array<std::atomic<const TriangleMesh*>, kCapacity> table{};
};
Store& store() {
  static Store s;
  return s;
}
} // namespace

MeshLibrary& MeshLibrary::instance() {
  static MeshLibrary lib;
  return lib;
}

std::size_t MeshLibrary::find(std::uint64_t hash, std::size_t bytes, Scalar scale) const {
  Store& s = store();
  std::lock_guard<std::mutex> lock(s.mutex);
  auto it = s.byKey.find(Key{hash, bytes, scale});
  return it == s.byKey.end() ? kNone : it->second;
}

std::size_t MeshLibrary::insert(std::uint64_t hash, std::size_t bytes, Scalar scale,
                                TriangleMesh m) {
  Store& s = store();
  std::lock_guard<std::mutex> lock(s.mutex);
  if (auto it = s.byKey.find(Key{hash, bytes, scale}); it != s.byKey.end()) return it->second;
  const std::size_t idx = s.meshes.size();
  if (idx >= kCapacity) throw Error("mesh: more than 4096 distinct meshes in one process");
  s.meshes.push_back(std::move(m));
  s.table[idx].store(&s.meshes.back(), std::memory_order_release);
  s.byKey.emplace(Key{hash, bytes, scale}, idx);
  return idx;
}

const TriangleMesh& MeshLibrary::get(std::size_t index) const {
  const TriangleMesh* m =
      index < kCapacity ? store().table[index].load(std::memory_order_acquire) : nullptr;
  if (!m) throw Error("mesh: shape row refers to an unknown mesh");
  return *m;
}

} // namespace vedo::meshes
