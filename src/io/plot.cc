#include "src/io/plot.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/io/csv_log.h"
#include "src/sim/error.h"

namespace pg {
namespace {

namespace fs = std::filesystem;

using Columns = std::vector<const std::vector<double>*>;

std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '_') {
      out += "\\\\_";  // no subscripts in labels
      continue;
    }
    out += c;
  }
  return out;
}

// rows of a series: the shortest of its columns
size_t Rows(const Columns& cols) {
  size_t n = cols.empty() ? 0 : cols[0]->size();
  for (const auto* c : cols) n = std::min(n, c->size());
  return n;
}

// true if some row has all its values finite
bool Drawable(const Columns& cols) {
  const size_t n = Rows(cols);
  for (size_t k = 0; k < n; ++k) {
    bool finite = true;
    for (const auto* c : cols) finite = finite && std::isfinite((*c)[k]);
    if (finite) return true;
  }
  return false;
}

// one row per point, space separated; NaN stays "nan" (undefined in gnuplot)
void WriteData(const std::string& file, const Columns& cols) {
  std::ofstream data(file);
  const size_t n = Rows(cols);
  for (size_t k = 0; k < n; ++k) {
    for (size_t j = 0; j < cols.size(); ++j) {
      data << (j ? " " : "") << FormatDouble((*cols[j])[k]);
    }
    data << '\n';
  }
  if (n == 0) {
    for (size_t j = 0; j < cols.size(); ++j) data << (j ? " " : "") << "nan";
    data << '\n';
  }
}

std::string DataFile(const std::string& data_dir, int figure, size_t series) {
  return data_dir + "/f" + std::to_string(figure) + "_s" +
         std::to_string(series) + ".dat";
}

// one `"file" using ... with ...` term of a plot or splot command
void WriteTerm(std::ostream& script, const std::string& file,
               const char* using_cols, const std::string& style, int dash,
               const std::string& color, const std::string& label) {
  script << "\"" << file << "\" using " << using_cols << " with " << style
         << " lw 2 dt " << dash;
  if (!color.empty()) script << " lc rgb \"" << Escape(color) << "\"";
  script << " title \"" << Escape(label) << "\"";
}

void WriteFigure(std::ostream& script, const PlotFigure& f,
                 const std::string& data_dir, int index) {
  script << "set title \"" << Escape(f.title) << "\"\n"
         << "set xlabel \"" << Escape(f.xlabel) << "\"\n"
         << "set ylabel \"" << Escape(f.ylabel) << "\"\n"
         << "set grid\nset key outside right top\n"
         << (f.equal_axes ? "set size ratio -1\n" : "set size noratio\n")
         << (f.logx ? "set logscale x\n" : "unset logscale x\n")
         << (f.logy ? "set logscale y\n" : "unset logscale y\n");
  // gnuplot refuses a plot whose points are all undefined: skip such series
  std::vector<size_t> drawable;
  for (size_t i = 0; i < f.series.size(); ++i) {
    if (Drawable({&f.series[i].x, &f.series[i].y})) drawable.push_back(i);
  }
  if (drawable.empty()) {
    script << "set label 1 \"no data\" at graph 0.5, 0.5 center\n"
           << "set xrange [0:1]\nset yrange [0:1]\n"
           << "plot 2 notitle\nunset label 1\n"
           << "set autoscale x\nset autoscale y\n";
    return;
  }
  script << "plot ";
  for (size_t j = 0; j < drawable.size(); ++j) {
    const size_t i = drawable[j];
    const PlotSeries& s = f.series[i];
    const std::string file = DataFile(data_dir, index, i);
    WriteData(file, {&s.x, &s.y});
    script << (j ? ", " : "");
    WriteTerm(script, file, "1:2", s.style, s.dash, s.color, s.label);
  }
  script << "\n";
}

void WriteFigure3(std::ostream& script, const PlotFigure3& f,
                  const std::string& data_dir) {
  script << "set title \"" << Escape(f.title) << "\"\n"
         << "set xlabel \"" << Escape(f.xlabel) << "\"\n"
         << "set ylabel \"" << Escape(f.ylabel) << "\"\n"
         << "set zlabel \"" << Escape(f.zlabel) << "\" rotate parallel\n"
         << "set grid\nset key outside right top\n"
         << "set view " << FormatDouble(f.view_rot_x) << ", "
         << FormatDouble(f.view_rot_z) << "\n"
         << (f.equal_axes ? "set view equal xyz\n" : "set view noequal\n")
         // x-y plane at the bottom of the z range, not below it
         << "set xyplane relative 0\n";
  // as in 2D: series without a single finite point are left out
  std::vector<size_t> drawable;
  for (size_t i = 0; i < f.series.size(); ++i) {
    const PlotSeries3& s = f.series[i];
    if (Drawable({&s.x, &s.y, &s.z})) drawable.push_back(i);
  }
  if (drawable.empty()) {
    script << "set label 1 \"no data\" at screen 0.5, 0.5 center\n"
           << "set xrange [0:1]\nset yrange [0:1]\nset zrange [0:1]\n"
           << "splot 2 notitle\n";
    return;
  }
  script << "splot ";
  for (size_t j = 0; j < drawable.size(); ++j) {
    const size_t i = drawable[j];
    const PlotSeries3& s = f.series[i];
    const std::string file = DataFile(data_dir, 0, i);
    WriteData(file, {&s.x, &s.y, &s.z});
    script << (j ? ", " : "");
    WriteTerm(script, file, "1:2:3", s.style, s.dash, s.color, s.label);
  }
  script << "\n";
}

// Runs gnuplot on a script whose body `write_body` writes (data files go to
// the folder it is given) onto a `width` x `height` PNG, then renames the
// result to `png_path`. Throws pg::Error naming `png_path` on failure.
void RunGnuplot(
    const std::string& png_path, int width, int height,
    const std::function<void(std::ostream&, const std::string&)>& write_body) {
  char tmpl[] = "/tmp/pg_plot_XXXXXX";
  const char* dir = mkdtemp(tmpl);
  if (!dir) {
    throw Error("plot '" + png_path + "': cannot create a temporary folder");
  }
  const std::string data_dir = dir;
  const std::string out_tmp = TempPathFor(png_path);
  const std::string script_path = data_dir + "/plot.gp";
  {
    std::ofstream script(script_path);
    script << "set terminal pngcairo size " << width << "," << height
           << " enhanced font \"sans,10\"\n"
           << "set output \"" << out_tmp << "\"\n";
    write_body(script, data_dir);
  }
  const std::string cmd =
      "gnuplot \"" + script_path + "\" 2>\"" + data_dir + "/err.txt\"";
  const int status = std::system(cmd.c_str());
  std::string err;
  {
    std::ifstream in(data_dir + "/err.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    err = ss.str();
  }
  fs::remove_all(data_dir);
  if (status != 0 || !fs::exists(out_tmp)) {
    std::remove(out_tmp.c_str());
    throw Error("plot '" + png_path + "': gnuplot failed (is gnuplot-nox " +
                "installed?) " + err);
  }
  RenameInto(out_tmp, png_path);
}

}  // namespace

void SavePlots(const std::vector<PlotFigure>& figures,
               const std::string& png_path) {
  if (figures.empty()) throw Error("plot '" + png_path + "': no figures");
  int width = 0, height = 0;
  for (const auto& f : figures) {
    width = std::max(width, f.width);
    height += f.height;
  }
  RunGnuplot(png_path, width, height,
             [&](std::ostream& script, const std::string& data_dir) {
               if (figures.size() > 1) {
                 script << "set multiplot layout " << figures.size() << ",1\n";
               }
               for (size_t i = 0; i < figures.size(); ++i) {
                 WriteFigure(script, figures[i], data_dir, static_cast<int>(i));
               }
               if (figures.size() > 1) script << "unset multiplot\n";
             });
}

void SavePlot(const PlotFigure& figure, const std::string& png_path) {
  SavePlots({figure}, png_path);
}

void SavePlot3(const PlotFigure3& figure, const std::string& png_path) {
  RunGnuplot(png_path, figure.width, figure.height,
             [&](std::ostream& script, const std::string& data_dir) {
               WriteFigure3(script, figure, data_dir);
             });
}

}  // namespace pg
