// The sensor-chain file (docs/hardware.md): YAML with the amplifier, the resistor network and
// the ADC, e.g. examples/sensors/bk4370_arduino.yaml (thesis §5.1 and Fig. 5.2).
#pragma once

#include <string>

#include "quell/hardware/sensor_chain.hpp"

namespace quell::hardware {

// Throws FileError "FILE:LINE:COLUMN: FIELD: message" for an unreadable file, invalid YAML, an
// unknown or missing key, a non-numeric or out-of-range value, and for what SensorChain rejects.
SensorChain read_sensor_chain(const std::string& path);
SensorChain parse_sensor_chain(const std::string& text, const std::string& file);

}  // namespace quell::hardware
