#include <gtest/gtest.h>

#include <algorithm>

#include "core/csv.hpp"
#include "core/text_file.hpp"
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
  EXPECT_TRUE(std::filesystem::exists(dir / output_marker_file));
}

namespace {
/// Every entry of a folder, hidden ones too, by name.
std::vector<std::string> entries(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}
}  // namespace

TEST(OutputFolder, ReplacesAnEarlierOutputWholeAndLeavesNothingBeside) {
  const auto parent = test::temporary_folder("output_folder_replace");
  const auto dir = parent / "out";
  OutputFolder first(dir.string());
  first.add("old.csv", "x\n1\n");
  first.add("sub/a.csv", "x\n1\n");
  first.commit();
  OutputFolder second(dir.string());
  second.add("new.csv", "y\n2\n");
  second.commit();
  // The earlier run's files are gone (no stale mix), and no staging folder is left.
  EXPECT_EQ(entries(dir), (std::vector<std::string>{output_marker_file, "new.csv"}));
  EXPECT_EQ(entries(parent), std::vector<std::string>{"out"});
}

TEST(OutputFolder, RefusesAFolderOfOtherFilesAndLeavesItAsItWas) {
  const auto parent = test::temporary_folder("output_folder_foreign");
  const auto dir = parent / "out";
  test::write_file(dir / "thesis.tex", "mine");
  std::filesystem::create_directories(dir / "raos.csv");  // a folder named like an output file
  OutputFolder out(dir.string());
  out.add("raos.csv", "x\n1\n");
  EXPECT_NE(test::input_error_message([&] { out.commit(); })
                .find("exists and holds files that are not an earlier Workability output"),
            std::string::npos);
  EXPECT_EQ(entries(dir), (std::vector<std::string>{"raos.csv", "thesis.tex"}));
  EXPECT_EQ(entries(parent), std::vector<std::string>{"out"});
  // A file where the folder should be is refused too; an empty folder is taken.
  test::write_file(parent / "file", "x");
  OutputFolder onto_file((parent / "file").string());
  EXPECT_NE(test::input_error_message([&] { onto_file.commit(); }).find("exists and is not a folder"), std::string::npos);
  std::filesystem::create_directories(parent / "empty");
  OutputFolder onto_empty((parent / "empty").string());
  onto_empty.add("a.csv", "x\n1\n");
  onto_empty.commit();
  EXPECT_TRUE(std::filesystem::exists(parent / "empty" / "a.csv"));
}

TEST(OutputFolder, AWriteThatFailsLeavesNoFolderAndNoStaging) {
  const auto parent = test::temporary_folder("output_folder_failure");
  OutputFolder out((parent / "out").string());
  out.add("a.csv", "x\n1\n");
  out.add("a.csv/b.csv", "x\n1\n");  // a.csv cannot be both a file and a folder
  EXPECT_THROW(out.commit(), InputError);
  EXPECT_TRUE(entries(parent).empty());
  EXPECT_THROW(out.add("../escape.csv", ""), std::logic_error);
}

TEST(TextFile, FoldersMissingFilesAndByteOrderMarks) {
  const auto dir = test::temporary_folder("text_file");
  EXPECT_EQ(test::input_error_message([&] { (void)read_text_file(dir.string(), "a CSV file"); }),
            dir.string() + ": is a folder, expected a CSV file");
  EXPECT_EQ(test::input_error_message([&] { (void)read_text_file((dir / "none.csv").string(), "a CSV file"); }),
            (dir / "none.csv").string() + ": no such file (expected a CSV file here)");
  // A spreadsheet's UTF-8 byte-order mark is dropped: the header reads as written.
  test::write_file(dir / "bom.csv", "\xEF\xBB\xBFhs_m,tz_s\n1.5,6\n");
  const csv::Table t = csv::read_file((dir / "bom.csv").string());
  EXPECT_EQ(t.header, (std::vector<std::string>{"hs_m", "tz_s"}));
  EXPECT_EQ(t.rows.at(0).cells.at(0), "1.5");
}

TEST(Csv, NumberGridsAreBoundedBeforeTheyAreBuilt) {
  EXPECT_EQ(csv::parse_number_grid("3:0.5:4", "--periods", 10, "periods"), (std::vector<double>{3.0, 3.5, 4.0}));
  EXPECT_EQ(csv::parse_number_grid("8,4,6", "--periods", 10, "periods"), (std::vector<double>{4.0, 6.0, 8.0}));
  EXPECT_EQ(test::input_error_message([] { (void)csv::parse_number_grid("3:1e-9:16", "--periods", 1000, "periods"); }),
            "--periods: '3:1e-9:16' gives 1.3e+10 values, more than the 1000 allowed");
  EXPECT_NE(test::input_error_message([] { (void)csv::parse_number_grid("4,4", "--periods", 10, "periods"); })
                .find("must be distinct"),
            std::string::npos);
  EXPECT_NE(test::input_error_message([] { (void)csv::parse_number_grid("0:1:3", "--periods", 10, "periods"); })
                .find("0 < FROM <= TO"),
            std::string::npos);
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

// One heading syntax for every command (docs/formats.md, "Heading lists").
TEST(Csv, HeadingGridTakesARangeOrAListInDegrees) {
  EXPECT_EQ(csv::parse_heading_grid("90:45:180", "--headings"), (std::vector<double>{90, 135, 180}));
  EXPECT_EQ(csv::parse_heading_grid("180,0,90", "--headings"), (std::vector<double>{0, 90, 180}));
  EXPECT_EQ(csv::parse_heading_grid("0:90:270", "--headings"), (std::vector<double>{0, 90, 180, 270}));
  const auto message = [](const std::string& text) {
    return test::input_error_message([&] { (void)csv::parse_heading_grid(text, "--headings"); });
  };
  EXPECT_EQ(message("180,400"), "--headings: expected headings in 0..360 deg, got 400");
  EXPECT_EQ(message("-10,90"), "--headings: expected numbers in degrees >= 0, got '-10'");
  EXPECT_EQ(message("90,180,90"), "--headings: heading 90 deg is given twice");
  EXPECT_EQ(message("0:90:360"), "--headings: headings 0 and 360 deg are the same direction; give one of them");
  EXPECT_EQ(message("0,x"), "--headings: expected comma-separated numbers in degrees, got 'x'");
  EXPECT_EQ(message("0:1e-4:360"), "--headings: '0:1e-4:360' gives 3.6e+06 values, more than the 3600 allowed");
}

TEST(CsvPrecision, EngineeringPrecisionFollowsTheColumnsUnit) {
  using csv::engineering_decimals;
  EXPECT_EQ(engineering_decimals("p90_h"), 1);
  EXPECT_EQ(engineering_decimals("workability_pct"), 1);
  EXPECT_EQ(engineering_decimals("job_limit_hs_m"), 2);
  EXPECT_EQ(engineering_decimals("tz_s"), 2);
  EXPECT_EQ(engineering_decimals("heading_deg"), 1);
  EXPECT_EQ(engineering_decimals("p90_cost"), 0);
  EXPECT_EQ(engineering_decimals("margin_to_next_cost"), 0);
  EXPECT_EQ(engineering_decimals("mean_interruptions"), 2);
  EXPECT_EQ(engineering_decimals("probability_not_exceeded"), -6);
  EXPECT_EQ(engineering_decimals("unresolved_tail_probability"), -6);
  EXPECT_EQ(engineering_decimals("vertical_acceleration_m_s2"), 3);
  EXPECT_EQ(engineering_decimals("label"), std::nullopt);

  csv::Writer w({"workability_pct", "limiting_hs_m", "p90_h", "probability_not_exceeded", "p90_cost", "other"},
                csv::Precision::engineering);
  w.cell(20.48054096).cell(1.812744141).cell(1788.0).cell(0.123456789012).cell(3756250.4).cell(1.23456789012);
  w.end_row();
  w.cell(-0.0001).cell(0.004).cell(0.04).cell(1e-9).cell(0.5).cell(0.0);
  w.end_row();
  EXPECT_EQ(w.text(),
            "workability_pct,limiting_hs_m,p90_h,probability_not_exceeded,p90_cost,other\n"
            "20.5,1.81,1788.0,0.123457,3756250,1.23456789\n"
            "0.0,0.00,0.0,1e-09,0,0\n");
  csv::Writer full({"workability_pct"});
  full.cell(20.48054096);
  full.end_row();
  EXPECT_EQ(full.text(), "workability_pct\n20.48054096\n");
}
