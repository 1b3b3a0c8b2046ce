#include "output/Xdmf.hpp"
#include "output/OutputTarget.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

namespace vedo::host {

std::string xmlEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
    case '&':
      out += "&amp;";
      break;
    case '<':
      out += "&lt;";
      break;
    case '>':
      out += "&gt;";
      break;
    case '"':
      out += "&quot;";
      break;
    case '\'':
      out += "&apos;";
      break;
    default:
      out += c;
    }
  }
  return out;
}

std::string xmlNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

namespace {

struct Writer {
  std::string out;
  std::string h5;   // escaped file name
  std::string n, t; // body and frame counts as text

  // Frame `frame` of the [T, N, width] dataset `path`.
  void slab(const std::string& indent, std::uint64_t frame, const char* path, int width) {
    const std::string w = std::to_string(width);
    out += indent + "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" + n + " " + w +
           "\" Type=\"HyperSlab\">\n";
    out += indent + " <DataItem Dimensions=\"3 3\" Format=\"XML\">" + std::to_string(frame) +
           " 0 0 1 1 1 1 " + n + " " + w + "</DataItem>\n";
    out += indent + " <DataItem Dimensions=\"" + t + " " + n + " " + w +
           "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + h5 + ":" + path +
           "</DataItem>\n";
    out += indent + "</DataItem>\n";
  }

  // Rows [first, first + count) of the [M, width] dataset `path`.
  void rows(const std::string& indent, std::uint64_t first, std::uint64_t count, const char* path,
            int width, const char* type, int precision, const std::string& total) {
    const std::string w = std::to_string(width), c = std::to_string(count);
    const std::string dims = width > 1 ? c + " " + w : c;
    out += indent + "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" + dims +
           "\" Type=\"HyperSlab\">\n";
    if (width > 1)
      out += indent + " <DataItem Dimensions=\"3 2\" Format=\"XML\">" + std::to_string(first) +
             " 0 1 1 " + c + " " + w + "</DataItem>\n";
    else
      out += indent + " <DataItem Dimensions=\"3 1\" Format=\"XML\">" + std::to_string(first) +
             " 1 " + c + "</DataItem>\n";
    out += indent + " <DataItem Dimensions=\"" + (width > 1 ? total + " " + w : total) +
           "\" NumberType=\"" + type + "\" Precision=\"" + std::to_string(precision) +
           "\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>\n";
    out += indent + "</DataItem>\n";
  }

  void cellAttribute(const char* name, const char* kind, const XdmfFrame& f, const char* path,
                     int width, const char* type, int precision, const std::string& total) {
    out += "   <Attribute Name=\"" + std::string(name) + "\" AttributeType=\"" + kind +
           "\" Center=\"Cell\">\n";
    rows("    ", f.contactOffset, f.contactCount, path, width, type, precision, total);
    out += "   </Attribute>\n";
  }

  void staticAttribute(const char* name, const char* path, const char* type, int precision) {
    out += "   <Attribute Name=\"" + std::string(name) +
           "\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    out += "    <DataItem Dimensions=\"" + n + "\" NumberType=\"" + type + "\" Precision=\"" +
           std::to_string(precision) + "\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>\n";
    out += "   </Attribute>\n";
  }

  void vectorAttribute(const char* name, std::uint64_t frame, const char* path) {
    out += "   <Attribute Name=\"" + std::string(name) +
           "\" AttributeType=\"Vector\" Center=\"Node\">\n";
    slab("    ", frame, path, 3);
    out += "   </Attribute>\n";
  }
};

} // namespace

std::string xdmfText(const std::string& h5Name, std::uint64_t bodies,
                     const std::vector<XdmfFrame>& frames, const XdmfNames& names,
                     const std::string& moreGrids) {
  // Field data (Center="Grid"): one array per name, its value the index.
  std::string table;
  for (const auto& [kind, list] :
       {std::pair<const char*, const std::vector<std::string>*>{"group", &names.groups},
        {"model", &names.models},
        {"shape", &names.shapes}})
    for (std::size_t k = 0; k < list->size(); ++k)
      table += "   <Attribute Name=\"" + xmlEscape(std::string(kind) + ": " + (*list)[k]) +
               "\" AttributeType=\"Scalar\" Center=\"Grid\">\n    <DataItem Dimensions=\"1\" "
               "NumberType=\"Int\" Precision=\"4\" Format=\"XML\">" +
               std::to_string(k) + "</DataItem>\n   </Attribute>\n";
  Writer x;
  x.h5 = xmlEscape(h5Name);
  x.n = std::to_string(bodies);
  x.t = std::to_string(frames.size());
  x.out.reserve(512 + frames.size() * 2600);
  x.out += "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  x.out += "<Xdmf Version=\"2.0\">\n <Domain>\n";
  x.out += "  <Grid Name=\"bodies\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::uint64_t f = 0; f < frames.size(); ++f) {
    x.out += "  <Grid Name=\"step_" + std::to_string(frames[f].step) + "\" GridType=\"Uniform\">\n";
    x.out += "   <Time Value=\"" + xmlNumber(frames[f].time) + "\"/>\n";
    // Polyvertex without connectivity: the points are the cells, in order.
    x.out += "   <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + x.n +
             "\" NodesPerElement=\"1\"/>\n";
    x.out += "   <Geometry GeometryType=\"XYZ\">\n";
    x.slab("    ", f, "/frames/position", 3);
    x.out += "   </Geometry>\n";
    x.staticAttribute("radius", "/static/radius", "Float", 8);
    // ParaView's glyph sphere has radius 0.5: scale by diameter, factor 1.
    x.staticAttribute("diameter", "/static/diameter", "Float", 8);
    // Int, not UInt: the Xdmf3 readers have no unsigned 64-bit type.
    x.staticAttribute("id", "/static/id", "Int", 8);
    x.staticAttribute("group", "/static/group", "UInt", 4);
    x.staticAttribute("model", "/static/model", "UInt", 4);
    x.staticAttribute("shape", "/static/shape", "UInt", 4);
    x.vectorAttribute("velocity", f, "/frames/velocity");
    x.vectorAttribute("angular_velocity", f, "/frames/angular_velocity");
    // The quaternion (w, x, y, z) as a 4-component point array, for glyph
    // orientation (e.g. a Python Calculator to a rotation, or TensorGlyph).
    x.out += "   <Attribute Name=\"orientation\" AttributeType=\"Matrix\" Center=\"Node\">\n";
    x.slab("    ", f, "/frames/orientation", 4);
    x.out += "   </Attribute>\n";
    x.out += table;
    x.out += "  </Grid>\n";
  }
  x.out += "  </Grid>\n" + moreGrids + " </Domain>\n</Xdmf>\n";
  return std::move(x.out);
}

std::string xdmfContactsText(const std::string& h5Name, std::uint64_t lineNodes,
                             std::uint64_t contacts, const std::vector<XdmfFrame>& frames) {
  Writer x;
  x.h5 = xmlEscape(h5Name);
  x.t = std::to_string(frames.size());
  const std::string m = std::to_string(contacts), k = std::to_string(lineNodes);
  x.out += "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  x.out += "<Xdmf Version=\"2.0\">\n <Domain>\n";
  x.out += "  <Grid Name=\"contacts\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::uint64_t f = 0; f < frames.size(); ++f) {
    const XdmfFrame& fr = frames[f];
    if (fr.contactCount == 0) continue;
    const std::string c = std::to_string(fr.contactCount), c2 = std::to_string(2 * fr.contactCount);
    // Two grids of one line per contact, with the same cell data: the half
    // from the first body's centre to the contact point, and the half from
    // the point (seen from the second body) to its centre (/contacts/ends).
    x.out += "  <Grid Name=\"step_" + std::to_string(fr.step) +
             "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
    x.out += "   <Time Value=\"" + xmlNumber(fr.time) + "\"/>\n";
    for (int half = 0; half < 2; ++half) {
      x.out +=
          "  <Grid Name=\"" + std::string(half ? "second" : "first") + "\" GridType=\"Uniform\">\n";
      x.out += "   <Topology TopologyType=\"Polyline\" NumberOfElements=\"" + c +
               "\" NodesPerElement=\"2\">\n";
      x.rows("    ", 0, fr.contactCount, "/contacts/line_nodes", 2, "Int", 8, k);
      x.out += "   </Topology>\n";
      x.out += "   <Geometry GeometryType=\"XYZ\">\n";
      x.out +=
          "    <DataItem ItemType=\"HyperSlab\" Dimensions=\"" + c2 + " 3\" Type=\"HyperSlab\">\n";
      x.out += "     <DataItem Dimensions=\"3 3\" Format=\"XML\">" +
               std::to_string(fr.contactOffset) + " " + (half ? "2" : "0") + " 0 1 1 1 " + c +
               " 2 3</DataItem>\n";
      x.out += "     <DataItem Dimensions=\"" + m +
               " 4 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + x.h5 +
               ":/contacts/ends</DataItem>\n";
      x.out += "    </DataItem>\n   </Geometry>\n";
      x.cellAttribute("force", "Vector", fr, "/contacts/force", 3, "Float", 8, m);
      x.cellAttribute("normal", "Vector", fr, "/contacts/normal", 3, "Float", 8, m);
      x.cellAttribute("overlap", "Scalar", fr, "/contacts/overlap", 1, "Float", 8, m);
      x.cellAttribute("group", "Scalar", fr, "/contacts/group", 1, "UInt", 4, m);
      x.out += "  </Grid>\n";
    }
    x.out += "  </Grid>\n";
  }
  x.out += "  </Grid>\n </Domain>\n</Xdmf>\n";
  return std::move(x.out);
}

} // namespace vedo::host
