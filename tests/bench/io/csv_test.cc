// bench/io/csv.h: a numeric CSV with a header row; every refusal names the file, the line and
// the column.
#include "bench/io/csv.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "bench/io/files.h"
#include "bench/io/input_error.h"
#include "tests/bench/scratch_folder.h"

namespace eodbench {
namespace {

using testing::MessageOf;

std::string ParseError(const std::string& text) {
  return MessageOf<InputError>([&] { CsvTable::Parse(text, "f.csv"); });
}

TEST(CsvTable, ReadsColumnsByHeaderName) {
  const CsvTable t = CsvTable::Parse("t,q1,q2\n0,1.5,-2\n0.01,2e-3,4\n", "f.csv");
  EXPECT_EQ(t.header(), (std::vector<std::string>{"t", "q1", "q2"}));
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.Column("t"), (std::vector<double>{0, 0.01}));
  EXPECT_EQ(t.Column("q1"), (std::vector<double>{1.5, 2e-3}));
  EXPECT_EQ(t.Column("q2"), (std::vector<double>{-2, 4}));
  EXPECT_TRUE(t.Has("q2"));
  EXPECT_FALSE(t.Has("q3"));
}

TEST(CsvTable, CrLfAByteOrderMarkSpacesBlankAndCommentLinesAreTolerated) {
  const std::string text =
      "\xEF\xBB\xBF# a comment\r\n t , q1\t\r\n\r\n0, 1\r\n# another\r\n 1 ,2 \r\n";
  const CsvTable t = CsvTable::Parse(text, "f.csv");
  EXPECT_EQ(t.header(), (std::vector<std::string>{"t", "q1"}));
  EXPECT_EQ(t.Column("t"), (std::vector<double>{0, 1}));
  EXPECT_EQ(t.Column("q1"), (std::vector<double>{1, 2}));
}

TEST(CsvTable, TheLastLineNeedsNoLineBreak) {
  EXPECT_EQ(CsvTable::Parse("a\n1\n2", "f.csv").Column("a"), (std::vector<double>{1, 2}));
}

TEST(CsvTable, AMissingColumnIsNamed) {
  const CsvTable t = CsvTable::Parse("t\n0\n", "f.csv");
  EXPECT_EQ(MessageOf<InputError>([&] { t.Column("q1"); }),
            "f.csv: column 'q1': expected a column with that header name, it is missing");
}

TEST(CsvTable, ARowOfAnotherWidthNamesItsLine) {
  EXPECT_EQ(ParseError("a,b\n1,2\n3\n"), "f.csv: line 3: expected 2 cells, got 1");
  // Lines are counted in the file, comments and blank lines included.
  EXPECT_EQ(ParseError("# c\na,b\n\n1,2,3\n"), "f.csv: line 4: expected 2 cells, got 3");
}

TEST(CsvTable, ATrailingSeparatorIsAnEmptyCell) {
  EXPECT_EQ(ParseError("a,b,\n1,2,\n"),
            "f.csv: line 1: expected a header row of non-empty column names");
  EXPECT_EQ(ParseError("a,b\n1,2,\n"), "f.csv: line 2: expected 2 cells, got 3");
  EXPECT_EQ(ParseError("a,b,c\n1,,2\n"),
            "f.csv: line 2, column 'b': expected a finite number, got ''");
}

TEST(CsvTable, AColumnNamedTwiceIsRefused) {
  EXPECT_EQ(ParseError("t,q,t\n1,2,3\n"), "f.csv: line 1: column 't' appears twice in the header");
}

TEST(CsvTable, NanAndInfinityTextAreRefused) {
  for (const std::string cell : {"nan", "NaN", "inf", "-inf", "Infinity"}) {
    EXPECT_EQ(ParseError("a,q1\n0," + cell + "\n"),
              "f.csv: line 2, column 'q1': expected a finite number, got '" + cell + "'");
  }
}

TEST(CsvTable, ANumberTooLargeForADoubleIsRefused) {
  const CsvTable t = CsvTable::Parse("a\n1e308\n-1.7976931348623157e308\n", "f.csv");
  EXPECT_EQ(t.Column("a"), (std::vector<double>{1e308, -1.7976931348623157e308}));
  EXPECT_EQ(ParseError("a\n1e309\n"),
            "f.csv: line 2, column 'a': expected a finite number, got '1e309'");
}

TEST(CsvTable, TextThatIsNotWhollyANumberIsRefused) {
  for (const std::string cell : {"1.5x", "0x10", "abc", "1 2"}) {
    EXPECT_EQ(ParseError("a\n" + cell + "\n"),
              "f.csv: line 2, column 'a': expected a finite number, got '" + cell + "'");
  }
}

TEST(CsvTable, NoHeaderOrNoDataRowIsRefused) {
  const std::string no_header = "f.csv: expected a header row, the file has none";
  EXPECT_EQ(ParseError(""), no_header);
  EXPECT_EQ(ParseError("\xEF\xBB\xBF"), no_header);
  EXPECT_EQ(ParseError("# only a comment\n\n"), no_header);
  EXPECT_EQ(ParseError("t,q1\n"), "f.csv: expected at least one data row after the header");
}

using CsvReadTest = testing::ScratchFolder;

TEST_F(CsvReadTest, ReadsAFileAndNamesItInErrors) {
  EXPECT_EQ(CsvTable::Read(Write("good.csv", "t\n0\n1\n")).rows(), 2u);
  const auto bad = Write("bad.csv", "t\nx\n");
  EXPECT_EQ(MessageOf<InputError>([&] { CsvTable::Read(bad); }),
            bad.string() + ": line 2, column 't': expected a finite number, got 'x'");
}

TEST_F(CsvReadTest, RefusesAMissingFileAFolderAndAnEmptyFile) {
  const auto missing = folder() / "missing.csv";
  EXPECT_EQ(MessageOf<InputError>([&] { CsvTable::Read(missing); }),
            missing.string() + ": no such file");
  EXPECT_EQ(MessageOf<InputError>([&] { CsvTable::Read(folder()); }),
            folder().string() + ": expected a file, found a folder");
  const auto empty = Write("empty.csv", "");
  EXPECT_EQ(MessageOf<InputError>([&] { CsvTable::Read(empty); }),
            empty.string() + ": the file is empty");
}

// Traces may be larger than other inputs: a file past kMaxInputBytes (sparse: a comment line
// of zero bytes, then the table) is read, one past kMaxTraceBytes is refused unread.
TEST_F(CsvReadTest, ReadsTracesUpToTheTraceCap) {
  const std::string table = "\na\n1\n";
  const auto big = Write("big.csv", "#");
  std::filesystem::resize_file(big, kMaxInputBytes);
  std::ofstream(big, std::ios::binary | std::ios::app) << table;
  EXPECT_EQ(CsvTable::Read(big).Column("a"), (std::vector<double>{1}));
  std::filesystem::resize_file(big, kMaxTraceBytes + 1);
  EXPECT_EQ(MessageOf<InputError>([&] { CsvTable::Read(big); }),
            big.string() +
                ": expected a file of at most 512 MiB (the input size cap), this one is "
                "512 MiB");
}

}  // namespace
}  // namespace eodbench
