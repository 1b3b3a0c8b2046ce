// An HDF5 file driver (VFD) for result files that a killed process leaves
// readable. HDF5 writes a flush's metadata in an order of its own, the
// superblock (which holds the end of the file's allocated space) last: a
// process killed in between leaves an object header or a B-tree node on disk
// that points past that end, and a reader fails ("addr overflow"). This
// driver writes raw data at once, as the POSIX driver does, but holds the
// metadata until the flush and then writes it in an order where every
// prefix is a readable file that holds every frame of the flushes before:
//   1. blocks never written before (nothing on disk points to them yet);
//   2. the file extended to its new end of allocation;
//   3. blocks written before, as runs of nearby blocks in one write each,
//      in address order: first the superblock with what was made at the
//      start (object headers, which hold the extents, and B-tree roots, so
//      that a frame's extent and its chunks in a root change in one write),
//      then B-tree nodes made later, a parent before the node it split.
// Past a B-tree's first level, a kill between two runs can leave the newest
// frame's chunks in a node not yet written: that frame reads as fill values
// (the sidecar, written after the flush, never names it).
// The file format is unchanged: any reader opens it with the default driver.
// It holds against a killed process (a write system call is never torn);
// after a power loss the kernel may still write pages out of order.
#pragma once

#include <hdf5.h>

#include <cstddef>
#include <functional>
#include <string>

namespace vedo::host::h5 {

// The driver's id, registered on first use.
hid_t orderedDriver();

// A failure while a file of this driver was closed ("" if none), cleared
// by the call. Closing never fails for HDF5 itself: after a failed write
// (ENOSPC) the driver writes nothing more and HDF5 can release the file.
std::string takeOrderedCloseError();

// Tests only: called before each metadata write of a flush with its index in
// that flush (a test ends the process there to see what a kill leaves).
void setOrderedWriteHook(std::function<void(std::size_t)> hook);

} // namespace vedo::host::h5
