#include "output/H5File.hpp"

#include "output/OrderedDriver.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace vedo::host::h5 {

namespace {

herr_t collect(unsigned, const H5E_error2_t* e, void* data) {
  auto* text = static_cast<std::string*>(data);
  std::string line;
  if (e->desc && *e->desc) line = e->desc;
  char minor[160] = {0};
  // The minor message names the kind of failure ("Unable to open file").
  if (H5Eget_msg(e->min_num, nullptr, minor, sizeof minor) > 0 && *minor) {
    line = line.empty() ? std::string(minor) : line + " (" + minor + ")";
  }
  if (line.empty()) return 0;
  if (!text->empty()) *text += "; ";
  *text += line;
  return 0;
}

std::string errorStack() {
  std::string text;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect, &text);
  H5Eclear2(H5E_DEFAULT);
  return text;
}

Id stringType() {
  Id t(check(H5Tcopy(H5T_C_S1), "H5Tcopy"), H5Tclose);
  check(H5Tset_size(t.get(), H5T_VARIABLE), "H5Tset_size");
  check(H5Tset_cset(t.get(), H5T_CSET_UTF8), "H5Tset_cset");
  return t;
}

Id simpleSpace(const std::vector<hsize_t>& dims, const std::vector<hsize_t>* maxDims = nullptr) {
  return Id(
      check(H5Screate_simple(int(dims.size()), dims.data(), maxDims ? maxDims->data() : nullptr),
            "H5Screate_simple"),
      H5Sclose);
}

std::vector<const char*> cStrings(const std::vector<std::string>& values) {
  std::vector<const char*> p;
  p.reserve(values.size());
  for (const auto& s : values) p.push_back(s.c_str());
  return p;
}

std::vector<std::string> takeStrings(std::vector<char*>& raw) {
  std::vector<std::string> out;
  out.reserve(raw.size());
  for (char* p : raw) {
    out.emplace_back(p ? p : "");
    H5free_memory(p);
  }
  return out;
}

} // namespace

void quiet() {
  thread_local bool done = false;
  if (!done) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    done = true;
  }
}

hid_t check(hid_t status, const std::string& what) {
  if (status >= 0) return status;
  const std::string stack = errorStack();
  throw std::runtime_error("HDF5: " + what + " failed" + (stack.empty() ? "" : ": " + stack));
}

// --- Id ---

Id& Id::operator=(Id&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = o.id_;
    closer_ = o.closer_;
    o.id_ = H5I_INVALID_HID;
  }
  return *this;
}

void Id::reset() noexcept {
  if (id_ >= 0 && closer_) {
    closer_(id_);
    H5Eclear2(H5E_DEFAULT);
  }
  id_ = H5I_INVALID_HID;
}

void Id::close() {
  if (id_ < 0) return;
  const hid_t id = id_;
  id_ = H5I_INVALID_HID; // never closed twice, even if closing fails
  if (closer_) check(closer_(id), "closing an HDF5 object");
}

// --- Object ---

bool Object::hasAttribute(const std::string& name) const {
  quiet();
  return check(H5Aexists(id(), name.c_str()), "H5Aexists " + name) > 0;
}

void Object::setAttribute(const std::string& name, const std::string& value) {
  quiet();
  if (hasAttribute(name)) check(H5Adelete(id(), name.c_str()), "H5Adelete " + name);
  Id type = stringType();
  Id space(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose);
  Id a(check(H5Acreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
             "H5Acreate " + name),
       H5Aclose);
  const char* p = value.c_str();
  check(H5Awrite(a.get(), type.get(), &p), "H5Awrite " + name);
  a.close();
}

void Object::setAttribute(const std::string& name, const std::vector<std::string>& values) {
  quiet();
  if (hasAttribute(name)) check(H5Adelete(id(), name.c_str()), "H5Adelete " + name);
  Id type = stringType();
  Id space = simpleSpace({hsize_t(values.size())});
  Id a(check(H5Acreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
             "H5Acreate " + name),
       H5Aclose);
  auto p = cStrings(values);
  if (!p.empty()) check(H5Awrite(a.get(), type.get(), p.data()), "H5Awrite " + name);
  a.close();
}

void Object::setAttributeRaw(const std::string& name, hid_t memType, std::size_t count,
                             const void* data) {
  quiet();
  if (hasAttribute(name)) check(H5Adelete(id(), name.c_str()), "H5Adelete " + name);
  Id space = count == 0 ? Id(check(H5Screate(H5S_SCALAR), "H5Screate"), H5Sclose)
                        : simpleSpace({hsize_t(count)});
  Id a(check(H5Acreate2(id(), name.c_str(), memType, space.get(), H5P_DEFAULT, H5P_DEFAULT),
             "H5Acreate " + name),
       H5Aclose);
  check(H5Awrite(a.get(), memType, data), "H5Awrite " + name);
  a.close();
}

void Object::readAttributeRaw(const std::string& name, hid_t memType, std::size_t count,
                              void* data) const {
  quiet();
  Id a(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), "H5Aopen " + name), H5Aclose);
  Id space(check(H5Aget_space(a.get()), "H5Aget_space " + name), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(space.get());
  if (n != hssize_t(count)) {
    throw std::runtime_error("HDF5: attribute " + name + " has " + std::to_string(n) +
                             " values, expected " + std::to_string(count));
  }
  check(H5Aread(a.get(), memType, data), "H5Aread " + name);
}

std::string Object::stringAttribute(const std::string& name) const {
  auto v = stringsAttribute(name);
  if (v.size() != 1) throw std::runtime_error("HDF5: attribute " + name + " is not one string");
  return v[0];
}

std::vector<std::string> Object::stringsAttribute(const std::string& name) const {
  quiet();
  Id a(check(H5Aopen(id(), name.c_str(), H5P_DEFAULT), "H5Aopen " + name), H5Aclose);
  Id space(check(H5Aget_space(a.get()), "H5Aget_space " + name), H5Sclose);
  const hssize_t n = check(H5Sget_simple_extent_npoints(space.get()), "H5Sget_npoints");
  Id type = stringType();
  std::vector<char*> raw(std::size_t(n), nullptr);
  if (n > 0) check(H5Aread(a.get(), type.get(), raw.data()), "H5Aread " + name);
  return takeStrings(raw);
}

// --- Dataset ---

std::vector<hsize_t> Dataset::dims() const {
  quiet();
  Id space(check(H5Dget_space(id()), "H5Dget_space " + name_), H5Sclose);
  const int rank = int(check(H5Sget_simple_extent_ndims(space.get()), "H5Sget_ndims"));
  std::vector<hsize_t> d(static_cast<std::size_t>(rank));
  check(H5Sget_simple_extent_dims(space.get(), d.data(), nullptr), "H5Sget_dims");
  return d;
}

std::size_t Dataset::elements() const {
  std::size_t n = 1;
  for (hsize_t d : dims()) n *= std::size_t(d);
  return n;
}

void Dataset::resize(hsize_t rows) {
  quiet();
  auto d = dims();
  d.at(0) = rows;
  check(H5Dset_extent(id(), d.data()), "H5Dset_extent " + name_);
}

void Dataset::writeRowsRaw(hsize_t first, hsize_t count, hid_t memType, const void* data) {
  quiet();
  auto d = dims();
  std::vector<hsize_t> start(d.size(), 0), n = d;
  start.at(0) = first;
  n[0] = count;
  std::size_t elems = 1;
  for (hsize_t k : n) elems *= std::size_t(k);
  if (elems == 0) return; // nothing to select; HDF5 needs no call
  Id file(check(H5Dget_space(id()), "H5Dget_space " + name_), H5Sclose);
  check(H5Sselect_hyperslab(file.get(), H5S_SELECT_SET, start.data(), nullptr, n.data(), nullptr),
        "H5Sselect_hyperslab " + name_);
  Id mem = simpleSpace(n);
  check(H5Dwrite(id(), memType, mem.get(), file.get(), H5P_DEFAULT, data), "H5Dwrite " + name_);
}

void Dataset::readRowsRaw(hsize_t first, hsize_t count, hid_t memType, void* data) const {
  quiet();
  auto d = dims();
  if (first + count > d.at(0))
    throw std::runtime_error("H5Dread " + name_ + ": rows " + std::to_string(first) + ".." +
                             std::to_string(first + count) + " beyond " + std::to_string(d[0]));
  std::vector<hsize_t> start(d.size(), 0), n = d;
  start.at(0) = first;
  n[0] = count;
  Id file(check(H5Dget_space(id()), "H5Dget_space " + name_), H5Sclose);
  check(H5Sselect_hyperslab(file.get(), H5S_SELECT_SET, start.data(), nullptr, n.data(), nullptr),
        "H5Sselect_hyperslab " + name_);
  Id mem = simpleSpace(n);
  check(H5Dread(id(), memType, mem.get(), file.get(), H5P_DEFAULT, data), "H5Dread " + name_);
}

void Dataset::writeAll(hid_t memType, const void* data) {
  quiet();
  if (elements() == 0) return;
  check(H5Dwrite(id(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite " + name_);
}

void Dataset::readAll(hid_t memType, void* data) const {
  quiet();
  check(H5Dread(id(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dread " + name_);
}

std::vector<std::string> Dataset::readStrings() const {
  quiet();
  Id type = stringType();
  std::vector<char*> raw(elements(), nullptr);
  if (!raw.empty()) {
    check(H5Dread(id(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "H5Dread " + name_);
  }
  return takeStrings(raw);
}

// --- Location ---

bool Location::exists(const std::string& name) const {
  quiet();
  return check(H5Lexists(id(), name.c_str(), H5P_DEFAULT), "H5Lexists " + name) > 0;
}

Group Location::createGroup(const std::string& name) {
  quiet();
  return Group(Id(check(H5Gcreate2(id(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                        "H5Gcreate " + name),
                  H5Gclose));
}

Group Location::openGroup(const std::string& name) const {
  quiet();
  return Group(Id(check(H5Gopen2(id(), name.c_str(), H5P_DEFAULT), "H5Gopen " + name), H5Gclose));
}

Dataset Location::openDataset(const std::string& name) const {
  quiet();
  return Dataset(Id(check(H5Dopen2(id(), name.c_str(), H5P_DEFAULT), "H5Dopen " + name), H5Dclose),
                 name);
}

Dataset Location::writeDatasetRaw(const std::string& name, hid_t memType,
                                  const std::vector<hsize_t>& dims, const void* data) {
  quiet();
  Id space = simpleSpace(dims);
  Dataset d(Id(check(H5Dcreate2(id(), name.c_str(), memType, space.get(), H5P_DEFAULT, H5P_DEFAULT,
                                H5P_DEFAULT),
                     "H5Dcreate " + name),
               H5Dclose),
            name);
  std::size_t n = 1;
  for (hsize_t k : dims) n *= std::size_t(k);
  if (n) check(H5Dwrite(d.id(), memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "H5Dwrite " + name);
  return d;
}

Dataset Location::writeStrings(const std::string& name, const std::vector<std::string>& values) {
  quiet();
  Id type = stringType();
  Id space = simpleSpace({hsize_t(values.size())});
  Dataset d(Id(check(H5Dcreate2(id(), name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                H5P_DEFAULT, H5P_DEFAULT),
                     "H5Dcreate " + name),
               H5Dclose),
            name);
  auto p = cStrings(values);
  if (!p.empty()) {
    check(H5Dwrite(d.id(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, p.data()),
          "H5Dwrite " + name);
  }
  return d;
}

Dataset Location::createExtendibleRaw(const std::string& name, hid_t memType,
                                      const std::vector<hsize_t>& itemDims,
                                      const std::vector<hsize_t>& chunk, const Compression& c) {
  quiet();
  std::vector<hsize_t> dims{0}, maxDims{H5S_UNLIMITED};
  dims.insert(dims.end(), itemDims.begin(), itemDims.end());
  maxDims.insert(maxDims.end(), itemDims.begin(), itemDims.end());
  if (chunk.size() != dims.size()) {
    throw std::runtime_error("HDF5: chunk rank of " + name + " does not match its rank");
  }
  // A fixed dimension must not be smaller than its chunk; an empty one can
  // only be chunked if it is unlimited.
  for (std::size_t k = 1; k < dims.size(); ++k) {
    if (maxDims[k] < chunk[k]) maxDims[k] = H5S_UNLIMITED;
  }
  Id space = simpleSpace(dims, &maxDims);
  Id dcpl(check(H5Pcreate(H5P_DATASET_CREATE), "H5Pcreate"), H5Pclose);
  check(H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data()), "H5Pset_chunk " + name);
  if (c.deflate > 0) {
    // Shuffle first: grouping the bytes of each double by significance is
    // what lets deflate find the runs.
    if (c.shuffle) check(H5Pset_shuffle(dcpl.get()), "H5Pset_shuffle " + name);
    check(H5Pset_deflate(dcpl.get(), unsigned(c.deflate)), "H5Pset_deflate " + name);
  }
  if (c.fletcher32) check(H5Pset_fletcher32(dcpl.get()), "H5Pset_fletcher32 " + name);
  return Dataset(Id(check(H5Dcreate2(id(), name.c_str(), memType, space.get(), H5P_DEFAULT,
                                     dcpl.get(), H5P_DEFAULT),
                          "H5Dcreate " + name),
                    H5Dclose),
                 name);
}

// --- File ---

namespace {

Id fileAccess() {
  Id fapl(check(H5Pcreate(H5P_FILE_ACCESS), "H5Pcreate"), H5Pclose);
  // Closing the file closes every object still open in it, so close() is final.
  check(H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_STRONG), "H5Pset_fclose_degree");
  return fapl;
}

// With evictions off, dirty metadata stays in memory until a flush: between
// flushes the file on disk keeps the consistent state of the last flush
// instead of a mix of old and new B-tree nodes and object headers.
void holdMetadataUntilFlush(hid_t file) {
  H5AC_cache_config_t cfg;
  std::memset(&cfg, 0, sizeof cfg);
  cfg.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  check(H5Fget_mdc_config(file, &cfg), "H5Fget_mdc_config");
  cfg.evictions_enabled = false;
  cfg.incr_mode = H5C_incr__off;
  cfg.flash_incr_mode = H5C_flash_incr__off;
  cfg.decr_mode = H5C_decr__off;
  check(H5Fset_mdc_config(file, &cfg), "H5Fset_mdc_config");
}

} // namespace

File File::create(const std::string& path, bool exclusive) {
  quiet();
  Id fapl = fileAccess();
  // Metadata in an order that a killed process leaves readable (OrderedDriver.hpp).
  check(H5Pset_driver(fapl.get(), orderedDriver(), nullptr), "H5Pset_driver");
  Id fcpl(check(H5Pcreate(H5P_FILE_CREATE), "H5Pcreate"), H5Pclose);
  // Chunk B-trees of 128 entries a node (HDF5's default 64): two levels hold
  // 16 384 chunks of a dataset. Past two, a node can lie below its parent,
  // and the driver's order by address no longer writes parents first.
  check(H5Pset_istore_k(fcpl.get(), 64), "H5Pset_istore_k");
  // Default (oldest) format bounds: a file that was not closed cleanly then
  // opens without h5clear, unlike the 1.10 superblock with status flags.
  File f(Id(check(H5Fcreate(path.c_str(), exclusive ? H5F_ACC_EXCL : H5F_ACC_TRUNC, fcpl.get(),
                            fapl.get()),
                  "creating " + path),
            H5Fclose),
         path);
  holdMetadataUntilFlush(f.id());
  return f;
}

File File::open(const std::string& path, bool writable) {
  quiet();
  Id fapl = fileAccess();
  return File(Id(check(H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl.get()),
                       "opening " + path),
                 H5Fclose),
              path);
}

void File::flush() {
  quiet();
  check(H5Fflush(id(), H5F_SCOPE_GLOBAL), "H5Fflush " + path_);
}

void File::close() {
  quiet();
  if (!valid()) return;
  takeOrderedCloseError(); // one left by a file released without close()
  id_.close();
  const std::string e = takeOrderedCloseError();
  if (!e.empty()) throw std::runtime_error("closing " + path_ + ": " + e);
}

} // namespace vedo::host::h5
