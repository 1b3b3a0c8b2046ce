#include "output/OrderedDriver.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <mutex>
#include <new>
#include <string>
#include <vector>

namespace vedo::host::h5 {

namespace {

std::function<void(std::size_t)>& writeHook() {
  static std::function<void(std::size_t)> hook;
  return hook;
}

// The driver's file: H5FD_t first, as HDF5 requires of every driver.
struct OrderedFile {
  H5FD_t pub;
  int fd = -1;
  dev_t device = 0;
  ino_t inode = 0;
  haddr_t eoa = 0;     // end of the allocated space, as HDF5 sets it
  haddr_t diskEnd = 0; // size of the file on disk
  haddr_t heldEnd = 0; // end of the furthest held write
  struct Held {
    haddr_t addr;
    std::vector<unsigned char> bytes;
  };
  std::vector<Held> held;            // metadata written since the last flush, in order
  std::map<haddr_t, haddr_t> onDisk; // metadata blocks written by earlier flushes: start -> end
  // After a failed write (a full disk) nothing more is written: the file on
  // disk keeps the state of the last good flush. Writes still "succeed" (a
  // dataset or file whose close fails stays registered in HDF5, which closes
  // it again at exit, on freed memory: exit 139); every flush but the one at
  // close fails with the first error, so the host sees it at its next flush.
  bool broken = false;
  std::string brokenWhy; // "writing data: No space left on device"
};

OrderedFile* of(H5FD_t* f) {
  return reinterpret_cast<OrderedFile*>(f);
}
const OrderedFile* of(const H5FD_t* f) {
  return reinterpret_cast<const OrderedFile*>(f);
}

// Blocks written before that lie closer than this go out in one write.
constexpr haddr_t kRunGap = 16 * 1024;

thread_local int lastError = 0; // errno of the last fail()

herr_t fail(const char* what, int err) {
  lastError = err;
  // The file name, not __FILE__: an installed binary names no build path.
  H5Epush2(H5E_DEFAULT, "OrderedDriver.cpp", what, __LINE__, H5E_ERR_CLS, H5E_VFL, H5E_WRITEERROR,
           "%s: %s", what, std::strerror(err));
  return -1;
}

std::mutex& closeErrorMutex() {
  static std::mutex m;
  return m;
}
std::string& closeError() {
  static std::string e;
  return e;
}
// A failure while closing is recorded here, not returned (see `broken`).
void recordCloseError(const std::string& what) {
  std::lock_guard<std::mutex> lock(closeErrorMutex());
  if (closeError().empty()) closeError() = what;
}

bool writeAll(int fd, haddr_t addr, const unsigned char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::pwrite(fd, p, n, off_t(addr));
    if (w < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    p += w;
    n -= std::size_t(w);
    addr += haddr_t(w);
  }
  return true;
}

bool overlapsDisk(const OrderedFile& f, haddr_t a, haddr_t b) {
  auto it = f.onDisk.upper_bound(a);
  if (it != f.onDisk.begin() && std::prev(it)->second > a) return true;
  return it != f.onDisk.end() && it->first < b;
}

void markOnDisk(OrderedFile& f, haddr_t a, haddr_t b) {
  auto it = f.onDisk.upper_bound(a);
  if (it != f.onDisk.begin() && std::prev(it)->second >= a) {
    --it;
    a = it->first;
    b = std::max(b, it->second);
    it = f.onDisk.erase(it);
  }
  while (it != f.onDisk.end() && it->first <= b) {
    b = std::max(b, it->second);
    it = f.onDisk.erase(it);
  }
  f.onDisk.emplace(a, b);
}

herr_t readAt(H5FD_t* file, H5FD_mem_t, hid_t, haddr_t addr, size_t size, void* buffer);

void breakFile(OrderedFile& f, const char* what, int err) {
  if (f.broken) return;
  f.broken = true;
  f.brokenWhy = std::string(what) + ": " + std::strerror(err);
}

// The first failure again, for every flush after it.
herr_t failBroken(const OrderedFile& f) {
  H5Epush2(H5E_DEFAULT, "OrderedDriver.cpp", "flush", __LINE__, H5E_ERR_CLS, H5E_VFL,
           H5E_WRITEERROR, "%s (nothing more is written to this file)", f.brokenWhy.c_str());
  return -1;
}

herr_t commitHeld(OrderedFile& f);
herr_t commit(OrderedFile& f) {
  if (f.broken) {
    f.held.clear();
    f.heldEnd = 0;
    return failBroken(f);
  }
  lastError = 0;
  const herr_t r = commitHeld(f);
  if (r < 0) breakFile(f, "writing metadata", lastError ? lastError : EIO);
  return r;
}

// Writes the held metadata in the order of the header comment.
herr_t commitHeld(OrderedFile& f) {
  if (f.held.empty()) return 0;
  std::size_t index = 0;
  const auto put = [&](haddr_t addr, const unsigned char* p, std::size_t n) {
    if (writeHook()) writeHook()(index);
    ++index;
    return writeAll(f.fd, addr, p, n);
  };
  // Blocks written before (the superblock among them), as runs of nearby
  // blocks: a run goes out in one write, from what is held over what is on
  // disk, so that the blocks of a run change together.
  struct Run {
    haddr_t begin, end;
  };
  std::vector<Run> runs;
  for (const auto& h : f.held) {
    const haddr_t end = h.addr + haddr_t(h.bytes.size());
    if (h.addr == 0 || overlapsDisk(f, h.addr, end))
      runs.push_back({h.addr, end});
    else if (!put(h.addr, h.bytes.data(), h.bytes.size()))
      return fail("writing new metadata", errno);
  }
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.begin < b.begin; });
  std::vector<Run> merged;
  for (const Run& r : runs) {
    if (!merged.empty() && r.begin <= merged.back().end + kRunGap)
      merged.back().end = std::max(merged.back().end, r.end);
    else
      merged.push_back(r);
  }
  // The superblock's end of allocation must never lie beyond the file's end.
  if (f.diskEnd < f.eoa) {
    if (::ftruncate(f.fd, off_t(f.eoa)) != 0) return fail("extending the file", errno);
    f.diskEnd = f.eoa;
  }
  // In address order: first the run with the superblock and what was made
  // at the start (object headers with the datasets' extents, B-tree roots),
  // then the nodes made later, so that a B-tree's parent, which points to a
  // node split off, is written before the node that gives up half its
  // entries: at no point is a chunk written by an earlier flush unreachable.
  std::vector<unsigned char> buf;
  for (auto r = merged.begin(); r != merged.end(); ++r) {
    buf.resize(std::size_t(r->end - r->begin));
    if (readAt(&f.pub, H5FD_MEM_SUPER, H5P_DEFAULT, r->begin, buf.size(), buf.data()) < 0)
      return -1;
    if (!put(r->begin, buf.data(), buf.size())) return fail("rewriting metadata", errno);
  }
  for (const auto& h : f.held) {
    const haddr_t end = h.addr + haddr_t(h.bytes.size());
    markOnDisk(f, h.addr, end);
    f.diskEnd = std::max(f.diskEnd, end);
  }
  f.held.clear();
  f.heldEnd = 0;
  return 0;
}

H5FD_t* openFile(const char* name, unsigned flags, hid_t, haddr_t maxaddr) {
  if (!name || !*name || maxaddr == 0 || maxaddr == HADDR_UNDEF) return nullptr;
  int o = (flags & H5F_ACC_RDWR) ? O_RDWR : O_RDONLY;
  if (flags & H5F_ACC_TRUNC) o |= O_TRUNC;
  if (flags & H5F_ACC_CREAT) o |= O_CREAT;
  if (flags & H5F_ACC_EXCL) o |= O_EXCL;
  const int fd = ::open(name, o | O_CLOEXEC, 0666);
  if (fd < 0) {
    fail(name, errno);
    return nullptr;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    fail(name, errno);
    ::close(fd);
    return nullptr;
  }
  auto* f = new (std::nothrow) OrderedFile();
  if (!f) {
    ::close(fd);
    return nullptr;
  }
  f->fd = fd;
  f->device = st.st_dev;
  f->inode = st.st_ino;
  f->diskEnd = haddr_t(st.st_size);
  return &f->pub;
}

herr_t closeFile(H5FD_t* file) {
  OrderedFile* f = of(file);
  const bool wasBroken = f->broken;
  herr_t r = 0;
  try {
    r = commit(*f);
  } catch (...) {
    r = -1;
  }
  // Never a failure for HDF5 (see `broken`): recorded for File::close.
  if (r < 0 && !wasBroken) recordCloseError(f->brokenWhy);
  if (::close(f->fd) != 0 && r == 0)
    recordCloseError(std::string("closing: ") + std::strerror(errno));
  delete f;
  return 0;
}

int compare(const H5FD_t* a, const H5FD_t* b) {
  const OrderedFile *x = of(a), *y = of(b);
  if (x->device != y->device) return x->device < y->device ? -1 : 1;
  if (x->inode != y->inode) return x->inode < y->inode ? -1 : 1;
  return 0;
}

herr_t query(const H5FD_t*, unsigned long* flags) {
  // No metadata accumulator: every metadata write must reach this driver
  // with its own address, to be held and ordered.
  if (flags)
    *flags = H5FD_FEAT_AGGREGATE_METADATA | H5FD_FEAT_AGGREGATE_SMALLDATA |
             H5FD_FEAT_POSIX_COMPAT_HANDLE | H5FD_FEAT_DATA_SIEVE;
  return 0;
}

haddr_t getEoa(const H5FD_t* file, H5FD_mem_t) {
  return of(file)->eoa;
}

herr_t setEoa(H5FD_t* file, H5FD_mem_t, haddr_t addr) {
  of(file)->eoa = addr;
  return 0;
}

haddr_t getEof(const H5FD_t* file, H5FD_mem_t) {
  const OrderedFile* f = of(file);
  return std::max(f->diskEnd, f->heldEnd);
}

herr_t getHandle(H5FD_t* file, hid_t, void** handle) {
  if (!handle) return -1;
  *handle = &of(file)->fd;
  return 0;
}

herr_t readAt(H5FD_t* file, H5FD_mem_t, hid_t, haddr_t addr, size_t size, void* buffer) {
  OrderedFile* f = of(file);
  auto* out = static_cast<unsigned char*>(buffer);
  std::size_t done = 0;
  while (done < size) {
    const ssize_t r = ::pread(f->fd, out + done, size - done, off_t(addr + done));
    if (r < 0) {
      if (errno == EINTR) continue;
      return fail("reading", errno);
    }
    if (r == 0) break; // past the end of the file: zeros, as the POSIX driver gives
    done += std::size_t(r);
  }
  std::fill(out + done, out + size, 0);
  // What is held is newer than what is on disk.
  const haddr_t end = addr + size;
  for (const auto& h : f->held) {
    const haddr_t a = std::max(addr, h.addr), b = std::min(end, h.addr + haddr_t(h.bytes.size()));
    if (a < b) std::memcpy(out + (a - addr), h.bytes.data() + (a - h.addr), std::size_t(b - a));
  }
  return 0;
}

herr_t writeAt(H5FD_t* file, H5FD_mem_t type, hid_t, haddr_t addr, size_t size,
               const void* buffer) {
  OrderedFile* f = of(file);
  const auto* p = static_cast<const unsigned char*>(buffer);
  if (f->broken) return 0; // dropped; the next flush fails (see `broken`)
  if (type == H5FD_MEM_DRAW) {
    // Raw data goes out at once: nothing points to a chunk before the
    // metadata that does is written.
    if (!writeAll(f->fd, addr, p, size)) {
      breakFile(*f, "writing data", errno);
      return 0;
    }
    f->diskEnd = std::max(f->diskEnd, addr + size);
    return 0;
  }
  try {
    f->held.push_back({addr, std::vector<unsigned char>(p, p + size)});
  } catch (...) {
    return fail("holding metadata", ENOMEM);
  }
  f->heldEnd = std::max(f->heldEnd, addr + size);
  return 0;
}

herr_t flushFile(H5FD_t* file, hid_t, hbool_t closing) {
  OrderedFile* f = of(file);
  const bool wasBroken = f->broken;
  herr_t r = -1;
  try {
    r = commit(*f);
  } catch (...) {
    breakFile(*f, "writing metadata", ENOMEM);
  }
  if (r >= 0 || !closing) return r;
  if (!wasBroken) recordCloseError(f->brokenWhy);
  return 0; // a close must succeed for HDF5 (see `broken`)
}

herr_t truncateFile(H5FD_t* file, hid_t, hbool_t closing) {
  OrderedFile* f = of(file);
  const bool wasBroken = f->broken;
  // While the file is open it is only ever extended: a shorter file could
  // cut what the superblock on disk still counts as allocated. At the close
  // everything is written first, then the unused end goes.
  if (closing || f->broken) {
    herr_t r = -1;
    try {
      r = commit(*f);
    } catch (...) {
      breakFile(*f, "writing metadata", ENOMEM);
    }
    if (r < 0) {
      if (!closing) return r;
      if (!wasBroken) recordCloseError(f->brokenWhy);
      return 0; // a close must succeed for HDF5 (see `broken`)
    }
  }
  if (f->broken) return closing ? 0 : failBroken(*f);
  if (f->diskEnd < f->eoa || (closing && f->diskEnd != f->eoa)) {
    if (::ftruncate(f->fd, off_t(f->eoa)) != 0) {
      breakFile(*f, "setting the file's size", errno);
      if (!closing) return failBroken(*f);
      recordCloseError(f->brokenWhy);
      return 0;
    }
    f->diskEnd = f->eoa;
  }
  return 0;
}

herr_t noLock(H5FD_t*, hbool_t) {
  return 0;
}
herr_t noUnlock(H5FD_t*) {
  return 0;
}

H5FD_class_t makeClass() {
  H5FD_class_t c;
  std::memset(&c, 0, sizeof c);
  c.name = "vedo-ordered";
  c.maxaddr = haddr_t(1) << 62;
  c.fc_degree = H5F_CLOSE_WEAK;
  c.open = openFile;
  c.close = closeFile;
  c.cmp = compare;
  c.query = query;
  c.get_eoa = getEoa;
  c.set_eoa = setEoa;
  c.get_eof = getEof;
  c.get_handle = getHandle;
  c.read = readAt;
  c.write = writeAt;
  c.flush = flushFile;
  c.truncate = truncateFile;
  c.lock = noLock;
  c.unlock = noUnlock;
  // Metadata and raw data from separate free lists, as the POSIX driver.
  const H5FD_mem_t map[H5FD_MEM_NTYPES] = H5FD_FLMAP_DICHOTOMY;
  std::copy(map, map + H5FD_MEM_NTYPES, c.fl_map);
  return c;
}

} // namespace

hid_t orderedDriver() {
  static std::once_flag once;
  static hid_t id = H5I_INVALID_HID;
  static const H5FD_class_t cls = makeClass();
  std::call_once(once, [] { id = H5FDregister(&cls); });
  return id;
}

std::string takeOrderedCloseError() {
  std::lock_guard<std::mutex> lock(closeErrorMutex());
  std::string e;
  e.swap(closeError());
  return e;
}

void setOrderedWriteHook(std::function<void(std::size_t)> hook) {
  writeHook() = std::move(hook);
}

} // namespace vedo::host::h5
