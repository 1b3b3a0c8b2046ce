#include "view/ViewerPage.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace vedo::host {

namespace {

// page.html, embedded at build time (host/CMakeLists.txt).
const char* kPage =
#include "ViewerTemplate.inc"
    ;

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "the page reads the arrays as little-endian Float32Array / Uint32Array");

template <class T> std::string base64(const std::vector<T>& v) {
  static const char* abc = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const auto* p = reinterpret_cast<const unsigned char*>(v.data());
  const std::size_t n = v.size() * sizeof(T);
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  std::size_t k = 0;
  for (; k + 2 < n; k += 3) {
    const std::uint32_t w = (std::uint32_t(p[k]) << 16) | (std::uint32_t(p[k + 1]) << 8) | p[k + 2];
    out += abc[w >> 18];
    out += abc[(w >> 12) & 63];
    out += abc[(w >> 6) & 63];
    out += abc[w & 63];
  }
  if (k < n) {
    const std::uint32_t w =
        (std::uint32_t(p[k]) << 16) | (k + 1 < n ? std::uint32_t(p[k + 1]) << 8 : 0);
    out += abc[w >> 18];
    out += abc[(w >> 12) & 63];
    out += k + 1 < n ? abc[(w >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", std::isfinite(v) ? v : 0.0);
  return buf;
}

template <class T> std::string list(const std::vector<T>& v) {
  std::string out = "[";
  for (std::size_t k = 0; k < v.size(); ++k) out += (k ? "," : "") + number(double(v[k]));
  return out + "]";
}

void replaceOnce(std::string& page, const std::string& mark, const std::string& with) {
  const auto at = page.find(mark);
  if (at == std::string::npos) throw std::logic_error("viewer template lacks " + mark);
  page.replace(at, mark.size(), with);
}

// A script's text may not contain "</script" (it would end the block).
std::string inlineScript(std::string js) {
  for (std::size_t at = 0; (at = js.find("</script", at)) != std::string::npos; at += 2)
    js.replace(at, 2, "<\\/");
  return js;
}

} // namespace

std::string scriptSafeJson(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\' || c < 0x20 || c == '<' || c == '>' || c == '&' || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += char(c);
    }
  }
  return out + "\"";
}

void writeViewerPage(std::ostream& out, const ResultScene& s, const std::string& threeJs,
                     const std::string& orbitControlsJs, const std::string& colour) {
  // A flat scene (the colloids' plane) is seen from its normal; any other
  // from an oblique eye, z up.
  const bool flat = s.extent > 0 && s.wallVertices == 0 && [&] {
    float lo = 1e30f, hi = -1e30f;
    for (std::size_t k = 2; k < s.position.size(); k += 3)
      if (std::isfinite(s.position[k])) {
        lo = std::min(lo, s.position[k]);
        hi = std::max(hi, s.position[k]);
      }
    return !(hi - lo > 0.05 * s.extent);
  }();
  std::ostringstream d;
  d << "{\"file\":" << scriptSafeJson(s.file) << ",\"bodies\":" << s.bodies
    << ",\"fileFrames\":" << s.fileFrames << ",\"frames\":" << list(s.frames)
    << ",\"time\":" << list(s.time) << ",\"extent\":" << number(s.extent)
    << ",\"eye\":" << (flat ? "[0,0,1]" : "[1.0,-1.6,0.9]")
    << ",\"up\":" << (flat ? "[0,1,0]" : "[0,0,1]") << ",\"colour\":" << scriptSafeJson(colour)
    << ",\"groupNames\":[";
  for (std::size_t k = 0; k < s.groupNames.size(); ++k)
    d << (k ? "," : "") << scriptSafeJson(s.groupNames[k]);
  d << "],\"radius\":\"" << base64(s.radius) << "\",\"group\":\"" << base64(s.group)
    << "\",\"position\":\"" << base64(s.position) << "\",\"speed\":\"" << base64(s.speed)
    << "\",\"wallVertices\":" << s.wallVertices << ",\"triangles\":\"" << base64(s.triangles)
    << "\",\"wallPoints\":\"" << base64(s.wallPoints) << "\",\"wallBlock\":" << list(s.wallBlock)
    << "}";
  std::string page = kPage;
  replaceOnce(page, "/*VEDO_DATA*/", d.str());
  replaceOnce(page, "/*VEDO_THREE*/", inlineScript(threeJs));
  replaceOnce(page, "/*VEDO_CONTROLS*/", inlineScript(orbitControlsJs));
  out << page;
}

} // namespace vedo::host
