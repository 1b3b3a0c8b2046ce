#include "vedo/Bodies.hpp"

namespace vedo {

namespace {
// a = a[perm] through `scratch`, which then holds the old values (and is
// reused for the next array of its type): one array at a time, so that the
// peak memory grows by one array, not by the whole store. Each thread writes
// the range of bodies it will own in the step (the same static split).
template <class T>
void permuteArray(std::vector<T>& a, std::vector<T>& scratch, const std::vector<Index>& perm) {
  scratch.resize(perm.size());
  const std::int64_t n = std::int64_t(perm.size());
#pragma omp parallel for schedule(static) if (n > 8192)
  for (std::int64_t k = 0; k < n; ++k) scratch[std::size_t(k)] = a[perm[std::size_t(k)]];
  a.swap(scratch);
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
  if (!fExt.empty()) {
    fExt.resize(n, Vec3::Zero());
    tExt.resize(n, Vec3::Zero());
  }
}

void BodyStore::permute(const std::vector<Index>& perm) {
  // A shorter perm keeps only the bodies it lists.
  std::vector<Vec3> v3;
  std::vector<Quat> qs;
  std::vector<Scalar> sc;
  std::vector<BodyId> ids;
  std::vector<std::uint32_t> u32;
  permuteArray(x, v3, perm);
  permuteArray(v, v3, perm);
  permuteArray(w, v3, perm);
  permuteArray(f, v3, perm);
  permuteArray(t, v3, perm);
  permuteArray(inertia, v3, perm);
  permuteArray(invInertia, v3, perm);
  permuteArray(x0, v3, perm);
  if (!fExt.empty()) {
    fExt.resize(x.size(), Vec3::Zero()); // bodies added since the loads were set have none
    tExt.resize(x.size(), Vec3::Zero());
    permuteArray(fExt, v3, perm);
    permuteArray(tExt, v3, perm);
  }
  permuteArray(q, qs, perm);
  permuteArray(mass, sc, perm);
  permuteArray(invMass, sc, perm);
  permuteArray(radius, sc, perm);
  permuteArray(id, ids, perm);
  permuteArray(model, u32, perm);
  permuteArray(group, u32, perm);
  permuteArray(shape, u32, perm);
  permuteArray(motion, u32, perm);
  permuteArray(shapeRow, u32, perm);
}

void BodyStore::append(const BodyStore& o, Index k) {
  x.push_back(o.x[k]);
  v.push_back(o.v[k]);
  q.push_back(o.q[k]);
  w.push_back(o.w[k]);
  f.push_back(o.f[k]);
  t.push_back(o.t[k]);
  mass.push_back(o.mass[k]);
  invMass.push_back(o.invMass[k]);
  inertia.push_back(o.inertia[k]);
  invInertia.push_back(o.invInertia[k]);
  radius.push_back(o.radius[k]);
  id.push_back(o.id[k]);
  model.push_back(o.model[k]);
  group.push_back(o.group[k]);
  shape.push_back(o.shape[k]);
  motion.push_back(o.motion[k]);
  shapeRow.push_back(o.shapeRow[k]);
  x0.push_back(o.x0[k]);
}

Index ShapeTable::addRow(const std::vector<Scalar>& values) {
  if (stride == 0) stride = values.size();
  const Index r = Index(rows());
  data.insert(data.end(), values.begin(), values.end());
  return r;
}

} // namespace vedo
