// Basic numeric types shared by the kernel and every plugin. They are part of
// the plugin ABI: the build fingerprint (Plugin.hpp) records the scalar type
// and the Eigen alignment so that mismatched builds are refused at load time.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>

namespace vedo {

using Scalar = double;
using Vec3 = Eigen::Matrix<Scalar, 3, 1>;
using Mat3 = Eigen::Matrix<Scalar, 3, 3>;
using Quat = Eigen::Quaternion<Scalar>;
using Index = std::uint32_t;  // position of a body in the contiguous arrays
using BodyId = std::uint64_t; // stable user-visible id, survives re-sorting

constexpr Index kNoIndex = ~Index(0);

// Where something came from in a scenario file, for error messages.
struct SourceLoc {
  std::string file;
  int line = 0;   // 1-based, 0 = unknown
  int column = 0; // 1-based
  std::string str() const {
    if (line <= 0) return file.empty() ? std::string("<input>") : file;
    return file + ":" + std::to_string(line) + ":" + std::to_string(column);
  }
};

} // namespace vedo
