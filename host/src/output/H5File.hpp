// A small RAII layer over the HDF5 C API (ECOSYSTEM §5.5: the C API is the
// packaged, complete and thread-safe layer; the C++ one is not). Every failing
// call throws std::runtime_error carrying HDF5's own error stack, and HDF5's
// automatic printing to stderr is turned off so errors surface only as
// exceptions.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace vedo::host::h5 {

// Throws if status < 0, with `what` and the HDF5 error stack of this thread.
hid_t check(hid_t status, const std::string& what);
// Turns off HDF5's error printing for the calling thread (error stacks are
// per thread in the thread-safe build, so each thread that calls in needs it).
void quiet();

// An owned hid_t and the function that closes it.
class Id {
public:
  using Closer = herr_t (*)(hid_t);
  Id() = default;
  Id(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  ~Id() { reset(); }
  Id(Id&& o) noexcept : id_(o.id_), closer_(o.closer_) { o.id_ = H5I_INVALID_HID; }
  Id& operator=(Id&& o) noexcept;
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset() noexcept; // closes, ignoring errors (for destructors)
  void close();          // closes, throwing on error

private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

template <class T> hid_t nativeType();
template <> inline hid_t nativeType<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <> inline hid_t nativeType<float>() {
  return H5T_NATIVE_FLOAT;
}
template <> inline hid_t nativeType<std::uint64_t>() {
  return H5T_NATIVE_UINT64;
}
template <> inline hid_t nativeType<std::int64_t>() {
  return H5T_NATIVE_INT64;
}
template <> inline hid_t nativeType<std::uint32_t>() {
  return H5T_NATIVE_UINT32;
}
template <> inline hid_t nativeType<std::int32_t>() {
  return H5T_NATIVE_INT32;
}
template <> inline hid_t nativeType<std::uint8_t>() {
  return H5T_NATIVE_UINT8;
}

// Filters of a chunked dataset. deflate 0 stores the chunks uncompressed.
struct Compression {
  int deflate = 0; // zlib level 0..9
  bool shuffle = false;
  bool fletcher32 = false; // a checksum per chunk, verified by every read
};

// Anything that carries attributes: a file (its root group), group or dataset.
class Object {
public:
  hid_t id() const { return id_.get(); }
  bool valid() const { return id_.valid(); }

  bool hasAttribute(const std::string& name) const;
  // Variable-length UTF-8 strings: they live in the global heap, so long texts
  // (a whole scenario) do not hit the 64 KiB object-header limit.
  void setAttribute(const std::string& name, const std::string& value);
  void setAttribute(const std::string& name, const char* value) {
    setAttribute(name, std::string(value));
  }
  void setAttribute(const std::string& name, const std::vector<std::string>& values);
  template <class T, std::enable_if_t<std::is_arithmetic_v<T>, int> = 0>
  void setAttribute(const std::string& name, T value) {
    setAttributeRaw(name, nativeType<T>(), 0, &value);
  }
  template <class T> void setAttribute(const std::string& name, const std::vector<T>& values) {
    setAttributeRaw(name, nativeType<T>(), values.size(), values.data());
  }

  std::string stringAttribute(const std::string& name) const;
  std::vector<std::string> stringsAttribute(const std::string& name) const;
  template <class T> T attribute(const std::string& name) const {
    T value{};
    readAttributeRaw(name, nativeType<T>(), 1, &value);
    return value;
  }

protected:
  Object() = default;
  explicit Object(Id id) : id_(std::move(id)) {}
  // count 0: a scalar attribute; otherwise a 1-D one of `count` values.
  void setAttributeRaw(const std::string& name, hid_t memType, std::size_t count, const void* data);
  void readAttributeRaw(const std::string& name, hid_t memType, std::size_t count,
                        void* data) const;
  Id id_;
};

class Dataset : public Object {
public:
  Dataset() = default;
  explicit Dataset(Id id, std::string name) : Object(std::move(id)), name_(std::move(name)) {}

  const std::string& name() const { return name_; }
  std::vector<hsize_t> dims() const;
  // Sets the extent of the first dimension (grow or shrink).
  void resize(hsize_t rows);
  // Writes rows [first, first + count) of the first dimension, all of the others.
  template <class T> void writeRows(hsize_t first, hsize_t count, const T* data) {
    writeRowsRaw(first, count, nativeType<T>(), data);
  }
  // Extends the first dimension by `count` rows and writes them.
  template <class T> void append(const T* data, hsize_t count = 1) {
    const hsize_t first = dims().at(0);
    resize(first + count);
    writeRows(first, count, data);
  }
  template <class T> void write(const std::vector<T>& data) {
    writeAll(nativeType<T>(), data.data());
  }
  template <class T> std::vector<T> read() const {
    std::vector<T> out(elements());
    if (!out.empty()) readAll(nativeType<T>(), out.data());
    return out;
  }
  // Rows [first, first + count) of the first dimension, all of the others.
  template <class T> std::vector<T> readRows(hsize_t first, hsize_t count) const {
    std::size_t per = 1;
    const auto d = dims();
    for (std::size_t k = 1; k < d.size(); ++k) per *= std::size_t(d[k]);
    std::vector<T> out(std::size_t(count) * per);
    if (!out.empty()) readRowsRaw(first, count, nativeType<T>(), out.data());
    return out;
  }
  std::vector<std::string> readStrings() const;
  std::size_t elements() const;

private:
  void readRowsRaw(hsize_t first, hsize_t count, hid_t memType, void* data) const;
  void writeRowsRaw(hsize_t first, hsize_t count, hid_t memType, const void* data);
  void writeAll(hid_t memType, const void* data);
  void readAll(hid_t memType, void* data) const;
  std::string name_;
};

class Group;

// A file or a group: something that holds named children.
class Location : public Object {
public:
  bool exists(const std::string& name) const; // a direct child
  Group createGroup(const std::string& name);
  Group openGroup(const std::string& name) const;
  Dataset openDataset(const std::string& name) const;

  // A fixed-size contiguous dataset holding `data` with shape `dims`
  // (1-D of data.size() if dims is empty).
  template <class T>
  Dataset writeDataset(const std::string& name, const std::vector<T>& data,
                       std::vector<hsize_t> dims = {}) {
    if (dims.empty()) dims = {hsize_t(data.size())};
    return writeDatasetRaw(name, nativeType<T>(), dims, data.data());
  }
  Dataset writeStrings(const std::string& name, const std::vector<std::string>& values);

  // An extendible dataset: first dimension unlimited and initially 0, the
  // others fixed at `itemDims`, chunked as `chunk` (rank 1 + itemDims.size()).
  template <class T>
  Dataset createExtendible(const std::string& name, const std::vector<hsize_t>& itemDims,
                           const std::vector<hsize_t>& chunk, const Compression& c = {}) {
    return createExtendibleRaw(name, nativeType<T>(), itemDims, chunk, c);
  }

protected:
  Location() = default;
  explicit Location(Id id) : Object(std::move(id)) {}

private:
  Dataset writeDatasetRaw(const std::string& name, hid_t memType, const std::vector<hsize_t>& dims,
                          const void* data);
  Dataset createExtendibleRaw(const std::string& name, hid_t memType,
                              const std::vector<hsize_t>& itemDims,
                              const std::vector<hsize_t>& chunk, const Compression& c);
};

class Group : public Location {
public:
  Group() = default;
  explicit Group(Id id) : Location(std::move(id)) {}
};

class File : public Location {
public:
  File() = default;
  // Creates (truncates) a file for writing. Metadata is held in memory until
  // flush(), so a process killed between flushes leaves the file exactly as
  // the last flush wrote it.
  // exclusive: fail if `path` exists (O_EXCL) instead of truncating it.
  static File create(const std::string& path, bool exclusive = false);
  static File open(const std::string& path, bool writable = false);

  const std::string& path() const { return path_; }
  void renamed(const std::string& path) { path_ = path; } // for messages, after a rename
  void flush(); // H5Fflush(H5F_SCOPE_GLOBAL): to the OS, not fsync
  void close(); // idempotent

private:
  File(Id id, std::string path) : Location(std::move(id)), path_(std::move(path)) {}
  std::string path_;
};

} // namespace vedo::host::h5
