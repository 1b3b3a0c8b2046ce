// The XDMF sidecar that lets ParaView and VisIt open a result file: an XML
// description of the frames in the .h5 (ECOSYSTEM §1.3). It holds no data,
// only HyperSlab references into /frames and /static, so it is cheap to
// regenerate whenever frames are added.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vedo::host {

// Text for XML attribute values and numbers (shortest exact, %.17g), shared
// by the sidecars' writers.
std::string xmlEscape(const std::string& s);
std::string xmlNumber(double x);

struct XdmfFrame {
  double time = 0;
  std::uint64_t step = 0;
  std::uint64_t contactOffset = 0, contactCount = 0; // rows of /contacts/* (if written)
};

// The name tables of /static (group_names, model_names, shape_names): the
// sidecar shows each entry as a field-data array "group: grains" = 0, so that
// ParaView's Information panel and pvpython can map the point arrays group,
// model and shape to names.
struct XdmfNames {
  std::vector<std::string> groups, models, shapes;
};

// The whole sidecar for `frames` of `bodies` bodies stored in the HDF5 file
// `h5Name` (a path relative to the sidecar, normally the basename), and
// `moreGrids` (the walls' collection) after the bodies'.
std::string xdmfText(const std::string& h5Name, std::uint64_t bodies,
                     const std::vector<XdmfFrame>& frames, const XdmfNames& names = {},
                     const std::string& moreGrids = {});

// The contact network sidecar: per frame, a spatial collection of two grids
// with one line (Polyline cell) per contact each: the first body's centre to
// the contact point, and the point seen from the second body to its centre
// (/contacts/ends; a periodic contact so shows as two halves, a wall's half
// ends at the contact point), with the force, normal, overlap and group as
// cell data. `lineNodes` rows of /contacts/line_nodes exist, `contacts` rows
// of /contacts/*. Frames without contacts are left out (a grid of zero cells
// is not valid XDMF).
std::string xdmfContactsText(const std::string& h5Name, std::uint64_t lineNodes,
                             std::uint64_t contacts, const std::vector<XdmfFrame>& frames);

} // namespace vedo::host
