#include "output/WallGeometry.hpp"
#include "output/Xdmf.hpp"

#include "vedo/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vedo::host {

namespace {

// Where unbounded walls (planes) are drawn: about the box of the bounded
// bodies (lo > hi when there are none).
void boundedBox(const Simulation& sim, Vec3& lo, Vec3& hi) {
  const BodyStore& b = sim.bodies;
  lo = Vec3::Constant(INFINITY);
  hi = -lo;
  for (Index k = 0; k < b.size(); ++k) {
    if (b.shape[k] >= sim.shapes.size() || !sim.shapes[b.shape[k]].type) continue;
    const ShapeKind& kind = sim.shapes[b.shape[k]];
    Vec3 l, h;
    kind.type->bounds(b, k, kind.table.stride ? kind.table.row(b.shapeRow[k]) : nullptr, l, h);
    if (!l.allFinite() || !h.allFinite()) continue;
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(h);
  }
}

DrawingRegion regionOf(const BodyStore& b, Index body, const Vec3& lo, const Vec3& hi) {
  DrawingRegion r;
  if (!lo.allFinite()) return r; // nothing bounded: 1 m about the wall
  r.centre = b.q[body].conjugate() * (0.5 * (lo + hi) - b.x[body]);
  r.halfSize = std::max(0.5 * (hi - lo).norm(), Scalar(1e-3));
  return r;
}

} // namespace

void WallGeometry::create(h5::File& file, const Simulation& sim, const std::vector<BodyId>& ids) {
  const BodyStore& b = sim.bodies;
  std::vector<std::int64_t> rows, firstVertex{0}, firstTriangle{0}, triangles;
  std::vector<BodyId> bodyIds;
  // Only runs with walls need the box (a pass over every body).
  Vec3 lo, hi;
  bool boxed = false;
  for (std::size_t r = 0; r < ids.size(); ++r) {
    const Index k = sim.indexOf(ids[r]);
    if (k == kNoIndex || b.invMass[k] != 0) continue;
    // Bodies of no known shape (bare test set-ups) have nothing to draw.
    if (b.shape[k] >= sim.shapes.size() || !sim.shapes[b.shape[k]].type) continue;
    const ShapeKind& kind = sim.shapes[b.shape[k]];
    const Scalar* row = kind.table.stride ? kind.table.row(b.shapeRow[k]) : nullptr;
    if (!boxed) boundedBox(sim, lo, hi), boxed = true;
    const SurfaceTriangles s = kind.type->surfaceTriangles(row, regionOf(b, k, lo, hi));
    if (s.triangles.empty()) continue;
    const std::size_t base = local_.size();
    walls_.push_back({ids[r], base, s.vertices.size()});
    local_.insert(local_.end(), s.vertices.begin(), s.vertices.end());
    for (const auto& t : s.triangles) {
      for (Index c : t) triangles.push_back(std::int64_t(base + c));
      triangleBody_.push_back(ids[r]);
    }
    rows.push_back(std::int64_t(r));
    bodyIds.push_back(ids[r]);
    firstVertex.push_back(std::int64_t(local_.size()));
    firstTriangle.push_back(std::int64_t(triangleBody_.size()));
  }
  if (walls_.empty()) return;
  h5::Group g = file.createGroup("walls");
  g.setAttribute("description",
                 "fixed and prescribed bodies drawn as triangles: vertices in each body's frame, "
                 "points per frame in the world frame (frame t: points[frame_points[t]])");
  g.writeDataset("body_ids", bodyIds);
  g.writeDataset("rows", rows);
  g.writeDataset("first_vertex", firstVertex);
  g.writeDataset("first_triangle", firstTriangle);
  std::vector<double> v;
  for (const Vec3& x : local_) v.insert(v.end(), {x.x(), x.y(), x.z()});
  g.writeDataset("vertices", v, {hsize_t(local_.size()), 3}).setAttribute("unit", "m");
  g.writeDataset("triangles", triangles, {hsize_t(triangleBody_.size()), 3});
  g.writeDataset("triangle_body", triangleBody_);
  const hsize_t rowsPerChunk = std::max<hsize_t>(1, std::min<hsize_t>(local_.size(), 16384));
  points_ = g.createExtendible<double>("points", {hsize_t(local_.size()), 3}, {1, rowsPerChunk, 3});
  points_.setAttribute("unit", "m");
  framePoints_ = g.createExtendible<std::int64_t>("frame_points", {}, {1024});
}

void WallGeometry::write(const Simulation& sim, std::uint64_t frame) {
  if (walls_.empty()) return;
  const BodyStore& b = sim.bodies;
  bool moved = pointFrames_ == 0;
  lastX_.resize(walls_.size());
  lastQ_.resize(walls_.size());
  std::vector<Index> at(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    at[w] = sim.indexOf(walls_[w].id);
    if (at[w] == kNoIndex) continue; // removed: its last drawing stays
    moved = moved || b.x[at[w]] != lastX_[w] || !(b.q[at[w]].coeffs() == lastQ_[w].coeffs());
  }
  if (moved) {
    buf_.resize(3 * local_.size());
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const Index k = at[w];
      const Mat3 rot =
          k == kNoIndex ? Mat3(lastQ_[w].toRotationMatrix()) : Mat3(b.q[k].toRotationMatrix());
      const Vec3 x = k == kNoIndex ? lastX_[w] : b.x[k];
      for (std::size_t v = 0; v < walls_[w].vertices; ++v) {
        const std::size_t i = walls_[w].firstVertex + v;
        const Vec3 p = x + rot * local_[i];
        buf_[3 * i] = p.x();
        buf_[3 * i + 1] = p.y();
        buf_[3 * i + 2] = p.z();
      }
      if (k != kNoIndex) {
        lastX_[w] = b.x[k];
        lastQ_[w] = b.q[k];
      }
    }
    points_.resize(hsize_t(pointFrames_ + 1));
    points_.writeRows(hsize_t(pointFrames_), 1, buf_.data());
    ++pointFrames_;
  }
  const std::int64_t p = pointFrames_ - 1;
  framePoints_.resize(frame + 1);
  framePoints_.writeRows(frame, 1, &p);
  pointsOfFrame_.resize(frame);
  pointsOfFrame_.push_back(p);
}

void WallGeometry::rollback(std::uint64_t frames) {
  if (walls_.empty()) return;
  pointsOfFrame_.resize(std::min<std::size_t>(pointsOfFrame_.size(), frames));
  pointFrames_ = pointsOfFrame_.empty() ? 0 : pointsOfFrame_.back() + 1;
  points_.resize(hsize_t(pointFrames_));
  framePoints_.resize(frames);
  // The next write compares against the last frame kept: force a copy.
  if (pointFrames_ == 0)
    lastX_.clear();
  else
    for (Vec3& x : lastX_) x = Vec3::Constant(NAN);
}

void WallGeometry::release() {
  points_ = {};
  framePoints_ = {};
}

std::string WallGeometry::xdmf(const std::string& h5Name,
                               const std::vector<XdmfFrame>& frames) const {
  if (walls_.empty() || frames.empty()) return {};
  const std::string h5 = xmlEscape(h5Name);
  const std::string f = std::to_string(triangleBody_.size()), v = std::to_string(local_.size()),
                    p = std::to_string(pointFrames_);
  std::string out;
  out += "  <Grid Name=\"walls\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t t = 0; t < frames.size() && t < pointsOfFrame_.size(); ++t) {
    out += "  <Grid Name=\"walls_" + std::to_string(frames[t].step) + "\" GridType=\"Uniform\">\n";
    out += "   <Time Value=\"" + xmlNumber(frames[t].time) + "\"/>\n";
    out += "   <Topology TopologyType=\"Triangle\" NumberOfElements=\"" + f + "\">\n";
    out += "    <DataItem Dimensions=\"" + f +
           " 3\" NumberType=\"Int\" Precision=\"8\" "
           "Format=\"HDF\">" +
           h5 + ":/walls/triangles</DataItem>\n";
    out += "   </Topology>\n";
    out += "   <Geometry GeometryType=\"XYZ\">\n";
    out += "    <DataItem ItemType=\"HyperSlab\" Dimensions=\"" + v + " 3\" Type=\"HyperSlab\">\n";
    out += "     <DataItem Dimensions=\"3 3\" Format=\"XML\">" + std::to_string(pointsOfFrame_[t]) +
           " 0 0 1 1 1 1 " + v + " 3</DataItem>\n";
    out += "     <DataItem Dimensions=\"" + p + " " + v +
           " 3\" NumberType=\"Float\" "
           "Precision=\"8\" Format=\"HDF\">" +
           h5 + ":/walls/points</DataItem>\n";
    out += "    </DataItem>\n";
    out += "   </Geometry>\n";
    out += "   <Attribute Name=\"wall_id\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    out += "    <DataItem Dimensions=\"" + f +
           "\" NumberType=\"Int\" Precision=\"8\" "
           "Format=\"HDF\">" +
           h5 + ":/walls/triangle_body</DataItem>\n";
    out += "   </Attribute>\n";
    out += "  </Grid>\n";
  }
  out += "  </Grid>\n";
  return out;
}

} // namespace vedo::host
