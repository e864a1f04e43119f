#include "src/sweep/plan.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "src/io/child_process.h"
#include "src/sim/error.h"

namespace pg::sweep {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> RunArgs(const Spec& spec, const Point& p) {
  std::vector<std::string> a = {"--quiet", "--seed", std::to_string(p.seed)};
  if (!spec.video) a.push_back("--no-video");
  for (const auto& [k, v] : spec.fixed)
    a.insert(a.end(), {"--set", k + "=" + v});
  for (const auto& [k, v] : p.values) a.insert(a.end(), {"--set", k + "=" + v});
  return a;
}

std::string Describe(const Point& p) {
  if (p.values.empty()) return "the fixed parameters";
  std::string d;
  for (const auto& [k, v] : p.values)
    d += (d.empty() ? "" : ", ") + k + "=" + v;
  return d + " (with the fixed parameters)";
}

// what the runs' folders are named after besides the resolved defaults
std::string PointText(const Point& p) {
  std::string t = "seed=" + std::to_string(p.seed) + "\n";
  for (const auto& [k, v] : p.values) t += k + "=" + v + "\n";
  return t;
}

// The checks: the fixed parameters alone, then every distinct value of
// every axis with them (a uniform interval: its two ends, which bound
// every value drawn inside). Parameter bounds are per key, so a point whose
// values pass one by one passes whole; checks that join several keys
// (an experiment's own validate) fail that run, recorded, at run time.
std::vector<Point> Checks(const Spec& spec) {
  std::vector<Point> checks = {Point{-1, {}, spec.seeds.front()}};
  for (const auto& a : spec.axes) {
    const std::vector<std::string> values =
        a.continuous
            ? std::vector<std::string>{NumberText(a.lo), NumberText(a.hi)}
            : a.values;
    std::set<std::string> seen;
    for (const auto& v : values) {
      if (seen.insert(v).second) {
        checks.push_back(Point{-1, {{a.key, v}}, spec.seeds.front()});
      }
    }
  }
  return checks;
}

// the experiment's resolved configuration for these arguments
std::string ResolvedConfig(const Spec& spec, const std::string& binary,
                           const Point& p, const fs::path& scratch) {
  ChildOptions o;
  o.argv = {binary, "--print-config"};
  const auto args = RunArgs(spec, p);
  o.argv.insert(o.argv.end(), args.begin(), args.end());
  o.output_path = scratch.string();
  o.time_limit_s = 60;
  const ChildResult r = RunChild(o);
  std::string out = ReadText(scratch.string());
  if (!r.ok()) {
    while (!out.empty() && out.back() == '\n') out.pop_back();
    throw Error("sweep spec '" + spec.path + "': " + Describe(p) + ": " +
                (out.empty() ? r.message : out));
  }
  return out;
}

}  // namespace

std::string ExperimentBinary(const Spec& spec, const std::string& bin_dir,
                             const std::vector<std::string>& known) {
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  if (std::find(known.begin(), known.end(), spec.experiment) == known.end()) {
    throw Error("sweep spec '" + spec.path + "': 'experiment': unknown '" +
                spec.experiment + "' (one of " + list + ")");
  }
  const fs::path exe = fs::path(bin_dir) / spec.experiment;
  if (access(exe.c_str(), X_OK) != 0) {
    throw Error("sweep spec '" + spec.path + "': experiment '" +
                spec.experiment + "' is not built (no " + exe.string() + ")");
  }
  return exe.string();
}

std::vector<int> DistinctRuns(const Plan& plan) {
  std::vector<int> out;
  std::set<std::string> folders;
  for (const auto& r : plan.runs) {
    if (folders.insert(r.folder).second) out.push_back(r.point.index);
  }
  return out;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string ShortHash(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char buf[17];
  std::snprintf(buf, sizeof(buf), "%016llx",
                static_cast<unsigned long long>(h));
  return std::string(buf, 12);
}

Plan MakePlan(const Spec& spec, const std::string& binary,
              const std::function<void(int, int)>& progress) {
  const std::vector<Point> checks = Checks(spec);
  std::vector<std::string> configs(checks.size()), errors(checks.size());
  std::atomic<size_t> next{0};
  std::atomic<int> done{0};
  std::mutex report;
  auto worker = [&](int w) {
    const fs::path scratch = fs::temp_directory_path() /
                             ("pg_sweep_check_" + std::to_string(getpid()) +
                              "_" + std::to_string(w) + ".txt");
    for (size_t k; (k = next.fetch_add(1)) < checks.size();) {
      try {
        configs[k] = ResolvedConfig(spec, binary, checks[k], scratch);
      } catch (const Error& e) {
        errors[k] = e.what();
      }
      std::lock_guard lock(report);
      if (progress) progress(++done, static_cast<int>(checks.size()));
    }
    std::error_code ec;
    fs::remove(scratch, ec);
  };
  const int workers = static_cast<int>(std::clamp<size_t>(
      std::thread::hardware_concurrency(), 1, checks.size()));
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(worker, w);
  for (auto& t : pool) t.join();
  for (const auto& e : errors) {
    if (!e.empty()) throw Error(e);  // the first in spec order
  }
  Plan plan{spec, binary, {}, spec.experiment + "\n" + configs[0] + "\n"};
  if (spec.optimise.enabled) return plan;
  for (const auto& p : ExpandPoints(spec))
    plan.runs.push_back(MakeRun(plan, p));
  return plan;
}

PlannedRun MakeRun(const Plan& plan, const Point& p) {
  return {p, "runs/" + ShortHash(plan.base + PointText(p)),
          RunArgs(plan.spec, p)};
}

nlohmann::json PlanToJson(const Plan& plan) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& r : plan.runs) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& [k, v] : r.point.values) values.push_back({k, v});
    runs.push_back({{"index", r.point.index},
                    {"values", values},
                    {"seed", r.point.seed},
                    {"folder", r.folder},
                    {"args", r.args}});
  }
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : plan.spec.axes) axes.push_back(a.key);
  nlohmann::json j = {
      {"experiment", plan.spec.experiment}, {"axes", axes}, {"runs", runs}};
  // an optimisation's runs come later: its folder is known by its base
  if (plan.spec.optimise.enabled) j["base"] = ShortHash(plan.base);
  return j;
}

Plan PlanFromJson(const Spec& spec, const std::string& binary,
                  const nlohmann::json& j) {
  Plan plan{spec, binary, {}, {}};
  try {
    for (const auto& r : j.at("runs")) {
      PlannedRun run;
      run.point.index = r.at("index");
      run.point.seed = r.at("seed");
      for (const auto& kv : r.at("values")) {
        run.point.values.emplace_back(kv.at(0), kv.at(1));
      }
      run.folder = r.at("folder");
      run.args = r.at("args").get<std::vector<std::string>>();
      plan.runs.push_back(std::move(run));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error("sweep plan.json: " + std::string(e.what()));
  }
  return plan;
}

}  // namespace pg::sweep
