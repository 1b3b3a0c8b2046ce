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
  // A result (the .h5, its sidecars and their temporaries) or a single file
  // written through one temporary (a page of `vedo-sim view`).
  enum class Kind { Result, Single } kind = Kind::Result;
  std::string hint = "system.output.file or --output"; // how to choose another name
};

// <base>.xmf and <base>-contacts.xmf beside `path` (the XDMF sidecars).
std::string sidecarPath(const std::string& path, const std::string& suffix = "");

// The result file, its two sidecars and the temporaries they are built in.
std::vector<std::string> outputFiles(const std::string& path);

// The temporary a single output file is built in before it is renamed.
std::string singleTemporary(const std::string& path);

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

// Writes `text` to `path` through a temporary beside it and a rename, so a
// reader (or a crash) sees either the old file or the new one, never half.
// Without replace an existing `path` is left alone and the call throws.
void writeFileAtomically(const std::string& path, const std::string& text, bool replace = true);

} // namespace vedo::host
