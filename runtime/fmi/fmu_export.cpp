#include "runtime/fmi/fmu_export.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <map>
#include <numbers>
#include <stdexcept>

#include "engine/context.hpp"
#include "engine/loader.hpp"
#include "engine/text.hpp"
#include "runtime/fmi/fmu_model.hpp"
#include "runtime/io/plot.hpp"

namespace fbc::fmi {

namespace fs = std::filesystem;

namespace {

std::string slurp(const std::string& path) {
  auto text = read_file(path);
  if (!text) throw std::runtime_error(fmt::format("cannot read {}", path));
  return std::move(*text);
}

// The 8 SI base units FMI's <BaseUnit> has, and a factor to them.
struct Dimension {
  std::array<int, 8> e{};  // kg, m, s, A, K, mol, cd, rad
  double factor = 1;
};

std::optional<Dimension> symbol(std::string_view s) {
  static const std::map<std::string_view, Dimension, std::less<>> kTable = {
      {"kg", {{1, 0, 0, 0, 0, 0, 0, 0}, 1}},       {"g", {{1, 0, 0, 0, 0, 0, 0, 0}, 1e-3}},
      {"m", {{0, 1, 0, 0, 0, 0, 0, 0}, 1}},        {"mm", {{0, 1, 0, 0, 0, 0, 0, 0}, 1e-3}},
      {"km", {{0, 1, 0, 0, 0, 0, 0, 0}, 1e3}},     {"s", {{0, 0, 1, 0, 0, 0, 0, 0}, 1}},
      {"ms", {{0, 0, 1, 0, 0, 0, 0, 0}, 1e-3}},    {"us", {{0, 0, 1, 0, 0, 0, 0, 0}, 1e-6}},
      {"µs", {{0, 0, 1, 0, 0, 0, 0, 0}, 1e-6}},    {"min", {{0, 0, 1, 0, 0, 0, 0, 0}, 60}},
      {"h", {{0, 0, 1, 0, 0, 0, 0, 0}, 3600}},     {"A", {{0, 0, 0, 1, 0, 0, 0, 0}, 1}},
      {"K", {{0, 0, 0, 0, 1, 0, 0, 0}, 1}},        {"mol", {{0, 0, 0, 0, 0, 1, 0, 0}, 1}},
      {"cd", {{0, 0, 0, 0, 0, 0, 1, 0}, 1}},       {"rad", {{0, 0, 0, 0, 0, 0, 0, 1}, 1}},
      {"deg", {{0, 0, 0, 0, 0, 0, 0, 1}, std::numbers::pi / 180}},
      {"rpm", {{0, 0, -1, 0, 0, 0, 0, 1}, std::numbers::pi / 30}},
      {"N", {{1, 1, -2, 0, 0, 0, 0, 0}, 1}},       {"kN", {{1, 1, -2, 0, 0, 0, 0, 0}, 1e3}},
      {"J", {{1, 2, -2, 0, 0, 0, 0, 0}, 1}},       {"W", {{1, 2, -3, 0, 0, 0, 0, 0}, 1}},
      {"kW", {{1, 2, -3, 0, 0, 0, 0, 0}, 1e3}},    {"V", {{1, 2, -3, -1, 0, 0, 0, 0}, 1}},
      {"Hz", {{0, 0, -1, 0, 0, 0, 0, 0}, 1}},      {"Ω", {{1, 2, -3, -2, 0, 0, 0, 0}, 1}},
      {"Wb", {{1, 2, -2, -1, 0, 0, 0, 0}, 1}},     {"H", {{1, 2, -2, -2, 0, 0, 0, 0}, 1}},
      {"%", {{}, 0.01}},                           {"1", {{}, 1}},
  };
  const auto it = kTable.find(s);
  if (it == kTable.end()) return std::nullopt;
  return it->second;
}

// N·m·s/rad, kg·m², m/s^2: symbols joined by · or *, all after a / divide.
std::optional<Dimension> decompose(const std::string& unit) {
  Dimension d;
  int sign = 1;
  std::size_t k = 0;
  while (k < unit.size()) {
    std::size_t end = k;
    std::string sym;
    int power = 1;
    while (end < unit.size()) {
      const std::string_view rest = std::string_view(unit).substr(end);
      if (rest.starts_with("·") || rest[0] == '*' || rest[0] == '/' || rest.starts_with("²") || rest.starts_with("³") ||
          rest[0] == '^')
        break;
      sym += unit[end++];
    }
    const std::string_view rest = std::string_view(unit).substr(end);
    if (rest.starts_with("²")) power = 2, end += std::string_view("²").size();
    else if (rest.starts_with("³")) power = 3, end += std::string_view("³").size();
    else if (!rest.empty() && rest[0] == '^') {
      std::size_t used = 0;
      power = std::stoi(std::string(rest.substr(1)), &used);
      end += 1 + used;
    }
    const auto s = symbol(sym);
    if (!s) return std::nullopt;
    for (std::size_t b = 0; b < 8; ++b) d.e[b] += sign * power * s->e[b];
    d.factor *= std::pow(s->factor, sign * power);
    if (end >= unit.size()) break;
    const std::string_view sep = std::string_view(unit).substr(end);
    if (sep.starts_with("·")) end += std::string_view("·").size();
    else if (sep[0] == '/') sign = -1, end += 1;
    else ++end;
    k = end;
  }
  return d;
}

std::string xml(std::string_view s) { return plot::xml_text(s); }

std::string number(double v) { return fmt::format("{}", v); }

std::string start_value(const FmuVariable& v) {
  switch (v.type) {
    case FmiType::Boolean: return v.start != 0 ? "true" : "false";
    case FmiType::Integer: return fmt::format("{}", static_cast<long long>(v.start));
    default: return number(v.start);
  }
}

std::string now_utc() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

// A C identifier from the chart's name: the modelIdentifier names the binary and its functions' prefix.
std::string identifier(const std::string& name) {
  std::string id;
  for (const char ch : name) id += std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' ? ch : '_';
  if (id.empty() || std::isdigit(static_cast<unsigned char>(id[0]))) id = "chart_" + id;
  return id;
}

std::uint32_t crc32(std::string_view data) {
  static const std::array<std::uint32_t, 256> kTable = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xFFFFFFFFu;
  for (const char ch : data) c = kTable[(c ^ static_cast<unsigned char>(ch)) & 0xFF] ^ (c >> 8);
  return c ^ 0xFFFFFFFFu;
}

void put16(std::string& s, unsigned v) {
  s += static_cast<char>(v & 0xFF);
  s += static_cast<char>((v >> 8) & 0xFF);
}
void put32(std::string& s, std::uint32_t v) {
  put16(s, v & 0xFFFF);
  put16(s, v >> 16);
}

std::string model_description(const CompiledChart& c, const std::vector<FmuVariable>& vars, const std::string& id,
                              const std::string& guid, const std::string& date) {
  std::string units;
  std::map<std::string, bool> seen;
  for (const auto& v : vars)
    if (!v.unit.empty() && !seen[v.unit]) {
      seen[v.unit] = true;
      units += "    " + unit_definition(v.unit) + "\n";
    }
  std::string vs, outputs;
  for (const auto& v : vars) {
    const char* type = v.type == FmiType::Real ? "Real" : v.type == FmiType::Integer ? "Integer" : "Boolean";
    const bool has_start = std::string_view(v.causality) != "local";
    std::string attrs;
    if (v.type == FmiType::Real && !v.unit.empty()) attrs += fmt::format(" unit=\"{}\"", xml(v.unit));
    if (has_start) attrs += fmt::format(" start=\"{}\"", start_value(v));
    const char* initial = std::string_view(v.causality) == "input" ? "" : has_start ? " initial=\"exact\"" : " initial=\"calculated\"";
    vs += fmt::format("    <!-- {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{}\" description=\"{}\" "
                      "causality=\"{}\" variability=\"{}\"{}>\n      <{}{}/>\n    </ScalarVariable>\n",
                      v.vr, xml(v.name), v.vr, xml(v.description.empty() ? v.causality : v.description), v.causality,
                      v.variability, initial, type, attrs);
    if (std::string_view(v.causality) == "output") outputs += fmt::format("      <Unknown index=\"{}\"/>\n", v.vr);
  }
  const double step = static_cast<double>(c.base_clock_ns) * 1e-9;
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"fbchart chart {}\" "
      "generationTool=\"fbchart {}\" generationDateAndTime=\"{}\" variableNamingConvention=\"flat\" "
      "numberOfEventIndicators=\"0\">\n"
      "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" "
      "canHandleVariableCommunicationStepSize=\"false\" canInterpolateInputs=\"false\" "
      "maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" "
      "canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"false\" "
      "providesDirectionalDerivative=\"false\"/>\n"
      "{}"
      "  <LogCategories>\n    <Category name=\"logStatusError\" description=\"errors\"/>\n"
      "    <Category name=\"logAll\" description=\"everything\"/>\n  </LogCategories>\n"
      "  <DefaultExperiment startTime=\"0\" stepSize=\"{}\"/>\n"
      "  <ModelVariables>\n{}  </ModelVariables>\n"
      "  <ModelStructure>\n{}  </ModelStructure>\n"
      "</fmiModelDescription>\n",
      xml(c.name), guid, xml(c.name), FBCHART_VERSION, date, id,
      units.empty() ? "" : "  <UnitDefinitions>\n" + units + "  </UnitDefinitions>\n", number(step), vs,
      outputs.empty() ? "" : "    <Outputs>\n" + outputs + "    </Outputs>\n");
}

}  // namespace

std::string unit_definition(const std::string& unit) {
  const auto d = decompose(unit);
  if (!d) return fmt::format("<Unit name=\"{}\"/>", xml(unit));
  static constexpr const char* kNames[] = {"kg", "m", "s", "A", "K", "mol", "cd", "rad"};
  std::string base;
  for (std::size_t b = 0; b < 8; ++b)
    if (d->e[b] != 0) base += fmt::format(" {}=\"{}\"", kNames[b], d->e[b]);
  if (d->factor != 1) base += fmt::format(" factor=\"{}\"", d->factor);
  return fmt::format("<Unit name=\"{}\"><BaseUnit{}/></Unit>", xml(unit), base);
}

std::string zip_archive(const std::vector<std::pair<std::string, std::string>>& files) {
  std::string out, central;
  for (const auto& [name, data] : files) {
    const std::uint32_t offset = static_cast<std::uint32_t>(out.size()), crc = crc32(data);
    const auto size = static_cast<std::uint32_t>(data.size());
    // Local file header: version 2.0, no flags, stored, a fixed date (1980-01-01) so that the same
    // chart gives the same archive.
    put32(out, 0x04034b50);
    put16(out, 20), put16(out, 0), put16(out, 0), put16(out, 0), put16(out, 0x21);
    put32(out, crc), put32(out, size), put32(out, size);
    put16(out, static_cast<unsigned>(name.size())), put16(out, 0);
    out += name;
    out += data;
    put32(central, 0x02014b50);
    put16(central, 0x031E), put16(central, 20), put16(central, 0), put16(central, 0), put16(central, 0),
        put16(central, 0x21);
    put32(central, crc), put32(central, size), put32(central, size);
    put16(central, static_cast<unsigned>(name.size())), put16(central, 0), put16(central, 0), put16(central, 0),
        put16(central, 0);
    const bool exe = name.size() > 3 && name.compare(name.size() - 3, 3, ".so") == 0;
    put32(central, (exe ? 0100755u : 0100644u) << 16);
    put32(central, offset);
    central += name;
  }
  const auto cd_offset = static_cast<std::uint32_t>(out.size()), cd_size = static_cast<std::uint32_t>(central.size());
  out += central;
  put32(out, 0x06054b50);
  put16(out, 0), put16(out, 0), put16(out, static_cast<unsigned>(files.size())), put16(out, static_cast<unsigned>(files.size()));
  put32(out, cd_size), put32(out, cd_offset), put16(out, 0);
  return out;
}

std::string fmu_runtime_path() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  for (const fs::path& p : {exe.parent_path() / "libfbchart_fmu.so", exe.parent_path() / ".." / "lib" / "fbchart" / "libfbchart_fmu.so"})
    if (fs::is_regular_file(p, ec)) return p.lexically_normal().string();
  return {};
}

FmuFiles build_fmu(const CompiledChart& c, const ChartDoc& doc, const std::string& runtime_so,
                   const FmuExportOptions& options) {
  FmuFiles f;
  f.model_identifier = identifier(c.name);
  std::vector<std::string> files;
  chart_files_of(doc, files);
  // The files keep their places relative to the deepest folder that holds them all (fig13.xml
  // includes ../deml/deml.xml): resources/ is that folder.
  std::vector<fs::path> paths;
  for (const std::string& file : files) paths.push_back(fs::absolute(fs::path(file)).lexically_normal());
  fs::path root = paths.at(0).parent_path();
  for (const fs::path& p : paths)
    while (p.lexically_relative(root).empty() || *p.lexically_relative(root).begin() == "..") root = root.parent_path();
  std::vector<std::pair<std::string, std::string>> chart_files;
  for (std::size_t k = 0; k < paths.size(); ++k) chart_files.emplace_back(paths[k].lexically_relative(root).generic_string(), slurp(files[k]));
  for (const std::string& n : options.locals)
    if (!c.find_signal(n)) throw std::runtime_error(fmt::format("--fmu-local {}: no such signal in chart '{}'", n, c.name));
  f.guid = fmu_guid(chart_files);
  Context ctx(std::shared_ptr<const CompiledChart>(std::shared_ptr<const CompiledChart>{}, &c));
  const auto vars = fmu_variables(ctx, options.locals, &f.notes);
  f.files.emplace_back("modelDescription.xml",
                       model_description(c, vars, f.model_identifier, f.guid,
                                         options.generation_date.empty() ? now_utc() : options.generation_date));
  f.files.emplace_back("binaries/linux64/" + f.model_identifier + ".so", slurp(runtime_so));
  std::string listing = chart_files.at(0).first + "\n";
  for (const std::string& n : options.locals) listing += n + "\n";
  f.files.emplace_back(std::string("resources/") + kTopChartFile, listing);
  for (const auto& [rel, text] : chart_files) f.files.emplace_back("resources/" + rel, text);
  return f;
}

}  // namespace fbc::fmi
