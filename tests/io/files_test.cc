// CSV logs, atomic files and run folders.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "src/io/atomic_file.h"
#include "src/io/csv_log.h"
#include "src/io/plot.h"
#include "src/io/run_folder.h"
#include "src/sim/error.h"
#include "tests/io/temp_dir.h"

namespace pg {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::TempDir;

TEST(CsvLogTest, RoundTripsExactlyWithDecimation) {
  const fs::path dir = TempDir("pg_csv_test");
  fs::create_directories(dir);
  const std::string path = (dir / "log.csv").string();
  {
    CsvLog log(path, {"t", "x"}, 3);
    for (int i = 0; i < 10; ++i) log.Log({i * 0.1, std::sqrt(2.0) * i});
    // nothing visible under the final name while the log is open
    EXPECT_FALSE(fs::exists(path));
    EXPECT_EQ(log.rows_written(), 4);  // calls 0, 3, 6, 9
  }
  const CsvTable t = ReadCsv(path);
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.columns, (std::vector<std::string>{"t", "x"}));
  // shortest round-trip formatting reads back bit for bit
  EXPECT_EQ(t.rows[2][1], std::sqrt(2.0) * 6);
  EXPECT_EQ(t.rows[3][0], 9 * 0.1);
  // no temporary file is left behind
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir))
    files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

TEST(CsvLogTest, WrongWidthIsAnError) {
  const fs::path dir = TempDir("pg_csv_width");
  fs::create_directories(dir);
  CsvLog log((dir / "w.csv").string(), {"a", "b"});
  EXPECT_THROW(log.Log({1.0}), Error);
  log.Close();
  fs::remove_all(dir);
}

TEST(CsvLogTest, MalformedCsvNamesFileAndLine) {
  const fs::path dir = TempDir("pg_csv_bad");
  fs::create_directories(dir);
  const std::string path = (dir / "bad.csv").string();
  std::ofstream(path) << "a,b\n1,2\n3,x\n";
  try {
    ReadCsv(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("bad.csv"));
    EXPECT_THAT(e.what(), HasSubstr("line 3"));
  }
  fs::remove_all(dir);
}

TEST(AtomicFileTest, DiscardLeavesNothing) {
  const fs::path dir = TempDir("pg_atomic");
  fs::create_directories(dir);
  const std::string path = (dir / "out.txt").string();
  {
    AtomicOutput out(path);
    out.stream() << "partial";
    out.Discard();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  WriteFileAtomic(path, "whole");
  std::ifstream in(path);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "whole");
  fs::remove_all(dir);
}

TEST(RunFolderTest, UnwritableFolderFailsUpFront) {
  // a folder cannot be made below a regular file (this holds for root too)
  const fs::path dir = TempDir("pg_not_a_dir");
  fs::create_directories(dir);
  std::ofstream(dir / "file") << "x";
  const std::string bad = (dir / "file" / "run").string();
  try {
    RunFolder folder(bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(bad));
  }
  fs::remove_all(dir);
}

TEST(RunFolderTest, WritesJsonTextAndLog) {
  const fs::path dir = TempDir("pg_run_folder");
  {
    RunFolder folder(dir.string());
    folder.set_quiet(true);
    folder.WriteJson("metrics.json", {{"answer", 42}});
    folder.WriteText("sub/note.txt", "hello");
    folder.Log("line one");
  }
  EXPECT_TRUE(fs::exists(dir / "metrics.json"));
  EXPECT_TRUE(fs::exists(dir / "sub" / "note.txt"));
  std::ifstream log(dir / "log.txt");
  std::string line;
  std::getline(log, line);
  EXPECT_EQ(line, "line one");
  fs::remove_all(dir);
}

TEST(PlotTest, WritesAPng) {
  const fs::path dir = TempDir("pg_plot");
  fs::create_directories(dir);
  const std::string path = (dir / "p.png").string();
  PlotSeries s{"sine", {}, {}};
  for (int i = 0; i < 50; ++i) {
    s.x.push_back(i * 0.1);
    s.y.push_back(std::sin(i * 0.1));
  }
  SavePlot({"test", "x", "y", {s}}, path);
  std::ifstream in(path, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace pg
