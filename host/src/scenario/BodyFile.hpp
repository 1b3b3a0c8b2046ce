// Body lists kept outside the YAML (yaml-cpp is slow on large documents):
// one body per line, fields separated by whitespace or commas, '#' starts a
// comment. Errors name the data file's own line and column.
#pragma once

#include "vedo/Types.hpp"
#include <cstdint>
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

// Longest line a body file may have (a line of 11 columns of 24 characters
// is under 300): anything longer is not a body list.
constexpr std::size_t kMaxBodyLine = 4096;

// `columns` must be valid names (checked by the caller, which knows where
// they were written); `openedFrom` locates the reference for an unreadable
// file. The file must be a regular file of lines up to kMaxBodyLine
// characters listing at most `maxRows` bodies (system.max_bodies).
std::vector<BodyRow> readBodyFile(const std::string& path, const std::vector<std::string>& columns,
                                  const SourceLoc& openedFrom, std::uint64_t maxRows);

} // namespace vedo::host::scenario
