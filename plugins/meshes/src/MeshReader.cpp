#include "MeshReader.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vedo::meshes {

namespace {

// Bytes a text format may spend per triangle before the file is refused
// outright: an ASCII STL facet with long numbers is ~ 260 bytes.
constexpr std::size_t kTextBytesPerTriangle = 1024;

[[noreturn]] void fail(const std::string& msg) {
  throw MeshFileError(msg);
}

std::string lineText(int line) {
  return "line " + std::to_string(line);
}

// A whitespace-separated token stream over text that knows its line.
class Tokens {
public:
  explicit Tokens(const std::string& s) : s_(s) {}
  // The next token, or empty at the end.
  std::string_view next() {
    skipSpace();
    const std::size_t b = pos_;
    while (pos_ < s_.size() && !std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
    tokenLine_ = line_;
    return std::string_view(s_).substr(b, pos_ - b);
  }
  int line() const { return tokenLine_; }

private:
  void skipSpace() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) {
      if (s_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  const std::string& s_;
  std::size_t pos_ = 0;
  int line_ = 1, tokenLine_ = 1;
};

// A finite number written in full, or a message naming `what` and the line.
double number(std::string_view t, const std::string& what, int line) {
  double v = 0;
  const char* end = t.data() + t.size();
  auto [ptr, ec] = std::from_chars(t.data(), end, v);
  if (t.empty() || ec != std::errc() || ptr != end)
    fail(lineText(line) + ": " + what + ": expected a number, found '" + std::string(t) + "'");
  if (!std::isfinite(v))
    fail(lineText(line) + ": " + what + ": coordinate '" + std::string(t) +
         "' is not a finite number");
  return v;
}

void capTriangles(std::size_t n, std::size_t cap, int line) {
  if (n > cap)
    fail((line > 0 ? lineText(line) + ": " : std::string()) + "more than " + std::to_string(cap) +
         " triangles (max_triangles)");
}

bool isBinaryStl(const std::string& b) {
  if (b.size() < 84) return false;
  std::uint32_t n;
  std::memcpy(&n, b.data() + 80, 4);
  return b.size() == 84 + 50 * std::uint64_t(n);
}

TriangleSoup binaryStl(const std::string& b, std::size_t cap) {
  TriangleSoup s;
  s.format = "binary STL";
  std::uint32_t n;
  std::memcpy(&n, b.data() + 80, 4);
  capTriangles(n, cap, 0);
  s.vertices.reserve(3 * std::size_t(n));
  s.triangles.reserve(n);
  s.lines.assign(n, 0);
  for (std::uint32_t k = 0; k < n; ++k) {
    const char* rec = b.data() + 84 + 50 * std::size_t(k);
    for (int v = 0; v < 3; ++v) {
      float c[3];
      std::memcpy(c, rec + 12 + 12 * v, 12); // after the stored normal
      if (!std::isfinite(c[0]) || !std::isfinite(c[1]) || !std::isfinite(c[2]))
        fail("triangle " + std::to_string(k + 1) + ": vertex " + std::to_string(v + 1) +
             " has a coordinate that is not a finite number");
      s.vertices.emplace_back(c[0], c[1], c[2]);
    }
    s.triangles.push_back({3 * k, 3 * k + 1, 3 * k + 2});
  }
  return s;
}

void expect(Tokens& t, std::string_view word, const std::string& context) {
  const std::string_view w = t.next();
  if (w != word)
    fail(lineText(t.line()) + ": " + context + ": expected '" + std::string(word) + "', found " +
         (w.empty() ? std::string("the end of the file") : "'" + std::string(w) + "'"));
}

TriangleSoup asciiStl(const std::string& b, std::size_t cap) {
  TriangleSoup s;
  s.format = "ASCII STL";
  Tokens t(b);
  std::string_view w = t.next(); // "solid", checked by the caller
  // One or more solids, each: solid [name...] facet... endsolid [name].
  while (!w.empty()) {
    if (w != "solid")
      fail(lineText(t.line()) + ": expected 'solid', found '" + std::string(w) + "'");
    // The name runs to the end of the line; skip tokens on the same line.
    const int nameLine = t.line();
    w = t.next();
    while (!w.empty() && t.line() == nameLine) w = t.next();
    while (w == "facet") {
      const int line = t.line();
      const std::string what = "triangle " + std::to_string(s.triangles.size() + 1);
      expect(t, "normal", what);
      for (int k = 0; k < 3; ++k) number(t.next(), what + " normal", t.line());
      expect(t, "outer", what);
      expect(t, "loop", what);
      const Index first = Index(s.vertices.size());
      for (int v = 0; v < 3; ++v) {
        expect(t, "vertex", what);
        Vec3 x;
        for (int k = 0; k < 3; ++k) x[k] = number(t.next(), what + " vertex", t.line());
        s.vertices.push_back(x);
      }
      expect(t, "endloop", what + " (STL facets are triangles: three vertices)");
      expect(t, "endfacet", what);
      capTriangles(s.triangles.size() + 1, cap, line);
      s.triangles.push_back({first, first + 1, first + 2});
      s.lines.push_back(line);
      w = t.next();
    }
    if (w != "endsolid")
      fail(lineText(t.line()) + ": expected 'facet' or 'endsolid', found " +
           (w.empty() ? std::string("the end of the file") : "'" + std::string(w) + "'"));
    const int endLine = t.line();
    w = t.next();
    while (!w.empty() && t.line() == endLine) w = t.next(); // the solid's name
  }
  return s;
}

// An OBJ vertex reference "i", "i/t", "i//n" or "i/t/n"; negative i counts
// back from the last vertex read.
Index objIndex(std::string_view item, std::size_t count, int line) {
  const std::string_view head = item.substr(0, item.find('/'));
  long long i = 0;
  auto [ptr, ec] = std::from_chars(head.data(), head.data() + head.size(), i);
  if (head.empty() || ec != std::errc() || ptr != head.data() + head.size())
    fail(lineText(line) + ": face vertex '" + std::string(item) + "' is not a vertex index");
  const long long n = static_cast<long long>(count);
  const long long k = i > 0 ? i - 1 : n + i;
  if (i == 0 || k < 0 || k >= n)
    fail(lineText(line) + ": face refers to vertex " + std::to_string(i) + ", but " +
         std::to_string(n) + " vertices are defined above it");
  return Index(k);
}

TriangleSoup obj(const std::string& b, std::size_t cap) {
  TriangleSoup s;
  s.format = "OBJ";
  std::istringstream in(b);
  std::string text;
  int line = 0;
  std::vector<std::string_view> items;
  while (std::getline(in, text)) {
    ++line;
    if (const auto hash = text.find('#'); hash != std::string::npos) text.resize(hash);
    items.clear();
    Tokens t(text);
    for (std::string_view w = t.next(); !w.empty(); w = t.next()) items.push_back(w);
    if (items.empty()) continue;
    const std::string_view key = items[0];
    if (key == "v") {
      // x y z, optionally w or an r g b colour.
      if (items.size() != 4 && items.size() != 5 && items.size() != 7)
        fail(lineText(line) + ": 'v' takes x y z (and optionally w, or r g b)");
      if (s.vertices.size() >= 3 * cap)
        fail(lineText(line) + ": more than " + std::to_string(3 * cap) +
             " vertices (3 max_triangles)");
      Vec3 x;
      for (int k = 0; k < 3; ++k)
        x[k] = number(items[std::size_t(k) + 1], "vertex " + std::to_string(s.vertices.size() + 1),
                      line);
      s.vertices.push_back(x);
    } else if (key == "f") {
      if (items.size() < 4) fail(lineText(line) + ": a face needs at least three vertices");
      // A polygon becomes a fan of triangles from its first vertex: faces
      // of CAD exports are convex.
      const Index a = objIndex(items[1], s.vertices.size(), line);
      Index prev = objIndex(items[2], s.vertices.size(), line);
      for (std::size_t k = 3; k < items.size(); ++k) {
        const Index c = objIndex(items[k], s.vertices.size(), line);
        capTriangles(s.triangles.size() + 1, cap, line);
        s.triangles.push_back({a, prev, c});
        s.lines.push_back(line);
        prev = c;
      }
    } else if (key == "vn" || key == "vt" || key == "vp" || key == "o" || key == "g" ||
               key == "s" || key == "usemtl" || key == "mtllib" || key == "l" || key == "p") {
      // Normals, texture, grouping, materials, lines and points: not geometry
      // a wall is made of.
    } else {
      fail(lineText(line) + ": '" + std::string(key) +
           "' is not supported (allowed: v, f, and the ignored vn, vt, vp, o, g, s, usemtl, "
           "mtllib, l, p; free-form geometry is not read)");
    }
  }
  return s;
}

// The first word of the text, skipping blank lines and OBJ comments.
std::string_view firstWord(const std::string& b) {
  std::size_t k = 0;
  while (k < b.size()) {
    while (k < b.size() && std::isspace(static_cast<unsigned char>(b[k]))) ++k;
    if (k < b.size() && b[k] == '#') {
      while (k < b.size() && b[k] != '\n') ++k;
      continue;
    }
    break;
  }
  std::size_t e = k;
  while (e < b.size() && !std::isspace(static_cast<unsigned char>(b[e]))) ++e;
  return std::string_view(b).substr(k, e - k);
}

bool isText(const std::string& b) {
  for (unsigned char c : b)
    if (c == 0 || (c < 32 && !std::isspace(c))) return false;
  return true;
}

} // namespace

std::string triangleName(const TriangleSoup& s, std::size_t k) {
  std::string n = "triangle " + std::to_string(k + 1);
  if (k < s.lines.size() && s.lines[k] > 0) n += " (" + lineText(s.lines[k]) + ")";
  return n;
}

TriangleSoup parseMesh(const std::string& bytes, std::size_t maxTriangles) {
  // Binary STL first: its 80-byte header may well start with "solid", but
  // the record count must match the size exactly, which text never does
  // by accident in practice.
  if (isBinaryStl(bytes)) return binaryStl(bytes, maxTriangles);
  if (!isText(bytes))
    fail("neither a binary STL (84 + 50 n bytes with n the count at byte 80) nor text (ASCII "
         "STL or OBJ): the file has " +
         std::to_string(bytes.size()) + " bytes and control characters");
  const std::string_view w = firstWord(bytes);
  if (w.empty()) fail("the file is empty: no triangles");
  if (w == "solid") return asciiStl(bytes, maxTriangles);
  return obj(bytes, maxTriangles);
}

std::string readMeshBytes(const std::string& path, std::size_t maxTriangles) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail("no such file");
  if (!std::filesystem::is_regular_file(path, ec)) fail("not a regular file");
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) fail("cannot open the file (not readable)");
  const std::streamoff size = in.tellg();
  if (size < 0) fail("cannot read the file's size");
  const std::uintmax_t limit = std::max<std::uintmax_t>(
      84 + 50 * std::uintmax_t(maxTriangles), kTextBytesPerTriangle * std::uintmax_t(maxTriangles));
  if (std::uintmax_t(size) > limit)
    fail("the file has " + std::to_string(size) + " bytes, more than " + std::to_string(limit) +
         " that max_triangles = " + std::to_string(maxTriangles) + " allows");
  std::string bytes(std::size_t(size), '\0');
  in.seekg(0);
  if (size > 0 && !in.read(bytes.data(), size)) fail("cannot read the file");
  return bytes;
}

} // namespace vedo::meshes
