#include <gtest/gtest.h>

#include "core/csv.hpp"
#include "core/error.hpp"
#include "core/output_folder.hpp"
#include "core/toml_file.hpp"
#include "test_support.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace workability;

TEST(Csv, ParsesHeaderCommentsAndNumbers) {
  const auto t = csv::parse("# a comment\n\nstate, p\n1, 0.5\n2,0.25e0\n", "x.csv");
  ASSERT_EQ(t.header.size(), 2u);
  EXPECT_EQ(t.header[1], "p");
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.rows[1].line, 5u);
  EXPECT_DOUBLE_EQ(t.number(t.rows[1], t.column("p")), 0.25);
  EXPECT_EQ(t.comments.at(0), "a comment");
}

TEST(Csv, ErrorsNameFileLineAndColumn) {
  const auto t = csv::parse("a,b\n1,x\n", "bad.csv");
  try {
    (void)t.number(t.rows[0], 1);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "bad.csv: line 2, column b: expected a finite number, got 'x'");
  }
  EXPECT_THROW((void)csv::parse("a,b\n1\n", "short.csv"), InputError);
  EXPECT_THROW((void)t.column("c"), InputError);
  EXPECT_FALSE(csv::to_number("nan").has_value());
  EXPECT_FALSE(csv::to_number("inf").has_value());
}

TEST(Csv, NumberListsNameTheOptionAndTheOffendingCell) {
  EXPECT_EQ(csv::parse_number_list(" 0, 45 ,90", "--headings"), (std::vector<double>{0.0, 45.0, 90.0}));
  EXPECT_EQ(csv::parse_number_list("3,1", "--periods"), (std::vector<double>{3.0, 1.0}));
  EXPECT_EQ(test::input_error_message([] { (void)csv::parse_number_list("0,x", "--headings", csv::Order::any, "numbers in degrees"); }),
            "--headings: expected comma-separated numbers in degrees, got 'x'");
  EXPECT_EQ(test::input_error_message([] { (void)csv::parse_number_list("1,,2", "--thresholds"); }),
            "--thresholds: expected comma-separated numbers, got ''");
  EXPECT_EQ(test::input_error_message([] { (void)csv::parse_number_list("1,inf", "--thresholds"); }),
            "--thresholds: expected comma-separated numbers, got 'inf'");
  EXPECT_EQ(test::input_error_message(
                [] { (void)csv::parse_number_list("0,2,2", "--classes", csv::Order::strictly_ascending, "wave heights in m"); }),
            "--classes: expected strictly ascending wave heights in m; '2' follows '2'");
}

TEST(Csv, WriterRefusesNaN) {
  csv::Writer w({"a_m"});
  EXPECT_THROW(w.cell(std::nan("")), std::logic_error);
  csv::Writer ok({"a_m", "b"});
  ok.cell(1.5).cell("x");
  ok.end_row();
  EXPECT_EQ(ok.text(), "a_m,b\n1.5,x\n");
}

TEST(OutputFolder, WritesAllFilesOnCommitAndNothingBefore) {
  const auto dir = test::temporary_folder("output_folder") / "out";
  OutputFolder out(dir.string());
  out.add("a.csv", "x\n1\n");
  out.note("row 7 normalised");
  EXPECT_FALSE(std::filesystem::exists(dir / "a.csv"));
  out.commit();
  EXPECT_TRUE(std::filesystem::exists(dir / "a.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "notes.txt"));
  EXPECT_FALSE(std::filesystem::exists(dir / "a.csv.tmp"));
}

TEST(TomlFile, UnknownKeysAreErrorsListingTheAcceptedOnes) {
  const auto t = TomlTable::parse("name = 'x'\ntime_step_h = 2\n[matrix]\nfile = 'm.csv'\n", "c.toml");
  EXPECT_DOUBLE_EQ(t.number("time_step_h"), 2.0);
  EXPECT_EQ(t.table("matrix").string("file"), "m.csv");
  try {
    t.check_keys({"name", "matrix"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "c.toml: field time_step_h: unknown key (accepted: name, matrix)");
  }
  EXPECT_THROW((void)TomlTable::parse("a = = 1", "s.toml"), InputError);
  EXPECT_THROW((void)t.number("name"), InputError);
}

TEST(TomlFile, StringsWrittenAreReadBackAsGiven) {
  const std::string text = "buoy \"44005\", C:\\data\tread as ndbc\nsecond line \x01";
  const auto t = TomlTable::parse("name = " + toml_string(text) + "\n", "written.toml");
  EXPECT_EQ(t.string("name"), text);
  EXPECT_EQ(toml_string("a \"b\" \\ c"), "\"a \\\"b\\\" \\\\ c\"");
}
