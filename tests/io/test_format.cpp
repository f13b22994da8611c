// Numbers and times as outputs write them, against independently formed text.
#include <catch2/catch.hpp>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>

#include <fmt/format.h>

#include "runtime/io/format.hpp"
#include "runtime/io/trace.hpp"

using namespace fbc;

namespace {

// Exact decimal seconds, formed another way: whole seconds, a '.', nine digits, trailing zeros cut.
std::string seconds_by_printf(std::int64_t ns) {
  const bool neg = ns < 0;
  const std::uint64_t a = neg ? 0 - static_cast<std::uint64_t>(ns) : static_cast<std::uint64_t>(ns);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s%" PRIu64 ".%09" PRIu64, neg ? "-" : "", a / 1000000000u, a % 1000000000u);
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

}  // namespace

TEST_CASE("format_seconds: exact decimal seconds, trailing zeros cut, at every digit count and the int64 edges",
          "[io][format]") {
  CHECK(format_seconds(125000) == "0.000125");
  CHECK(format_seconds(0) == "0");
  CHECK(format_seconds(-250000) == "-0.00025");
  std::vector<std::int64_t> cases = {1, 9, 10, 999'999'999, 1'000'000'000, 1'000'000'001, 9'999'999'999, 10'000'000'000,
                                     std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::min()};
  for (std::int64_t p = 1;; p *= 10) {  // 1, 10, ... 10^18, and 7 times each plus 3
    cases.push_back(p), cases.push_back(p * 7 + 3);
    if (p > std::numeric_limits<std::int64_t>::max() / 10) break;
  }
  std::mt19937_64 rng(7);
  for (int k = 0; k < 200000; ++k) {
    const std::int64_t v = static_cast<std::int64_t>(rng());
    cases.push_back(v >> (rng() % 64));  // every magnitude
  }
  // Every count of trailing zeros in the nine decimals, 0 to 8, with other digits before them.
  std::int64_t scale = 1;
  for (int zeros = 0; zeros <= 8; ++zeros, scale *= 10)
    for (int k = 0; k < 2000; ++k) {
      const std::int64_t digits = static_cast<std::int64_t>(rng() % (1'000'000'000 / scale));
      if (digits % 10 == 0) continue;
      const std::int64_t ns = static_cast<std::int64_t>(rng() % 100'000) * 1'000'000'000 + digits * scale;
      cases.push_back(ns), cases.push_back(-ns);
    }
  for (const std::int64_t ns : cases) {
    INFO(ns);
    REQUIRE(format_seconds(ns) == seconds_by_printf(ns));
  }
}

TEST_CASE("append_csv_rows: each row as fmt writes it, also for rows wider than its buffer", "[io][format]") {
  std::mt19937_64 rng(11);
  for (const std::size_t width : {1u, 6u, 700u}) {  // 700 signals: a row of some 8 kB, past the 8192-byte buffer
    std::vector<SignalInfo> signals(width);
    for (std::size_t c = 0; c < width; ++c)
      signals[c].slot.type = c % 4 == 0 ? DataType::REAL : c % 4 == 1 ? DataType::LREAL : c % 4 == 2 ? DataType::DINT : DataType::BOOL;
    const std::size_t rows = 40;
    std::vector<std::int64_t> ticks(rows);
    std::vector<double> values(rows * width);
    std::string expected;
    for (std::size_t r = 0; r < rows; ++r) {
      ticks[r] = static_cast<std::int64_t>(r * 3 + (rng() % 5));
      expected += seconds_by_printf(ticks[r] * 125000);
      for (std::size_t c = 0; c < width; ++c) {
        double& v = values[r * width + c];
        const double x = std::ldexp(static_cast<double>(rng() >> 11) / 9007199254740992.0 - 0.5, static_cast<int>(rng() % 80) - 40);
        switch (signals[c].slot.type) {
          case DataType::REAL: v = static_cast<float>(x); expected += fmt::format(",{}", static_cast<float>(v)); break;
          case DataType::LREAL: v = x; expected += fmt::format(",{}", v); break;
          case DataType::DINT: v = static_cast<double>(static_cast<std::int32_t>(rng())); expected += fmt::format(",{}", static_cast<std::int64_t>(v)); break;
          case DataType::BOOL: v = static_cast<double>(rng() % 2); expected += fmt::format(",{}", static_cast<std::int64_t>(v)); break;
          default: break;
        }
      }
      expected += '\n';
    }
    std::string out = "head\n";
    append_csv_rows(out, signals, 125000, ticks.data(), values.data(), rows);
    INFO("width " << width);
    CHECK(out == "head\n" + expected);
  }
}
