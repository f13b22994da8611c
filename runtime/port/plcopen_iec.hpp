// IEC 61131-3 standard functions and function blocks as fbchart's free blocks:
// for each IEC name, the blocks that compute it and how its formal parameters
// meet their connectors. Held as data, so docs/porting.md's table is printed
// from it (`fbchart import --mapping`) and cannot drift from what import does.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/types.hpp"

namespace fbc::port::iec {

// Where a connector of one recipe block takes its value.
struct Arg {
  enum class Kind { Iec, Node, Const };
  Kind kind = Kind::Iec;
  std::string iec;        // Iec: the IEC formal parameter ("IN1", "PT")
  int node = -1;          // Node: an earlier (or, with feedback, later) block of the recipe
  std::string pin;        // Node: its output
  bool feedback = false;  // Node: reads a recipe block that runs later (its previous value)
  std::string value;      // Const: a chart literal
};

struct RecipeBlock {
  std::string type;  // the DCC type: "ADD_I"
  std::string role;  // suffix of its name when a recipe has more than one block ("cmp2"); "" for the main one
  std::vector<std::pair<std::string, Arg>> pins;
};

struct Recipe {
  std::vector<RecipeBlock> blocks;  // in run sequence
  // IEC output formal -> (block, connector); an IEC output absent here cannot be read.
  std::vector<std::pair<std::string, std::pair<int, std::string>>> outputs;
  std::string passthrough;  // MOVE: its output is this IEC input, no block at all
  std::vector<std::pair<std::string, std::string>> unmapped_outputs;  // formal -> why it has no connector
};

// One row of the mapping table, for the docs and for messages.
struct Entry {
  std::string_view iec;
  std::string_view inputs;   // the IEC formals, as a user sees them
  std::string_view blocks;   // "ADD, ADD_I, ADD_D (REAL, INT, DINT)"
  std::string_view note;     // what differs, or why it is not mapped
  bool mapped = true;
};
const std::vector<Entry>& table();

// Is `name` an IEC standard function or function block fbchart knows of (mapped or not)?
bool is_standard(std::string_view name);
// Standard function blocks (with instance state: TON, RS, R_TRIG ...), as opposed to functions.
bool is_function_block(std::string_view name);

// The recipe for IEC `name` on operands of type `t` with `n_inputs` inputs named `formals` (as the
// file names them, upper case); nullopt with the reason in *why when no block computes it.
std::optional<Recipe> recipe(std::string_view name, std::optional<DataType> t, const std::vector<std::string>& formals,
                             std::string* why);

// Which inputs decide a generic function's operand type ("IN1", "IN2" for ADD; "IN0", "IN1" for SEL).
bool is_operand(std::string_view name, std::string_view formal);
// The IEC type its output has when it is not the operand type (GT -> BOOL, INT_TO_REAL -> REAL).
std::optional<DataType> result_type(std::string_view name, std::optional<DataType> operand);

// An IEC literal: 2#1010, 16#FF, INT#-5, REAL#1.5, 1_000.0, TRUE, T#1m30s.
struct Literal {
  std::string text;                // as a chart literal: "10", "1.5", "true", "0.05" (a TIME in s)
  std::optional<DataType> type;    // its type, when written typed or unambiguous (BOOL, REAL with '.')
  bool time = false;               // a TIME: `text` is seconds
  bool integer = false;            // a whole number with no type prefix (fits any integer type)
};
// IEC names are case-insensitive: they compare in upper case ("In1" is "IN1", "add" is "ADD").
// The free block of `base`'s family for type t: LIM -> LIM (REAL), LIM_I (INT), LIM_D (DINT), LIM_SI
// (SINT), LIM_US, LIM_UI, LIM_UD; empty for a type no block of the family takes (BOOL, LREAL).
std::string typed_block(std::string_view base, DataType t);

std::string upper(std::string_view s);

// A name IEC reserves in any case (a keyword, a type, a standard function or block, EN, ENO): it
// cannot name a variable, an instance or a connector.
bool reserved(std::string_view name);
// name, or name + "_v" where IEC reserves it: IEC allows no name that ends in '_' (matiec refuses
// limit_). fbchart's export names so, and its import reads the "_v" back.
std::string safe_name(std::string_view name);

// Whether `text` is written as a literal at all (rather than a variable name).
bool looks_literal(std::string_view text);
std::optional<Literal> parse_literal(std::string_view text, std::string* why);

// A task's interval in ns: IEC's T#20ms / t#1.5s, or the XML Schema duration CODESYS writes
// (PT0.05S, PT1M30S, P1DT2H). nullopt, with why, for anything else, years or months (no fixed length),
// or a negative span.
std::optional<double> interval_ns(std::string_view text, std::string* why);

// The markdown table of docs/porting.md.
std::string mapping_markdown();

}  // namespace fbc::port::iec
