// The files a run writes, checked before any work is done: a result never
// replaces an existing file unless asked (--overwrite), never anything but a
// regular file (a device node, a folder, a link to one), and never one of the
// run's own inputs (the scenario, the file a restart reads) under whatever
// name it is reached (same device and inode).
#pragma once

#include "vedo/Types.hpp"

#include <string>
#include <vector>

namespace vedo::host {

struct OutputTarget {
  std::string path;                // the result file (.h5)
  bool overwrite = false;          // --overwrite: existing regular files may be replaced
  std::vector<std::string> inputs; // files the run reads: never written, even with overwrite
  SourceLoc where;                 // where the name comes from (output.file, or --output)
};

// <base>.xmf and <base>-contacts.xmf beside `path` (the XDMF sidecars).
std::string sidecarPath(const std::string& path, const std::string& suffix = "");

// The result file, its two sidecars and the temporaries they are built in.
std::vector<std::string> outputFiles(const std::string& path);

// Throws InputError at t.where when the run may not write its files: the
// folder is missing or not writable, a file exists (without overwrite), is
// not a regular file, or is one of the inputs.
void checkOutputTarget(const OutputTarget& t);

// Removes a temporary of ours left by a killed run, so that it can be
// created afresh with O_EXCL; refuses (throws) if it is not a regular file
// or a symbolic link (a link is removed, never followed).
void removeStaleTemporary(const std::string& path);

// rename(from, to) that fails instead of replacing an existing `to`
// (renameat2 RENAME_NOREPLACE; link + unlink where the file system lacks it).
// With replace, `to` may be an existing regular file (or a link, which is
// replaced itself), never anything else. Throws std::runtime_error.
void renameInto(const std::string& from, const std::string& to, bool replace);

} // namespace vedo::host
