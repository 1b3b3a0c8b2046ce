// The scenario reader and every assembly check (`vedo-sim check`) on
// arbitrary text: any input either reads or fails with a vedo::Error; no
// crash, leak, undefined behaviour, hang or unbounded allocation.
#include "FuzzSupport.hpp"
#include "scenario/ScenarioReader.hpp"
#include "vedo/Error.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vedo::Registry& reg = vedo::fuzz::registry();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    // At most 20 000 bodies: the reader's own limit (1e7) is for machines,
    // not for a fuzzer's memory budget.
    const vedo::DOWorld w =
        vedo::host::readScenarioText(text, "fuzz.yaml", vedo::fuzz::scratchDir(), reg, 20000);
    vedo::validate(w, reg);
  } catch (const vedo::Error&) {
  }
  return 0;
}
