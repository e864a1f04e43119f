// A run folder: where one experiment run leaves its resolved configuration,
// logs, metrics, plots and videos. Checked for writability before anything
// is simulated; every file in it is written atomically.
#ifndef PG_IO_RUN_FOLDER_H_
#define PG_IO_RUN_FOLDER_H_

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace pg {

class RunFolder {
 public:
  // Creates `dir` (and parents) and checks that files can be written there.
  // Throws pg::Error naming the folder otherwise.
  explicit RunFolder(const std::string& dir);
  ~RunFolder();

  const std::string& dir() const { return dir_; }
  // Path of a file in the folder (sub-folders are created).
  std::string Path(const std::string& name) const;

  void WriteText(const std::string& name, const std::string& text) const;
  void WriteJson(const std::string& name, const nlohmann::json& j) const;

  // Messages kept for log.txt (also printed to stderr unless quiet).
  void Log(const std::string& message);
  void set_quiet(bool quiet) { quiet_ = quiet; }
  // Writes log.txt (also done by the destructor).
  void FlushLog();

 private:
  std::string dir_;
  std::vector<std::string> log_;
  bool quiet_ = false;
};

}  // namespace pg

#endif  // PG_IO_RUN_FOLDER_H_
