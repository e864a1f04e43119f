#include "src/io/plot.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/io/child_process.h"
#include "src/io/csv_log.h"
#include "src/io/interrupt.h"
#include "src/sim/error.h"

namespace pg {
namespace {

namespace fs = std::filesystem;

using Columns = std::vector<const std::vector<double>*>;

// A gnuplot string for text that may come from a user: single-quoted
// pieces (gnuplot substitutes backquotes, macros and escapes in
// double-quoted strings, but nothing in single-quoted ones) joined by the
// string concatenation operator around "'" (a single quote cannot be
// escaped inside single quotes); control characters become spaces, and
// enhanced-text markup is escaped so it prints as itself.
std::string Quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      out += ' ';
    } else if (c == '\'') {
      out += "'.\"'\".'";
    } else if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~' ||
               c == '{' || c == '}' || c == '\\') {
      out += '\\';
      out += c;
    } else {
      out += c;
    }
  }
  return out + "'";
}

// A gnuplot colour name or #rrggbb: anything else is refused (it goes into
// the script as a string, but a bad colour would make gnuplot fail)
std::string Colour(const std::string& s) {
  for (char c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '#' && c != '-') {
      throw Error("plot: colour '" + s + "' is not a name or #rrggbb");
    }
  }
  return "'" + s + "'";
}

// the one data file of a plot: block i (gnuplot `index i`) is series i
constexpr const char* kDataFile = "data.dat";
constexpr const char* kScriptFile = "plot.gp";
constexpr const char* kOutputFile = "out.png";
constexpr const char* kErrorFile = "gnuplot.txt";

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

// one block per series (two blank lines apart), one row per point, space
// separated; NaN stays "nan" (undefined in gnuplot)
int AppendBlock(std::ostream& data, int* blocks, const Columns& cols) {
  if (*blocks > 0) data << "\n\n";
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
  return (*blocks)++;
}

// one `'<data_name>' index i using ... with ...` term of a plot or splot;
// data_name is the fixed scratch name while gnuplot runs, the kept copy's
// own name in the script kept beside the PNG
void WriteTerm(std::ostream& script, const char* data_name, int block,
               const char* using_cols, const std::string& style, int dash,
               const std::string& color, const std::string& label) {
  if (style != "lines" && style != "points" && style != "linespoints") {
    throw Error("plot: style '" + style +
                "' is not lines, points or "
                "linespoints");
  }
  script << "'" << data_name << "' index " << block << " using " << using_cols
         << " with " << style << " lw 2 dt " << dash;
  if (!color.empty()) script << " lc rgb " << Colour(color);
  script << " title " << Quoted(label);
}

void WriteFigure(std::ostream& script, std::ostream& data,
                 const char* data_name, int* blocks, const PlotFigure& f) {
  script << "set title " << Quoted(f.title) << "\n"
         << "set xlabel " << Quoted(f.xlabel) << "\n"
         << "set ylabel " << Quoted(f.ylabel) << "\n"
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
    const int block = AppendBlock(data, blocks, {&s.x, &s.y});
    script << (j ? ", " : "");
    WriteTerm(script, data_name, block, "1:2", s.style, s.dash, s.color,
              s.label);
  }
  script << "\n";
}

void WriteFigure3(std::ostream& script, std::ostream& data,
                  const char* data_name, const PlotFigure3& f) {
  int blocks = 0;
  script << "set title " << Quoted(f.title) << "\n"
         << "set xlabel " << Quoted(f.xlabel) << "\n"
         << "set ylabel " << Quoted(f.ylabel) << "\n"
         << "set zlabel " << Quoted(f.zlabel) << " rotate parallel\n"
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
    const int block = AppendBlock(data, &blocks, {&s.x, &s.y, &s.z});
    script << (j ? ", " : "");
    WriteTerm(script, data_name, block, "1:2:3", s.style, s.dash, s.color,
              s.label);
  }
  script << "\n";
}

double plot_time_limit_s = 120.0;

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// a PNG that gnuplot finished: the signature first, the IEND chunk last (a
// full disk or a killed gnuplot leaves a file without it)
bool CompletePng(const std::string& b) {
  static const std::string kSignature = "\x89PNG\r\n\x1a\n";
  static const std::string kEnd("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return b.size() > kSignature.size() + kEnd.size() &&
         b.compare(0, kSignature.size(), kSignature) == 0 &&
         b.compare(b.size() - kEnd.size(), kEnd.size(), kEnd) == 0;
}

// A private folder for one gnuplot run holding its fixed-name files; removed
// on every way out, and registered so that a forced exit removes it too.
class Scratch {
 public:
  Scratch() {
    std::error_code ec;
    const fs::path base = fs::temp_directory_path(ec);
    std::string tmpl = ((ec ? fs::path("/tmp") : base) / "pg_plot_XXXXXX");
    if (!mkdtemp(tmpl.data())) {
      throw Error("plot: cannot create a temporary folder under " +
                  (ec ? std::string("/tmp") : base.string()) + ": " +
                  std::strerror(errno));
    }
    dir_ = tmpl;
    handles_.push_back(RegisterTempPath(dir_, /*is_directory=*/true));
    for (const char* f : {kDataFile, kScriptFile, kOutputFile, kErrorFile}) {
      handles_.push_back(RegisterTempPath(File(f)));
    }
  }
  ~Scratch() {
    for (const char* f : {kDataFile, kScriptFile, kOutputFile, kErrorFile}) {
      std::remove(File(f).c_str());
    }
    rmdir(dir_.c_str());
    for (int h : handles_) ReleaseTempPath(h);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  const std::string& dir() const { return dir_; }
  std::string File(const char* name) const { return dir_ + "/" + name; }

 private:
  std::string dir_;
  std::vector<int> handles_;
};

void WriteScratchFile(const std::string& path, const std::string& text,
                      const std::string& png_path) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) {
    throw Error("plot '" + png_path + "': cannot write " + path +
                " (disk full?)");
  }
}

// The kept copy's file stem: the PNG's own, with anything but letters,
// digits, '.', '_' and '-' replaced by '_' (it is written into the script).
std::string KeptStem(const std::string& png_path) {
  std::string stem = fs::path(png_path).stem().string();
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' &&
        c != '-') {
      c = '_';
    }
  }
  return stem.empty() ? "plot" : stem;
}

// writes a script's body (reading the data file named by its third
// argument) and its data
using BodyWriter =
    std::function<void(std::ostream&, std::ostream&, const char*)>;

// the whole script, reading `data_name` and writing `output_name`
std::string Script(int width, int height, const char* data_name,
                   const std::string& output_name, const BodyWriter& body,
                   std::ostream& data) {
  std::ostringstream script;
  script << "set terminal pngcairo size " << width << "," << height
         << " enhanced font 'sans,10'\n"
         << "set output '" << output_name << "'\n";
  body(script, data, data_name);
  return script.str();
}

// The script and its data beside the PNG (<stem>.gp, <stem>.dat): `cd` to
// the folder and `gnuplot <stem>.gp` redraws <stem>.png, restyled at will.
void KeepScript(const std::string& png_path, int width, int height,
                const BodyWriter& body, const std::string& data) {
  const std::string stem = KeptStem(png_path);
  const fs::path dir = fs::path(png_path).parent_path();
  const std::string data_name = stem + ".dat";
  std::ostringstream unused;
  const std::string script =
      "# drawn by the run; redraw with: gnuplot " + stem + ".gp\n" +
      Script(width, height, data_name.c_str(), stem + ".png", body, unused);
  WriteFileAtomic((dir / (stem + ".gp")).string(), script);
  WriteFileAtomic((dir / data_name).string(), data);
}

// Runs gnuplot on a script whose body `write_body` writes (series data into
// the data stream, read back as the fixed name data.dat) onto a `width` x
// `height` PNG, checks that the PNG is complete and writes it atomically to
// `png_path`, with the script and data kept beside it (KeepScript). gnuplot
// runs in its scratch folder and sees only fixed relative file names: no
// path or user string becomes gnuplot code. Throws pg::Error naming
// `png_path` on failure; nothing is left under it then.
void RunGnuplot(const std::string& png_path, int width, int height,
                const BodyWriter& write_body) {
  Scratch scratch;
  std::ostringstream data;
  const std::string script =
      Script(width, height, kDataFile, kOutputFile, write_body, data);
  WriteScratchFile(scratch.File(kScriptFile), script, png_path);
  WriteScratchFile(scratch.File(kDataFile), data.str(), png_path);
  ChildOptions child;
  child.argv = {"gnuplot", kScriptFile};
  child.cwd = scratch.dir();
  child.output_path = scratch.File(kErrorFile);
  child.time_limit_s = plot_time_limit_s;
  const ChildResult r = RunChild(child);
  const std::string where = "plot '" + png_path + "': ";
  if (r.outcome == ChildResult::Outcome::kInterrupted) {
    throw Error(where + "not drawn: the run was interrupted");
  }
  if (!r.ok()) {
    std::string why = r.message;
    if (r.exit_code == 127) why = "gnuplot not found (install gnuplot-nox)";
    throw Error(where + why + " " + ReadAll(scratch.File(kErrorFile)));
  }
  const std::string png = ReadAll(scratch.File(kOutputFile));
  if (!CompletePng(png)) {
    throw Error(where + "gnuplot wrote an incomplete PNG (" +
                std::to_string(png.size()) + " bytes; disk full?) " +
                ReadAll(scratch.File(kErrorFile)));
  }
  WriteFileAtomic(png_path, png);
  try {
    KeepScript(png_path, width, height, write_body, data.str());
  } catch (const Error& e) {
    std::remove(png_path.c_str());  // no figure without its script
    throw Error(where + e.what());
  }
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
  RunGnuplot(
      png_path, width, height,
      [&](std::ostream& script, std::ostream& data, const char* data_name) {
        if (figures.size() > 1) {
          script << "set multiplot layout " << figures.size() << ",1\n";
        }
        int blocks = 0;
        for (const auto& f : figures) {
          WriteFigure(script, data, data_name, &blocks, f);
        }
        if (figures.size() > 1) script << "unset multiplot\n";
      });
}

void SavePlot(const PlotFigure& figure, const std::string& png_path) {
  SavePlots({figure}, png_path);
}

void SavePlot3(const PlotFigure3& figure, const std::string& png_path) {
  RunGnuplot(
      png_path, figure.width, figure.height,
      [&](std::ostream& script, std::ostream& data, const char* data_name) {
        WriteFigure3(script, data, data_name, figure);
      });
}

void SetPlotTimeLimit(double seconds) { plot_time_limit_s = seconds; }

}  // namespace pg
