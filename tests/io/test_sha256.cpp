#include <catch2/catch.hpp>

#include "runtime/io/sha256.hpp"

TEST_CASE("SHA-256 against the FIPS 180-4 test vectors", "[runtime][sha256]") {
  CHECK(fbc::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(fbc::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  CHECK(fbc::sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq") ==
        "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  CHECK(fbc::sha256_hex(std::string(1000000, 'a')) ==
        "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST_CASE("SHA-256 fed in pieces of every size gives the digest of the whole", "[runtime][sha256]") {
  // Pieces that straddle the 64-byte block in every way, and the 55/56/64-byte padding edges.
  std::string text;
  for (int k = 0; k < 300; ++k) text += static_cast<char>('a' + (k * 7) % 26);
  for (std::size_t total : {0u, 1u, 55u, 56u, 63u, 64u, 65u, 119u, 120u, 128u, 300u})
    for (std::size_t piece : {1u, 3u, 63u, 64u, 65u, 200u}) {
      fbc::Sha256 h;
      for (std::size_t at = 0; at < total; at += piece) h.update(std::string_view(text).substr(at, std::min(piece, total - at)));
      INFO("total " << total << ", pieces of " << piece);
      CHECK(h.hex() == fbc::sha256_hex(std::string_view(text).substr(0, total)));
    }
}
