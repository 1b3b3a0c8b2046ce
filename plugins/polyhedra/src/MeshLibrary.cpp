#include "MeshLibrary.hpp"

#include "vedo/Error.hpp"
#include <array>
#include <atomic>
#include <deque>
#include <map>
#include <mutex>

namespace vedo::poly {

namespace {
constexpr std::size_t kCapacity = 1 << 16;
struct Store {
  std::mutex mutex;
  std::deque<ConvexMesh> meshes;                    // stable addresses
  std::map<std::vector<Scalar>, std::size_t> byKey; // vertex coordinates + face loops
  std::array<std::atomic<const ConvexMesh*>, kCapacity> table{};
  std::atomic<std::size_t> count{0};
};
Store& store() {
  static Store s;
  return s;
}
std::vector<Scalar> key(const ConvexMesh& m) {
  std::vector<Scalar> k;
  for (const Vec3& v : m.vertices) k.insert(k.end(), {v.x(), v.y(), v.z()});
  for (const auto& f : m.faces) {
    k.push_back(-1);
    for (int i : f) k.push_back(Scalar(i));
  }
  return k;
}
} // namespace

MeshLibrary& MeshLibrary::instance() {
  static MeshLibrary lib;
  return lib;
}

std::size_t MeshLibrary::add(const ConvexMesh& m) {
  Store& s = store();
  std::lock_guard<std::mutex> lock(s.mutex);
  auto k = key(m);
  if (auto it = s.byKey.find(k); it != s.byKey.end()) return it->second;
  const std::size_t idx = s.meshes.size();
  if (idx >= kCapacity) throw Error("polyhedron: more than 65536 distinct meshes");
  s.meshes.push_back(m);
  s.table[idx].store(&s.meshes.back(), std::memory_order_release);
  s.count.store(idx + 1, std::memory_order_release);
  s.byKey.emplace(std::move(k), idx);
  return idx;
}

const ConvexMesh& MeshLibrary::get(std::size_t index) const {
  const ConvexMesh* m =
      index < kCapacity ? store().table[index].load(std::memory_order_acquire) : nullptr;
  if (!m) throw Error("polyhedron: shape row refers to an unknown mesh");
  return *m;
}

std::size_t MeshLibrary::size() const {
  return store().count.load(std::memory_order_acquire);
}

} // namespace vedo::poly
