// A plugin built for a newer plugin ABI. The descriptor is written by hand
// (VEDO_PLUGIN would stamp the current ABI); the host must refuse it before
// calling registerAll, so "bad-abi-law" must never appear.
#include "FaultLaws.hpp"
#include "vedo/Plugin.hpp"

namespace {
void registerAll(vedo::Registrar& r) {
  r.addSolver(vedo::faults::nullLaw("bad-abi-law"));
}
int entry(vedo::Registrar* r, char* err, std::size_t len) {
  return vedo::detail::guardedRegister(&registerAll, r, err, len);
}
const VedoPluginDescriptor descriptor{VEDO_PLUGIN_ABI + 1, "bad-abi", "1.0.0",
                                      VEDO_BUILD_FINGERPRINT, &entry};
const VedoPluginDescriptor* descriptorPtr() {
  return &descriptor;
}
} // namespace

BOOST_DLL_ALIAS(descriptorPtr, vedo_plugin)
