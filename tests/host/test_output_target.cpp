// The rename that puts a result in place never replaces a file that is there
// (unless asked), and the writer refuses to write over an existing result.
#include "output/OutputTarget.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace fs = std::filesystem;
using vedo::host::renameInto;

namespace {
std::string read(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
} // namespace

TEST_CASE("renameInto does not replace an existing file unless asked", "[output]") {
  const fs::path dir = fs::temp_directory_path() / ("vedo-rename-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "new") << "new";
  std::ofstream(dir / "old") << "old";
  CHECK_THROWS_WITH(renameInto((dir / "new").string(), (dir / "old").string(), false),
                    Catch::Contains("exists"));
  CHECK(read(dir / "old") == "old");
  CHECK(fs::exists(dir / "new"));
  renameInto((dir / "new").string(), (dir / "fresh").string(), false);
  CHECK(read(dir / "fresh") == "new");
  CHECK(!fs::exists(dir / "new"));
  renameInto((dir / "fresh").string(), (dir / "old").string(), true);
  CHECK(read(dir / "old") == "new");
  fs::create_directories(dir / "sub");
  std::ofstream(dir / "x") << "x";
  CHECK_THROWS(renameInto((dir / "x").string(), (dir / "sub").string(), true));
  fs::remove_all(dir);
}
