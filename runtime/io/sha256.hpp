// SHA-256 (FIPS 180-4): to name exactly which chart files produced a result,
// and which files make a published output set (its manifest).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace fbc {

// A hash fed in pieces, so that a file of any size is hashed in a fixed buffer.
// On x86-64 with the SHA extensions it uses them (FBCHART_SHA256=portable in
// the environment forces the portable code).
class Sha256 {
 public:
  Sha256();
  void update(std::string_view data);
  std::string hex();  // the digest as 64 lowercase hex digits; ends the hash

 private:
  std::array<std::uint32_t, 8> h_;
  std::array<unsigned char, 64> block_{};
  std::size_t buffered_ = 0;
  std::uint64_t total_ = 0;
};

std::string sha256_hex(std::string_view data);

// The hash of the file at `path`, read without following a link; false with why.
bool sha256_of_file(const std::string& path, std::string* hex, std::string* why);

}  // namespace fbc
