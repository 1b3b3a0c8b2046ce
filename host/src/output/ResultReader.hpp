// Reading a result file someone may have sent (`run --restart`, `view`):
// every dataset is checked for type, rank and extent before a value is
// read, and nothing is allocated from a count that the dataset's own extent
// does not bound. Each failure is an InputError naming the file and what the
// reader needed; `purpose` starts every message ("cannot restart from this
// file", "cannot view this file").
#pragma once

#include "output/H5File.hpp"

#include <string>
#include <vector>

namespace vedo::host {

struct ResultSource {
  std::string path;
  std::string purpose;
  std::string needs = "the scenario needs"; // before the shape a dataset must have
};

[[noreturn]] void bad(const ResultSource& src, const std::string& why);

h5::File openResult(const ResultSource& src);

std::string shapeText(const std::vector<hsize_t>& dims);

enum class Kind { Real, Unsigned, Signed, Unsigned32 };

// A dataset `name` of `where` (a group path, for messages) of the given kind
// (64-bit but Unsigned32), whose extents past the first are exactly `item`, and whose first
// extent is at least `minRows` (`item` empty and minRows 0: any 1-D extent).
h5::Dataset need(const ResultSource& src, const h5::Location& g, const std::string& where,
                 const std::string& name, Kind kind, const std::vector<hsize_t>& item,
                 hsize_t minRows);

template <class T>
std::vector<T> readRows(const ResultSource& src, const h5::Dataset& d, const std::string& full,
                        hsize_t first, hsize_t count) {
  try {
    return d.readRows<T>(first, count);
  } catch (const std::bad_alloc&) {
    bad(src, "dataset " + full + ": not enough memory for " + std::to_string(count) + " rows");
  } catch (const std::exception& e) {
    bad(src, "dataset " + full + " cannot be read (" + e.what() + ")");
  }
}

std::string stringAttr(const ResultSource& src, const h5::Object& o, const std::string& where,
                       const std::string& name);

h5::Group group(const ResultSource& src, const h5::Location& g, const std::string& where,
                const std::string& name);

// The string table `where`/`name` (a 1-D dataset of strings), at most
// `maxEntries` long.
std::vector<std::string> readNames(const ResultSource& src, const h5::Location& g,
                                   const std::string& where, const std::string& name,
                                   hsize_t maxEntries);

} // namespace vedo::host
