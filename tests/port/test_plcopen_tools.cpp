// PLCopen import as the writing tool runs it (issue 34): the run sequence by the rule of the tool
// and version that wrote the file, <dataTypes> aliases, BOOL literals, CODESYS's task form. Each
// sample in tests/port/plcopen is written in the tool's form; the cycles expected are worked out
// from the tool's documented rule (the sample README says which), not from fbchart.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tests/support/chart_fixture.hpp"

using namespace fbc::testing;

namespace {

std::string plcopen_sample(const std::string& name) { return source_dir() + "/tests/port/plcopen/" + name; }

// Imports `file` (with `options`) into dir/name.xml and runs it for `cycles` of 20 ms, tracing
// `signals`: each traced row, its cells after the time.
std::vector<std::vector<std::string>> imported_run(const TempDir& dir, const std::string& name, const std::string& file,
                                                   const std::string& options, int cycles, const std::string& signals) {
  auto r = run_fbchart(fmt::format("import plcopen {} {} -o {}", quoted(file), options, quoted(dir.file(name + ".xml"))));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  r = run_fbchart(fmt::format("run {} --duration {}ms --trace {} -o {}", quoted(dir.file(name + ".xml")), 20 * cycles,
                              signals, quoted(dir.file(name + "_run"))));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::vector<std::vector<std::string>> rows;
  for (const auto& line : csv_lines(file_contents(dir.file(name + "_run/trace.csv")))) {
    if (line.empty() || line[0] == '#' || line.rfind("time", 0) == 0) continue;
    auto cells = split_at(line, ',');
    cells.erase(cells.begin());
    rows.push_back(cells);
  }
  return rows;
}

}  // namespace

TEST_CASE("plcopen import: a Beremiz counter runs in today's file order, or in sheet order as Beremiz did before "
          "2022-10-28",
          "[port][plcopen][issue34]") {
  // cnt := ADD(cnt, 1) first in the file, out := cnt above it on the sheet. Beremiz since its
  // Python 3 port (commit 8b360aee, 2022-10-28) keeps the file's order: out = cnt = n in cycle n.
  // Before, it sorted by place: out := cnt ran first, so out = n − 1.
  TempDir dir;
  const std::string file = plcopen_sample("beremiz_counter.xml");
  const auto today = imported_run(dir, "today", file, "", 5, "out,cnt");
  REQUIRE(today.size() == 5);
  for (int n = 1; n <= 5; ++n) {
    CHECK(today[n - 1][0] == std::to_string(n));
    CHECK(today[n - 1][1] == std::to_string(n));
  }
  const auto before = imported_run(dir, "sheet", file, "--order sheet", 5, "out,cnt");
  REQUIRE(before.size() == 5);
  for (int n = 1; n <= 5; ++n) {
    CHECK(before[n - 1][0] == std::to_string(n - 1));
    CHECK(before[n - 1][1] == std::to_string(n));
  }
  // The same file saved in 2021 is read by the rule of its time, and the note says why.
  std::string old = file_contents(file);
  old.replace(old.find("modificationDateTime=\"2024"), 26, "modificationDateTime=\"2021");
  const std::string old_file = dir.write("old.xml", old);
  const auto r = run_fbchart("import plcopen " + quoted(old_file) + " -o " + quoted(dir.file("old_chart.xml")));
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("saved 2021-05-21, when Beremiz still ran them in sheet order"));
  CHECK(imported_run(dir, "old_auto", old_file, "", 3, "out,cnt") == std::vector<std::vector<std::string>>(before.begin(), before.begin() + 3));
  // --order takes only its three values.
  CHECK(run_fbchart("import plcopen " + quoted(file) + " --order random").exit_code == 2);
}

TEST_CASE("plcopen import: <dataTypes> aliases are their base type, TRUE and FALSE are BOOL, an undeclared type is "
          "one error at its declaration",
          "[port][plcopen][issue34]") {
  TempDir dir;
  // q := AND(TRUE, en) with en TRUE; sel_out (of LEVEL, an alias of HMI_INT, an alias of INT) :=
  // SEL(FALSE, level, 3) = level = 5.
  const auto rows = imported_run(dir, "types", plcopen_sample("beremiz_types.xml"), "", 2, "q,sel_out");
  REQUIRE(rows.size() == 2);
  CHECK(rows[1] == std::vector<std::string>{"1", "5"});
  CHECK_THAT(file_contents(dir.file("types.xml")), Catch::Contains("<param name=\"level\" type=\"INT\" value=\"5\"/>"));

  const auto r = run_fbchart("import plcopen " + quoted(plcopen_sample("beremiz_unknown_type.xml")));
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  const auto lines = lines_of(r.err);
  REQUIRE(lines.size() == 2);  // the one error and the count: nothing it causes is said again
  CHECK_THAT(lines[0], Catch::EndsWith("beremiz_unknown_type.xml:5:100: error: variable 'level': type 'PUMP_LEVEL' is "
                                       "declared nowhere in the file: no <dataType> of that name, no function block, "
                                       "no IEC standard one; declare it (TYPE PUMP_LEVEL : INT in <dataTypes>) or "
                                       "import the library that has it"));
}

TEST_CASE("plcopen import: CODESYS's task with an XML duration (PT0.05S) and typeName=\"\"", "[port][plcopen][issue34]") {
  TempDir dir;
  const auto r = run_fbchart("import plcopen " + quoted(plcopen_sample("codesys_tasks.xml")) + " -o " +
                             quoted(dir.file("c.xml")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string chart = file_contents(dir.file("c.xml"));
  CHECK_THAT(chart, Catch::Contains("<group number=\"1\" sampling=\"50 ms\"/>"));
  CHECK_THAT(chart, Catch::Contains("task 'MainTask' (priority 1, interval PT0.05S)"));
  // XML durations as the schema writes them; years and months have no fixed length.
  std::string bad = file_contents(plcopen_sample("codesys_tasks.xml"));
  bad.replace(bad.find("PT0.05S"), 7, "P1M");
  const auto b = run_fbchart("import plcopen " + quoted(dir.write("bad.xml", bad)));
  CHECK(b.exit_code == 2);
  CHECK_THAT(b.err, Catch::Contains("task 'MainTask': 'P1M' is not a cycle time: an XML duration of days, hours, "
                                    "minutes and seconds (PT0.05S) has no 'M' before T"));
}

TEST_CASE("plcopen import: a variable read before it is assigned starts at its initial value, behind a feedback pin "
          "too",
          "[port][plcopen][issue34]") {
  // osc := NOT(osc), osc FALSE at start: IEC gives TRUE, FALSE, TRUE, ... from cycle 1. NOT's Q
  // starts at 1 in fbchart, so reading it directly would run one cycle late.
  TempDir dir;
  const auto rows = imported_run(dir, "osc", plcopen_sample("beremiz_oscillator.xml"), "", 4, "osc");
  REQUIRE(rows.size() == 4);
  for (int n = 1; n <= 4; ++n) CHECK(rows[n - 1][0] == (n % 2 == 1 ? "1" : "0"));
  // Initialised TRUE, NOT's own start serves: FALSE from cycle 1.
  std::string text = file_contents(plcopen_sample("beremiz_oscillator.xml"));
  text.replace(text.find("value=\"FALSE\""), 13, "value=\"TRUE\"");
  const auto t = imported_run(dir, "osc_true", dir.write("osc_true_src.xml", text), "", 2, "osc");
  REQUIRE(t.size() == 2);
  CHECK(t[0][0] == "0");
  CHECK(t[1][0] == "1");
}

TEST_CASE("plcopen import: an in-out variable takes its declared type, literal operands the type they are assigned to",
          "[port][plcopen][issue34]") {
  // As Beremiz's own tests/projects/mqtt_client: acc := ADD(acc, 1) through an in-out variable of
  // DINT, r := MOD(acc, 50), out := SEL(GT(r, 24), 24, 666) into a DINT. Following the in-out's loop
  // typed ADD by its literal (INT), and SEL of two literals was INT where out is DINT.
  TempDir dir;
  const auto rows = imported_run(dir, "dint", plcopen_sample("beremiz_dint_counter.xml"), "", 30, "acc,r,out");
  REQUIRE(rows.size() == 30);
  for (int n = 1; n <= 30; ++n) {
    INFO("cycle " << n);
    CHECK(rows[n - 1] == std::vector<std::string>{std::to_string(n), std::to_string(n % 50), n % 50 > 24 ? "666" : "24"});
  }
  const std::string chart = file_contents(dir.file("dint.xml"));
  CHECK_THAT(chart, Catch::Contains("<block type=\"ADD_D\"") && Catch::Contains("<block type=\"NSW_D\""));
}

TEST_CASE("plcopen import: the svghmi types Beremiz adds to a project are read as its library declares them",
          "[port][plcopen][issue34]") {
  // HMI_INT and HMI_BOOL, named in plc.xml but declared in Beremiz's svghmi/pous.xml: shown :=
  // MUL(setpoint, 2) = 42 with setpoint 21, released := NOT(pressed) = FALSE with pressed TRUE.
  TempDir dir;
  const auto rows = imported_run(dir, "hmi", plcopen_sample("beremiz_svghmi.xml"), "", 2, "shown,released");
  REQUIRE(rows.size() == 2);
  CHECK(rows[1] == std::vector<std::string>{"42", "0"});
  const auto r = run_fbchart("import plcopen " + quoted(plcopen_sample("beremiz_svghmi.xml")));
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("note: type HMI_INT of variable 'setpoint' is not declared in the file: Beremiz's "
                                    "svghmi library (svghmi/pous.xml) declares it as INT, and it is read so"));
  // The file's own declaration wins over the library's.
  std::string own = file_contents(plcopen_sample("beremiz_svghmi.xml"));
  own.replace(own.find("<dataTypes>"), 11, "<dataTypes><dataType name=\"HMI_INT\"><baseType><DINT/></baseType></dataType>");
  const auto o = run_fbchart("import plcopen " + quoted(dir.write("own.xml", own)));
  CHECK(o.exit_code == 0);
  CHECK_THAT(o.out, Catch::Contains("<param name=\"setpoint\" type=\"DINT\" value=\"21\"/>"));
}

TEST_CASE("plcopen import: CTU and CTD count as matiec's library does, a constant read before it is assigned starts "
          "at the variable's value",
          "[port][plcopen][issue34]") {
  // beremiz_counters.xml: blink := NOT(blink); load := NOT(started), started := TRUE (load TRUE in
  // cycle 1 only); CTU0(CU := blink, R := FALSE, PV := 5), CTD0(CD := blink, LD := load, PV := 3).
  // matiec's lib/counter.txt, which Beremiz compiles with: CTU counts an edge while CV < PV, CTD while
  // CV > 0, LD first. Edges of blink in cycles 1, 3, 5, ...: count = min((n+1)/2, 5), done from
  // cycle 9; remaining = 3 loaded in cycle 1, then 2, 1, 0 in cycles 3, 5, 7, empty from cycle 7.
  // (Beremiz's generator and matiec gave these 20 cycles too, docs/porting.md.)
  TempDir dir;
  const auto rows = imported_run(dir, "cnt", plcopen_sample("beremiz_counters.xml"), "", 20, "blink,count,done,remaining,empty");
  REQUIRE(rows.size() == 20);
  for (int n = 1; n <= 20; ++n) {
    INFO("cycle " << n);
    const int count = std::min((n + 1) / 2, 5), remaining = std::max(3 - (n - 1) / 2, 0);
    CHECK(rows[n - 1] == std::vector<std::string>{n % 2 ? "1" : "0", std::to_string(count), count >= 5 ? "1" : "0",
                                                  std::to_string(remaining), remaining <= 0 ? "1" : "0"});
  }
}

TEST_CASE("plcopen import: CTUD counts as matiec's library does: R, then LD, then up or down, neither on both edges",
          "[port][plcopen][issue34]") {
  // beremiz_ctud.xml: CU on fast (an edge every other cycle), CD on slow (every fourth), LD on first
  // (TRUE in cycle 2 only: it is assigned after the call), PV 3. By matiec's lib/counter.txt: in
  // cycle 1 both edges come together, so CV stays 0; cycle 2 loads 3; up is then blocked at PV, and
  // each edge of slow takes one off until the next edge of fast puts it back. Beremiz's generator
  // and matiec give this sequence of CV over 30 cycles (docs/porting.md).
  const std::vector<int> level = {0,3,3,2,3,3,3,2,3,3,3,2,3,3,3,2,3,3,3,2,3,3,3,2,3,3,3,2,3,3};
  TempDir dir;
  const auto rows = imported_run(dir, "ctud", plcopen_sample("beremiz_ctud.xml"), "", 30, "level,full,none");
  REQUIRE(rows.size() == 30);
  for (std::size_t n = 0; n < 30; ++n) {
    INFO("cycle " << n + 1);
    CHECK(rows[n] == std::vector<std::string>{std::to_string(level[n]), level[n] >= 3 ? "1" : "0", level[n] <= 0 ? "1" : "0"});
  }
}

namespace {

// IEC 61131-3's standard function blocks as matiec's library computes them (lib/timer.txt,
// lib/edge_detection.txt, lib/counter.txt), for the machine sample's reference run.
// matiec's timers share one machine: idle (0), timing from an edge (1), elapsed (2); a cancelling
// level returns it to idle.
struct IecTimer {
  int state = 0;
  bool prev_in = false;
  long start_ms = 0;
  void advance(bool edge, bool cancel, long pt_ms, long now_ms) {
    if (state == 0 && edge) state = 1, start_ms = now_ms;
    else if (cancel) state = 0;
    else if (state == 1 && start_ms + pt_ms <= now_ms) state = 2;
  }
};
struct IecTon : IecTimer {  // TON: Q once IN has been TRUE for PT, timed on the task's clock
  bool q = false;
  void call(bool in, long pt_ms, long now_ms) {
    advance(!prev_in && in, !in, pt_ms, now_ms);
    q = state == 2;
    prev_in = in;
  }
};
struct IecRTrig {
  bool m = false, q = false;
  void call(bool clk) { q = clk && !m, m = clk; }
};
struct IecFTrig {
  bool m = false, q = false;
  void call(bool clk) { q = !clk && !m, m = !clk; }
};
struct IecCtu {
  IecRTrig cu_t;
  int cv = 0;
  bool q = false;
  void call(bool cu, bool r, int pv) {
    cu_t.call(cu);
    if (r) cv = 0;
    else if (cu_t.q && cv < pv) ++cv;
    q = cv >= pv;
  }
};
struct IecTp : IecTimer {  // TP: a pulse of PT from a rising edge of IN, not retriggered while it runs
  bool q = false;
  void call(bool in, long pt_ms, long now_ms) {
    advance(!prev_in && in, false, pt_ms, now_ms);
    if (state == 2 && !in) state = 0;
    q = state == 1;
    prev_in = in;
  }
};
struct IecTof : IecTimer {  // TOF: Q while IN and for PT after its falling edge
  bool q = false;
  void call(bool in, long pt_ms, long now_ms) {
    advance(prev_in && !in, in, pt_ms, now_ms);
    q = in || state == 1;
    prev_in = in;
  }
};
struct IecCtd {
  IecRTrig cd_t;
  int cv = 0;
  void call(bool cd, bool ld, int pv) {
    cd_t.call(cd);
    if (ld) cv = pv;
    else if (cd_t.q && cv > 0) --cv;
  }
};
// A BOOL as the trace writes it.
std::string trace_bit(bool x) { return x ? "1" : "0"; }

// The sample's function block STATION: TON0(IN, PT); R_TRIG0(TON0.Q); CTU0(R_TRIG0.Q, RST, 3).
struct IecStation {
  IecTon ton;
  IecRTrig rise;
  IecCtu ctu;
  void call(bool in, long pt_ms, bool rst, long now_ms) {
    ton.call(in, pt_ms, now_ms);
    rise.call(ton.q);
    ctu.call(rise.q, rst, 3);
  }
};

}  // namespace

TEST_CASE("plcopen import: a Beremiz machine with a user function block of TON, R_TRIG and CTU, F_TRIG, SEL and MUX "
          "runs cycle for cycle as IEC's library computes it",
          "[port][plcopen][issue34]") {
  // beremiz_machine.xml, in today's Beremiz order (file order): tick := tick + 1; part := tick MOD 7
  // > 2; st1(part, pt1 = T#40ms, reset), st2(part, T#60ms, FALSE) of the function block STATION;
  // F_TRIG0(part); speed := SEL(st1.DONE, 10, 20); stage := MUX(st2.N, 0, 100, 200, 300); reset :=
  // tick = 40, read by st1 one cycle later. The reference below runs the program's statements in
  // that order on matiec's definitions of the standard blocks, with the clock of Beremiz's test
  // mode (20 ms more each cycle). Beremiz's generator and matiec gave the same 60 cycles
  // (docs/porting.md).
  TempDir dir;
  const auto rows = imported_run(dir, "machine", plcopen_sample("beremiz_machine.xml"), "", 60,
                                 "tick,part,count1,full1,count2,drop,speed,stage,reset");
  REQUIRE(rows.size() == 60);
  IecStation st1, st2;
  IecFTrig f_trig0;
  int tick = 0;
  bool reset = false;
  for (int n = 1; n <= 60; ++n) {
    INFO("cycle " << n);
    const long now_ms = 20L * (n - 1);
    tick += 1;
    const bool part = tick % 7 > 2;
    st1.call(part, 40, reset, now_ms);
    st2.call(part, 60, false, now_ms);
    f_trig0.call(part);
    const int speed = st1.ctu.q ? 20 : 10;
    const int k = st2.ctu.cv;
    const int stage = k == 1 ? 100 : k == 2 ? 200 : k == 3 ? 300 : 0;
    reset = tick == 40;
    CHECK(rows[n - 1] == std::vector<std::string>{std::to_string(tick), trace_bit(part), std::to_string(st1.ctu.cv),
                                                  trace_bit(st1.ctu.q), std::to_string(st2.ctu.cv), trace_bit(f_trig0.q),
                                                  std::to_string(speed), std::to_string(stage), trace_bit(reset)});
  }
}

TEST_CASE("plcopen import: Beremiz function blocks nested two deep, with TP, TOF, CTD, SR, LIMIT, MAX and a REAL "
          "output fed back, run cycle for cycle as IEC's library computes them",
          "[port][plcopen][issue34]") {
  // beremiz_nested.xml: INNER(IN, PT) calls TP0 and TOF0; OUTER(GO, T1 := T#60ms, X, LOAD) calls
  // in1 : INNER, then Y := Y + (X - Y) * K (K := 0.25, Y an output starting at 0.0), then CTD0(CD :=
  // in1.F, LD := LOAD, PV := 4). The program: tick := tick + 1; go := tick MOD 9 < 6; o1(go, pt :=
  // T#40ms, INT_TO_REAL(tick), tick = 1); TON0(go, pt); ylim := LIMIT(0.0, o1.Y, 10.0); SR0(S1 :=
  // TON0.Q, R := o1.F); big := MAX(tick, o1.REST). The reference runs these statements, in the order
  // Beremiz's generator writes them, on matiec's definitions, each REAL step rounded to float as the
  // compiled C does; Beremiz's generator and matiec gave the same 60 cycles (docs/porting.md).
  TempDir dir;
  const auto rows = imported_run(dir, "nested", plcopen_sample("beremiz_nested.xml"), "", 60,
                                 "tick,go,p,f,y,rest,tq,ylim,latch,big");
  REQUIRE(rows.size() == 60);
  IecTp tp0;
  IecTof tof0;
  IecCtd ctd0;
  IecTon ton0;
  bool latch = false;
  float y = 0.0F;
  const float k = 0.25F;
  int tick = 0;
  for (int n = 1; n <= 60; ++n) {
    INFO("cycle " << n);
    const long now_ms = 20L * (n - 1), pt_ms = 40;
    tick += 1;
    const bool go = tick % 9 < 6;
    tp0.call(go, pt_ms, now_ms);
    tof0.call(go, pt_ms, now_ms);
    const float x = static_cast<float>(tick), dx = x - y, step = dx * k;
    y = y + step;
    ctd0.call(tof0.q, tick == 1, 4);
    ton0.call(go, pt_ms, now_ms);
    const float ylim = std::min(std::max(0.0F, y), 10.0F);
    latch = ton0.q || (!tof0.q && latch);
    const auto& r = rows[n - 1];
    REQUIRE(r.size() == 10);
    CHECK(std::vector<std::string>{r[0], r[1], r[2], r[3], r[5], r[6], r[8], r[9]} ==
          std::vector<std::string>{std::to_string(tick), trace_bit(go), trace_bit(tp0.q), trace_bit(tof0.q), std::to_string(ctd0.cv),
                                   trace_bit(ton0.q), trace_bit(latch), std::to_string(std::max(tick, ctd0.cv))});
    CHECK(std::stof(r[4]) == y);
    CHECK(std::stof(r[7]) == ylim);
  }
}

TEST_CASE("plcopen import: subranges, enumerations and initial values other than 0 read before the assignment, as "
          "matiec runs them",
          "[port][plcopen][issue34]") {
  // beremiz_initial.xml, in file order: tick := tick + 1; fill : PCT (INT (0..100)) := 30 tick - 50;
  // low : LEVEL (an alias of PCT) := fill - 7; prev := mode, then mode := OP_MODE#HALT, mode an
  // enumeration (IDLE, RUN, HALT) starting at the type's RUN; osc := NOT(osc), osc TRUE; before :=
  // cnt, then cnt := cnt + 3, cnt DINT 10; rprev := r, then r := r * 0.5, r 8.0; early := target,
  // then target := sp, target -3, sp a parameter 4; pulse := TON0(osc, T#0s).Q and hold :=
  // TOF0(osc, T#0s).Q, on matiec's timers (IecTon, IecTof above); keep := keep. matiec keeps a subrange's value unchecked (its
  // range check is called on no assignment), numbers an enumeration from 0 and starts each variable
  // at its initial value; Beremiz's generator and matiec gave these 10 cycles (docs/porting.md).
  TempDir dir;
  const auto imported = run_fbchart(fmt::format("import plcopen {} -o {}", quoted(plcopen_sample("beremiz_initial.xml")),
                                                quoted(dir.file("notes.xml"))));
  REQUIRE(imported.exit_code == 0);
  CHECK_THAT(imported.err, Catch::Contains("variable 'mode' of enumeration OP_MODE is an INT in the chart, as matiec "
                                           "holds it: IDLE = 0, RUN = 1, HALT = 2"));
  CHECK_THAT(imported.err, Catch::Contains("variable 'low' (INT (0..100)) is held as INT in the chart"));
  // keep := keep, which matiec compiles and runs as a no-op (keep stays 7).
  CHECK_THAT(imported.err, Catch::Contains("'keep := keep' keeps 'keep' as it is"));
  CHECK_THAT(imported.err, !Catch::Contains(": error:"));
  const auto rows = imported_run(dir, "initial", plcopen_sample("beremiz_initial.xml"), "", 10,
                                 "tick,fill,low,mode,prev,osc,cnt,before,r,rprev,early,pulse,hold");
  REQUIRE(rows.size() == 10);
  IecTon ton0;
  IecTof tof0;
  for (int n = 1; n <= 10; ++n) {
    INFO("cycle " << n);
    const auto& r = rows[n - 1];
    REQUIRE(r.size() == 13);
    const bool osc = n % 2 == 0;
    ton0.call(osc, 0, 20L * (n - 1));
    tof0.call(osc, 0, 20L * (n - 1));
    CHECK(r[11] == trace_bit(ton0.q));
    CHECK(r[12] == trace_bit(tof0.q));
    const int fill = 30 * n - 50;
    CHECK(std::vector<std::string>{r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[10]} ==
          std::vector<std::string>{std::to_string(n), std::to_string(fill), std::to_string(fill - 7), "2",
                                   n == 1 ? "1" : "2", n % 2 == 0 ? "1" : "0", std::to_string(10 + 3 * n),
                                   std::to_string(10 + 3 * (n - 1)), n == 1 ? "-3" : "4"});
    CHECK(std::stod(r[8]) == std::ldexp(8.0, -n));
    CHECK(std::stod(r[9]) == std::ldexp(8.0, 1 - n));
  }
}

TEST_CASE("plcopen import: CODESYS's counters, with its RESET and LOAD for IEC's R and LD", "[port][plcopen][issue34]") {
  // codesys_counters.xml, CODESYS's form (networks in file order): blink := NOT(blink); first :=
  // NOT(started), then started := TRUE; CTU0(CU := blink, RESET := FALSE, PV := 3), CTD0(CD :=
  // blink, LOAD := first, PV := 2). CODESYS's Standard library names the inputs RESET and LOAD
  // (helpme-codesys.com, Standard, Counter); its pages do not say whether CTU stops at PV, Beckhoff's
  // Tc2_Standard CTU page (its CODESYS-based library) says CV counts while CV < PV, as matiec's
  // does, which is what is expected here (assumed for CODESYS). Edges of blink in cycles 1, 3, 5, ...
  TempDir dir;
  const auto rows = imported_run(dir, "cc", plcopen_sample("codesys_counters.xml"), "", 12, "ups,full,downs,empty");
  REQUIRE(rows.size() == 12);
  for (int n = 1; n <= 12; ++n) {
    INFO("cycle " << n);
    const int ups = std::min((n + 1) / 2, 3);
    const int downs = std::max(2 - (n - 1) / 2, 0);  // loaded in cycle 1, whose edge LOAD overrides
    CHECK(rows[n - 1] == std::vector<std::string>{std::to_string(ups), ups >= 3 ? "1" : "0", std::to_string(downs),
                                                  downs <= 0 ? "1" : "0"});
  }
  // CV into a WORD, as CODESYS's own CV is typed: refused at the assignment, saying why.
  std::string word = file_contents(plcopen_sample("codesys_counters.xml"));
  const std::string ups_int = "<variable name=\"ups\"><type><INT/>";
  REQUIRE(word.find(ups_int) != std::string::npos);
  word.replace(word.find(ups_int), ups_int.size(), "<variable name=\"ups\"><type><WORD/>");
  const auto r = run_fbchart("import plcopen " + quoted(dir.write("word.xml", word)) + " -o " + quoted(dir.file("w.xml")));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Matches("(.|\n)*word\\.xml:[0-9]+:[0-9]+: error: 'ups' is WORD and is assigned an INT \\(CTU0\\): "
                                   "IEC would need a conversion here(.|\n)*"));
  CHECK_THAT(r.err, !Catch::Contains("importer fault"));
}
