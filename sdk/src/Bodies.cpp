#include "vedo/Bodies.hpp"

#include <omp.h>

namespace vedo {

namespace {
// out[k] = a[perm[k]] for the k of this thread's static share (or all of them
// outside a parallel region).
template <class T>
void gather(const std::vector<T>& a, std::vector<T>& out, const Index* perm, std::int64_t lo,
            std::int64_t hi) {
  for (std::int64_t k = lo; k < hi; ++k) out[std::size_t(k)] = a[perm[k]];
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
  // A shorter perm keeps only the bodies it lists.
  const std::size_t m = perm.size();
  // Sized without filling (Eigen's fixed-size types are left uninitialised):
  // every element is written below.
  BodyStore out;
  out.x = std::vector<Vec3>(m);
  out.v = std::vector<Vec3>(m);
  out.q = std::vector<Quat>(m);
  out.w = std::vector<Vec3>(m);
  out.f = std::vector<Vec3>(m);
  out.t = std::vector<Vec3>(m);
  out.mass = std::vector<Scalar>(m);
  out.invMass = std::vector<Scalar>(m);
  out.inertia = std::vector<Vec3>(m);
  out.invInertia = std::vector<Vec3>(m);
  out.radius = std::vector<Scalar>(m);
  out.id = std::vector<BodyId>(m);
  out.model = std::vector<std::uint32_t>(m);
  out.group = std::vector<std::uint32_t>(m);
  out.shape = std::vector<std::uint32_t>(m);
  out.motion = std::vector<std::uint32_t>(m);
  out.shapeRow = std::vector<Index>(m);
  out.x0 = std::vector<Vec3>(m);
  const std::int64_t n = std::int64_t(m);
  // One parallel pass over all the arrays; each thread writes the range of
  // bodies it will own in the step (same static split), so their cache
  // lines start out on its core.
#pragma omp parallel if (n > 8192)
  {
    const std::int64_t nt = omp_get_num_threads(), tid = omp_get_thread_num();
    const std::int64_t lo = n * tid / nt, hi = n * (tid + 1) / nt;
    const Index* p = perm.data();
    gather(x, out.x, p, lo, hi);
    gather(v, out.v, p, lo, hi);
    gather(q, out.q, p, lo, hi);
    gather(w, out.w, p, lo, hi);
    gather(f, out.f, p, lo, hi);
    gather(t, out.t, p, lo, hi);
    gather(mass, out.mass, p, lo, hi);
    gather(invMass, out.invMass, p, lo, hi);
    gather(inertia, out.inertia, p, lo, hi);
    gather(invInertia, out.invInertia, p, lo, hi);
    gather(radius, out.radius, p, lo, hi);
    gather(id, out.id, p, lo, hi);
    gather(model, out.model, p, lo, hi);
    gather(group, out.group, p, lo, hi);
    gather(shape, out.shape, p, lo, hi);
    gather(motion, out.motion, p, lo, hi);
    gather(shapeRow, out.shapeRow, p, lo, hi);
    gather(x0, out.x0, p, lo, hi);
  }
  *this = std::move(out);
}

Index ShapeTable::addRow(const std::vector<Scalar>& values) {
  if (stride == 0) stride = values.size();
  const Index r = Index(rows());
  data.insert(data.end(), values.begin(), values.end());
  return r;
}

} // namespace vedo
