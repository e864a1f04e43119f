// Memory against run length, every experiment end to end: each binary runs
// headless (no video: bench_video measures the recorder) at a short and a
// long run length, as a child; its peak resident set (wait4's ru_maxrss)
// is printed for both with their ratio. Memory is flat with run length
// when the ratio stays near 1 while the run grows `factor` times.
//
//   bench_memory <folder of the experiment binaries>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Case {
  std::string exe;
  std::vector<std::string> common;  // both runs
  std::vector<std::string> short_run, long_run;
  std::string length;  // what grows, for the table
};

// peak RSS of one run in MiB (-1 if it failed)
double PeakRssMiB(const fs::path& bin, const Case& c,
                  const std::vector<std::string>& run, const fs::path& out) {
  std::vector<std::string> args = {
      (bin / c.exe).string(), "--quiet", "--no-video",
      "--overwrite",          "--out",   out.string()};
  args.insert(args.end(), c.common.begin(), c.common.end());
  args.insert(args.end(), run.begin(), run.end());
  const pid_t pid = fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1;
  return ru.ru_maxrss / 1024.0;  // KiB on Linux
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_memory <experiment binary folder>\n");
    return 2;
  }
  const fs::path bin = argv[1];
  const std::vector<Case> cases = {
      {"ball_throw",
       {},
       {"--duration", "5"},
       {"--duration", "50"},
       "simulated s 5 -> 50"},
      // past 16 s the plot traces are at their bound (BoundedTrace)
      {"cf_attitude_analysis",
       {},
       {"--duration", "30"},
       {"--duration", "120"},
       "simulated s 30 -> 120"},
      {"cf_sysid",
       {},
       {"--duration", "16", "--set", "hover.duration_s=12"},
       {"--duration", "64", "--set", "hover.duration_s=48"},
       "flight s 16 -> 64, hover s 12 -> 48"},
      {"pingpong",
       {"--set", "camera.width=480", "--set", "camera.height=300"},
       {"--set", "throws.n=2"},
       {"--set", "throws.n=8"},
       "throws 2 -> 8"},
      {"swarm_flight",
       {},
       {"--duration", "14"},
       {"--duration", "56"},
       "simulated s 14 -> 56"},
      {"hunt",
       {},
       {"--duration", "25"},
       {"--duration", "100"},
       "simulated s 25 -> 100"},
      {"formation",
       {},
       {"--duration", "20"},
       {"--duration", "80"},
       "simulated s 20 -> 80 (law 7.5 -> 67.5 s)"},
      {"payload",
       {},
       {"--duration", "5"},
       {"--duration", "20"},
       "simulated s 5 -> 20"},
      {"fl_lqr_pso",
       {},
       {"--duration", "5"},
       {"--duration", "20"},
       "each flight s 5 -> 20"},
  };
  std::string tmpl =
      (fs::temp_directory_path() / "bench_memory_XXXXXX").string();
  const char* dir = mkdtemp(tmpl.data());
  if (dir == nullptr) return 1;
  std::printf(
      "| experiment | run length | peak RSS short, MiB | long, MiB | "
      "ratio |\n| --- | --- | --- | --- | --- |\n");
  for (const Case& c : cases) {
    if (!fs::exists(bin / c.exe)) continue;
    const double a = PeakRssMiB(bin, c, c.short_run, fs::path(dir) / "a");
    const double b = PeakRssMiB(bin, c, c.long_run, fs::path(dir) / "b");
    std::printf("| %s | %s | %.1f | %.1f | %.3f |\n", c.exe.c_str(),
                c.length.c_str(), a, b, a > 0 && b > 0 ? b / a : 0.0);
    std::fflush(stdout);
  }
  fs::remove_all(dir);
  return 0;
}
