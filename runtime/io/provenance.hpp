// What produced an output: the '#' lines every trace, table and summary starts with.
#pragma once

#include <string>
#include <vector>

#include "engine/compiled_chart.hpp"

namespace fbc {

// The lines every output starts with: fbchart's version, each chart file with
// its SHA-256, the --set overrides and every parameter's value.
std::vector<std::string> provenance(const CompiledChart& c, const std::vector<std::string>& set_args);

// `line` as it may stand in one '#' line: control characters (a newline or an
// escape in a file name, a value) written as \n, \r, \t, \xNN. Safe text is
// returned as it is, so a line read back from a trace can be written again.
std::string comment_safe(std::string_view line);

// "# line\n" for each of `lines`, each comment_safe: the head of a CSV output.
std::string comment_head(const std::vector<std::string>& lines);

// Each of `lines` comment_safe, one per line, without the '# ' (nor a final
// newline): comment_head's text as a trace.mat carries it.
std::string comment_text(const std::vector<std::string>& lines);

// `svg` with `head` (comment_head's lines) in its <metadata>, as XML text: a
// comment could not hold a "--" of a path.
std::string with_metadata(std::string svg, const std::string& head);

}  // namespace fbc
