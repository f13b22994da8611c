// A PLCopen TC6 XML file (2.01, or CODESYS's 2.00) read into plain data: its POUs
// with their variables and FBD networks, its tasks, its global variables. Every
// item keeps where it stands in the file, so the importer's errors point there.
// Nothing here knows fbchart's blocks; plcopen_import maps this onto them.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/diagnostics.hpp"

namespace fbc::port::plc {

enum class VarKind { Input, Output, InOut, Local, Temp, External, Global, Access };

struct Var {
  std::string name;
  std::string type;     // "REAL", "BOOL", ...; for a function block instance its type name
  bool derived = false; // type is a user or standard function block (<derived name="..."/>)
  bool array_or_struct = false;
  std::string alias;    // the <dataTypes> name it was declared with (HMI_INT), where `type` is its base (INT)
  std::string range_lower, range_upper;  // a subrange's limits (INT (0..100)), empty for none
  std::string enumeration;               // an enumeration's name (or "(anonymous)"); its `type` is INT
  std::vector<std::pair<std::string, std::int64_t>> enum_values;  // its names and the INT each is
  std::string library;  // the library that declares that name, where the file does not
  std::string initial;  // the initial value's text, empty if none
  bool constant = false;
  VarKind kind = VarKind::Local;
  std::string unit, doc;  // fbchart's addData (unit) and <documentation>
  std::string bico;       // fbchart's addData (bico)
  std::string address;    // a located variable: %IX0.0 (an input), %QW1 (an output), %MW2
  std::string original;   // fbchart's addData: the chart's name where it is an IEC keyword ("int" as "int_")
  std::string qualified;  // fbchart's addData: a sub-chart's parameter, by its place ("load.Jem")
  SourceLoc loc;
};

// A connection of an input point: the element it reads and, for a block, which output.
struct Link {
  std::string ref;      // refLocalId
  std::string formal;   // formalParameter of the source block's output, empty otherwise
  SourceLoc loc;
};

struct Point {
  std::string formal;   // formalParameter on a block; empty for variables
  bool negated = false;
  std::string edge;     // "rising"/"falling"/"" (IEC edge modifiers on an input)
  std::string storage;  // "set"/"reset"/"" (a latching connector)
  std::vector<Link> links;
  bool has_point = false;  // a connectionPointIn/Out is present
  SourceLoc loc;
};

enum class ElemKind { Block, InVariable, OutVariable, InOutVariable, Connector, Continuation, Comment, Other };

struct Elem {
  ElemKind kind = ElemKind::Other;
  std::string tag;        // the element's name, for messages ("jump", "label", ...)
  std::string id;         // localId
  std::string type_name;  // block: typeName
  std::string instance;   // block: instanceName (empty for a function)
  long exec_order = -1;   // executionOrderId; -1 when absent
  std::string expression; // variables
  std::string doc;        // block: its <documentation>, one line
  std::string name;       // connector / continuation
  bool negated = false;   // variables: negated attribute of the element
  std::string modifier;   // variables: the first of negated/edge/storage (or their In/Out forms) set, as written
  std::vector<Point> inputs, inouts, outputs;  // block pins
  Point in;               // outVariable, inOutVariable, connector: what it reads
  SourceLoc loc;
  std::size_t order = 0;  // place in the body, for a stable data-flow order
  double x = 0, y = 0;    // position on the sheet: Beremiz runs unnumbered elements top to bottom, left to right
};

enum class PouKind { Program, FunctionBlock, Function };

struct Pou {
  std::string name;
  PouKind kind = PouKind::Program;
  std::vector<Var> vars;
  std::string body;        // "FBD", "ST", "IL", "LD", "SFC" or "" (no body); CODESYS's CFC reads as FBD
  bool cfc = false;
  SourceLoc body_loc;
  std::vector<Elem> elems;
  std::string dcc_type;    // fbchart's addData: this POU declares the DCC block type of that name
  std::string instance;    // fbchart's addData: the sub-chart instance this POU is ("dyn.load")
  std::string doc;
  SourceLoc loc;

  const Var* var(std::string_view n) const;
};

struct Task {
  std::string name;
  std::string interval;    // as written, "T#10ms"
  std::string single;      // an event-triggered task's trigger variable
  int priority = 0;
  std::vector<std::pair<std::string, std::string>> instances;  // (instance name, POU type name)
  SourceLoc loc;
};

// An <addData><data> block neither fbchart nor a known editor writes.
struct Unknown {
  std::string what;
  bool discardable = false;  // handleUnknown="discard"
  SourceLoc loc;
};

struct Project {
  std::string name;
  std::string schema;      // "2.01" or "2.00"
  std::vector<Pou> pous;
  std::vector<Task> tasks;
  std::vector<Var> globals;  // of every resource and configuration
  std::map<std::string, std::string> global_list;  // global name -> its globalVars name ("inputs", ...)
  std::vector<Unknown> unknown;  // addData and pragmas the importer must not ignore silently
  // <dataTypes> by name, upper case: what each is ("INT" for TYPE HMI_INT : INT, "enum", "struct", ...).
  struct DataTypeDecl {
    std::string name, base;  // base: an elementary type, a derived name, or the kind (array, struct, enum ...)
    bool elementary = false;
    SourceLoc loc;
    std::string library;  // where a type the file does not declare comes from ("Beremiz's svghmi library")
    std::string lower, upper;  // a subrange's limits
    std::vector<std::pair<std::string, std::int64_t>> values;  // an enumeration's names and numbers
    std::string initial;       // the type's initial value, for variables that give none
  };
  std::map<std::string, DataTypeDecl> data_types;
  std::int64_t base_clock_ns = 0;  // fbchart's addData
  // Who wrote it: fileHeader's productName and productVersion ("CODESYS", "CODESYS V3.5 SP14"; Beremiz
  // and the OpenPLC Editor write the user's own product there), and when it was last saved
  // (contentHeader's modificationDateTime, else fileHeader's creationDateTime: "2024-11-04T10:03:17").
  std::string product, product_version, saved;
  std::string chart_doc;
  SourceLoc loc;

  const Pou* pou(std::string_view n) const;
};

// Reads the file; nullopt with errors in d (file:line:column of the PLCopen file) when it is not
// a PLCopen project.
std::optional<Project> read_project(std::string_view xml, const std::string& path, Diagnostics& d);

}  // namespace fbc::port::plc
