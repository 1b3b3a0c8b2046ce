#include "scenario/YamlInput.hpp"

#include "scenario/NumberText.hpp"
#include "vedo/Error.hpp"
#include <algorithm>
#include <cmath>

namespace vedo::host::scenario {

SourceLoc locOf(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return SourceLoc{file, 0, 0};
  // yaml-cpp gives column -1 for some nodes (a block list at the root).
  return SourceLoc{file, std::max(mark.line, 0) + 1, std::max(mark.column, 0) + 1};
}

YAML::Node parseYaml(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(locOf(file, e.mark), "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw InputError(locOf(file, e.mark), "cannot read YAML: " + e.msg);
  }
}

Entry rootEntry(const YAML::Node& root, const std::string& file) {
  SourceLoc start{file, 1, 1};
  return Entry{"", "", root, start, start};
}

void fail(const SourceLoc& at, const std::string& msg) {
  throw InputError(at, msg);
}

std::string describe(const YAML::Node& n) {
  switch (n.Type()) {
  case YAML::NodeType::Scalar:
    // yaml-cpp tags quoted scalars "!": say so, since '1' and 1 look alike.
    return n.Tag() == "!" ? "the quoted text \"" + n.Scalar() + "\"" : "'" + n.Scalar() + "'";
  case YAML::NodeType::Sequence:
    return n.size() ? "a list of " + std::to_string(n.size()) : "an empty list";
  case YAML::NodeType::Map:
    return n.size() ? "a map" : "an empty map";
  default:
    return "nothing";
  }
}

static std::string prefix(const Entry& e) {
  return e.path.empty() ? "" : e.path + ": ";
}

void expected(const Entry& e, const std::string& what) {
  std::string got = describe(e.node);
  if (e.node.IsScalar() && e.node.Tag() != "!" && isYamlBoolean(e.node.Scalar()))
    got += " (a YAML boolean)";
  fail(e.loc, prefix(e) + "expected " + what + ", got " + got);
}

std::string joinPath(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k) out += (k ? ", " : "") + names[k];
  return out;
}

MapView::MapView(const Entry& map, std::vector<std::string> allowed, const std::string& what)
    : self_(map) {
  if (!map.node.IsMap()) expected(map, what);
  const std::string& file = map.loc.file;
  for (auto it = map.node.begin(); it != map.node.end(); ++it) {
    // Copies: yaml-cpp's iterator yields a temporary pair, so a reference would dangle.
    const YAML::Node key = it->first;
    const YAML::Node value = it->second;
    const SourceLoc keyLoc = locOf(file, key.Mark());
    if (!key.IsScalar() || key.Scalar().empty())
      fail(keyLoc, prefix(map) + "expected a name as key, got " + describe(key));
    const std::string name = key.Scalar();
    // An empty value has the mark of whatever follows it: point at the key.
    const SourceLoc valueLoc = value.IsNull() ? keyLoc : locOf(file, value.Mark());
    Entry e{joinPath(map.path, name), name, value, valueLoc, keyLoc};
    if (const Entry* first = find(name))
      fail(keyLoc, prefix(map) + "duplicate key '" + name + "' (first given at " +
                       first->keyLoc.str() + ")");
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      fail(keyLoc, "unknown key '" + name + "'" + (map.path.empty() ? "" : " in " + map.path) +
                       "; " + suggest(name, allowed));
    index_.emplace(name, entries_.size());
    entries_.push_back(std::move(e));
  }
}

const Entry* MapView::find(const std::string& key) const {
  const auto it = index_.find(key);
  return it == index_.end() ? nullptr : &entries_[it->second];
}

const Entry& MapView::require(const std::string& key, const std::string& what) const {
  if (const Entry* e = find(key)) return *e;
  const std::string where = self_.path.empty() ? "the scenario" : self_.path;
  fail(self_.keyLoc, where + ": missing required key '" + key + "' (" + what + ")");
}

std::vector<Entry> listItems(const Entry& e, const std::string& what) {
  if (!e.node.IsSequence()) expected(e, "a list of " + what);
  std::vector<Entry> out;
  std::size_t k = 0;
  for (auto it = e.node.begin(); it != e.node.end(); ++it, ++k) {
    const YAML::Node& item = *it;
    SourceLoc at = item.IsNull() ? e.loc : locOf(e.loc.file, item.Mark());
    out.push_back(Entry{e.path + "[" + std::to_string(k) + "]", "", item, at, at});
  }
  return out;
}

namespace {
// The plain text of a scalar that should be a number; quoted text, lists,
// maps and empty values are reported as what they are.
const std::string* plainScalar(const Entry& e) {
  if (!e.node.IsScalar() || e.node.Tag() == "!") return nullptr;
  return &e.node.Scalar();
}
} // namespace

double number(const Entry& e) {
  const std::string* s = plainScalar(e);
  if (!s) expected(e, "a number");
  if (auto v = parseReal(*s)) return *v;
  expected(e, parseReal(*s, true) ? "a finite number" : "a number");
}

double positive(const Entry& e, const std::string& unit) {
  const double v = number(e);
  if (!(v > 0)) expected(e, "a number > 0 (" + unit + ")");
  return v;
}

double nonNegative(const Entry& e, const std::string& unit) {
  const double v = number(e);
  if (!(v >= 0)) expected(e, "a number >= 0 (" + unit + ")");
  return v;
}

long long integer(const Entry& e, long long min, long long max) {
  const std::string range = std::to_string(min) + " .. " + std::to_string(max);
  const std::string* s = plainScalar(e);
  if (!s) expected(e, "an integer " + range);
  auto v = parseInteger(*s);
  if (!v || *v < min || *v > max) expected(e, "an integer " + range);
  return *v;
}

std::uint64_t unsigned64(const Entry& e) {
  const std::string* s = plainScalar(e);
  std::optional<std::uint64_t> v;
  if (s && !s->empty()) v = parseUnsigned((*s)[0] == '+' ? s->substr(1) : *s);
  if (!v) expected(e, "an integer 0 .. 18446744073709551615");
  return *v;
}

std::string text(const Entry& e, const std::string& what) {
  if (!e.node.IsScalar() || e.node.Scalar().empty()) expected(e, what);
  return e.node.Scalar();
}

std::vector<double> numbers(const Entry& e, std::size_t count, const std::string& what) {
  if (!e.node.IsSequence() || e.node.size() != count) expected(e, what);
  std::vector<double> out;
  for (const Entry& item : listItems(e, "numbers")) out.push_back(number(item));
  return out;
}

Vec3 vector3(const Entry& e) {
  const auto v = numbers(e, 3, "a vector of 3 numbers [x, y, z]");
  return Vec3(v[0], v[1], v[2]);
}

RawParam rawParam(const Entry& e) {
  RawParam p;
  p.loc = e.loc;
  if (e.node.IsSequence()) {
    p.kind = ParamKind::Vector;
    p.vector = vector3(e);
  } else if (e.node.IsScalar() && !e.node.Scalar().empty()) {
    const std::string* s = plainScalar(e);
    std::optional<double> v;
    if (s) v = parseReal(*s, true);
    if (v) {
      p.kind = ParamKind::Scalar;
      p.scalar = *v;
    } else {
      p.kind = ParamKind::Text;
      p.text = e.node.Scalar();
    }
  } else {
    expected(e, "a number, a vector of 3 numbers or a name");
  }
  return p;
}

RawParams rawParams(const MapView& map, const std::vector<std::string>& skip) {
  RawParams out;
  for (const Entry& e : map.entries())
    if (std::find(skip.begin(), skip.end(), e.key) == skip.end()) out.emplace(e.key, rawParam(e));
  return out;
}

} // namespace vedo::host::scenario
