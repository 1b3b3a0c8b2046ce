// `vedo-sim view RESULT.h5`: a self-contained HTML page of a result, for a
// quick look without ParaView. The result file is read as untrusted input
// (view/ResultScene.hpp); the page is written like any output: never over an
// existing file without --overwrite, never over the result itself.
#include "output/OutputTarget.hpp"
#include "run/Commands.hpp"
#include "view/ResultScene.hpp"
#include "view/ViewerPage.hpp"

#include "vedo/Error.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace vedo::host {

namespace {

// Each array of a page is at most this many floats in all (2^23 floats,
// a page of about 45 MB): enough for 40 000 bodies at 50 frames.
constexpr std::size_t kMaxFloats = std::size_t(1) << 23;

std::string readScript(const char* path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in || s.str().empty())
    throw InputError(SourceLoc{path, 0, 0},
                     std::string("vedo-sim view needs ") + what +
                         " from three.js (Debian: libjs-three); it cannot be read here");
  return s.str();
}

std::string defaultPage(const std::string& result) {
  const auto slash = result.find_last_of('/');
  const auto dot = result.find_last_of('.');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash))
    return result.substr(0, dot) + ".html";
  return result + ".html";
}

} // namespace

int viewCommand(const Options& o) {
  if (o.colour != "speed" && o.colour != "radius" && o.colour != "group")
    throw InputError(SourceLoc{"--colour", 0, 0},
                     "--colour takes speed, radius or group, not '" + o.colour + "'");
  OutputTarget t;
  t.path = o.output.empty() ? defaultPage(o.scenario) : o.output;
  t.overwrite = o.overwrite;
  t.inputs = {o.scenario};
  t.where = o.output.empty() ? SourceLoc{o.scenario + " (its default page; or give --output)", 0, 0}
                             : SourceLoc{"--output", 0, 0};
  t.kind = OutputTarget::Kind::Single;
  t.hint = "--output";
  checkOutputTarget(t);
  const ResultScene scene = readResultScene(o.scenario, std::size_t(o.frames), kMaxFloats);
  std::ostringstream page;
  writeViewerPage(page, scene, readScript(VEDO_THREE_JS, "three.min.js"),
                  readScript(VEDO_ORBIT_CONTROLS_JS, "OrbitControls.js"), o.colour);
  try {
    writeFileAtomically(t.path, page.str(), o.overwrite);
  } catch (const std::exception& e) {
    throw InputError(t.where, std::string("cannot write the page: ") + e.what());
  }
  if (!o.quiet)
    std::printf("view: %s (%zu bodies, %zu of %zu frames%s)\n", t.path.c_str(), scene.bodies,
                scene.frames.size(), scene.fileFrames, scene.wallVertices ? ", walls" : "");
  return kExitOk;
}

} // namespace vedo::host
