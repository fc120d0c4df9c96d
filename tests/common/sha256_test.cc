#include "common/sha256.h"

#include <gtest/gtest.h>

#include <string>

namespace hexbench {
namespace {

// The examples of FIPS 180-4 (NIST's "SHA256.pdf" and "SHA2_Additional.pdf").
TEST(Sha256, TheStandardsExamples) {
  EXPECT_EQ(sha256Hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256Hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256Hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256Hex(std::string(1000000, 'a')), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

// Fed in pieces of any size, the digest is that of the whole (across the 56- and 64-byte edges).
TEST(Sha256, PiecesGiveTheDigestOfTheWhole) {
  std::string text;
  for (int k = 0; k < 300; ++k) text += char('a' + k % 26);
  for (std::size_t piece : {1u, 7u, 55u, 56u, 63u, 64u, 65u}) {
    Sha256 s;
    for (std::size_t at = 0; at < text.size(); at += piece) s.update(std::string_view(text).substr(at, piece));
    EXPECT_EQ(s.hexDigest(), sha256Hex(text)) << piece;
  }
}

}  // namespace
}  // namespace hexbench
