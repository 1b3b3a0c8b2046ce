// The body-file reader on arbitrary bytes: the first byte picks the columns
// (x y z always, then id, velocities, spins, radius by its bits), the rest is
// the file. Every input reads or fails with an InputError at a line.
#include "FuzzSupport.hpp"
#include "scenario/BodyFile.hpp"
#include "vedo/Error.hpp"

#include <cstddef>
#include <cstdint>
#include <fstream>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = vedo::fuzz::scratchDir() + "/bodies.txt";
  std::vector<std::string> columns;
  const unsigned pick = data[0];
  if (pick & 1) columns.push_back("id");
  columns.insert(columns.end(), {"x", "y", "z"});
  if (pick & 2) columns.insert(columns.end(), {"vx", "vy", "vz"});
  if (pick & 4) columns.insert(columns.end(), {"wx", "wy", "wz"});
  if (pick & 8) columns.push_back("radius");
  if (pick & 16) std::swap(columns.front(), columns.back());
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  try {
    const auto rows = vedo::host::scenario::readBodyFile(
        path, columns, vedo::SourceLoc{"fuzz.yaml", 1, 1}, (pick & 32) ? 3 : 100000);
    for (const auto& r : rows)
      if (!r.x.allFinite() || !r.v.allFinite() || !r.w.allFinite()) __builtin_trap();
  } catch (const vedo::InputError&) {
  }
  return 0;
}
