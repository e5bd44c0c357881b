// The shared numeric CSV reader: what it keeps (values, lines, directives) and that each kind of
// bad file gets its own message naming the file and line.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "common/csv_table.hpp"
#include "common/error.hpp"

namespace flexrail {
namespace {

std::string write(const std::string& name, const std::string& text) {
  const std::string path = std::string(FLEXRAIL_TEST_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_csv_table(path);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTable, ReadsColumnsLinesAndDirectives) {
  const std::string p = write("good.csv",
                              "# psd_unit: m^2/(rad/m)\n# a plain comment, kept as nothing\n"
                              " s , z\n\n0, 1.5e-3\n0.25,-2\n");
  const CsvTable t = read_csv_table(p);
  ASSERT_EQ(t.names, (std::vector<std::string>{"s", "z"}));
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.column("z"), (std::vector<double>{1.5e-3, -2}));  // exact: from_chars rounds once
  EXPECT_EQ(t.lines, (std::vector<int>{5, 6}));
  EXPECT_EQ(t.directives.at("psd_unit"), "m^2/(rad/m)");
  EXPECT_EQ(t.directives.size(), 1u);
  EXPECT_TRUE(t.has("s"));
  EXPECT_EQ(t.find("q"), -1);
}

TEST(CsvTable, EachBadFileHasItsOwnMessage) {
  EXPECT_EQ(
      error_of(write("twice.csv", "a,b,a\n1,2,3\n")),
      write("twice.csv", "a,b,a\n1,2,3\n") + ": line 1: column 'a' appears twice in the header");
  const std::string unnamed = write("unnamed.csv", "a,,b\n");
  EXPECT_EQ(error_of(unnamed), unnamed + ": line 1: header column 2 has no name ('a,,b')");
  const std::string count = write("count.csv", "a,b\n1,2\n3\n");
  EXPECT_EQ(error_of(count), count + ": line 3: 1 values, expected 2 (one per header column)");
  const std::string text = write("text.csv", "a,b\n1,x\n");
  EXPECT_EQ(error_of(text), text + ": line 2: column 'b': 'x' is not a number");
  const std::string nan = write("nan.csv", "a,b\n1,2\nnan,3\n");
  EXPECT_EQ(error_of(nan), nan + ": line 3: column 'a': value 'nan' is not finite");
  const std::string empty = write("empty.csv", "# only a comment\n\n");
  EXPECT_EQ(error_of(empty), empty + ": no header line (expected column names)");
  EXPECT_EQ(error_of("/nonexistent/x.csv"), "/nonexistent/x.csv: cannot open the file");
  const CsvTable t = read_csv_table(write("ab.csv", "a,b\n1,2\n"));
  try {
    t.column("c");
    FAIL() << "no error for a missing column";
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), t.path + ": missing column 'c' (columns are: a, b)");
  }
}

}  // namespace
}  // namespace flexrail
