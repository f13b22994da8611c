// A streamed trace: its CSV the same as the in-memory one, the plot's copy bounded and keeping
// every extreme, and a run's memory not growing with its duration (issue 16).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "runtime/io/trace_stream.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

std::vector<SignalInfo> three_signals() {
  return {{"a", {DataType::REAL, 0}, "rad/s"}, {"b", {DataType::LREAL, 0}, ""}, {"c", {DataType::BOOL, 0}, ""}};
}

// Row r's values: a slow sine, a ramp, a flag; with one spike in a and in b at their own rows.
void row_values(std::size_t r, double* v) {
  v[0] = std::sin(static_cast<double>(r) * 1e-5) + (r == 1'234'567 ? 50.0 : 0.0);
  v[1] = static_cast<double>(r) * 0.5 - (r == 2'000'001 ? 1e6 : 0.0);
  v[2] = static_cast<double>((r / 1000) % 2);
}

}  // namespace

TEST_CASE("TraceCsvWriter: in chunks, the same lines as the trace written at once", "[trace]") {
  const auto sig = three_signals();
  std::vector<std::int64_t> ticks;
  std::vector<double> values;
  for (std::size_t r = 0; r < 10'000; ++r) {
    ticks.push_back(static_cast<std::int64_t>(r) * 3);
    values.resize(values.size() + 3);
    row_values(r, &values[values.size() - 3]);
  }
  std::string whole;
  append_csv_rows(whole, sig, 125'000, ticks.data(), values.data(), ticks.size());
  std::FILE* f = std::tmpfile();
  REQUIRE(f);
  TraceCsvWriter w(f, sig, 125'000);
  for (std::size_t at = 0; at < ticks.size(); at += 777)
    w.take(&ticks[at], &values[at * 3], std::min<std::size_t>(777, ticks.size() - at));
  CHECK(w.ok());
  std::string back(static_cast<std::size_t>(std::ftell(f)), '\0');
  std::rewind(f);
  CHECK(std::fread(back.data(), 1, back.size(), f) == back.size());
  std::fclose(f);
  CHECK(back == whole);
  CHECK(whole.rfind("0,0,0,0\n0.000375,", 0) == 0);
}

TEST_CASE("TracePlotCopy: a long trace kept in bounded memory with every extreme", "[trace]") {
  const auto sig = three_signals();
  const std::size_t rows = 3'000'000;  // 9e6 values: over what is kept whole
  TracePlotCopy copy(sig, 1'000'000, 1, rows);
  REQUIRE(copy.enveloped());
  std::vector<std::int64_t> ticks(4096);
  std::vector<double> values(4096 * 3);
  std::vector<double> lo(3, 1e300), hi(3, -1e300);
  for (std::size_t at = 0; at < rows; at += 4096) {
    const std::size_t n = std::min<std::size_t>(4096, rows - at);
    for (std::size_t k = 0; k < n; ++k) {
      ticks[k] = static_cast<std::int64_t>(at + k);
      row_values(at + k, &values[k * 3]);
      for (std::size_t c = 0; c < 3; ++c) {
        lo[c] = std::min(lo[c], values[k * 3 + c]);
        hi[c] = std::max(hi[c], values[k * 3 + c]);
      }
    }
    copy.take(ticks.data(), values.data(), n);
  }
  const TraceTable t = copy.table();
  REQUIRE(t.columns.size() == 3);
  for (std::size_t c = 0; c < 3; ++c) {
    CAPTURE(c);
    const auto& v = t.columns[c];
    const auto& time = t.time_of(c);
    REQUIRE(time.size() == v.size());
    CHECK(v.size() <= 4 * TracePlotCopy::kBuckets);  // bounded, whatever the rows
    CHECK(std::is_sorted(time.begin(), time.end()));
    CHECK(*std::min_element(v.begin(), v.end()) == lo[c]);  // the spikes are kept, exactly
    CHECK(*std::max_element(v.begin(), v.end()) == hi[c]);
    CHECK(time.front() == 0.0);
    CHECK(time.back() == Approx(2999.999));  // the last row, at 1 ms a tick
  }
  CHECK(std::find(t.columns[0].begin(), t.columns[0].end(), hi[0]) - t.columns[0].begin() >= 0);
  const auto spike = std::find(t.columns[0].begin(), t.columns[0].end(), hi[0]) - t.columns[0].begin();
  CHECK(t.time_of(0)[static_cast<std::size_t>(spike)] == Approx(1234.567));  // at its own time
}

TEST_CASE("fbchart run: 5 million rows in a few MB, the plot over all of them", "[trace][cli]") {
#if defined(__SANITIZE_ADDRESS__)
  WARN("under AddressSanitizer a memory limit (ulimit -v) cannot be set: not run");
#else
  TempDir tmp;
  std::string chart = kRampChart;
  chart.replace(chart.find("baseClock=\"250us\""), 17, "baseClock=\"1ms\"");
  const std::string path = tmp.write("ramp.xml", chart);
  // 60 MB of address space: the rows alone would take 80 MB in memory, their CSV text 90 MB.
  const auto r = run_command("ulimit -v 60000; '" + std::string(FBCHART_BINARY) + "' run '" + path +
                             "' --duration 5000s --sample 1ms --plot --out '" + tmp.file("out") + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("traced 1 signal(s) x 5000000 rows") != std::string::npos);
  const std::string csv = file_contents(tmp.file("out/trace.csv"));
  // The last row: INT's float32 sum of (Ta/TI)·X, 5 million times.
  float y = 0;
  for (int k = 0; k < 5'000'000; ++k) y = y + (0.001f / 1.0f) * 2.0f;
  CHECK(csv.size() > 80'000'000);
  CHECK(csv.substr(csv.rfind('\n', csv.size() - 2) + 1) == fmt::format("4999.999,{}\n", y));
  const std::string svg = file_contents(tmp.file("out/plot.svg"));
  CHECK(svg.find(">10000<") != std::string::npos);  // the y axis reaches the ramp's end
  CHECK(svg.size() < 200'000);
#endif
}

TEST_CASE("fbchart run: unasked, a trace keeps within a million rows, and says so", "[trace][cli]") {
  TempDir tmp;
  std::string chart = kRampChart;  // one group at 1 ms, on a 1 ms base clock: a tick a row
  chart.replace(chart.find("baseClock=\"250us\""), 17, "baseClock=\"1ms\"");
  const std::string path = tmp.write("ramp.xml", chart);
  auto r = run_fbchart("run '" + path + "' --duration 2500s --out '" + tmp.file("a") + "'");
  REQUIRE(r.exit_code == 0);
  // 2.5 million rows at 1 ms: every 3 ms instead, the smallest whole multiple within a million.
  CHECK(r.err == "note: tracing every 3 ms (833334 rows); the fastest group's 1 ms would give 2500000 rows: --sample to "
                 "choose\n");
  CHECK(r.out.find("traced 1 signal(s) x 833334 rows") != std::string::npos);
  r = run_fbchart("run '" + path + "' --duration 1000s --out '" + tmp.file("b") + "'");
  CHECK(r.err.empty());  // a million rows exactly: the fastest group's time
  CHECK(r.out.find("x 1000000 rows") != std::string::npos);
}
