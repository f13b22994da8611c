// The chart as a block diagram in SVG: boxes with connector names, wires,
// runtime groups and run-sequence numbers, laid out left to right by data flow.
#pragma once

#include <string>

#include "runtime/port/port_model.hpp"

namespace fbc::port {

std::string draw_svg(const PortChart& c);

}  // namespace fbc::port
