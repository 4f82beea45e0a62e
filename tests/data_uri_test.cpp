// base64 and data: URIs, which carry report.html's figures, against the test vectors of
// RFC 4648 section 10 and a decode of every byte value.
#include "report/data_uri.hpp"

#include <gtest/gtest.h>

#include <string>

namespace {

using rotor::report::base64;
using rotor::report::data_uri;

TEST(Base64, MatchesTheTestVectorsOfRfc4648) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
}

// An independent decoder (the alphabet's positions, written out) gives back all 256 byte values.
TEST(Base64, EveryByteValueDecodesBack) {
  std::string bytes;
  for (int b = 0; b < 256; ++b) bytes += static_cast<char>(b);
  const std::string encoded = base64(bytes);
  ASSERT_EQ(encoded.size(), 344u);  // ceil(256 / 3) * 4
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string decoded;
  unsigned bits = 0, value = 0;
  for (const char c : encoded) {
    if (c == '=') break;
    const std::size_t digit = alphabet.find(c);
    ASSERT_NE(digit, std::string::npos) << c;
    value = value << 6 | static_cast<unsigned>(digit);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      decoded += static_cast<char>(value >> bits & 0xFF);
    }
  }
  EXPECT_EQ(decoded, bytes);
}

TEST(DataUri, NamesTheMediaTypeAndBase64) {
  EXPECT_EQ(data_uri("image/svg+xml", "<svg/>"), "data:image/svg+xml;base64,PHN2Zy8+");
}

}  // namespace
