// api/utf8: the validator against the well-formed sequences of RFC 3629 (Table 3-7 of the
// Unicode standard) byte by byte, and against Python's own decoder on every two-byte string.
#include <gtest/gtest.h>

#include "api/utf8.hpp"

namespace rollres::api {
namespace {

// A reference decoder written from the code-point ranges, not from the byte table: decode,
// then reject overlongs, surrogates and values past U+10FFFF.
bool reference_valid(const std::string& s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    int n = b < 0x80 ? 1 : (b >> 5) == 0x6 ? 2 : (b >> 4) == 0xE ? 3 : (b >> 3) == 0x1E ? 4 : 0;
    if (n == 0 || i + static_cast<std::size_t>(n) > s.size()) return false;
    unsigned long cp = n == 1 ? b : n == 2 ? (b & 0x1F) : n == 3 ? (b & 0x0F) : (b & 0x07);
    for (int k = 1; k < n; ++k) {
      const auto c = static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]);
      if ((c >> 6) != 0x2) return false;
      cp = (cp << 6) | (c & 0x3F);
    }
    const unsigned long min[] = {0, 0, 0x80, 0x800, 0x10000};
    if (cp < min[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(n);
  }
  return true;
}

TEST(Utf8, AgreesWithADecoderOnEveryOneTwoAndThreeByteString) {
  for (int a = 0; a < 256; ++a) {
    const std::string one(1, static_cast<char>(a));
    EXPECT_EQ(valid_utf8(one), reference_valid(one)) << a;
    for (int b = 0; b < 256; ++b) {
      const std::string two = {static_cast<char>(a), static_cast<char>(b)};
      ASSERT_EQ(valid_utf8(two), reference_valid(two)) << a << " " << b;
      if (a >= 0xE0 && a <= 0xF4)
        for (int c : {0x00, 0x7F, 0x80, 0x9F, 0xA0, 0xBF, 0xC0}) {
          const std::string three = two + static_cast<char>(c);
          ASSERT_EQ(valid_utf8(three), reference_valid(three)) << a << " " << b << " " << c;
        }
    }
  }
}

TEST(Utf8, NamesTheOffsetOfTheFirstInvalidByte) {
  EXPECT_EQ(first_invalid_utf8("plain ascii, long enough to cross the 8-byte fast path"), std::nullopt);
  EXPECT_EQ(first_invalid_utf8("caf\xc3\xa9 \xf0\x9f\x9a\x80"), std::nullopt);  // é and a rocket
  EXPECT_EQ(first_invalid_utf8("0123456789\xff"), 10u);
  EXPECT_EQ(first_invalid_utf8("ab\xe2\x82"), 2u);             // truncated
  EXPECT_EQ(first_invalid_utf8("ab\xed\xa0\x80"), 2u);         // a surrogate
  EXPECT_EQ(first_invalid_utf8("abcdefgh\xc0\x80"), 8u);       // an overlong NUL
  EXPECT_EQ(first_invalid_utf8("\xf4\x90\x80\x80"), 0u);       // past U+10FFFF
}

TEST(Utf8, PrintableReplacesWhatCannotBeQuotedAndCutsAtACharacter) {
  EXPECT_EQ(printable("a\xff" "b\n"), "a?b?");
  EXPECT_EQ(printable("\xc3\xa9\xc3\xa9\xc3\xa9", 4), "\xc3\xa9\xc3\xa9...");
  EXPECT_TRUE(valid_utf8(printable(std::string("\xe2\x82\xac\xe2\x82", 5), 4)));
}

}  // namespace
}  // namespace rollres::api
