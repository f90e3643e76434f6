#include "io/printable_text.h"

#include <gtest/gtest.h>

namespace packsim {
namespace {

TEST(Printable, ControlBytesAndBrokenUtf8AreEscapedAndUtf8Kept) {
  EXPECT_EQ(printable("plain"), "plain");
  EXPECT_EQ(printable(std::string("a\0b", 3)), "a\\x00b");
  EXPECT_EQ(printable("\x1b[31mred"), "\\x1B[31mred");
  EXPECT_EQ(printable("tab\tkept"), "tab\tkept");
  EXPECT_EQ(printable("caf\xc3\xa9 \xce\xbc"), "caf\xc3\xa9 \xce\xbc");  // café μ
  EXPECT_EQ(printable("\xff\xc3"), "\\xFF\\xC3");                      // not UTF-8, and cut short
  EXPECT_EQ(printable("\xc0\xaf"), "\\xC0\\xAF");                      // overlong '/'
  EXPECT_EQ(printable("\xed\xa0\x80"), "\\xED\\xA0\\x80");              // a surrogate
}

TEST(Printable, C1ControlsAndBidiOverridesAreEscaped) {
  EXPECT_EQ(printable("\xc2\x9b" "2J"), "\\u009B2J");          // CSI, a terminal escape on its own
  EXPECT_EQ(printable("a\xe2\x80\xae" "b"), "a\\u202Eb");      // right-to-left override
  EXPECT_EQ(printable("\xc2\xa0"), "\xc2\xa0");                 // no-break space is shown
}

TEST(Printable, LongTextIsCut) {
  EXPECT_EQ(printable(std::string(100, 'x'), 10), std::string(10, 'x') + "...");
  EXPECT_EQ(printable(std::string(10, 'x'), 10), std::string(10, 'x'));
}

}  // namespace
}  // namespace packsim
