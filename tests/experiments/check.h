// The pass/fail tally of the end-to-end checkers (smoke_check,
// failure_check): each check prints one line; the checker's exit code is
// whether any failed.
#ifndef PG_TESTS_EXPERIMENTS_CHECK_H_
#define PG_TESTS_EXPERIMENTS_CHECK_H_

#include <iostream>
#include <string>

namespace pg::test {

inline int failures = 0;

inline void Check(bool ok, const std::string& what) {
  std::cout << (ok ? "ok   " : "FAIL ") << what << "\n";
  if (!ok) ++failures;
}

}  // namespace pg::test

#endif  // PG_TESTS_EXPERIMENTS_CHECK_H_
