// 3D perspective plots (gnuplot splot).
#include "src/io/plot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "src/sim/error.h"
#include "tests/io/temp_dir.h"

namespace pg {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using test::TempDir;

// a helix, a dashed line with a NaN gap and a few points
PlotFigure3 Helix() {
  PlotFigure3 f{"helix", "x [m]", "y [m]", "z [m]", {}};
  PlotSeries3 h{"helix", {}, {}, {}};
  PlotSeries3 line{"line", {}, {}, {}, "lines", 2};
  for (int i = 0; i < 100; ++i) {
    h.x.push_back(std::cos(i * 0.1));
    h.y.push_back(std::sin(i * 0.1));
    h.z.push_back(i * 0.01);
    line.x.push_back(i * 0.01);
    line.y.push_back(0);
    line.z.push_back(i == 50 ? NAN : 0.5);
  }
  f.series = {h, line, {"points", {0, 1}, {1, 0}, {0.5, 0.5}, "points"}};
  // all-undefined series are skipped, not an error
  f.series.push_back({"empty", {NAN}, {NAN}, {NAN}});
  return f;
}

std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Plot3Test, WritesAPng) {
  const fs::path dir = TempDir("pg_plot3");
  fs::create_directories(dir);
  const std::string path = (dir / "p3.png").string();
  SavePlot3(Helix(), path);
  ASSERT_TRUE(fs::exists(path));
  EXPECT_GT(fs::file_size(path), 1000u);
  std::ifstream in(path, std::ios::binary);
  unsigned char magic[4] = {};
  in.read(reinterpret_cast<char*>(magic), 4);
  EXPECT_EQ(magic[0], 0x89);
  EXPECT_EQ(magic[1], 'P');
  EXPECT_EQ(magic[2], 'N');
  EXPECT_EQ(magic[3], 'G');
  // the PNG, its script and data (kept to restyle it), no temporary file
  std::set<std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    files.insert(e.path().filename().string());
  EXPECT_EQ(files, (std::set<std::string>{"p3.dat", "p3.gp", "p3.png"}));
  fs::remove_all(dir);
}

TEST(PlotTest, KeptScriptRedrawsTheSameFigure) {
  // `gnuplot <stem>.gp` in the plot's folder draws the PNG again, byte for
  // byte (pngcairo is deterministic for the same script and data); a name
  // with characters gnuplot would read as code keeps a sanitised stem.
  const fs::path dir = TempDir("pg_plot_kept");
  fs::create_directories(dir);
  PlotFigure f{"kept", "x [m]", "y [m]", {{"line", {0, 1, 2}, {0, 1, 4}}}};
  const std::string path = (dir / "a'b.png").string();
  SavePlot(f, path);
  ASSERT_TRUE(fs::exists(dir / "a_b.gp"));
  ASSERT_TRUE(fs::exists(dir / "a_b.dat"));
  const std::string drawn = ReadBytes(path);
  fs::rename(path, dir / "first.png");
  ASSERT_EQ(std::system(("cd '" + dir.string() +
                         "' && gnuplot a_b.gp > /dev/null 2>&1")
                            .c_str()),
            0);
  EXPECT_EQ(ReadBytes((dir / "a_b.png").string()), drawn);
  fs::remove_all(dir);
}

TEST(Plot3Test, NoDataStillWritesAPng) {
  const fs::path dir = TempDir("pg_plot3_empty");
  fs::create_directories(dir);
  const std::string path = (dir / "empty.png").string();
  SavePlot3({"nothing", "x", "y", "z", {{"nan", {NAN}, {NAN}, {NAN}}}}, path);
  EXPECT_GT(fs::file_size(path), 0u);
  fs::remove_all(dir);
}

TEST(Plot3Test, UnwritablePathThrowsNamingIt) {
  const fs::path dir = TempDir("pg_plot3_missing");  // never created
  const std::string path = (dir / "sub" / "p3.png").string();
  try {
    SavePlot3(Helix(), path);
    FAIL() << "expected pg::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr(path));
  }
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace pg
