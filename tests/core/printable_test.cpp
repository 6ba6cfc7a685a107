// printable() (src/core/printable.h): user strings in text output cannot
// control the terminal.  Expected forms from docs/robustness.md#printable-text.
#include "core/printable.h"

#include <gtest/gtest.h>

using wrenchcert::internal::printable;

TEST(Printable, KeepsPlainTextAndUtf8) {
  EXPECT_EQ(printable("floor_left"), "floor_left");
  EXPECT_EQ(printable("Gr\xC3\xBC\xC3\x9F" "e \xE2\x88\x9A"), "Gr\xC3\xBC\xC3\x9F" "e \xE2\x88\x9A");
  EXPECT_EQ(printable(""), "");
}

TEST(Printable, EscapesC0ControlsAndDel) {
  EXPECT_EQ(printable("a\nb"), "a\\nb");
  EXPECT_EQ(printable("a\tb\rc"), "a\\tb\\rc");
  EXPECT_EQ(printable("\x1b[8m"), "\\u001b[8m");
  EXPECT_EQ(printable(std::string("x\0y", 3)), "x\\u0000y");
  EXPECT_EQ(printable("\x7f"), "\\u007f");
}

TEST(Printable, EscapesBackslashSoEscapesAreUnambiguous) {
  EXPECT_EQ(printable("a\\nb"), "a\\\\nb");
}

TEST(Printable, EscapesC1ControlsAndBidiOverrides) {
  EXPECT_EQ(printable("\xC2\x9B" "8m"), "\\u009b8m");        // U+009B CSI
  EXPECT_EQ(printable("a\xE2\x80\xAE" "b"), "a\\u202eb");    // U+202E RLO
  EXPECT_EQ(printable("a\xE2\x80\xA8" "b"), "a\\u2028b");    // U+2028 line separator
}

TEST(Printable, EscapesBytesThatAreNotUtf8) {
  EXPECT_EQ(printable("\x9b" "8m"), "\\x9b8m");              // a raw C1 byte
  EXPECT_EQ(printable("\xC3"), "\\xc3");                      // truncated sequence
  EXPECT_EQ(printable("\xC0\x8A"), "\\xc0\\x8a");             // overlong newline
  EXPECT_EQ(printable("\xED\xA0\x80"), "\\xed\\xa0\\x80");    // surrogate
}
