// Which file a run writes and where its name comes from (the scenario's
// `output.file` key with its line and column, --output, or the restart's
// default), found from a light read of the scenario before any plugin is
// loaded, so that `check` and `run` refuse a bad output before other work.
#pragma once

#include "output/OutputTarget.hpp"
#include "run/Commands.hpp"

namespace vedo::host {

OutputTarget chooseOutput(const Options& o);

} // namespace vedo::host
