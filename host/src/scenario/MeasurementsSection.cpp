// `measurements:` -> MeasurementSpec per named entry: {type: <registered>, <its params>}.
#include "scenario/Sections.hpp"

namespace vedo::host::scenario {

void readMeasurements(Context& c, const Entry& e) {
  const MapView all(e, {}, "a map of measurement name -> {type: ..., params}");
  for (const Entry& item : all.entries()) {
    const MapView m(item, {}, "{type: <measurement>, <its parameters>}");
    MeasurementSpec s;
    s.name = item.key;
    s.loc = item.loc;
    const Entry& type = m.require("type", "the measurement's name (see `vedo-sim plugins`)");
    s.type = text(type, "a measurement name");
    s.typeLoc = type.loc;
    c.registry.measurement(s.type, type.loc);
    s.params = rawParams(m, {"type"});
    c.world.measurements.push_back(std::move(s));
  }
}

} // namespace vedo::host::scenario
