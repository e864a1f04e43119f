#include "src/io/run_folder.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "src/io/atomic_file.h"
#include "src/sim/error.h"

namespace pg {

namespace fs = std::filesystem;

RunFolder::RunFolder(const std::string& dir) : dir_(dir) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_)) {
    throw Error("cannot create output folder '" + dir_ +
                "': " + (ec ? ec.message() : "not a directory"));
  }
  // prove that a file can be created, written and removed
  const std::string probe = (fs::path(dir_) / ".write_probe").string();
  {
    std::ofstream out(probe);
    out << "probe";
    if (!out) {
      throw Error("output folder '" + dir_ +
                  "' is not writable: " + std::strerror(errno));
    }
  }
  std::remove(probe.c_str());
}

RunFolder::~RunFolder() {
  try {
    FlushLog();
  } catch (...) {
  }
}

std::string RunFolder::Path(const std::string& name) const {
  const fs::path p = fs::path(dir_) / name;
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  return p.string();
}

void RunFolder::WriteText(const std::string& name,
                          const std::string& text) const {
  WriteFileAtomic(Path(name), text);
}

void RunFolder::WriteJson(const std::string& name,
                          const nlohmann::json& j) const {
  WriteFileAtomic(Path(name), j.dump(2) + "\n");
}

void RunFolder::Log(const std::string& message) {
  log_.push_back(message);
  if (!quiet_) std::cerr << message << "\n";
}

void RunFolder::FlushLog() {
  std::string text;
  for (const auto& line : log_) text += line + "\n";
  WriteFileAtomic(Path("log.txt"), text);
}

}  // namespace pg
