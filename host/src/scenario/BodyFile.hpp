// Body lists kept outside the YAML (yaml-cpp is slow on large documents):
// one body per line, fields separated by whitespace or commas, '#' starts a
// comment. Errors name the data file's own line and column.
#pragma once

#include "vedo/Types.hpp"
#include <string>
#include <vector>

namespace vedo::host::scenario {

// Column names a body file may use.
const std::vector<std::string>& bodyFileColumns(); // id x y z vx vy vz wx wy wz radius

struct BodyRow {
  BodyId id = 0; // 0: no id column
  Vec3 x = Vec3::Zero(), v = Vec3::Zero(), w = Vec3::Zero();
  Scalar radius = 0;
  bool hasRadius = false;
  SourceLoc loc, radiusLoc;
};

// `columns` must be valid names (checked by the caller, which knows where
// they were written); `openedFrom` locates the reference for an unreadable file.
std::vector<BodyRow> readBodyFile(const std::string& path, const std::vector<std::string>& columns,
                                  const SourceLoc& openedFrom);

} // namespace vedo::host::scenario
