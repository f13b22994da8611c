// The IEC 61131-3 standard library against the free blocks. A recipe is the
// smallest set of blocks that computes the IEC function with the same bits;
// where a block differs from IEC (rounding, a limit order), the table says so
// and the importer refuses rather than change a program's meaning.
#include "runtime/port/plcopen_iec.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <set>

namespace fbc::port::iec {

namespace {

using Kind = Arg::Kind;

Arg iec(std::string f) { return {Kind::Iec, std::move(f), -1, {}, false, {}}; }
Arg node(int n, std::string pin, bool feedback = false) { return {Kind::Node, {}, n, std::move(pin), feedback, {}}; }
Arg constant(std::string v) { return {Kind::Const, {}, -1, {}, false, std::move(v)}; }

// ADD -> ADD (REAL), ADD_I (INT), ADD_D (DINT); none for the other types.
std::string typed(std::string_view base, std::optional<DataType> t) {
  if (!t) return {};
  switch (*t) {
    case DataType::REAL: return std::string(base);
    case DataType::INT: return std::string(base) + "_I";
    case DataType::DINT: return std::string(base) + "_D";
    case DataType::SINT: return std::string(base) + "_SI";
    case DataType::USINT: return std::string(base) + "_US";
    case DataType::UINT: return std::string(base) + "_UI";
    case DataType::UDINT: return std::string(base) + "_UD";
    default: return {};
  }
}

const std::vector<Entry> kTable = {
    {"ADD", "IN1, IN2, ... (extensible)", "ADD, ADD_I, ADD_D", "more than 4 inputs: a chain of blocks, summed left to right as IEC does; INT and DINT saturate at the type's range (DCC), where IEC tools wrap around; REAL saturates at ±3.40282e38, where matiec's C gives ±inf; −0 + −0 is +0 (the unused inputs add +0)"},
    {"MUL", "IN1, IN2, ... (extensible)", "MUL, MUL_I, MUL_D", "as ADD"},
    {"SUB", "IN1, IN2", "SUB, SUB_I, SUB_D", "INT and DINT saturate, as ADD"},
    {"DIV", "IN1, IN2", "DIV, DIV_I, DIV_D", "division by zero gives DCC's result (integers: the range limit and QF), where IEC leaves it to the implementation"},
    {"MOD", "IN1, IN2", "DIV_I, DIV_D (YMOD)", "INT and DINT; the remainder has the dividend's sign, as in IEC"},
    {"MAX", "IN1, IN2, ... (extensible)", "MAS, MAS_I, MAS_D", ""},
    {"MIN", "IN1, IN2, ... (extensible)", "MIS, MIS_I, MIS_D", ""},
    {"LIMIT", "MN, IN, MX", "LIM, LIM_I, LIM_D", "MN > MX: IEC gives MN, LIM gives MX (its LU); constant limits in that order are refused"},
    {"ABS", "IN", "AVA, AVA_I, AVA_D", ""},
    {"SQRT", "IN", "SQR", "REAL"},
    {"SIN", "IN", "SIN", "REAL"},
    {"COS", "IN", "COS", "REAL"},
    {"TAN", "IN", "TAN", "REAL"},
    {"ATAN", "IN", "ATAN", "REAL"},
    {"EXP", "IN", "EXP", "REAL"},
    {"LN", "IN", "LN", "REAL"},
    {"GT", "IN1, IN2", "NCM, NCM_I, NCM_D (QU)", "two inputs; a chained comparison (GT with three inputs) is refused"},
    {"LT", "IN1, IN2", "NCM ... (QL)", "as GT"},
    {"EQ", "IN1, IN2", "NCM ... (QE); BOOL: XOR then NOT", "as GT"},
    {"GE", "IN1, IN2", "NCM ... (QL) then NOT", "as GT"},
    {"LE", "IN1, IN2", "NCM ... (QU) then NOT", "as GT"},
    {"NE", "IN1, IN2", "NCM ... (QE) then NOT; BOOL: XOR", "as GT"},
    {"SEL", "G, IN0, IN1", "NSW, NSW_I, NSW_D; BOOL: BSW", ""},
    {"MUX", "K, IN0, IN1, ...", "NCM_I or NCM_D (QE) and NSW per input after IN0", "K outside 0 ... n-1 gives IN0 (IEC: an error)"},
    {"MOVE", "IN", "(a wire)", "no block: its readers read IN"},
    {"AND", "IN1, IN2, ... (extensible)", "AND", "BOOL only; on integers IEC means bitwise, which no block does"},
    {"OR", "IN1, IN2, ... (extensible)", "OR", "BOOL only"},
    {"XOR", "IN1, IN2, ... (extensible)", "XOR", "BOOL only"},
    {"NOT", "IN", "NOT", "BOOL only"},
    {"INT_TO_REAL", "IN", "I_R", ""},
    {"DINT_TO_REAL", "IN", "D_R", ""},
    {"INT_TO_DINT", "IN", "I_D", ""},
    {"DINT_TO_INT", "IN", "D_I", "out of range: DCC saturates, IEC leaves it to the implementation"},
    {"REAL_TO_LREAL", "IN", "R_LR", ""},
    {"LREAL_TO_REAL", "IN", "LR_R", ""},
    {"TRUNC, REAL_TRUNC_INT, TRUNC_INT", "IN", "R_I", "towards 0, as IEC's TRUNC (to INT)"},
    {"REAL_TRUNC_DINT, TRUNC_DINT", "IN", "R_D", "as TRUNC, to DINT"},
    {"REAL_TO_INT, REAL_TO_DINT", "IN", "(none)", "IEC rounds to the nearest integer, R_I and R_D truncate: use TRUNC", false},
    {"RS", "S, R1 -> Q1", "RSR", "reset dominant, as IEC's RS"},
    {"SR", "S1, R -> Q1", "NOT, AND, RSR", "set dominant: RSR reset by R AND NOT S1"},
    {"R_TRIG", "CLK -> Q", "MFP with T = 0", "a one-cycle pulse on a rising edge; a first cycle with CLK = 1 counts as an edge, as in IEC"},
    {"F_TRIG", "CLK -> Q", "NOT, NOT, OR, AND", "Q = NOT CLK AND (CLK of the previous cycle, TRUE before the first): a first cycle with CLK = 0 counts as an edge, as in IEC"},
    {"TON", "IN, PT -> Q", "PDE", "PT in s on T; ET has no connector and cannot be read; PT = 0 (or none) becomes T = 1 µs: matiec's TON, whose clock moves once a cycle, gives Q a cycle after IN there, as PDE does for any T up to one sampling time"},
    {"TOF", "IN, PT -> Q", "PDF", "as TON: at PT = 0 matiec's Q falls a cycle after IN"},
    {"TP", "IN, PT -> Q", "MFP", "as TON; PT = 0 gives a one-cycle pulse where IEC gives none, so a constant PT = 0 is refused"},
    {"CTU", "CU, R, PV -> Q, CV", "MFP, NCM_I, AND, NSW_I, ADD_I, NSW_I, NCM_I, OR", "as matiec's library counts (lib/counter.txt, Beremiz's and the OpenPLC Editor's): CV counts the rising edges of CU while CV < PV (a first cycle with CU = 1 counts), R sets it to 0, Q = CV >= PV; INT only. CODESYS's RESET is R (its Standard library's name); that CODESYS counts as matiec does is assumed (Beckhoff's Tc2_Standard page says so, CODESYS's says nothing)"},
    {"CTD", "CD, LD, PV -> Q, CV", "MFP, NCM_I, AND, NSW_I, SUB_I, NSW_I, NCM_I, OR", "as matiec's library counts: CV counts the rising edges of CD down while CV > 0, LD loads PV, Q = CV <= 0; INT only. CODESYS's LOAD is LD; as CTU for CODESYS"},
    {"CTUD", "CU, CD, R, LD, PV -> QU, QD, CV", "MFP, NCM_I, AND, NOT, NSW_I, ADD_I, SUB_I, OR", "as matiec's library counts: R first, then LD, then up on an edge of CU while CV < PV or down on one of CD while CV > 0, neither on both; QU = CV >= PV, QD = CV <= 0; INT only; CODESYS's RESET and LOAD are R and LD"},
    {"EXPT, LOG, ASIN, ACOS, SHL, SHR, ROL, ROR", "", "(none)", "no free block", false},
    {"string functions (LEN, CONCAT ...)", "", "(none)", "fbchart has no strings", false},
    {"other conversions (BOOL_TO_INT, REAL_TO_SINT, TO_REAL ...)", "", "(none)", "no free block; the types beyond BOOL, INT, DINT, REAL, LREAL have none", false},
};

bool listed(std::string_view names, std::string_view name) {
  std::size_t k = 0;
  while (k < names.size()) {
    const std::size_t e = std::min(names.find(',', k), names.size());
    std::string_view one = names.substr(k, e - k);
    while (!one.empty() && one.front() == ' ') one.remove_prefix(1);
    if (one == name) return true;
    k = e + 1;
  }
  return false;
}

std::optional<Recipe> fail(std::string* why, std::string text) {
  if (why) *why = std::move(text);
  return std::nullopt;
}

std::string type_text(std::optional<DataType> t) { return t ? std::string(type_name(*t)) : "an unknown type"; }

// ADD, MUL, MAX, MIN, AND, OR, XOR: four inputs a block, chained.
Recipe extensible(const std::string& type, std::string_view prefix, std::string_view out,
                  const std::vector<std::string>& ins) {
  Recipe r;
  std::size_t k = 0;
  int n = 0;
  while (k < ins.size() || n == 0) {
    RecipeBlock b{type, n == 0 ? "" : fmt::format("chain{}", n), {}};
    int pin = 1;
    if (n > 0) b.pins.push_back({fmt::format("{}1", prefix), node(n - 1, std::string(out))}), ++pin;
    for (; pin <= 4 && k < ins.size(); ++pin) b.pins.push_back({fmt::format("{}{}", prefix, pin), iec(ins[k++])});
    r.blocks.push_back(std::move(b));
    ++n;
  }
  r.outputs.push_back({"OUT", {n - 1, std::string(out)}});
  return r;
}

Recipe single(const std::string& type, std::vector<std::pair<std::string, Arg>> pins,
              std::vector<std::pair<std::string, std::pair<int, std::string>>> outputs) {
  Recipe r;
  r.blocks.push_back({type, "", std::move(pins)});
  r.outputs = std::move(outputs);
  return r;
}

}  // namespace

const std::vector<Entry>& table() { return kTable; }

// A type conversion of IEC's form: BOOL_TO_INT, REAL_TO_SINT, TO_REAL, INT_TO_STRING ...
bool conversion(std::string_view name) {
  static const std::string_view kTypes[] = {"BOOL", "SINT", "INT", "DINT", "LINT", "USINT", "UINT", "UDINT", "ULINT",
                                            "REAL", "LREAL", "BYTE", "WORD", "DWORD", "LWORD", "TIME", "STRING",
                                            "WSTRING", "DATE", "TOD", "DT"};
  auto known = [&](std::string_view t) { return std::find(std::begin(kTypes), std::end(kTypes), t) != std::end(kTypes); };
  const auto k = name.find("_TO_");
  if (k == std::string_view::npos) return false;
  return (k == 0 ? true : known(name.substr(0, k))) && known(name.substr(k + 4));
}

std::string typed_block(std::string_view base, DataType t) { return typed(base, t); }

bool is_standard(std::string_view name) {
  if (conversion(name) || (name.rfind("TO_", 0) == 0 && conversion("_" + std::string(name)))) return true;
  for (const auto& e : kTable)
    if (listed(e.iec, name)) return true;
  static const std::string_view kMore[] = {"CTU", "CTD", "CTUD", "EXPT", "LOG", "ASIN", "ACOS", "SHL", "SHR", "ROL",
                                           "ROR", "LEN", "CONCAT", "LEFT", "RIGHT", "MID", "INSERT", "DELETE",
                                           "REPLACE", "FIND", "REAL_TO_INT", "REAL_TO_DINT"};
  return std::find(std::begin(kMore), std::end(kMore), name) != std::end(kMore);
}

bool is_function_block(std::string_view name) {
  static const std::string_view kFbs[] = {"RS", "SR", "R_TRIG", "F_TRIG", "TON", "TOF", "TP", "CTU", "CTD", "CTUD"};
  return std::find(std::begin(kFbs), std::end(kFbs), name) != std::end(kFbs);
}

bool is_operand(std::string_view name, std::string_view formal) {
  if (name == "SEL") return formal == "IN0" || formal == "IN1";
  if (name == "MUX") return formal != "K";
  if (name == "LIMIT") return formal == "IN";
  return formal != "EN";
}

std::optional<DataType> result_type(std::string_view name, std::optional<DataType> operand) {
  static const std::string_view kBool[] = {"GT", "LT", "EQ", "GE", "LE", "NE"};
  if (std::find(std::begin(kBool), std::end(kBool), name) != std::end(kBool)) return DataType::BOOL;
  if (name == "INT_TO_REAL" || name == "DINT_TO_REAL" || name == "LREAL_TO_REAL") return DataType::REAL;
  if (name == "INT_TO_DINT" || name == "REAL_TRUNC_DINT" || name == "TRUNC_DINT") return DataType::DINT;
  if (name == "DINT_TO_INT" || name == "TRUNC" || name == "REAL_TRUNC_INT" || name == "TRUNC_INT") return DataType::INT;
  if (name == "REAL_TO_LREAL") return DataType::LREAL;
  return operand;
}

std::optional<Recipe> recipe(std::string_view name, std::optional<DataType> t, const std::vector<std::string>& ins,
                             std::string* why) {
  const std::string n(name);
  auto need = [&](std::size_t count) { return ins.size() == count; };
  auto numeric = [&](std::string_view base) -> std::optional<Recipe> {
    const std::string ty = typed(base, t);
    if (ty.empty()) return fail(why, fmt::format("{} on {}: no free block (REAL, SINT, USINT, INT, UINT, DINT and UDINT only)", n, type_text(t)));
    return Recipe{{{ty, "", {}}}, {}, {}, {}};
  };
  if (n == "ADD" || n == "MUL" || n == "MAX" || n == "MIN") {
    if (ins.size() < 2) return fail(why, fmt::format("{} needs two inputs or more, it has {}", n, ins.size()));
    const std::string base = n == "MAX" ? "MAS" : n == "MIN" ? "MIS" : n;
    const std::string ty = typed(base, t);
    if (ty.empty()) return fail(why, fmt::format("{} on {}: no free block (REAL, SINT, USINT, INT, UINT, DINT and UDINT only)", n, type_text(t)));
    return extensible(ty, "X", "Y", ins);
  }
  if (n == "AND" || n == "OR" || n == "XOR") {
    if (ins.size() < 2) return fail(why, fmt::format("{} needs two inputs or more, it has {}", n, ins.size()));
    if (t != DataType::BOOL)
      return fail(why, fmt::format("{} on {}: IEC means a bitwise operation, and no free block does one", n, type_text(t)));
    return extensible(n, "I", "Q", ins);
  }
  if (n == "SUB" || n == "DIV" || n == "MOD") {
    if (!need(2)) return fail(why, fmt::format("{} has two inputs (IN1, IN2), not {}", n, ins.size()));
    if (n == "MOD" && (t != DataType::INT && t != DataType::DINT))
      return fail(why, fmt::format("MOD on {}: only INT and DINT have a remainder block (DIV_I, DIV_D)", type_text(t)));
    auto r = numeric(n == "MOD" ? "DIV" : n);
    if (!r) return r;
    r->blocks[0].pins = {{"X1", iec(ins[0])}, {"X2", iec(ins[1])}};
    r->outputs = {{"OUT", {0, n == "MOD" ? "YMOD" : "Y"}}};
    return r;
  }
  if (n == "GT" || n == "LT" || n == "EQ" || n == "GE" || n == "LE" || n == "NE") {
    if (!need(2)) return fail(why, fmt::format("{} with {} inputs: only the two-input comparison has a block", n, ins.size()));
    if (t == DataType::BOOL) {
      if (n != "EQ" && n != "NE") return fail(why, fmt::format("{} on BOOL: no free block", n));
      Recipe r = single("XOR", {{"I1", iec(ins[0])}, {"I2", iec(ins[1])}}, {{"OUT", {0, "Q"}}});
      if (n == "EQ") {
        r.blocks.push_back({"NOT", "not", {{"I", node(0, "Q")}}});
        r.outputs = {{"OUT", {1, "Q"}}};
      }
      return r;
    }
    auto r = numeric("NCM");
    if (!r) return r;
    r->blocks[0].pins = {{"X1", iec(ins[0])}, {"X2", iec(ins[1])}};
    const std::string q = n == "GT" ? "QU" : n == "LT" ? "QL" : n == "EQ" ? "QE" : n == "GE" ? "QL" : n == "LE" ? "QU" : "QE";
    r->outputs = {{"OUT", {0, q}}};
    if (n == "GE" || n == "LE" || n == "NE") {
      r->blocks.push_back({"NOT", "not", {{"I", node(0, q)}}});
      r->outputs = {{"OUT", {1, "Q"}}};
    }
    return r;
  }
  if (n == "SEL") {
    if (t == DataType::BOOL) return single("BSW", {{"I", iec("G")}, {"I0", iec("IN0")}, {"I1", iec("IN1")}}, {{"OUT", {0, "Q"}}});
    auto r = numeric("NSW");
    if (!r) return r;
    r->blocks[0].pins = {{"I", iec("G")}, {"X0", iec("IN0")}, {"X1", iec("IN1")}};
    r->outputs = {{"OUT", {0, "Y"}}};
    return r;
  }
  if (n == "MUX") {
    std::vector<std::string> data;
    for (const auto& f : ins)
      if (f != "K") data.push_back(f);
    if (data.size() < 2) return fail(why, "MUX needs K and two inputs or more");
    const bool boolean = t == DataType::BOOL;
    const std::string sw = boolean ? "BSW" : typed("NSW", t);
    if (sw.empty()) return fail(why, fmt::format("MUX on {}: no free block", type_text(t)));
    Recipe r;
    // K's type is not known here: the importer retypes the comparators to K's (INT or DINT).
    int prev = -1;
    for (std::size_t k = 1; k < data.size(); ++k) {
      const int cmp = static_cast<int>(r.blocks.size());
      r.blocks.push_back({"NCM_I", fmt::format("k{}", k), {{"X1", iec("K")}, {"X2", constant(std::to_string(k))}}});
      RecipeBlock s{sw, k + 1 == data.size() ? "" : fmt::format("sel{}", k), {}};
      const Arg lower = prev < 0 ? iec(data[0]) : node(prev, boolean ? "Q" : "Y");
      s.pins = {{boolean ? "I0" : "X0", lower}, {boolean ? "I1" : "X1", iec(data[k])}, {"I", node(cmp, "QE")}};
      prev = static_cast<int>(r.blocks.size());
      r.blocks.push_back(std::move(s));
    }
    r.outputs = {{"OUT", {prev, boolean ? "Q" : "Y"}}};
    return r;
  }
  if (n == "LIMIT") {
    auto r = numeric("LIM");
    if (!r) return r;
    r->blocks[0].pins = {{"X", iec("IN")}, {"LL", iec("MN")}, {"LU", iec("MX")}};
    r->outputs = {{"OUT", {0, "Y"}}};
    return r;
  }
  if (n == "ABS") {
    auto r = numeric("AVA");
    if (!r) return r;
    r->blocks[0].pins = {{"X", iec(ins.empty() ? "IN" : ins[0])}};
    r->outputs = {{"OUT", {0, "Y"}}};
    return r;
  }
  static const std::pair<std::string_view, std::string_view> kReal[] = {
      {"SQRT", "SQR"}, {"SIN", "SIN"}, {"COS", "COS"}, {"TAN", "TAN"}, {"ATAN", "ATAN"}, {"EXP", "EXP"}, {"LN", "LN"}};
  for (const auto& [i, b] : kReal)
    if (n == i) {
      if (t != DataType::REAL) return fail(why, fmt::format("{} on {}: the free block {} is REAL only", n, type_text(t), b));
      return single(std::string(b), {{"X", iec(ins.empty() ? "IN" : ins[0])}}, {{"OUT", {0, "Y"}}});
    }
  if (n == "MOVE") {
    Recipe r;
    r.passthrough = ins.empty() ? "IN" : ins[0];
    return r;
  }
  if (n == "NOT") {
    if (t != DataType::BOOL) return fail(why, fmt::format("NOT on {}: bitwise, no free block", type_text(t)));
    return single("NOT", {{"I", iec(ins.empty() ? "IN" : ins[0])}}, {{"OUT", {0, "Q"}}});
  }
  static const std::pair<std::string_view, std::string_view> kConv[] = {
      {"INT_TO_REAL", "I_R"},     {"DINT_TO_REAL", "D_R"},    {"INT_TO_DINT", "I_D"},    {"DINT_TO_INT", "D_I"},
      {"REAL_TO_LREAL", "R_LR"},  {"LREAL_TO_REAL", "LR_R"},  {"TRUNC", "R_I"},          {"REAL_TRUNC_INT", "R_I"},
      {"TRUNC_INT", "R_I"},       {"REAL_TRUNC_DINT", "R_D"}, {"TRUNC_DINT", "R_D"}};
  for (const auto& [i, b] : kConv)
    if (n == i) return single(std::string(b), {{"X", iec(ins.empty() ? "IN" : ins[0])}}, {{"OUT", {0, "Y"}}});
  if (n == "REAL_TO_INT" || n == "REAL_TO_DINT")
    return fail(why, fmt::format("{} rounds to the nearest integer; R_I and R_D truncate towards 0. Use TRUNC "
                                 "(REAL_TRUNC_INT) if truncation is meant",
                                 n));
  if (n == "RS") return single("RSR", {{"S", iec("S")}, {"R", iec("R1")}}, {{"Q1", {0, "Q"}}});
  if (n == "SR") {
    Recipe r;
    r.blocks.push_back({"NOT", "nots", {{"I", iec("S1")}}});
    r.blocks.push_back({"AND", "reset", {{"I1", iec("R")}, {"I2", node(0, "Q")}}});
    r.blocks.push_back({"RSR", "", {{"S", iec("S1")}, {"R", node(1, "Q")}}});
    r.outputs = {{"Q1", {2, "Q"}}};
    return r;
  }
  if (n == "R_TRIG") return single("MFP", {{"I", iec("CLK")}, {"T", constant("0")}}, {{"Q", {0, "Q"}}});
  if (n == "CTU" || n == "CTD") {
    // As the counters of matiec's library run them (lib/counter.txt, which Beremiz and the OpenPLC
    // Editor compile with): CTU: IF R THEN CV := 0 ELSIF the rising edge of CU AND CV < PV THEN
    // CV := CV + 1; Q := CV >= PV. CTD: IF LD THEN CV := PV ELSIF the edge of CD AND CV > 0 THEN
    // CV := CV - 1; Q := CV <= 0. The edge is R_TRIG's (MFP, T = 0).
    const bool up = n == "CTU";
    Recipe r;
    r.blocks.push_back({"MFP", "edge", {{"I", iec(up ? "CU" : "CD")}, {"T", constant("0")}}});
    r.blocks.push_back({"NCM_I", "room", {{"X1", node(5, "Y", true)}, {"X2", up ? iec("PV") : constant("0")}}});
    r.blocks.push_back({"AND", "counts", {{"I1", node(0, "Q")}, {"I2", node(1, up ? "QL" : "QU")}}});
    r.blocks.push_back({"NSW_I", "step", {{"I", node(2, "Q")}, {"X0", constant("0")}, {"X1", constant("1")}}});
    r.blocks.push_back({up ? "ADD_I" : "SUB_I", "count", {{"X1", node(5, "Y", true)}, {"X2", node(3, "Y")}}});
    r.blocks.push_back({"NSW_I", "", {{"I", iec(up ? "R" : "LD")}, {"X0", node(4, "Y")}, {"X1", up ? constant("0") : iec("PV")}}});
    r.blocks.push_back({"NCM_I", "cmp", {{"X1", node(5, "Y")}, {"X2", up ? iec("PV") : constant("0")}}});
    r.blocks.push_back({"OR", "q", {{"I1", node(6, up ? "QU" : "QL")}, {"I2", node(6, "QE")}}});
    r.outputs = {{"Q", {7, "Q"}}, {"CV", {5, "Y"}}};
    return r;
  }
  if (n == "F_TRIG") {
    Recipe r;
    // IEC: Q := NOT CLK AND NOT M; M := NOT CLK, M FALSE before the first cycle, so a first cycle
    // with CLK = FALSE counts as a falling edge. M is held by an OR (its Q starts at 0; a NOT's
    // starts at 1) and `last` = NOT M of the previous cycle runs first.
    r.blocks.push_back({"NOT", "last", {{"I", node(2, "Q", true)}}});
    r.blocks.push_back({"NOT", "notclk", {{"I", iec("CLK")}}});
    r.blocks.push_back({"OR", "m", {{"I1", node(1, "Q")}, {"I2", constant("0")}}});
    r.blocks.push_back({"AND", "", {{"I1", node(1, "Q")}, {"I2", node(0, "Q")}}});
    r.outputs = {{"Q", {3, "Q"}}};
    return r;
  }
  if (n == "TON" || n == "TOF" || n == "TP") {
    Recipe r = single(n == "TON" ? "PDE" : n == "TOF" ? "PDF" : "MFP", {{"I", iec("IN")}, {"T", iec("PT")}}, {{"Q", {0, "Q"}}});
    r.unmapped_outputs = {{"ET", "the free block has no elapsed-time output"}};
    return r;
  }
  if (n == "CTUD") {
    // matiec's CTUD (lib/counter.txt): IF R THEN CV := 0 ELSIF LD THEN CV := PV ELSIF NOT (both
    // edges) THEN up on CU's edge while CV < PV, else down on CD's while CV > 0; QU := CV >= PV,
    // QD := CV <= 0.
    Recipe r;
    const int cv = 14;  // the main block, read back by the tests of the next cycle
    r.blocks.push_back({"MFP", "up_edge", {{"I", iec("CU")}, {"T", constant("0")}}});                          // 0
    r.blocks.push_back({"MFP", "down_edge", {{"I", iec("CD")}, {"T", constant("0")}}});                        // 1
    r.blocks.push_back({"NCM_I", "room", {{"X1", node(cv, "Y", true)}, {"X2", iec("PV")}}});                   // 2
    r.blocks.push_back({"NCM_I", "floor", {{"X1", node(cv, "Y", true)}, {"X2", constant("0")}}});              // 3
    r.blocks.push_back({"AND", "both", {{"I1", node(0, "Q")}, {"I2", node(1, "Q")}}});                         // 4
    r.blocks.push_back({"NOT", "not_both", {{"I", node(4, "Q")}}});                                           // 5
    r.blocks.push_back({"AND", "inc", {{"I1", node(0, "Q")}, {"I2", node(2, "QL")}, {"I3", node(5, "Q")}}});   // 6
    r.blocks.push_back({"NOT", "not_inc", {{"I", node(6, "Q")}}});                                            // 7
    r.blocks.push_back({"AND", "dec", {{"I1", node(1, "Q")}, {"I2", node(3, "QU")}, {"I3", node(5, "Q")}, {"I4", node(7, "Q")}}});  // 8
    r.blocks.push_back({"NSW_I", "up", {{"I", node(6, "Q")}, {"X0", constant("0")}, {"X1", constant("1")}}});  // 9
    r.blocks.push_back({"NSW_I", "down", {{"I", node(8, "Q")}, {"X0", constant("0")}, {"X1", constant("1")}}});  // 10
    r.blocks.push_back({"ADD_I", "plus", {{"X1", node(cv, "Y", true)}, {"X2", node(9, "Y")}}});                // 11
    r.blocks.push_back({"SUB_I", "minus", {{"X1", node(11, "Y")}, {"X2", node(10, "Y")}}});                    // 12
    r.blocks.push_back({"NSW_I", "load", {{"I", iec("LD")}, {"X0", node(12, "Y")}, {"X1", iec("PV")}}});        // 13
    r.blocks.push_back({"NSW_I", "", {{"I", iec("R")}, {"X0", node(13, "Y")}, {"X1", constant("0")}}});        // 14
    r.blocks.push_back({"NCM_I", "cmp", {{"X1", node(cv, "Y")}, {"X2", iec("PV")}}});                          // 15
    r.blocks.push_back({"OR", "qu", {{"I1", node(15, "QU")}, {"I2", node(15, "QE")}}});                        // 16
    r.blocks.push_back({"NCM_I", "cmp0", {{"X1", node(cv, "Y")}, {"X2", constant("0")}}});                     // 17
    r.blocks.push_back({"OR", "qd", {{"I1", node(17, "QL")}, {"I2", node(17, "QE")}}});                        // 18
    r.outputs = {{"QU", {16, "Q"}}, {"QD", {18, "Q"}}, {"CV", {cv, "Y"}}};
    return r;
  }
  if (conversion(n) || n.rfind("TO_", 0) == 0)
    return fail(why, fmt::format("{}: no free block makes this conversion (those there are: INT_TO_REAL, DINT_TO_REAL, "
                                 "INT_TO_DINT, DINT_TO_INT, REAL_TO_LREAL, LREAL_TO_REAL, TRUNC)",
                                 n));
  return fail(why, fmt::format("{}: no free block computes it", n));
}

std::string mapping_markdown() {
  std::string s = "| IEC | inputs | free blocks | note |\n|---|---|---|---|\n";
  for (const auto& e : kTable)
    s += fmt::format("| {} | {} | {} | {} |\n", e.iec, e.inputs, e.blocks, e.note.empty() ? "" : e.note);
  return s;
}

}  // namespace fbc::port::iec

namespace fbc::port::iec {

bool looks_literal(std::string_view s) {
  if (s.empty()) return false;
  const char c = s.front();
  if (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.') return true;
  if (s.find('#') != std::string_view::npos) return true;
  const std::string u = upper(s);
  return u == "TRUE" || u == "FALSE";
}

std::string upper(std::string_view s) {
  std::string u(s);
  for (auto& ch : u) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return u;
}

// IEC identifiers are case-insensitive: a name that is a keyword, a type or a standard function
// in any case is taken, and gets a suffix (the original travels in addData).
bool reserved(std::string_view name) {
  const std::string u = upper(name);
  static const std::set<std::string> kWords = {
      "ABS",      "ACOS",      "ACTION",   "ADD",      "AND",     "ANY",      "ARRAY",     "ASIN",    "AT",
      "ATAN",     "BOOL",      "BY",       "BYTE",     "CASE",    "CONFIGURATION", "CONSTANT", "COS", "CTD",
      "CTU",      "CTUD",      "DATE",     "DINT",     "DIV",     "DO",       "DT",        "DWORD",   "ELSE",
      "ELSIF",    "END",       "EQ",       "EXIT",     "EXP",     "EXPT",     "FALSE",     "FOR",     "FUNCTION",
      "F_TRIG",   "GE",        "GT",       "IF",       "INT",     "LE",       "LIMIT",     "LINT",    "LN",
      "LOG",      "LREAL",     "LT",       "LWORD",    "MAX",     "MIN",      "MOD",       "MOVE",    "MUL",
      "MUX",      "NE",        "NOT",      "OF",       "OR",      "PROGRAM",  "REAL",      "REPEAT",  "RESOURCE",
      "RETURN",   "RS",        "R_TRIG",   "SEL",      "SIN",     "SINT",     "SQRT",      "SR",      "STEP",
      "STRING",   "SUB",       "TAN",      "TASK",     "THEN",    "TIME",     "TO",        "TOD",     "TOF",
      "TON",      "TP",        "TRUE",     "TRUNC",    "TYPE",    "UDINT",    "UINT",      "ULINT",   "UNTIL",
      "USINT",    "VAR",       "WHILE",    "WITH",     "WORD",    "XOR",      "WSTRING",   "TRANSITION",
      // EN and ENO are every call's; the blocks of IEC 61131-3's Annex F, which matiec's library has.
      "EN",       "ENO",       "RAMP",     "HYSTERESIS", "INTEGRAL", "DERIVATIVE", "PID", "LIMITALARM",
      "ANALOG_LIMITALARM", "RTC", "SEMA",  "SHL",      "SHR",     "ROL",      "ROR",       "LEN",     "LEFT",
      "RIGHT",    "MID",       "CONCAT",   "INSERT",   "DELETE",  "REPLACE",  "FIND",      "BCD_TO_INT",
      "INT_TO_BCD", "NOW",    "MUX",      "SET",      "RESET",   "INTERVAL", "PRIORITY",  "SINGLE",  "ON",
      "READ_ONLY", "READ_WRITE", "RETAIN", "NON_RETAIN", "OVERLAP", "REF", "NULL", "THIS", "SUPER"};
  return kWords.count(u) > 0 || u.rfind("END_", 0) == 0 || u.rfind("VAR_", 0) == 0;
}

// A name IEC reserves (a keyword, a standard function or block, EN) gets "_v": IEC allows no name
// that ends in '_' (matiec refuses limit_); the chart's own name rides along in addData.
std::string safe_name(std::string_view name) { return reserved(name) ? std::string(name) + "_v" : std::string(name); }

namespace {

// T#1h2m3s4ms5us6ns, T#1.5s, T#-5ms: nanoseconds.
std::optional<double> duration_ns(std::string_view s, std::string* why) {
  bool negative = false;
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) negative = s.front() == '-', s.remove_prefix(1);
  static const std::pair<std::string_view, double> kUnits[] = {{"D", 86400e9}, {"H", 3600e9}, {"MS", 1e6},
                                                                {"M", 60e9},   {"S", 1e9},     {"US", 1e3},
                                                                {"NS", 1}};
  const std::string u = upper(s);
  std::size_t k = 0;
  double ns = 0;
  bool any = false;
  while (k < u.size()) {
    if (u[k] == '_') {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < u.size() && (std::isdigit(static_cast<unsigned char>(u[e])) || u[e] == '.' || u[e] == '_')) ++e;
    if (e == k) {
      if (why) *why = fmt::format("'{}' is not a duration: a number must come before each unit (T#1m30s)", s);
      return std::nullopt;
    }
    std::string num = u.substr(k, e - k);
    num.erase(std::remove(num.begin(), num.end(), '_'), num.end());
    double unit = 0;
    std::size_t len = 0;
    for (const auto& [name, f] : kUnits)
      if (u.compare(e, name.size(), name) == 0) {
        // "M" must not take the "MS" of milliseconds: kUnits lists MS first.
        unit = f;
        len = name.size();
        break;
      }
    if (len == 0) {
      if (why) *why = fmt::format("'{}' is not a duration: a unit (d, h, m, s, ms, us, ns) must follow {}", s, num);
      return std::nullopt;
    }
    ns += std::stod(num) * unit;
    k = e + len;
    any = true;
  }
  if (!any) {
    if (why) *why = "an empty duration";
    return std::nullopt;
  }
  return negative ? -ns : ns;
}

}  // namespace

std::optional<double> interval_ns(std::string_view text, std::string* why) {
  const std::string u = upper(text);
  if (u.rfind("P", 0) != 0) {
    std::string w;
    const auto lit = parse_literal(text, &w);
    if (!lit || !lit->time) {
      if (why) *why = fmt::format("'{}' is not a cycle time: write T#10ms (or, as CODESYS does, PT0.01S)", text);
      return std::nullopt;
    }
    return std::stod(lit->text) * 1e9;
  }
  // xs:duration: P [nD] [T [nH] [nM] [nS]], the seconds with a fraction.
  double ns = 0;
  bool in_time = false, any = false;
  for (std::size_t k = 1; k < u.size();) {
    if (u[k] == 'T' && !in_time) {
      in_time = true;
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < u.size() && (std::isdigit(static_cast<unsigned char>(u[e])) || u[e] == '.')) ++e;
    if (e == k || e == u.size()) break;
    const double v = std::stod(u.substr(k, e - k));
    const char unit = u[e];
    double f = 0;
    if (!in_time && unit == 'D') f = 86400e9;
    else if (in_time && unit == 'H') f = 3600e9;
    else if (in_time && unit == 'M') f = 60e9;
    else if (in_time && unit == 'S') f = 1e9;
    if (f == 0) {
      if (why)
        *why = fmt::format("'{}' is not a cycle time: an XML duration of days, hours, minutes and seconds "
                           "(PT0.05S) has no '{}' {}",
                           text, unit, in_time ? "after T" : "before T");
      return std::nullopt;
    }
    ns += v * f;
    any = true;
    k = e + 1;
    if (k == u.size()) return ns;
  }
  if (why && any) *why = fmt::format("'{}' is not a cycle time: malformed XML duration (write PT0.05S)", text);
  if (why && !any) *why = fmt::format("'{}' is not a cycle time: an XML duration names a span (PT0.05S)", text);
  return std::nullopt;
}

std::optional<Literal> parse_literal(std::string_view text, std::string* why) {
  Literal lit;
  std::string s(text);
  const std::string u = upper(s);
  // TYPE#value: the type first (INT#16#FF has two '#').
  static const std::pair<std::string_view, std::optional<DataType>> kTypes[] = {
      {"BOOL", DataType::BOOL}, {"INT", DataType::INT},   {"DINT", DataType::DINT}, {"REAL", DataType::REAL},
      {"LREAL", DataType::LREAL}, {"TIME", std::nullopt}, {"T", std::nullopt},      {"LTIME", std::nullopt}};
  const auto hash = u.find('#');
  if (hash != std::string::npos) {
    const std::string prefix = u.substr(0, hash);
    bool typed = false;
    for (const auto& [name, t] : kTypes)
      if (prefix == name) {
        typed = true;
        if (!t) {
          std::string w;
          const auto ns = duration_ns(std::string_view(s).substr(hash + 1), &w);
          if (!ns) {
            if (why) *why = w;
            return std::nullopt;
          }
          lit.time = true;
          lit.type = DataType::REAL;
          lit.text = fmt::format("{}", *ns / 1e9);
          return lit;
        }
        lit.type = t;
        s = s.substr(hash + 1);
        break;
      }
    if (!typed && prefix != "2" && prefix != "8" && prefix != "16") {
      if (why)
        *why = fmt::format("'{}': type {} is not one fbchart has (BOOL, INT, DINT, REAL, LREAL, TIME)", text, prefix);
      return std::nullopt;
    }
  }
  const std::string v = upper(s);
  if (v == "TRUE" || v == "FALSE") {
    if (lit.type && lit.type != DataType::BOOL) {
      if (why) *why = fmt::format("'{}': TRUE/FALSE is a BOOL", text);
      return std::nullopt;
    }
    lit.type = DataType::BOOL;
    lit.text = v == "TRUE" ? "true" : "false";
    return lit;
  }
  bool negative = false;
  std::string body = v;
  if (!body.empty() && (body[0] == '-' || body[0] == '+')) negative = body[0] == '-', body = body.substr(1);
  body.erase(std::remove(body.begin(), body.end(), '_'), body.end());
  if (const auto h = body.find('#'); h != std::string::npos) {
    const int base = std::atoi(body.substr(0, h).c_str());
    if (base != 2 && base != 8 && base != 16) {
      if (why) *why = fmt::format("'{}': base {} is not 2, 8 or 16", text, base);
      return std::nullopt;
    }
    const std::string digits = body.substr(h + 1);
    if (digits.empty()) {
      if (why) *why = fmt::format("'{}': no digits after '#'", text);
      return std::nullopt;
    }
    long long value = 0;
    for (const char c : digits) {
      const int d = std::isdigit(static_cast<unsigned char>(c)) ? c - '0' : (c >= 'A' && c <= 'F') ? c - 'A' + 10 : 99;
      if (d >= base) {
        if (why) *why = fmt::format("'{}': '{}' is not a base-{} digit", text, c, base);
        return std::nullopt;
      }
      value = value * base + d;
      if (value > 0xFFFFFFFFLL) {
        if (why) *why = fmt::format("'{}' is beyond 32 bits", text);
        return std::nullopt;
      }
    }
    // IEC: a based literal gives the bit pattern; 16#FFFF as INT is -1, as DINT 65535.
    if (lit.type == DataType::INT && value <= 0xFFFF && value > 0x7FFF) value -= 0x10000;
    if (lit.type == DataType::DINT && value > 0x7FFFFFFFLL) value -= 0x100000000LL;
    lit.text = std::to_string(negative ? -value : value);
    lit.integer = !lit.type;
    if (lit.type == DataType::BOOL && value > 1) {
      if (why) *why = fmt::format("'{}' is no BOOL", text);
      return std::nullopt;
    }
    if (lit.type == DataType::BOOL) lit.text = value ? "true" : "false";
    return lit;
  }
  if (body.empty() || !(std::isdigit(static_cast<unsigned char>(body[0])) || body[0] == '.')) {
    if (why) *why = fmt::format("'{}' is neither a number nor a variable name", text);
    return std::nullopt;
  }
  char* end = nullptr;
  std::strtod(body.c_str(), &end);
  if (*end != '\0') {
    if (why) *why = fmt::format("'{}' is not a number", text);
    return std::nullopt;
  }
  const bool real = body.find_first_of(".E") != std::string::npos;
  if (real && lit.type && is_integer(*lit.type)) {
    if (why) *why = fmt::format("'{}': a {} has no fraction", text, type_name(*lit.type));
    return std::nullopt;
  }
  if (real && !lit.type) lit.type = DataType::REAL;  // IEC: ANY_REAL; REAL unless written LREAL#
  lit.integer = !real && !lit.type;
  std::string out = (negative ? "-" : "") + body;
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lit.type == DataType::BOOL) {
    if (out != "0" && out != "1") {
      if (why) *why = fmt::format("'{}' is no BOOL", text);
      return std::nullopt;
    }
    out = out == "1" ? "true" : "false";
  }
  lit.text = out;
  return lit;
}

}  // namespace fbc::port::iec
