// A fresh (removed, not created) folder under the system temporary
// directory, for the io tests.
#ifndef PG_TESTS_IO_TEMP_DIR_H_
#define PG_TESTS_IO_TEMP_DIR_H_

#include <filesystem>
#include <string>

namespace pg::test {

inline std::filesystem::path TempDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / name;
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace pg::test

#endif  // PG_TESTS_IO_TEMP_DIR_H_
