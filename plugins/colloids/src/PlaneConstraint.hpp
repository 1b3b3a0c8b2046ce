// Confinement of translation to a coordinate plane (the paper's case is 2D):
// the out-of-plane component of every velocity, force and random kick is
// removed, and rotation is kept about the plane's normal only, which is the
// only rotation that keeps a sphere's motion in the plane meaningful.
#pragma once

#include "Normals.hpp"
#include "vedo/Error.hpp"
#include "vedo/Types.hpp"
#include <string>

namespace vedo::colloids {

class PlaneConstraint {
public:
  explicit PlaneConstraint(const std::string& plane) {
    if (plane == "none")
      normal_ = -1;
    else if (plane == "yz")
      normal_ = 0;
    else if (plane == "xz")
      normal_ = 1;
    else if (plane == "xy")
      normal_ = 2;
    else
      throw Error("plane must be none, xy, xz or yz, not '" + plane + "'");
  }
  bool active() const { return normal_ >= 0; }
  // Translation: drop the normal component.
  Vec3 inPlane(Vec3 v) const {
    if (normal_ >= 0) v[normal_] = 0;
    return v;
  }
  // Rotation: keep only the component along the normal.
  Vec3 aboutNormal(const Vec3& w) const {
    if (normal_ < 0) return w;
    Vec3 out = Vec3::Zero();
    out[normal_] = w[normal_];
    return out;
  }

  // Unit normal deviates for one body's step: zt for translation, zr for
  // rotation. Confined, only the three that survive the projections are
  // drawn (two in-plane, one about the normal), half the work of six.
  void thermal(std::uint64_t& state, Vec3& zt, Vec3& zr) const {
    double z[6];
    if (normal_ < 0) {
      normals(state, z, 6);
      zt = Vec3(z[0], z[1], z[2]);
      zr = Vec3(z[3], z[4], z[5]);
      return;
    }
    normals(state, z, 3);
    zt.setZero();
    zr.setZero();
    zt[(normal_ + 1) % 3] = z[0];
    zt[(normal_ + 2) % 3] = z[1];
    zr[normal_] = z[2];
  }

private:
  int normal_ = -1;
};

} // namespace vedo::colloids
