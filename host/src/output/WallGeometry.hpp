// The walls of a run in the result file, so that ParaView shows the
// container: every body that is fixed or prescribed (no inverse mass) and
// whose shape draws its surface (DiscreteObjectType::surfaceTriangles) gets
// its triangles stored once, in its own frame, and the world positions of
// their corners per frame - written again only when a wall has moved, so a
// fixed container of a million triangles costs one copy. Layout:
//
//   /walls    body_ids [W] u64, rows [W] i64 (rows of /frames/*),
//             first_vertex [W + 1] i64, first_triangle [W + 1] i64;
//             vertices [V, 3] f64 (each wall in its own frame),
//             triangles [F, 3] i64 (into the vertices), triangle_body [F] u64;
//             points [P, V, 3] f64 (world frame), frame_points [T] i64:
//             frame t's corners are points[frame_points[t]]
//
// and in the XDMF sidecar a second temporal collection, "walls", of
// triangle grids beside the bodies' points.
#pragma once

#include "output/H5File.hpp"
#include "output/Xdmf.hpp"
#include "vedo/Types.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace vedo {
class Simulation;
}

namespace vedo::host {

class WallGeometry {
public:
  WallGeometry() = default;
  // Writes the static part of /walls; nothing when the run has no walls.
  // `ids` are the bodies' ids in row order.
  void create(h5::File& file, const Simulation& sim, const std::vector<BodyId>& ids);
  bool empty() const { return walls_.empty(); }
  void write(const Simulation& sim, std::uint64_t frame);
  void rollback(std::uint64_t frames);
  void release();
  std::uint64_t triangles() const { return triangleBody_.size(); }
  // The "walls" collection for the sidecar (empty text when there are none).
  std::string xdmf(const std::string& h5Name, const std::vector<XdmfFrame>& frames) const;

private:
  struct Wall {
    BodyId id;
    std::size_t firstVertex, vertices;
  };
  std::vector<Wall> walls_;
  std::vector<Vec3> local_; // every wall's vertices in its own frame
  std::vector<BodyId> triangleBody_;
  std::vector<Vec3> lastX_;
  std::vector<Quat> lastQ_;
  h5::Dataset points_, framePoints_;
  std::vector<std::int64_t> pointsOfFrame_;
  std::int64_t pointFrames_ = 0;
  std::vector<double> buf_;
};

} // namespace vedo::host
