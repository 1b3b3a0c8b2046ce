#include "output/ResultReader.hpp"

#include "vedo/Error.hpp"

#include <sstream>

namespace vedo::host {

void bad(const ResultSource& src, const std::string& why) {
  throw InputError(SourceLoc{src.path, 0, 0}, src.purpose + ": " + why);
}

h5::File openResult(const ResultSource& src) {
  try {
    return h5::File::open(src.path);
  } catch (const std::exception& e) {
    bad(src, std::string("not a readable HDF5 file (") + e.what() + ")");
  }
}

std::string shapeText(const std::vector<hsize_t>& d) {
  std::ostringstream s;
  s << "[";
  for (std::size_t k = 0; k < d.size(); ++k) s << (k ? ", " : "") << d[k];
  s << "]";
  return s.str();
}

namespace {

h5::Dataset openDataset(const ResultSource& src, const h5::Location& g, const std::string& full,
                        const std::string& name) {
  if (!g.exists(name)) bad(src, "dataset " + full + " is missing");
  try {
    return g.openDataset(name);
  } catch (const std::exception&) {
    bad(src, full + " is not a dataset");
  }
}

} // namespace

h5::Dataset need(const ResultSource& src, const h5::Location& g, const std::string& where,
                 const std::string& name, Kind kind, const std::vector<hsize_t>& item,
                 hsize_t minRows) {
  const std::string full = where + "/" + name;
  h5::Dataset d = openDataset(src, g, full, name);
  const hid_t type = H5Dget_type(d.id());
  if (type < 0) bad(src, "dataset " + full + " has no readable type");
  const H5T_class_t cls = H5Tget_class(type);
  const H5T_sign_t sign = cls == H5T_INTEGER ? H5Tget_sign(type) : H5T_SGN_ERROR;
  const std::size_t size = H5Tget_size(type);
  H5Tclose(type);
  if (kind == Kind::Real && !(cls == H5T_FLOAT && size == 8))
    bad(src, "dataset " + full + " must hold 64-bit floating-point numbers");
  if (kind == Kind::Unsigned && !(cls == H5T_INTEGER && sign == H5T_SGN_NONE && size == 8))
    bad(src, "dataset " + full + " must hold unsigned 64-bit integers");
  if (kind == Kind::Signed && !(cls == H5T_INTEGER && sign == H5T_SGN_2 && size == 8))
    bad(src, "dataset " + full + " must hold signed 64-bit integers");
  if (kind == Kind::Unsigned32 && !(cls == H5T_INTEGER && sign == H5T_SGN_NONE && size == 4))
    bad(src, "dataset " + full + " must hold unsigned 32-bit integers");
  std::vector<hsize_t> dims;
  try {
    dims = d.dims();
  } catch (const std::exception&) {
    bad(src, "dataset " + full + " has no readable shape");
  }
  std::vector<std::string> want{minRows > 0 ? ">= " + std::to_string(minRows) : "any"};
  for (hsize_t k : item) want.push_back(std::to_string(k));
  std::string wantText = "[";
  for (std::size_t k = 0; k < want.size(); ++k) wantText += (k ? ", " : "") + want[k];
  wantText += "]";
  bool ok = dims.size() == item.size() + 1 && dims[0] >= minRows;
  for (std::size_t k = 0; ok && k < item.size(); ++k) ok = dims[k + 1] == item[k];
  if (!ok)
    bad(src,
        "dataset " + full + " has shape " + shapeText(dims) + "; " + src.needs + " " + wantText);
  return d;
}

std::string stringAttr(const ResultSource& src, const h5::Object& o, const std::string& where,
                       const std::string& name) {
  if (!o.hasAttribute(name)) bad(src, where + " has no attribute '" + name + "'");
  try {
    return o.stringAttribute(name);
  } catch (const std::exception&) {
    bad(src, "attribute '" + name + "' of " + where + " is not a string");
  }
}

h5::Group group(const ResultSource& src, const h5::Location& g, const std::string& where,
                const std::string& name) {
  if (!g.exists(name)) bad(src, "group " + where + "/" + name + " is missing");
  try {
    return g.openGroup(name);
  } catch (const std::exception&) {
    bad(src, where + "/" + name + " is not a group");
  }
}

std::vector<std::string> readNames(const ResultSource& src, const h5::Location& g,
                                   const std::string& where, const std::string& name,
                                   hsize_t maxEntries) {
  const std::string full = where + "/" + name;
  h5::Dataset d = openDataset(src, g, full, name);
  const hid_t type = H5Dget_type(d.id());
  const bool isString = type >= 0 && H5Tget_class(type) == H5T_STRING;
  if (type >= 0) H5Tclose(type);
  if (!isString) bad(src, "dataset " + full + " must hold strings");
  std::vector<hsize_t> dims;
  try {
    dims = d.dims();
  } catch (const std::exception&) {
    bad(src, "dataset " + full + " has no readable shape");
  }
  if (dims.size() != 1 || dims[0] > maxEntries)
    bad(src, "dataset " + full + " has shape " + shapeText(dims) +
                 "; it must be 1-D with at most " + std::to_string(maxEntries) + " entries");
  try {
    return d.readStrings();
  } catch (const std::exception& e) {
    bad(src, "dataset " + full + " cannot be read (" + e.what() + ")");
  }
}

} // namespace vedo::host
