#include "run/WallGaps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace vedo::host {

namespace {

int column(const std::vector<std::string>& names, const char* n) {
  const auto it = std::find(names.begin(), names.end(), n);
  return it == names.end() ? -1 : int(it - names.begin());
}

} // namespace

std::vector<WallGap> wallGaps(const Simulation& s, Scalar smallest) {
  const BodyStore& b = s.bodies;
  if (!(smallest > 0)) {
    smallest = std::numeric_limits<Scalar>::infinity();
    for (const BodyStore* store : {&b, &s.pendingBodies}) // bodies to be inserted count too
      for (std::size_t k = 0; k < store->size(); ++k)
        if (store->invMass[k] > 0) smallest = std::min(smallest, 2 * store->radius[k]);
  }
  std::vector<WallGap> out;
  if (!std::isfinite(smallest)) return out; // nothing that could leak
  std::vector<Index> walls;
  for (std::size_t k = 0; k < b.size(); ++k)
    if (b.invMass[k] == 0) walls.push_back(Index(k));
  const auto distance = [&](Index self, const Vec3& p, Index& nearest) {
    Scalar d = std::numeric_limits<Scalar>::infinity();
    for (Index w : walls) {
      if (w == self) continue;
      const ShapeKind& sk = s.shapes[b.shape[w]];
      const Scalar dw = sk.type->surfaceDistance(b, w, sk.table.row(b.shapeRow[w]), p);
      if (dw < d) {
        d = dw;
        nearest = w;
      }
    }
    return d;
  };
  for (Index w : walls) {
    const ShapeKind& sk = s.shapes[b.shape[w]];
    const std::vector<std::string> names = sk.type->rowNames();
    const int cx = column(names, "half_length_x"), cy = column(names, "half_length_y");
    if (cx < 0 || cy < 0) continue;
    const Scalar* row = sk.table.row(b.shapeRow[w]);
    const Scalar h[2] = {row[cx], row[cy]};
    const Mat3 R = b.q[w].toRotationMatrix();
    for (int axis = 0; axis < 2; ++axis)
      for (int sign = -1; sign <= 1; sign += 2) {
        const Vec3 u = Scalar(sign) * R.col(axis); // outwards, in the plate's plane
        const Vec3 along = R.col(1 - axis);        // the edge's direction
        const Scalar reach = 2 * h[axis];          // the plate's own size across the edge
        const Vec3 mid = b.x[w] + h[axis] * u;
        WallGap worst;
        int sealed = 0; // points of the edge within `smallest` of another wall
        constexpr int kPoints = 17;
        for (int k = 0; k < kPoints; ++k) {
          const Vec3 p = mid + (-1 + 2.0 * k / (kPoints - 1)) * h[1 - axis] * along;
          Index other = kNoIndex;
          const Scalar d0 = distance(w, p, other);
          if (!(d0 > smallest)) {
            ++sealed;
            continue;
          }
          if (!std::isfinite(d0)) continue;
          // Sphere tracing: each distance is a lower bound, so no wall is skipped.
          Scalar t = 0;
          bool hit = false;
          for (int it = 0; it < 200 && t <= reach; ++it) {
            const Scalar d = distance(w, p + t * u, other);
            if (d < 1e-3 * smallest) {
              hit = true;
              break;
            }
            t += d;
          }
          if (hit && t <= reach && d0 > worst.gap) {
            worst.plate = b.id[w];
            worst.other = b.id[other];
            worst.edgePoint = p;
            worst.gap = d0;
            worst.smallest = smallest;
          }
        }
        // An edge that rests on another wall along a quarter of it or more
        // closes on that wall; the rest of it overhangs the container (two
        // walls crossing seal only the points next to the crossing).
        if (worst.plate && 4 * sealed < kPoints) out.push_back(worst);
      }
  }
  return out;
}

std::vector<std::string> describeWallGaps(const std::vector<WallGap>& gaps, const Simulation& s,
                                          const std::vector<DOStatus>& bodies) {
  std::unordered_map<BodyId, const DOStatus*> byId;
  for (const DOStatus& d : bodies) byId[d.id] = &d;
  const auto where = [&](BodyId id) {
    const auto it = byId.find(id);
    return it == byId.end() ? std::string("body id ") + std::to_string(id) : it->second->loc.str();
  };
  const auto model = [&](BodyId id) {
    const Index k = s.indexOf(id);
    return k == kNoIndex ? std::string("?") : s.modelNames[s.bodies.model[k]];
  };
  std::vector<std::string> out;
  for (const WallGap& g : gaps) {
    std::ostringstream m;
    m << where(g.plate) << ": the wall (model '" << model(g.plate) << "') stops " << g.gap
      << " m short of the wall at " << where(g.other) << " (model '" << model(g.other)
      << "') near [" << g.edgePoint.x() << ", " << g.edgePoint.y() << ", " << g.edgePoint.z()
      << "]; particles of diameter " << g.smallest
      << " m can pass (check its half lengths, 'axis' and 'x_axis')";
    out.push_back(m.str());
  }
  return out;
}

} // namespace vedo::host
