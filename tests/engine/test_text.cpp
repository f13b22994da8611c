// The UTF-8 check every chart file passes first: the first bad byte's offset,
// wherever it falls against the checker's eight-byte steps.
#include <catch2/catch.hpp>

#include <string>

#include "engine/text.hpp"

using fbc::invalid_utf8_at;

TEST_CASE("invalid_utf8_at: the offset of the first bad byte at every position", "[text]") {
  // Each bad sequence, put into ASCII text at every offset of strings 1 ... 40 bytes long.
  const std::string bad[] = {std::string(1, '\0'), "\xFF", "\x80", "\xC0\xAF" /* overlong '/' */,
                             "\xED\xA0\x80" /* surrogate */, "\xF4\x90\x80\x80" /* above U+10FFFF */, "\xC3x"};
  for (const auto& b : bad)
    for (std::size_t len = 1; len <= 40; ++len)
      for (std::size_t pos = 0; pos < len; ++pos) {
        std::string s(len, 'a');
        s.replace(pos, 1, b);
        INFO("len " << len << " pos " << pos << " byte " << static_cast<int>(static_cast<unsigned char>(b[0])));
        REQUIRE(invalid_utf8_at(s) == pos);
      }
}

TEST_CASE("invalid_utf8_at: valid multi-byte characters anywhere, a sequence cut off by the end", "[text]") {
  const std::string good[] = {"\xC3\xA9" /* é */, "\xE2\x82\xAC" /* € */, "\xF0\x9F\x98\x80" /* U+1F600 */,
                              "\xC2\xB7" /* · as in N·m */};
  for (const auto& g : good)
    for (std::size_t len = 0; len <= 24; ++len)
      for (std::size_t pos = 0; pos <= len; ++pos) {
        std::string s(len, 'x');
        s.insert(pos, g);
        INFO("len " << len << " pos " << pos);
        REQUIRE(invalid_utf8_at(s) == std::string::npos);
        // The same character without its last byte, at the very end: the lead byte is the bad one.
        std::string cut = std::string(len, 'x') + g.substr(0, g.size() - 1);
        REQUIRE(invalid_utf8_at(cut) == len);
      }
  CHECK(invalid_utf8_at("") == std::string::npos);
}

TEST_CASE("edit_distance_within: the full distance where it is within the limit, else nothing", "[text]") {
  // Random strings over a small alphabet (many near misses), every limit 0 ... 5, against the full
  // dynamic programme.
  std::uint64_t x = 88172645463325252ull;
  const auto next = [&] { return x ^= x << 13, x ^= x >> 7, x ^= x << 17; };
  const auto word = [&] {
    std::string s(next() % 12, 'a');
    for (char& c : s) c = "abcAB."[next() % 6];
    return s;
  };
  for (int k = 0; k < 20'000; ++k) {
    const std::string a = word(), b = word();
    const std::size_t d = fbc::edit_distance(a, b);
    for (std::size_t limit = 0; limit <= 5; ++limit) {
      CAPTURE(a, b, limit);
      const auto w = fbc::edit_distance_within(a, b, limit);
      if (d <= limit) {
        REQUIRE(w);
        CHECK(*w == d);
      } else {
        CHECK(!w);
      }
    }
  }
}
