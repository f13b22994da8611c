// PLCopen TC6 XML 2.01 (the interchange format of IEC 61131-3 tools: Beremiz,
// OpenPLC Editor, CODESYS ...): export of a chart, and import of FBD programs
// into chart files. The mapping is in docs/porting.md.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/diagnostics.hpp"
#include "engine/model.hpp"
#include "runtime/port/port_model.hpp"

namespace fbc::port {

// With the chart's document, sub-charts become function block POUs of their own (one per instance,
// as each instance has its own parameter values); without it, or where a sub-chart runs in more
// than one group, the chart is written flattened, as the compiler runs it, and *note says why.
std::string plcopen_export(const PortChart& c, const ChartDoc* doc = nullptr, std::string* note = nullptr);

// The DCC types the export gives an ST body (runtime/port/st/TYPE.st, FINITE the helper function),
// and a body's text as the file holds it. Throws nothing.
std::vector<std::string_view> st_body_types();
std::string_view st_body_source(std::string_view type);

struct PlcopenImportOptions {
  std::string chart_file = "chart.xml";  // name of the chart file; sub-charts are written beside it
  std::string program;                   // the program to import when no task names one
  std::string sampling = "10ms";         // its cycle when no task gives one (said as a warning)
  bool partial = false;                  // skip what cannot be mapped, each as a warning
  // The run sequence of an FBD body without executionOrderId: "auto" (the rule of the tool and
  // version that wrote the file, docs/porting.md), "file" (the file's order: Beremiz since
  // 2022-10-28, the OpenPLC Editor of 2024) or "sheet" (top to bottom, left to right: Beremiz before).
  std::string order = "auto";
};

// Where a line of a written file came from in the PLCopen file.
struct LineOrigin {
  int line = 0;
  SourceLoc from;
};

struct PlcopenImport {
  // The chart file first, then one file per user function block (sub-chart), by file name.
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::vector<LineOrigin>> origins;  // per file, ascending lines
};

// Reads a PLCopen project and writes its FBD programs as a chart (and sub-charts). Errors go to
// `diags` at the PLCopen file's line:column; the result is empty when there is any.
PlcopenImport plcopen_import(std::string_view xml, const std::string& path, const PlcopenImportOptions& options,
                             Diagnostics& diags);

}  // namespace fbc::port
