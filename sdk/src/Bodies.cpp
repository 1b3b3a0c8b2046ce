#include "vedo/Bodies.hpp"

namespace vedo {

namespace {
template <class T> void applyPerm(std::vector<T>& a, const std::vector<Index>& perm) {
  std::vector<T> out(perm.size()); // shorter than a: keeps only the listed ones
  const std::int64_t n = std::int64_t(perm.size());
#pragma omp parallel for schedule(static) if (n > 8192)
  for (std::int64_t k = 0; k < n; ++k) out[std::size_t(k)] = a[perm[std::size_t(k)]];
  a.swap(out);
}
} // namespace

void BodyStore::resize(std::size_t n) {
  x.resize(n, Vec3::Zero());
  v.resize(n, Vec3::Zero());
  q.resize(n, Quat::Identity());
  w.resize(n, Vec3::Zero());
  f.resize(n, Vec3::Zero());
  t.resize(n, Vec3::Zero());
  mass.resize(n, 0);
  invMass.resize(n, 0);
  inertia.resize(n, Vec3::Zero());
  invInertia.resize(n, Vec3::Zero());
  radius.resize(n, 0);
  id.resize(n, 0);
  model.resize(n, 0);
  group.resize(n, 0);
  shape.resize(n, 0);
  motion.resize(n, 0);
  shapeRow.resize(n, 0);
  x0.resize(n, Vec3::Zero());
}

void BodyStore::permute(const std::vector<Index>& perm) {
  applyPerm(x, perm);
  applyPerm(v, perm);
  applyPerm(q, perm);
  applyPerm(w, perm);
  applyPerm(f, perm);
  applyPerm(t, perm);
  applyPerm(mass, perm);
  applyPerm(invMass, perm);
  applyPerm(inertia, perm);
  applyPerm(invInertia, perm);
  applyPerm(radius, perm);
  applyPerm(id, perm);
  applyPerm(model, perm);
  applyPerm(group, perm);
  applyPerm(shape, perm);
  applyPerm(motion, perm);
  applyPerm(shapeRow, perm);
  applyPerm(x0, perm);
}

Index ShapeTable::addRow(const std::vector<Scalar>& values) {
  if (stride == 0) stride = values.size();
  const Index r = Index(rows());
  data.insert(data.end(), values.begin(), values.end());
  return r;
}

} // namespace vedo
