// The self-contained HTML page of `vedo-sim view`: page.html with three.js,
// its orbit controls and the scene (JSON with base64 float arrays) inlined,
// so that the page opens from a file anywhere, loading nothing.
#pragma once

#include "view/ResultScene.hpp"

#include <ostream>
#include <string>

namespace vedo::host {

// `colour`: the field the bodies are coloured by at first (speed, radius,
// group). Every string from the result file is escaped for a script block.
void writeViewerPage(std::ostream& out, const ResultScene& scene, const std::string& threeJs,
                     const std::string& orbitControlsJs, const std::string& colour);

// A string as a JSON literal that is also safe inside <script>: quotes,
// backslashes, control characters and < > & as \u escapes.
std::string scriptSafeJson(const std::string& text);

} // namespace vedo::host
