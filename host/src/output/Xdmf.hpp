// The XDMF sidecar that lets ParaView and VisIt open a result file: an XML
// description of the frames in the .h5 (ECOSYSTEM §1.3). It holds no data,
// only HyperSlab references into /frames and /static, so it is cheap to
// regenerate whenever frames are added.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vedo::host {

struct XdmfFrame {
  double time = 0;
  std::uint64_t step = 0;
  std::uint64_t contactOffset = 0, contactCount = 0; // rows of /contacts/* (if written)
};

// The whole sidecar for `frames` of `bodies` bodies stored in the HDF5 file
// `h5Name` (a path relative to the sidecar, normally the basename), and
// `moreGrids` (the walls' collection) after the bodies'.
std::string xdmfText(const std::string& h5Name, std::uint64_t bodies,
                     const std::vector<XdmfFrame>& frames, const std::string& moreGrids = {});

// The contact network sidecar: per frame, one line (Polyline cell) per contact
// between the two bodies' positions, with the force, normal, overlap and
// group as cell data; `contacts` is the total rows of /contacts/*. Frames
// without contacts are left out (a grid of zero cells is not valid XDMF).
std::string xdmfContactsText(const std::string& h5Name, std::uint64_t bodies,
                             std::uint64_t contacts, const std::vector<XdmfFrame>& frames);

// Writes `text` to `path` through a temporary beside it and a rename, so a
// reader (or a crash) sees either the old file or the new one, never half.
void writeFileAtomically(const std::string& path, const std::string& text);

} // namespace vedo::host
