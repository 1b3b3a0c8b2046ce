// A plugin that claims another toolchain (old libstdc++ ABI). Its factories
// would not be safe to call, so the host must refuse it before registerAll.
#include "FaultLaws.hpp"
#include "vedo/Plugin.hpp"

namespace {
void registerAll(vedo::Registrar& r) {
  r.addSolver(vedo::faults::nullLaw("bad-fingerprint-law"));
}
int entry(vedo::Registrar* r, char* err, std::size_t len) {
  return vedo::detail::guardedRegister(&registerAll, r, err, len);
}
const VedoPluginDescriptor descriptor{
    VEDO_PLUGIN_ABI, "bad-fingerprint", "1.0.0",
    "gcc-1;cxx11abi=0;eigen=3.3.0;eigen_align=16;scalar=double;sizeof_contact=152", &entry};
const VedoPluginDescriptor* descriptorPtr() {
  return &descriptor;
}
} // namespace

BOOST_DLL_ALIAS(descriptorPtr, vedo_plugin)
