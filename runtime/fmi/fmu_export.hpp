// runtime/fmi: a chart as an FMI 2.0 co-simulation FMU for Linux x86-64 (docs/fmi.md): the export
// (modelDescription.xml, the archive), the variables both sides share (fmu_model.hpp), and the
// FMU's own binary (fmu_slave.cpp, built into libfbchart_fmu.so, not into fbchart).
// May use runtime/io and engine.
#pragma once

#include <string>
#include <vector>

#include "engine/compiled_chart.hpp"
#include "engine/model.hpp"

namespace fbc::fmi {

struct FmuExportOptions {
  std::vector<std::string> locals;  // signals to show as local variables (block.PIN, names)
  std::string generation_date;      // ISO 8601 UTC; empty: now
};

// The FMU's files, each (path inside the archive, contents), in archive order.
struct FmuFiles {
  std::vector<std::pair<std::string, std::string>> files;
  std::string model_identifier;
  std::string guid;
  std::vector<std::string> notes;  // what the FMU leaves out, and why
};

// Builds the FMU of compiled chart `c` (its files c.files, the top first): modelDescription.xml,
// binaries/linux64/<id>.so (a copy of `runtime_so`, fbchart's FMU binary), resources/ with the
// chart files at their places below the deepest folder that holds them all. Throws
// std::runtime_error with the reason when a local is no signal or a file cannot be read.
// `doc` is the loaded chart `c` was compiled from: every file the loader reads for it (sub-charts,
// the files that replace them, an experiment's real= chart) goes into resources/.
FmuFiles build_fmu(const CompiledChart& c, const ChartDoc& doc, const std::string& runtime_so,
                   const FmuExportOptions& options);

// The modelDescription.xml's <Unit> of an fbchart unit: its SI base-unit exponents and factor
// (N·m -> kg="1" m="2" s="-2"; rpm -> rad="1" s="-1" factor="0.10471975511965977"), or a bare
// <Unit name=.../> for one it cannot decompose.
std::string unit_definition(const std::string& unit);

// A ZIP archive (PKWARE APPNOTE 6.3, stored entries, CRC-32) of the files in order.
std::string zip_archive(const std::vector<std::pair<std::string, std::string>>& files);

// Where fbchart's FMU binary is: beside the fbchart executable (a build), or in
// ../lib/fbchart/ from it (installed). Empty if neither has it.
std::string fmu_runtime_path();

}  // namespace fbc::fmi
