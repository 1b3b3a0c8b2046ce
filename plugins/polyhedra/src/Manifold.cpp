#include "Manifold.hpp"

#include <algorithm>

namespace vedo::poly {

void Manifold::reduce() {
  if (count <= kMax) return;
  int keep[kMax];
  int a = 0;
  for (int k = 1; k < count; ++k)
    if (depth[k] > depth[a]) a = k;
  int b = a == 0 ? 1 : 0;
  for (int k = 0; k < count; ++k)
    if ((point[k] - point[a]).squaredNorm() > (point[b] - point[a]).squaredNorm()) b = k;
  const Vec3 ab = point[b] - point[a];
  int c = -1, d = -1;
  Scalar cMax = 0, dMin = 0;
  for (int k = 0; k < count; ++k) {
    const Scalar s = ab.cross(point[k] - point[a]).dot(normal);
    if (s > cMax) cMax = s, c = k;
    if (s < dMin) dMin = s, d = k;
  }
  int n = 0;
  keep[n++] = a;
  keep[n++] = b;
  if (c >= 0) keep[n++] = c;
  if (d >= 0) keep[n++] = d;
  std::sort(keep, keep + n);
  Vec3 p[kMax];
  Scalar dd[kMax];
  for (int k = 0; k < n; ++k) p[k] = point[keep[k]], dd[k] = depth[keep[k]];
  for (int k = 0; k < n; ++k) point[k] = p[k], depth[k] = dd[k];
  count = n;
}

} // namespace vedo::poly
