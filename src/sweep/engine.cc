#include "src/sweep/engine.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "src/io/atomic_file.h"
#include "src/io/child_process.h"
#include "src/io/interrupt.h"

namespace pg::sweep {
namespace {

namespace fs = std::filesystem;

double Now() {
  return std::chrono::duration<double>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

bool IsFinal(const std::string& status) {
  return status == "completed" || status == "failed" || status == "diverged" ||
         status == "crashed" || status == "timed_out";
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

// the status the run's own files give (metrics.json), else from its exit
std::string StatusOf(const ChildResult& r, const fs::path& dir) {
  if (r.outcome == ChildResult::Outcome::kTimedOut) return "timed_out";
  if (r.outcome != ChildResult::Outcome::kExited) return "crashed";
  const nlohmann::json m = ReadJson(dir / "metrics.json");
  if (m.is_object() && m.contains("status") && m["status"].is_string()) {
    const std::string s = m["status"];
    if (IsFinal(s)) return s;
  }
  return r.exit_code == 0 ? "crashed" : "failed";  // exit 0 without metrics
}

}  // namespace

bool ReadFinished(const std::string& run_dir, RunRecord* record) {
  const nlohmann::json j = ReadJson(fs::path(run_dir) / "sweep_point.json");
  if (!j.is_object() || !j.contains("status") || !j["status"].is_string() ||
      !IsFinal(j["status"].get<std::string>())) {
    return false;
  }
  record->status = j["status"];
  record->exit_code = j.value("exit_code", -1);
  record->wall_s = j.value("wall_s", 0.0);
  return true;
}

int CountFinished(const Plan& plan, const std::vector<int>& indices,
                  const std::string& sweep_dir) {
  int n = 0;
  for (const int i : indices) {
    RunRecord rec;
    n += ReadFinished((fs::path(sweep_dir) / plan.runs[i].folder).string(),
                      &rec);
  }
  return n;
}

bool RunPoint(const Plan& plan, const PlannedRun& run,
              const std::string& sweep_dir, RunRecord* record) {
  const fs::path dir = fs::path(sweep_dir) / run.folder;
  std::error_code ec;
  fs::remove_all(dir, ec);  // an unfinished earlier attempt
  fs::create_directories(dir.parent_path(), ec);
  ChildOptions o;
  o.argv = {plan.binary, "--out", dir.string()};
  o.argv.insert(o.argv.end(), run.args.begin(), run.args.end());
  o.output_path =
      (fs::path(sweep_dir) / "logs" / (dir.filename().string() + ".txt"))
          .string();
  fs::create_directories(fs::path(o.output_path).parent_path(), ec);
  o.time_limit_s = plan.spec.run_time_limit_s;
  const double start = Now();
  const ChildResult r = RunChild(o);
  if (r.outcome == ChildResult::Outcome::kInterrupted || Interrupted()) {
    return false;
  }
  if (r.outcome == ChildResult::Outcome::kExited && r.exit_code == 130) {
    return false;  // the run itself was interrupted: not a result
  }
  record->status = StatusOf(r, dir);
  record->exit_code =
      r.outcome == ChildResult::Outcome::kExited ? r.exit_code : -1;
  record->wall_s = Now() - start;
  fs::create_directories(dir, ec);  // a crash before the folder existed
  const nlohmann::json j = {{"status", record->status},
                            {"exit_code", record->exit_code},
                            {"wall_s", record->wall_s},
                            {"message", r.message},
                            {"index", run.point.index}};
  WriteFileAtomic((dir / "sweep_point.json").string(), j.dump(2) + "\n");
  return true;
}

bool RunLocal(const Plan& plan, const std::vector<int>& indices,
              const std::string& sweep_dir, int workers,
              const OnPointDone& done) {
  std::atomic<size_t> next{0};
  std::atomic<bool> stopped{false};
  std::mutex report;
  auto worker = [&] {
    for (;;) {
      const size_t k = next.fetch_add(1);
      if (k >= indices.size() || stopped.load()) return;
      const PlannedRun& run = plan.runs[indices[k]];
      RunRecord rec;
      if (ReadFinished((fs::path(sweep_dir) / run.folder).string(), &rec)) {
        continue;  // done in an earlier sweep, or a duplicate point
      }
      if (!RunPoint(plan, run, sweep_dir, &rec)) {
        stopped.store(true);
        return;
      }
      std::lock_guard lock(report);
      if (done) done(run, rec);
    }
  };
  std::vector<std::thread> pool;
  for (int w = 0; w < std::max(1, workers); ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  return !stopped.load() && !Interrupted();
}

SweepProgress::SweepProgress(int total, int already_done, bool quiet)
    : total_(total),
      done_(already_done),
      started_with_(already_done),
      quiet_(quiet),
      tty_(isatty(2) != 0),
      start_s_(Now()) {}

void SweepProgress::Done(const PlannedRun& run, const RunRecord& record) {
  ++done_;
  failed_ += record.status != "completed";
  if (quiet_) return;
  const double elapsed = Now() - start_s_;
  const int fresh = done_ - started_with_;
  const double eta = fresh > 0 ? elapsed / fresh * (total_ - done_) : 0.0;
  char line[256];
  std::snprintf(line, sizeof(line),
                "sweep: %d/%d runs done, %d not completed, ETA %.0f s "
                "(last: %s %s)",
                done_, total_, failed_, eta, run.folder.c_str(),
                record.status.c_str());
  std::fprintf(stderr, tty_ ? "\r%-110s" : "%s\n", line);
}

void SweepProgress::Finish() {
  if (!quiet_ && tty_) std::fprintf(stderr, "\n");
}

RunBatch LocalBatch(const std::string& sweep_dir, int workers) {
  return [sweep_dir, workers](const Plan& plan, const std::vector<int>& indices,
                              const OnPointDone& done) {
    return RunLocal(plan, indices, sweep_dir, workers, done);
  };
}

}  // namespace pg::sweep
