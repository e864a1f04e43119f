#include "src/sweep/optimise.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/io/plot.h"
#include "src/opt/genetic.h"
#include "src/opt/pso.h"
#include "src/sim/error.h"
#include "src/sweep/summary.h"
#include "src/sweep/sweep_folder.h"

namespace pg::sweep {
namespace {

namespace fs = std::filesystem;
constexpr double kInf = std::numeric_limits<double>::infinity();

bool HasPath(const nlohmann::json& m, const std::string& dotted);

struct Interrupted {};  // unwinds the optimiser when the sweep is stopped

struct Candidate {
  int iteration = 0;
  Eigen::VectorXd x;
  double cost = kInf;  // as minimised (negated metric when maximising)
};

// The search: its plan grows by a point per candidate and seed.
class Search {
 public:
  Search(const Plan& plan, const DriveOptions& o, const RunBatch& run)
      : all_(plan), options_(o), run_(run) {}

  std::vector<double> Evaluate(const std::vector<Eigen::VectorXd>& xs,
                               std::uint64_t iteration);
  const Plan& all() const { return all_; }
  const std::vector<Candidate>& candidates() const { return candidates_; }

 private:
  double CostOf(const std::vector<int>& runs) const;

  Plan all_;
  DriveOptions options_;
  RunBatch run_;
  std::vector<Candidate> candidates_;
};

std::vector<double> Search::Evaluate(const std::vector<Eigen::VectorXd>& xs,
                                     std::uint64_t iteration) {
  const Spec& spec = all_.spec;
  std::vector<std::vector<int>> runs_of(xs.size());
  std::vector<int> batch;
  std::set<std::string> folders;  // a candidate repeated within the batch
  for (size_t c = 0; c < xs.size(); ++c) {
    for (const std::int64_t seed : spec.seeds) {
      Point p{static_cast<int>(all_.runs.size()), {}, seed};
      for (size_t k = 0; k < spec.axes.size(); ++k) {
        p.values.emplace_back(spec.axes[k].key, NumberText(xs[c][k]));
      }
      all_.runs.push_back(MakeRun(all_, p));
      runs_of[c].push_back(p.index);
      if (folders.insert(all_.runs.back().folder).second) {
        batch.push_back(p.index);
      }
    }
  }
  if (!options_.quiet) {
    std::fprintf(stderr, "sweep: optimise: iteration %llu of %d\n",
                 static_cast<unsigned long long>(iteration),
                 spec.optimise.iterations);
  }
  SweepProgress progress(static_cast<int>(batch.size()),
                         CountFinished(all_, batch, options_.dir),
                         options_.quiet);
  const bool ok =
      run_(all_, batch, [&](const PlannedRun& r, const RunRecord& rec) {
        progress.Done(r, rec);
      });
  progress.Finish();
  if (!ok) throw Interrupted{};
  std::vector<double> costs;
  for (size_t c = 0; c < xs.size(); ++c) {
    costs.push_back(CostOf(runs_of[c]));
    candidates_.push_back({static_cast<int>(iteration), xs[c], costs.back()});
  }
  return costs;
}

double Search::CostOf(const std::vector<int>& runs) const {
  const OptimiseSpec& o = all_.spec.optimise;
  double sum = 0.0;
  for (const int i : runs) {
    const fs::path dir = fs::path(options_.dir) / all_.runs[i].folder;
    RunRecord rec;
    if (!ReadFinished(dir.string(), &rec) || rec.status != "completed") {
      return kInf;
    }
    nlohmann::json m;
    try {
      m = nlohmann::json::parse(ReadText((dir / "metrics.json").string()));
    } catch (const nlohmann::json::exception&) {
      return kInf;
    }
    const auto scalars = ScalarMetrics(m);
    const auto it = scalars.find(o.metric);
    if (it == scalars.end() && HasPath(m, o.metric)) return kInf;  // null
    if (it == scalars.end()) {
      throw Error("sweep spec '" + all_.spec.path + "': 'optimise.metric': '" +
                  o.metric + "' is not a scalar metric of " +
                  all_.spec.experiment + " (see " + dir.string() +
                  "/metrics.json)");
    }
    sum += it->second;
  }
  const double mean = sum / static_cast<double>(runs.size());
  return o.maximise ? -mean : mean;
}

// whether the dotted name is in the metrics (a null value included)
bool HasPath(const nlohmann::json& m, const std::string& dotted) {
  const nlohmann::json* at = &m;
  std::stringstream parts(dotted);
  for (std::string part; std::getline(parts, part, '.');) {
    if (!at->is_object() || !at->contains(part)) return false;
    at = &(*at)[part];
  }
  return true;
}

opt::Bounds BoundsOf(const Spec& spec) {
  opt::Bounds b{Eigen::VectorXd(spec.axes.size()),
                Eigen::VectorXd(spec.axes.size())};
  for (size_t k = 0; k < spec.axes.size(); ++k) {
    b.lower[k] = spec.axes[k].lo;
    b.upper[k] = spec.axes[k].hi;
  }
  return b;
}

opt::OptResult Minimise(Search& search, const Spec& spec) {
  const OptimiseSpec& o = spec.optimise;
  const opt::BatchObjective batch = [&](const std::vector<Eigen::VectorXd>& xs,
                                        std::uint64_t n) {
    return search.Evaluate(xs, n);
  };
  if (o.method == "ga") {
    opt::GaOptions g;
    g.population = o.population;
    g.generations = o.iterations;
    g.elite = std::min(2, o.population - 1);
    g.seed = o.seed;
    return opt::MinimiseGa(batch, BoundsOf(spec), g);
  }
  opt::PsoOptions p;
  p.particles = o.population;
  p.iterations = o.iterations;
  p.seed = o.seed;
  return opt::MinimisePso(batch, BoundsOf(spec), p);
}

// the metric as the user reads it (not negated)
double Metric(const OptimiseSpec& o, double cost) {
  return o.maximise ? -cost : cost;
}

void WriteResult(const Search& search, const opt::OptResult& r,
                 const DriveOptions& options) {
  const Spec& spec = search.all().spec;
  const OptimiseSpec& o = spec.optimise;
  std::ostringstream csv;
  csv.precision(17);
  csv << "iteration,candidate";
  for (const auto& a : spec.axes) csv << "," << a.key;
  csv << "," << o.metric << "\n";
  int index = 0, last = -1;
  for (const Candidate& c : search.candidates()) {
    index = c.iteration == last ? index + 1 : 0;
    last = c.iteration;
    csv << c.iteration << "," << index;
    for (int k = 0; k < c.x.size(); ++k) csv << "," << c.x[k];
    csv << "," << Metric(o, c.cost) << "\n";
  }
  const fs::path dir(options.dir);
  WriteFileAtomic((dir / "optimise.csv").string(), csv.str());
  nlohmann::json best = nlohmann::json::object();
  for (size_t k = 0; k < spec.axes.size(); ++k) {
    best[spec.axes[k].key] = r.best_x[static_cast<int>(k)];
  }
  nlohmann::json j = {{"method", o.method},
                      {"metric", o.metric},
                      {"goal", o.maximise ? "maximise" : "minimise"},
                      {"best", best},
                      {"best_metric", Metric(o, r.best_f)},
                      {"iterations", r.iterations},
                      {"evaluations", r.evaluations},
                      {"best_per_iteration", nlohmann::json::array()},
                      {"mean_per_iteration", nlohmann::json::array()}};
  for (const double f : r.best_per_iteration) {
    j["best_per_iteration"].push_back(Metric(o, f));
  }
  for (const double f : r.mean_per_iteration) {
    j["mean_per_iteration"].push_back(std::isfinite(f) ? Metric(o, f) : NAN);
  }
  WriteFileAtomic((dir / "optimise.json").string(), j.dump(2) + "\n");
  if (!options.plots) return;
  PlotFigure f;
  f.title = o.method + " on " + spec.experiment + ": " + o.metric;
  f.xlabel = "iteration";
  f.ylabel = o.metric;
  PlotSeries b{"best so far", {}, {}, "linespoints", 1, "#1f4e9c"};
  PlotSeries m{"mean of the iteration", {}, {}, "linespoints", 2, "#7f7f7f"};
  for (size_t n = 0; n < r.best_per_iteration.size(); ++n) {
    b.x.push_back(static_cast<double>(n));
    b.y.push_back(Metric(o, r.best_per_iteration[n]));
    if (std::isfinite(r.mean_per_iteration[n])) {
      m.x.push_back(static_cast<double>(n));
      m.y.push_back(Metric(o, r.mean_per_iteration[n]));
    }
  }
  f.series = {b, m};
  fs::create_directories(dir / "plots");
  SavePlot(f, (dir / "plots" / "optimise.png").string());
}

}  // namespace

int DriveOptimisation(const Plan& plan, const DriveOptions& options,
                      const RunBatch& run) {
  SweepFolder folder(options.dir, plan, false);
  Search search(plan, options, run);
  opt::OptResult r;
  try {
    r = Minimise(search, plan.spec);
  } catch (const Interrupted&) {
    return 130;
  }
  WriteResult(search, r, options);
  WriteSweepReport(search.all(), options.dir, options.plots);
  if (!options.quiet) {
    std::fprintf(stderr, "sweep: optimise: best %s = %.6g\n",
                 plan.spec.optimise.metric.c_str(),
                 Metric(plan.spec.optimise, r.best_f));
  }
  return 0;
}

}  // namespace pg::sweep
