#include "src/io/csv_log.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "src/sim/error.h"

namespace pg {

std::string FormatDouble(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  auto res = std::to_chars(buf, buf + sizeof(buf), x);
  return std::string(buf, res.ptr);
}

CsvLog::CsvLog(const std::string& path, std::vector<std::string> columns,
               int decimation)
    : out_(path), columns_(std::move(columns)), decimation_(decimation) {
  if (decimation_ < 1) {
    throw Error("log '" + path + "': decimation must be >= 1, got " +
                std::to_string(decimation_));
  }
  for (size_t i = 0; i < columns_.size(); ++i) {
    out_.stream() << (i ? "," : "") << columns_[i];
  }
  out_.stream() << '\n';
}

void CsvLog::Log(std::span<const double> values) {
  if (values.size() != columns_.size()) {
    throw Error("log '" + out_.path() + "': " + std::to_string(values.size()) +
                " values for " + std::to_string(columns_.size()) + " columns");
  }
  if (calls_++ % decimation_ != 0) return;
  // shortest round-trip text, written in place (no string per value)
  line_.clear();
  char buf[32];
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) line_ += ',';
    const double x = values[i];
    if (std::isfinite(x)) {
      line_.append(buf, std::to_chars(buf, buf + sizeof(buf), x).ptr);
    } else {
      line_ += FormatDouble(x);
    }
  }
  line_ += '\n';
  out_.stream() << line_;
  ++rows_;
}

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return static_cast<int>(i);
  }
  throw Error("CSV has no column '" + name + "'");
}

CsvTable ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open CSV '" + path + "'");
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) throw Error("CSV '" + path + "' is empty");
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) {
    table.columns.push_back(name);
  }
  int lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      double v = 0;
      if (cell == "nan") {
        v = NAN;
      } else {
        auto res = std::from_chars(cell.data(), cell.data() + cell.size(), v);
        if (res.ec != std::errc() || res.ptr != cell.data() + cell.size()) {
          throw Error("CSV '" + path + "' line " + std::to_string(lineno) +
                      ": '" + cell + "' is not a number");
        }
      }
      row.push_back(v);
    }
    if (row.size() != table.columns.size()) {
      throw Error("CSV '" + path + "' line " + std::to_string(lineno) + ": " +
                  std::to_string(row.size()) + " cells for " +
                  std::to_string(table.columns.size()) + " columns");
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

}  // namespace pg
