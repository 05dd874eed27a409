// UTF-8 validity and the escapes of core/text.hpp, against the well-formed byte sequences
// of the Unicode Standard (15.0, table 3-7) and cases of Markus Kuhn's UTF-8 decoder
// stress test (overlong forms, surrogates, code points above U+10FFFF, truncations).

#include <gtest/gtest.h>

#include <string>

#include "core/text.hpp"

namespace firetrack::core {
namespace {

TEST(Utf8Test, WellFormedSequencesOfEveryLengthAreValid) {
  EXPECT_TRUE(IsValidUtf8(""));
  EXPECT_TRUE(IsValidUtf8("plain ASCII ~\x7f"));
  EXPECT_TRUE(IsValidUtf8("\xc2\x80 \xdf\xbf"));                  // U+0080, U+07FF
  EXPECT_TRUE(IsValidUtf8("\xe0\xa0\x80 \xed\x9f\xbf \xee\x80\x80"));  // U+0800, U+D7FF, U+E000
  EXPECT_TRUE(IsValidUtf8("\xef\xbf\xbd"));                       // U+FFFD
  EXPECT_TRUE(IsValidUtf8("\xf0\x90\x80\x80 \xf4\x8f\xbf\xbf"));  // U+10000, U+10FFFF
  EXPECT_TRUE(IsValidUtf8("caf\xc3\xa9 \xce\xba\xe1\xbd\xb9\xcf\x83\xce\xbc\xce\xb5"));  // "café κόσμε"
}

TEST(Utf8Test, IllFormedSequencesAreFoundAtTheirFirstByte) {
  EXPECT_EQ(InvalidUtf8Offset("caf\xff"), 3u);          // a byte that never occurs
  EXPECT_EQ(InvalidUtf8Offset("a\x80"), 1u);            // a lone continuation byte
  EXPECT_EQ(InvalidUtf8Offset("ab\xc0\xaf"), 2u);       // overlong '/' (2 bytes)
  EXPECT_EQ(InvalidUtf8Offset("\xc1\xbf"), 0u);         // overlong U+007F
  EXPECT_EQ(InvalidUtf8Offset("\xe0\x80\xaf"), 0u);     // overlong '/' (3 bytes)
  EXPECT_EQ(InvalidUtf8Offset("\xf0\x80\x80\xaf"), 0u);  // overlong '/' (4 bytes)
  EXPECT_EQ(InvalidUtf8Offset("x\xed\xa0\x80"), 1u);    // surrogate U+D800
  EXPECT_EQ(InvalidUtf8Offset("\xed\xbf\xbf"), 0u);     // surrogate U+DFFF
  EXPECT_EQ(InvalidUtf8Offset("\xf4\x90\x80\x80"), 0u);  // U+110000
  EXPECT_EQ(InvalidUtf8Offset("\xf5\x80\x80\x80"), 0u);  // lead byte F5
  EXPECT_EQ(InvalidUtf8Offset("ok\xe2\x82"), 2u);       // truncated at the end
  EXPECT_EQ(InvalidUtf8Offset("\xc3\x28"), 0u);         // continuation missing
}

TEST(Utf8Test, EscapingKeepsWellFormedTextAndWritesBadBytesAsHex) {
  EXPECT_EQ(EscapeInvalidUtf8("caf\xc3\xa9"), "caf\xc3\xa9");
  EXPECT_EQ(EscapeInvalidUtf8("g\xff\xfe.yaml"), "g\\xFF\\xFE.yaml");
  EXPECT_EQ(EscapeInvalidUtf8("\xed\xa0\x80"), "\\xED\\xA0\\x80");
  EXPECT_TRUE(IsValidUtf8(EscapeInvalidUtf8("\xc0\xaf\x80\xf8")));
}

TEST(Utf8Test, PrintableEscapesControlCharactersAndTruncates) {
  EXPECT_EQ(Printable("a\tb\x01"), "a\\tb\\x01");
  EXPECT_EQ(Printable(std::string(100, 'x'), 10), std::string(10, 'x') + "... (100 bytes)");
  EXPECT_EQ(Printable("\xce\xba\xce\xba"), "\xce\xba\xce\xba");
}

TEST(Utf8Test, PrintablePathKeepsTheFileNameOfALongPath) {
  EXPECT_EQ(PrintablePath("run/trajectory.csv"), "run/trajectory.csv");
  // 200 bytes of directories, then the name: the last 20 bytes kept, the size said first.
  const std::string path = std::string(200, 'd') + "/trajectory.csv";
  EXPECT_EQ(PrintablePath(path, 20), "(215 bytes) ...ddddd/trajectory.csv");
  // The cut moves past a character's continuation bytes (2-byte kappas) rather than split it.
  const std::string kappas = "\xce\xba\xce\xba\xce\xba";
  EXPECT_EQ(PrintablePath(kappas, 3), "(6 bytes) ...\xce\xba");
  EXPECT_EQ(PrintablePath("a\nb", 80), "a\\x0Ab");
}

}  // namespace
}  // namespace firetrack::core
