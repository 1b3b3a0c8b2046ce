#include "scenario/BodyFile.hpp"

#include "scenario/NumberText.hpp"
#include "vedo/Error.hpp"
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>

namespace vedo::host::scenario {

const std::vector<std::string>& bodyFileColumns() {
  static const std::vector<std::string> names{"id", "x",  "y",  "z",  "vx",    "vy",
                                              "vz", "wx", "wy", "wz", "radius"};
  return names;
}

namespace {
struct Token {
  std::string text;
  int column; // 1-based
};

std::vector<Token> split(const std::string& line) {
  std::vector<Token> out;
  std::size_t i = 0;
  const auto isSep = [](char ch) { return ch == ' ' || ch == '\t' || ch == ',' || ch == '\r'; };
  while (i < line.size()) {
    while (i < line.size() && isSep(line[i])) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && !isSep(line[i]) && line[i] != '#') ++i;
    out.push_back(Token{line.substr(start, i - start), int(start) + 1});
  }
  return out;
}

std::string spaced(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
  return s;
}

void store(BodyRow& row, const std::string& column, double v) {
  static const std::string xyz = "xyz";
  if (column == "radius") {
    row.radius = v;
    row.hasRadius = true;
  } else if (column.size() == 1) {
    row.x[long(xyz.find(column[0]))] = v;
  } else if (column[0] == 'v') {
    row.v[long(xyz.find(column[1]))] = v;
  } else {
    row.w[long(xyz.find(column[1]))] = v;
  }
}
} // namespace

std::vector<BodyRow> readBodyFile(const std::string& path, const std::vector<std::string>& columns,
                                  const SourceLoc& openedFrom, std::uint64_t maxRows) {
  // A device or a pipe (/dev/zero) never ends: only regular files are read.
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw InputError(openedFrom, "body file '" + path + "' is not a regular file");
  std::ifstream in(path);
  if (!in) throw InputError(openedFrom, "cannot open body file '" + path + "'");
  std::vector<BodyRow> rows;
  std::string line;
  std::vector<char> buf(kMaxBodyLine + 2);
  int lineNo = 0;
  while (true) {
    in.getline(buf.data(), std::streamsize(buf.size()));
    const std::streamsize got = in.gcount();
    if (in.fail() && !in.eof() && got == std::streamsize(buf.size()) - 1)
      throw InputError(SourceLoc{path, lineNo + 1, 1},
                       "line longer than " + std::to_string(kMaxBodyLine) +
                           " characters; a body file holds one body per line");
    if (got == 0 && (in.eof() || in.fail())) break;
    line.assign(buf.data());
    in.clear(in.rdstate() & ~std::ios::failbit);
    if (lineNo == std::numeric_limits<int>::max())
      throw InputError(SourceLoc{path, lineNo, 1}, "more than 2^31 - 1 lines in a body file");
    ++lineNo;
    const std::vector<Token> tokens = split(line);
    if (tokens.empty()) continue;
    const SourceLoc at{path, lineNo, tokens[0].column};
    if (tokens.size() != columns.size())
      throw InputError(at, "expected " + std::to_string(columns.size()) + " values (" +
                               spaced(columns) + "), got " + std::to_string(tokens.size()));
    BodyRow row;
    row.loc = at;
    for (std::size_t k = 0; k < columns.size(); ++k) {
      const Token& t = tokens[k];
      const SourceLoc tokenAt{path, lineNo, t.column};
      if (columns[k] == "id") {
        const auto id = parseUnsigned(t.text);
        if (!id || *id == 0)
          throw InputError(tokenAt, "column 'id': expected an integer >= 1, got '" + t.text + "'");
        row.id = *id;
        continue;
      }
      const auto v = parseReal(t.text);
      if (!v)
        throw InputError(tokenAt, "column '" + columns[k] + "': expected a number, got '" + t.text +
                                      "'" + (lineNo == 1 ? " (start a header line with '#')" : ""));
      if (columns[k] == "radius") row.radiusLoc = tokenAt;
      store(row, columns[k], *v);
    }
    if (rows.size() >= maxRows)
      throw InputError(at, "more bodies than the limit of " + std::to_string(maxRows) +
                               " left by system.max_bodies; raise it with system: "
                               "{max_bodies: N} if the machine has the memory");
    rows.push_back(row);
    if (in.eof()) break;
  }
  if (rows.empty()) throw InputError(openedFrom, "body file '" + path + "' lists no bodies");
  return rows;
}

} // namespace vedo::host::scenario
