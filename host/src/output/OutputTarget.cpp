#include "output/OutputTarget.hpp"

#include "vedo/Error.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace vedo::host {

std::string sidecarPath(const std::string& path, const std::string& suffix) {
  const auto slash = path.find_last_of('/');
  const auto dot = path.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) {
    return path.substr(0, dot) + suffix + ".xmf";
  }
  return path + suffix + ".xmf";
}

std::vector<std::string> outputFiles(const std::string& path) {
  const std::string xmf = sidecarPath(path), contacts = sidecarPath(path, "-contacts");
  return {path, xmf, contacts, path + ".partial", xmf + ".tmp", contacts + ".tmp"};
}

std::string singleTemporary(const std::string& path) {
  return path + ".tmp";
}

namespace {

const char* kindOf(const struct stat& s) {
  if (S_ISDIR(s.st_mode)) return "a folder";
  if (S_ISCHR(s.st_mode)) return "a character device";
  if (S_ISBLK(s.st_mode)) return "a block device";
  if (S_ISFIFO(s.st_mode)) return "a named pipe";
  if (S_ISSOCK(s.st_mode)) return "a socket";
  return "not a regular file";
}

} // namespace

void checkOutputTarget(const OutputTarget& t) {
  const auto fail = [&](const std::string& msg) { throw InputError(t.where, msg); };
  if (t.path.empty()) fail("the output file name is empty");
  const fs::path dir =
      fs::path(t.path).parent_path().empty() ? fs::path(".") : fs::path(t.path).parent_path();
  struct stat ds {};
  if (::stat(dir.c_str(), &ds) != 0)
    fail("the output folder '" + dir.string() + "' does not exist (" + std::strerror(errno) + ")");
  if (!S_ISDIR(ds.st_mode)) fail("the output folder '" + dir.string() + "' is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    fail("the output folder '" + dir.string() + "' is not writable (" + std::strerror(errno) + ")");
  // The inputs by device and inode: another spelling or a link is the same file.
  std::vector<std::pair<std::string, struct stat>> inputs;
  for (const auto& in : t.inputs) {
    struct stat s {};
    if (!in.empty() && ::stat(in.c_str(), &s) == 0) inputs.push_back({in, s});
  }
  const bool result = t.kind == OutputTarget::Kind::Result;
  const auto files =
      result ? outputFiles(t.path) : std::vector<std::string>{t.path, singleTemporary(t.path)};
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string& f = files[k];
    const bool temporary = k >= (result ? 3u : 1u);
    struct stat ls {
    }, s{};
    if (::lstat(f.c_str(), &ls) != 0) continue; // not there: fine
    const bool link = S_ISLNK(ls.st_mode);
    const bool resolves = ::stat(f.c_str(), &s) == 0;
    if (resolves)
      for (const auto& [name, in] : inputs)
        if (in.st_dev == s.st_dev && in.st_ino == s.st_ino)
          fail("the output '" + f + "' is the run's input '" + name +
               "'; choose another output file (" + t.hint + ")");
    // A temporary of ours left by a killed run is replaced (a link is
    // removed, not followed); anything else under that name is refused.
    if (temporary) {
      if (!link && !S_ISREG(ls.st_mode))
        fail("'" + f + "' (a temporary of the output) is " + kindOf(ls) + "; remove it");
      continue;
    }
    if (resolves && !S_ISREG(s.st_mode))
      fail("the output '" + f + "' is " + (link ? "a symbolic link to " : "") + kindOf(s) +
           "; the output must be a regular file");
    if (!link && !S_ISREG(ls.st_mode))
      fail("the output '" + f + "' is " + kindOf(ls) + "; the output must be a regular file");
    if (!t.overwrite)
      fail("the output '" + f +
           "' exists; give --overwrite to replace it, or choose another output file (" + t.hint +
           ")");
  }
}

void removeStaleTemporary(const std::string& path) {
  struct stat ls {};
  if (::lstat(path.c_str(), &ls) != 0) return;
  if (!S_ISREG(ls.st_mode) && !S_ISLNK(ls.st_mode))
    throw std::runtime_error("'" + path + "' (a temporary of the output) is " + kindOf(ls) +
                             "; remove it");
  if (::unlink(path.c_str()) != 0 && errno != ENOENT)
    throw std::runtime_error("cannot remove the stale temporary '" + path +
                             "': " + std::strerror(errno));
}

void renameInto(const std::string& from, const std::string& to, bool replace) {
  const auto fail = [&](int err) {
    throw std::runtime_error("cannot rename " + from + " to " + to + ": " +
                             (err == EEXIST ? std::string("the file exists (give --overwrite to "
                                                          "replace it)")
                                            : std::string(std::strerror(err))));
  };
  if (replace) {
    struct stat s {};
    if (::stat(to.c_str(), &s) == 0 && !S_ISREG(s.st_mode))
      throw std::runtime_error("cannot replace " + to + ": it is " + kindOf(s));
    if (std::rename(from.c_str(), to.c_str()) != 0) fail(errno);
    return;
  }
#if defined(RENAME_NOREPLACE)
  if (::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return;
  if (errno != EINVAL && errno != ENOSYS && errno != ENOTSUP) fail(errno);
#endif
  // A file system without the flag: a hard link never replaces either.
  if (::link(from.c_str(), to.c_str()) != 0) fail(errno);
  ::unlink(from.c_str());
}

void writeFileAtomically(const std::string& path, const std::string& text, bool replace) {
  const std::string tmp = singleTemporary(path);
  removeStaleTemporary(tmp);
  const auto fail = [&](const char* what) {
    const std::string msg = std::string(what) + " " + tmp + ": " + std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(msg);
  };
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + tmp + ": " + std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t k = ::write(fd, text.data() + done, text.size() - done);
    if (k < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("cannot write");
    }
    done += std::size_t(k);
  }
  if (::close(fd) != 0) fail("cannot close");
  try {
    renameInto(tmp, path, replace);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
}

} // namespace vedo::host
