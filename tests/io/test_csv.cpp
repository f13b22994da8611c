// Reading traces as CSV: fbchart's own, and a drive's trace exported with
// semicolons and decimal commas.
#include <catch2/catch.hpp>
#include <numbers>

#include "runtime/io/csv.hpp"
#include "runtime/io/trace_table.hpp"

using namespace fbc;

TEST_CASE("csv_number: decimal point, and a decimal comma only where ',' separates", "[io][csv]") {
  double v = 0;
  CHECK((csv_number("1.5", ',', &v) && v == 1.5));
  CHECK((csv_number(" -3e-4 ", ',', &v) && v == -3e-4));
  CHECK((csv_number("+2", ',', &v) && v == 2));
  CHECK_FALSE(csv_number("1,5", ',', &v));
  CHECK((csv_number("1,5", ';', &v) && v == 1.5));
  CHECK((csv_number("-0,125", ';', &v) && v == -0.125));
  CHECK((csv_number("1.5", ';', &v) && v == 1.5));
  CHECK_FALSE(csv_number("1.234,5", ';', &v));  // a thousands separator is not read as anything
  CHECK_FALSE(csv_number("1,2,3", ';', &v));
  CHECK_FALSE(csv_number("", ';', &v));
  CHECK_FALSE(csv_number("abc", ',', &v));
  CHECK_FALSE(csv_number("nan", ',', &v));
  CHECK_FALSE(csv_number("inf", ',', &v));
  CHECK_FALSE(csv_number("1e400", ',', &v));
}

TEST_CASE("read_trace_csv: fbchart's own trace, unchanged", "[io][csv]") {
  std::string why;
  const auto t = read_trace_csv("# fbchart 1\ntime [s],w [rad/s],q\n0,1.5,1\n0.001,2.5,0\n", "a.csv", &why);
  INFO(why);
  REQUIRE(t);
  CHECK(t->comments == std::vector<std::string>{"fbchart 1"});
  CHECK(t->names == std::vector<std::string>{"w", "q"});
  CHECK(t->units == std::vector<std::string>{"rad/s", ""});
  CHECK(t->time == std::vector<double>{0, 0.001});
  CHECK(t->columns[0] == std::vector<double>{1.5, 2.5});
  CHECK(t->header_line == 2);
  CHECK(t->header_columns == std::vector<int>{10, 20});
  CHECK(t->row_lines == std::vector<int>{3, 4});
}

TEST_CASE("read_trace_csv: a drive's export: ',', decimal comma, quotes, BOM, '#' lines, time in ms", "[io][csv]") {
  const std::string text =
      "\xEF\xBB\xBF#Trace 1 of drive_1\r\n"
      "#\r\n"
      "\"Time [ms]\";\"n_set [rpm]\";\"r63[0] [1/min]\"\r\n"
      "0;0;-1,5\r\n"
      "\r\n"
      "0,125;1500;2\r\n"
      "0,25 ; 1499,75 ; 3\r\n";
  std::string why;
  const auto t = read_trace_csv(text, "drive.csv", &why);
  INFO(why);
  REQUIRE(t);
  CHECK(t->comments == std::vector<std::string>{"Trace 1 of drive_1", ""});
  CHECK(t->names == std::vector<std::string>{"n_set", "r63[0]"});
  CHECK(t->units == std::vector<std::string>{"rpm", "1/min"});
  REQUIRE(t->time.size() == 3);
  CHECK(t->time[1] == Approx(0.000125).epsilon(1e-15));
  CHECK(t->time[2] == Approx(0.00025).epsilon(1e-15));
  CHECK(t->columns[0] == std::vector<double>{0, 1500, 1499.75});
  CHECK(t->columns[1] == std::vector<double>{-1.5, 2, 3});
  CHECK(t->row_lines == std::vector<int>{4, 6, 7});
}

TEST_CASE("read_trace_csv: what it refuses, with file:line:column", "[io][csv]") {
  const auto error = [](const std::string& text) {
    std::string why;
    CHECK_FALSE(read_trace_csv(text, "r.csv", &why));
    return why;
  };
  CHECK(
      error("n [rpm],time [s]\n0,0\n") ==
      "r.csv:1:1: the first column must be the time, e.g. 'time [s]' or 'Time [ms]'; the header starts with 'n [rpm]'");
  CHECK(error("time,n\n0,0\n") ==
        "r.csv:1:1: the time column 'time' needs a unit of time, e.g. 'time [s]' or 'time [ms]'");
  CHECK_THAT(error("t [rpm],n\n0,0\n"), Catch::StartsWith("r.csv:1:1: the time column 't [rpm]' needs a unit of time"));
  CHECK(error("time [s],n\n0,0\n0.1,x\n") == "r.csv:3:5: field 2 ('n') 'x' is not a number");
  CHECK(error("time [s];n\n0;0\n0,1;1,5,0\n") == "r.csv:3:5: field 2 ('n') '1,5,0' is not a number");
  CHECK(error("time [s],n\n0,0\n0.1,1\n0.1,2\n") ==
        "r.csv:4:1: the time does not increase: 0.1 s after 0.1 s on line 3");
  CHECK(error("time [s],n\n0,0\n0.1\n") == "r.csv:3: 1 fields, the header has 2");
  CHECK(error("# only a comment\n") == "r.csv: empty: no header line");
  // Issue 37, item 8: text after a closing quote was dropped ("2"9 read as 2, "u"junk named u).
  CHECK(error("time [s],n\n0,\"2\"9\n") ==
        "r.csv:2:6: '9' after the closing quote of \"2\": a quoted field ends at its quote, then comes the separator ','");
  CHECK(error("time [s],\"n\"junk\n0,1\n") ==
        "r.csv:1:13: 'junk' after the closing quote of \"n\": a quoted field ends at its quote, then comes the separator "
        "','");
  CHECK(error("time [s],n\n0,\"2\n") == "r.csv:2:3: a quoted field without its closing quote");
}

TEST_CASE("error_line: a reader's message written as a chart's errors are", "[io][csv]") {
  CHECK(error_line("r.csv:3:5: field 2 ('n') 'x' is not a number", "r.csv") ==
        "r.csv:3:5: error: field 2 ('n') 'x' is not a number");
  CHECK(error_line("r.csv:3: 1 fields, the header has 2", "r.csv") == "r.csv:3: error: 1 fields, the header has 2");
  CHECK(error_line("r.csv: empty: no header line", "r.csv") == "r.csv: error: empty: no header line");
  CHECK(error_line("no shards to merge", "r.csv") == "error: no shards to merge");
  // A path with a colon and digits of its own, and a message about another file.
  CHECK(error_line("c:12/r.csv:4:1: bad", "c:12/r.csv") == "c:12/r.csv:4:1: error: bad");
  CHECK(error_line("other.csv:4:1: bad", "r.csv") == "error: other.csv:4:1: bad");
}
