#include "view/ResultScene.hpp"

#include "output/ResultReader.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vedo::host {

namespace {

// Frames k = 0..F-1 spread evenly over 0..T-1, the last one included.
std::vector<std::uint64_t> spread(std::size_t total, std::size_t wanted) {
  std::vector<std::uint64_t> out;
  if (total == 0) return out;
  const std::size_t n = std::max<std::size_t>(1, std::min(total, wanted));
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(n == 1
                      ? total - 1
                      : std::uint64_t(std::llround(double(k) * double(total - 1) / double(n - 1))));
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

} // namespace

ResultScene readResultScene(const std::string& path, std::size_t maxFrames, std::size_t maxFloats) {
  const ResultSource src{path, "cannot view this file", "a result file has"};
  h5::File f = openResult(src);
  if (!f.exists("meta")) bad(src, "no /meta group (not a vedo-sim result file)");
  h5::Group meta = group(src, f, "", "meta");
  if (!meta.hasAttribute("format") || stringAttr(src, meta, "/meta", "format") != "vedo-results")
    bad(src, "not a vedo-sim result file (/meta has no format 'vedo-results')");

  ResultScene s;
  s.file = path;
  h5::Group st = group(src, f, "", "static");
  const h5::Dataset radiusSet = need(src, st, "/static", "radius", Kind::Real, {}, 0);
  const hsize_t n = radiusSet.dims()[0];
  const h5::Dataset groupSet = need(src, st, "/static", "group", Kind::Unsigned32, {}, n);
  if (groupSet.dims()[0] != n)
    bad(src, "/static/group has " + std::to_string(groupSet.dims()[0]) + " rows, /static/radius " +
                 std::to_string(n));
  // Name tables are a few entries per model or group; more than a body each
  // is not a result file.
  s.groupNames = readNames(src, st, "/static", "group_names", std::max<hsize_t>(n, 1));

  h5::Group fr = group(src, f, "", "frames");
  const h5::Dataset posSet = need(src, fr, "/frames", "position", Kind::Real, {n, 3}, 0);
  const h5::Dataset velSet = need(src, fr, "/frames", "velocity", Kind::Real, {n, 3}, 0);
  h5::Group se = group(src, f, "", "series");
  const h5::Dataset timeSet = need(src, se, "/series", "time", Kind::Real, {}, 0);
  // A run still being written (or killed) may have one dataset a row ahead.
  s.fileFrames = std::size_t(std::min({posSet.dims()[0], velSet.dims()[0], timeSet.dims()[0]}));
  if (s.fileFrames == 0) bad(src, "it holds no frames yet");

  const auto radius = readRows<double>(src, radiusSet, "/static/radius", 0, n);
  const auto groups = readRows<std::uint32_t>(src, groupSet, "/static/group", 0, n);

  // Walls: their rows are drawn as triangles, not as spheres.
  std::vector<std::uint8_t> isWall(std::size_t(n), 0);
  bool walls = false;
  std::size_t wallBlocks = 0;
  h5::Dataset pointSet, blockSet;
  if (f.exists("walls")) {
    h5::Group w = group(src, f, "", "walls");
    const h5::Dataset rowSet = need(src, w, "/walls", "rows", Kind::Signed, {}, 0);
    if (rowSet.dims()[0] > n) bad(src, "/walls/rows lists more walls than there are bodies");
    for (std::int64_t r : readRows<std::int64_t>(src, rowSet, "/walls/rows", 0, rowSet.dims()[0])) {
      if (r < 0 || std::uint64_t(r) >= n)
        bad(src, "/walls/rows holds row " + std::to_string(r) + "; rows are 0.." +
                     std::to_string(n - 1));
      isWall[std::size_t(r)] = 1;
    }
    const h5::Dataset vertSet = need(src, w, "/walls", "vertices", Kind::Real, {3}, 0);
    s.wallVertices = std::size_t(vertSet.dims()[0]);
    const h5::Dataset triSet = need(src, w, "/walls", "triangles", Kind::Signed, {3}, 0);
    pointSet = need(src, w, "/walls", "points", Kind::Real, {hsize_t(s.wallVertices), 3}, 0);
    wallBlocks = std::size_t(pointSet.dims()[0]);
    blockSet = need(src, w, "/walls", "frame_points", Kind::Signed, {}, 0);
    walls = true;
    s.fileFrames = std::min<std::size_t>(s.fileFrames, std::size_t(blockSet.dims()[0]));
    if (s.fileFrames == 0) bad(src, "it holds no frames yet");
    const hsize_t tris = triSet.dims()[0];
    if (3 * tris + 3 * s.wallVertices > maxFloats / 2)
      bad(src, "its walls have " + std::to_string(tris) + " triangles and " +
                   std::to_string(s.wallVertices) + " corners; a page holds at most " +
                   std::to_string(maxFloats / 2) + " values for them");
    for (std::int64_t v : readRows<std::int64_t>(src, triSet, "/walls/triangles", 0, tris)) {
      if (v < 0 || std::uint64_t(v) >= s.wallVertices)
        bad(src, "/walls/triangles holds corner " + std::to_string(v) + "; corners are 0.." +
                     std::to_string(s.wallVertices) + " (exclusive)");
      s.triangles.push_back(std::uint32_t(v));
    }
  }

  std::vector<std::size_t> drawn;
  for (std::size_t k = 0; k < std::size_t(n); ++k)
    if (!isWall[k] && std::isfinite(radius[k]) && radius[k] > 0) drawn.push_back(k);
  s.bodies = drawn.size();
  for (std::size_t k : drawn) {
    s.radius.push_back(float(radius[k]));
    if (groups[k] >= s.groupNames.size())
      bad(src, "/static/group holds group " + std::to_string(groups[k]) +
                   "; /static/group_names has " + std::to_string(s.groupNames.size()));
    s.group.push_back(float(groups[k]));
  }

  // Four floats per body and frame (position, speed), plus the walls.
  const std::size_t perFrame = 4 * std::max<std::size_t>(s.bodies, 1);
  if (perFrame > maxFloats / 2)
    bad(src, "it has " + std::to_string(s.bodies) + " bodies; a page holds at most " +
                 std::to_string(maxFloats / 8) + " (use ParaView for larger runs)");
  const std::size_t fit = std::max<std::size_t>(1, (maxFloats / 2) / perFrame);
  s.frames = spread(s.fileFrames, std::min(maxFrames, fit));
  // Only the frames shown are read: an extent in the file bounds nothing.
  std::vector<double> times;
  for (std::uint64_t t : s.frames)
    times.push_back(readRows<double>(src, timeSet, "/series/time", t, 1)[0]);

  // The centre and size from the last frame's bodies and walls.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  auto grow = [&](const Vec3& p, double r) {
    if (!p.allFinite()) return;
    lo = lo.cwiseMin(p - Vec3::Constant(r));
    hi = hi.cwiseMax(p + Vec3::Constant(r));
  };
  std::vector<std::vector<double>> pos, vel;
  for (std::uint64_t t : s.frames) {
    pos.push_back(readRows<double>(src, posSet, "/frames/position", t, 1));
    vel.push_back(readRows<double>(src, velSet, "/frames/velocity", t, 1));
  }
  for (std::size_t j = 0; j < drawn.size(); ++j) {
    const std::size_t k = drawn[j];
    grow(Vec3(pos.back()[3 * k], pos.back()[3 * k + 1], pos.back()[3 * k + 2]), radius[k]);
  }
  std::vector<double> blockPoints;
  std::vector<std::int64_t> blocksUsed;
  if (walls) {
    for (std::uint64_t t : s.frames) {
      const std::int64_t b = readRows<std::int64_t>(src, blockSet, "/walls/frame_points", t, 1)[0];
      if (b < 0 || std::uint64_t(b) >= wallBlocks)
        bad(src, "/walls/frame_points holds block " + std::to_string(b) + "; /walls/points has " +
                     std::to_string(wallBlocks));
      blocksUsed.push_back(b);
    }
    std::vector<std::int64_t> distinct = blocksUsed;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    if (distinct.size() * 3 * s.wallVertices > maxFloats / 2)
      bad(src, "its walls move at " + std::to_string(distinct.size()) +
                   " of the frames shown; give fewer frames (--frames)");
    for (std::int64_t b : distinct) {
      const auto p = readRows<double>(src, pointSet, "/walls/points", hsize_t(b), 1);
      for (std::size_t v = 0; v < s.wallVertices; ++v)
        grow(Vec3(p[3 * v], p[3 * v + 1], p[3 * v + 2]), 0);
      blockPoints.insert(blockPoints.end(), p.begin(), p.end());
    }
    for (std::int64_t b : blocksUsed)
      s.wallBlock.push_back(
          std::uint32_t(std::lower_bound(distinct.begin(), distinct.end(), b) - distinct.begin()));
  }
  if (!(lo.array() <= hi.array()).all()) {
    lo = Vec3::Constant(-0.5);
    hi = Vec3::Constant(0.5);
  }
  s.centre = 0.5 * (lo + hi);
  s.extent = std::max((hi - lo).maxCoeff(), 1e-300);

  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    s.time.push_back(times[i]);
    for (std::size_t k : drawn) {
      const Vec3 p(pos[i][3 * k], pos[i][3 * k + 1], pos[i][3 * k + 2]);
      const Vec3 v(vel[i][3 * k], vel[i][3 * k + 1], vel[i][3 * k + 2]);
      const bool in = p.allFinite();
      for (int d = 0; d < 3; ++d) s.position.push_back(in ? float(p[d] - s.centre[d]) : nan);
      s.speed.push_back(in && v.allFinite() ? float(v.norm()) : 0.0f);
    }
  }
  for (std::size_t k = 0; k < blockPoints.size(); ++k)
    s.wallPoints.push_back(float(blockPoints[k] - s.centre[k % 3]));
  return s;
}

} // namespace vedo::host
