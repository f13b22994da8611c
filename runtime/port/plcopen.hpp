// PLCopen XML (IEC 61131-10, TC6 XML 2.01): export of a chart, and import back
// into a chart file. The mapping is in docs/porting.md.
#pragma once

#include <string>
#include <string_view>

#include "engine/diagnostics.hpp"
#include "runtime/port/port_model.hpp"

namespace fbc::port {

std::string plcopen_export(const PortChart& c);

// Reads a PLCopen file written by plcopen_export (or shaped like it) and returns the chart XML;
// empty with errors in `diags` (at the PLCopen file's line:column) when it cannot.
std::string plcopen_import(std::string_view xml, const std::string& path, Diagnostics& diags);

}  // namespace fbc::port
