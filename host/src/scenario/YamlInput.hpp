// Typed, located access to a parsed YAML tree. Every value is read through
// an Entry that knows its path ("system.dt") and its place in the file, so
// every rejection names file:line:column, what was expected and what was
// found. Nodes are only read through const references and iteration, never
// through operator[] (yaml-cpp 0.7 creates keys and rebinds references).
#pragma once

#include "vedo/Params.hpp"
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace vedo::host::scenario {

struct Entry {
  std::string path; // "system.dt", "objects[2].position"
  std::string key;  // the key in its map; empty for a list item
  YAML::Node node;
  SourceLoc loc;    // the value; for an empty value, its key
  SourceLoc keyLoc; // the key in its map; for a list item, the item
};

// yaml-cpp marks are 0-based; SourceLoc is 1-based.
SourceLoc locOf(const std::string& file, const YAML::Mark& mark);

// Parses text; a syntax error becomes an InputError at its mark.
YAML::Node parseYaml(const std::string& text, const std::string& file);

// The whole document as an Entry with an empty path.
Entry rootEntry(const YAML::Node& root, const std::string& file);

[[noreturn]] void fail(const SourceLoc& at, const std::string& msg);
// "<path>: expected <what>, got <what the node is>".
[[noreturn]] void expected(const Entry& e, const std::string& what);
std::string describe(const YAML::Node& n); // "'ten'", "a list", "a map", "nothing"
std::string joinPath(const std::string& path, const std::string& key);
std::string join(const std::vector<std::string>& names);

// The entries of a map, checked once on construction: it is a map, keys are
// plain scalars, no key appears twice, and (unless `allowed` is empty) every
// key is allowed, with the closest allowed names for an unknown one.
class MapView {
public:
  // `what` describes the expected map for the message if it is not one.
  MapView(const Entry& map, std::vector<std::string> allowed, const std::string& what = "a map");
  const Entry* find(const std::string& key) const;
  // `what` describes the value for the message ("time step in s, > 0").
  const Entry& require(const std::string& key, const std::string& what) const;
  const std::vector<Entry>& entries() const { return entries_; }
  const Entry& self() const { return self_; }

private:
  Entry self_;
  std::vector<Entry> entries_;
  // key -> index in entries_: a map of n keys is checked for duplicates in
  // O(n), not O(n^2) (80 000 keys took 22 s).
  std::unordered_map<std::string, std::size_t> index_;
};

// Items of a list, each with path "<path>[i]" (0-based).
std::vector<Entry> listItems(const Entry& e, const std::string& what);

double number(const Entry& e); // finite
double positive(const Entry& e, const std::string& unit);
double nonNegative(const Entry& e, const std::string& unit);
long long integer(const Entry& e, long long min, long long max);
std::uint64_t unsigned64(const Entry& e);
std::string text(const Entry& e, const std::string& what); // non-empty scalar
std::vector<double> numbers(const Entry& e, std::size_t count, const std::string& what);
Vec3 vector3(const Entry& e);

// A plugin parameter, kind taken from the value: a list of 3 numbers is a
// vector, a plain number a scalar, anything else scalar is text. Values are
// range-checked later against the plugin's specs, at this entry's location.
RawParam rawParam(const Entry& e);
// Every entry of a map as parameters, except the keys in `skip`.
RawParams rawParams(const MapView& map, const std::vector<std::string>& skip = {});

} // namespace vedo::host::scenario
