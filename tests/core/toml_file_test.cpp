#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/toml_file.hpp"
#include "test_support.hpp"

using namespace workability;

// TOML files are UTF-8; anything else is refused with the line before the TOML parser sees it
// (toml11 3.7 read outside its buffer reporting invalid UTF-8 in a literal string; fuzz/).
TEST(TomlFile, InvalidUtf8IsAnInputErrorNamingTheLine) {
  EXPECT_EQ(test::input_error_message([] { (void)TomlTable::parse("name = 'a'\nfile = '\xff'\n", "s.toml"); }),
            "s.toml: line 2: not valid UTF-8 (a TOML file must be UTF-8 text)");
  EXPECT_EQ(test::input_error_message([] { (void)TomlTable::parse("file = \"\xc0\xaf\"\n", "s.toml"); }),  // overlong '/'
            "s.toml: line 1: not valid UTF-8 (a TOML file must be UTF-8 text)");
  EXPECT_EQ(test::input_error_message([] { (void)TomlTable::parse("# \xed\xa0\x80\n", "s.toml"); }),  // a surrogate
            "s.toml: line 1: not valid UTF-8 (a TOML file must be UTF-8 text)");
  EXPECT_EQ(test::input_error_message([] { (void)TomlTable::parse("a = '\xe2\x82'", "s.toml"); }),  // cut short
            "s.toml: line 1: not valid UTF-8 (a TOML file must be UTF-8 text)");
  // Valid multi-byte text still parses.
  const TomlTable t = TomlTable::parse("name = 'Nordsee \xc3\xbc \xe2\x82\xac \xf0\x9f\x8c\x8a'\n", "s.toml");
  EXPECT_EQ(t.string("name"), "Nordsee \xc3\xbc \xe2\x82\xac \xf0\x9f\x8c\x8a");
}
