// The "sieve" shape: a square-mesh screen in the local x-y plane (normal
// local +z), made of wires of square section `wire` leaving square openings
// of side `opening`, framed by a wire on each border. Geometrically it is a
// set of boxes: full-length wires along x and wire segments along y between
// them (so no two boxes overlap). Fixed or prescribed (shaken).
#pragma once

#include "vedo/DiscreteObjectType.hpp"

namespace vedo::poly {

// Wire centre lines across one axis of half length h: -h + w/2, then every
// opening + wire, and a last wire flush with +h.
struct WireLines {
  Scalar h, w, pitch;
  int count;
  WireLines(Scalar half, Scalar wire, Scalar opening);
  Scalar at(int k) const { return k == count - 1 ? h - 0.5 * w : -h + 0.5 * w + k * pitch; }
  // Index range of the lines whose wire may come within m of coordinate c.
  void near(Scalar c, Scalar m, int& lo, int& hi) const;
};

class Sieve : public DiscreteObjectType {
public:
  explicit Sieve(const Params&) {}
  static ParamSpecs specs();
  enum { HalfX, HalfY, Opening, Wire, RowSize };

  std::vector<Scalar> shapeRow(const Params& p) const override;
  MassProperties massProperties(const Scalar* row) const override;
  Scalar surfaceDistance(const BodyStore& b, Index body, const Scalar* row,
                         const Vec3& p) const override;
  void bounds(const BodyStore& b, Index body, const Scalar* row, Vec3& lo, Vec3& hi) const override;
  Scalar displaySize(const Scalar* row) const override { return row[Opening]; }
  std::vector<std::string> rowNames() const override {
    return {"half_length_x", "half_length_y", "opening", "wire"};
  }
  static Vec3 halfExtents(const Scalar* row) {
    return Vec3(row[HalfX], row[HalfY], 0.5 * row[Wire]);
  }
};

} // namespace vedo::poly
