#include "measurements/Measurements.hpp"

namespace vedo {

void registerBuiltinMeasurements(Registrar& r) {
  measurements::registerPlanePassage(r);
  measurements::registerExtent(r);
  measurements::registerGranularTemperature(r);
  measurements::registerGridAverage(r);
  measurements::registerPlaneFlux(r);
}

} // namespace vedo
