// A Google Benchmark console reporter that also remembers each benchmark's
// rate (items/s), so a benchmark binary can print ratios of "ours" against
// a baseline measured in the same run.
#ifndef PG_BENCH_RATIO_REPORTER_H_
#define PG_BENCH_RATIO_REPORTER_H_

#include <benchmark/benchmark.h>

#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pg::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs) {
      // keep the median aggregate when repetitions are used
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median")
        continue;
      auto it = r.counters.find("items_per_second");
      if (it == r.counters.end()) continue;
      const auto& n = r.run_name;
      rates[n.function_name + (n.args.empty() ? "" : "/" + n.args)] =
          it->second;
    }
  }
  // rate of a benchmark by name ("BM_Bare/4"), 0 if missing
  double Rate(const std::string& name) const {
    auto it = rates.find(name);
    return it == rates.end() ? 0.0 : it->second.value;
  }
  void PrintRatio(const std::string& ours, const std::string& base) const {
    const double a = Rate(ours), b = Rate(base);
    std::printf("ratio %-40s / %-32s = %.3f  (%.0f vs %.0f /s)\n", ours.c_str(),
                base.c_str(), b > 0 ? a / b : 0.0, a, b);
  }
  std::map<std::string, benchmark::Counter> rates;
};

// The body of a benchmark binary's main: runs the benchmarks selected on
// the command line through a RatioReporter, then `report` (ratios and
// derived figures printed from the measured rates).
inline int RunBenchmarks(
    int argc, char** argv,
    const std::function<void(const RatioReporter&)>& report) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  report(reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace pg::bench

#endif  // PG_BENCH_RATIO_REPORTER_H_
