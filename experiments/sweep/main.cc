// sweep: runs one experiment over the points of a TOML spec (src/sweep/
// spec.h) into a sweep folder of ordinary run folders, with summary.csv,
// summary.json, axis plots and index.html; a spec with [optimise] runs a
// PSO or GA whose candidates are the sweep's points (src/sweep/optimise.h).
//
//   sweep SPEC.toml [--out DIR] [-j N] [--backend local|mpi|slurm]
//   mpirun -n K sweep SPEC.toml --out DIR       (the MPI backend)
//   sweep SPEC.toml --backend slurm --slurm-tasks K --out DIR
//   sweep SPEC.toml --slice I/K --out DIR       (what a Slurm task runs)
//   sweep collect DIR                           (summary after the array)
//   sweep SPEC.toml --list [--slice I/K]        (the points, nothing run)
//
// Exit codes: 0 every point has a record (a failed run is a record), 2 bad
// spec or folder, 130 interrupted (resume by running the same command).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "src/io/atomic_file.h"
#include "src/io/interrupt.h"
#include "src/sim/error.h"
#include "src/sweep/engine.h"
#include "src/sweep/optimise.h"
#include "src/sweep/slurm.h"
#include "src/sweep/sweep_folder.h"
#ifdef PG_SWEEP_HAVE_MPI
#include "src/sweep/mpi_backend.h"
#endif

namespace fs = std::filesystem;
using namespace pg::sweep;

namespace {

struct Options {
  std::string spec;
  std::string out;
  int jobs = 0;
  std::string backend = "local";
  int slurm_tasks = 0;
  std::string slice;
  bool list = false;
  bool no_plots = false;
  bool quiet = false;
};

std::string BinDir() {
  return fs::read_symlink("/proc/self/exe").parent_path();
}

std::vector<std::string> Known() {
  std::vector<std::string> out;
  std::stringstream s(PG_SWEEP_EXPERIMENTS);
  for (std::string e; std::getline(s, e, ',');) out.push_back(e);
  return out;
}

Plan Prepare(const Options& o) {
  const Spec spec = LoadSpec(o.spec);
  const std::string binary = ExperimentBinary(spec, BinDir(), Known());
  return MakePlan(spec, binary, [&](int done, int total) {
    if (!o.quiet && isatty(2)) {
      std::cerr << "\rsweep: checking values " << done << "/" << total
                << (done == total ? "\n" : "") << std::flush;
    }
  });
}

// this slice's points (every point when slice is empty): distinct run
// folders in plan order, the k-th to slice k mod K
std::vector<int> SliceIndices(const Plan& plan, const std::string& slice) {
  int part = 0, parts = 1;
  if (!slice.empty()) {
    char slash = 0;
    std::istringstream in(slice);
    if (!(in >> part >> slash >> parts) || slash != '/' || parts < 1 ||
        part < 0 || part >= parts || !in.eof()) {
      throw pg::Error("--slice '" + slice + "': expected I/K with 0 <= I < K");
    }
  }
  std::vector<int> out;
  const std::vector<int> distinct = DistinctRuns(plan);
  for (size_t k = 0; k < distinct.size(); ++k) {
    if (static_cast<int>(k % parts) == part) out.push_back(distinct[k]);
  }
  return out;
}

bool StartedByMpirunIfBuilt() {
#ifdef PG_SWEEP_HAVE_MPI
  return StartedByMpirun();
#else
  return false;
#endif
}

int Jobs(const Options& o) {
  return o.jobs > 0 ? o.jobs
                    : static_cast<int>(
                          std::max(1u, std::thread::hardware_concurrency()));
}

DriveOptions DriveOf(const Options& o) {
  return DriveOptions{o.out, o.quiet, !o.no_plots};
}

// A whole sweep (or a Slurm slice) through `run`: the folder, progress and,
// for a whole sweep, the report.
int DriveSweep(const Options& o, const Plan& plan, const RunBatch& run) {
  if (plan.spec.optimise.enabled)
    return DriveOptimisation(plan, DriveOf(o), run);
  const auto indices = SliceIndices(plan, o.slice);
  SweepFolder folder(o.out, plan, !o.slice.empty());
  SweepProgress progress(static_cast<int>(indices.size()),
                         CountFinished(plan, indices, o.out), o.quiet);
  const bool ok =
      run(plan, indices, [&](const PlannedRun& r, const RunRecord& rec) {
        progress.Done(r, rec);
      });
  progress.Finish();
  if (!ok) {
    std::cerr << "sweep: interrupted; run the same command to resume\n";
    return 130;
  }
  if (o.slice.empty()) WriteSweepReport(plan, o.out, !o.no_plots);
  if (!o.quiet) std::cerr << "sweep: done: " << o.out << "\n";
  return 0;
}

int RunMpi(int argc, char** argv, const Options& o) {
#ifdef PG_SWEEP_HAVE_MPI
  MpiSweep s;
  s.plan = [&] { return Prepare(o); };
  s.plan_from_json = [&](const nlohmann::json& j) {
    const Spec spec = LoadSpec(o.spec);
    return PlanFromJson(spec, ExperimentBinary(spec, BinDir(), Known()), j);
  };
  s.dir = o.out;
  s.local_workers = Jobs(o);
  s.drive = [&](const Plan& plan, const RunBatch& run) {
    return DriveSweep(o, plan, run);
  };
  return RunMpiSweep(&argc, &argv, s);
#else
  (void)argc;
  (void)argv;
  (void)o;
  throw pg::Error(
      "--backend mpi: this build has no MPI (install libopenmpi-dev and "
      "openmpi-bin, then configure again)");
#endif
}

int RunHere(const Options& o, const Plan& plan) {
  if (o.list) {
    if (plan.spec.optimise.enabled) {
      const OptimiseSpec& opt = plan.spec.optimise;
      std::cout << "optimise: " << opt.method << ", population "
                << opt.population << ", iterations " << opt.iterations
                << ": at most "
                << (opt.iterations + 1) * opt.population *
                       static_cast<long>(plan.spec.seeds.size())
                << " runs, chosen as the search goes\n";
      return 0;
    }
    for (const int i : SliceIndices(plan, o.slice)) {
      std::cout << i << " " << plan.runs[i].folder << "\n";
    }
    return 0;
  }
  return DriveSweep(o, plan, LocalBatch(o.out, Jobs(o)));
}

int Main(int argc, char** argv) {
  if (argc >= 2 && std::string(argv[1]) == "collect") {
    CLI::App app("Builds a sweep folder's summary from its run folders",
                 "sweep collect");
    std::string dir;
    bool no_plots = false;
    app.add_option("dir", dir, "the sweep folder")->required();
    app.add_flag("--no-plots", no_plots, "summary tables only");
    try {
      app.parse(argc - 1, argv + 1);
    } catch (const CLI::ParseError& e) {
      return e.get_exit_code() == 0 ? app.exit(e) : (app.exit(e), 2);
    }
    const Plan plan = LoadFolderPlan(dir, BinDir());
    WriteSweepReport(plan, dir, !no_plots);
    return 0;
  }
  Options o;
  CLI::App app("Runs an experiment over the points of a sweep spec", "sweep");
  app.add_option("spec", o.spec, "the sweep spec (TOML)")->required();
  app.add_option("--out", o.out, "sweep folder (default sweeps/<spec name>)");
  app.add_option("-j,--jobs", o.jobs,
                 "local processes at a time (default: cores)")
      ->check(CLI::Range(1, 4096));
#ifdef PG_SWEEP_HAVE_MPI
  const char* backends = "local, mpi or slurm";
#else
  const char* backends = "local or slurm (this build has no MPI)";
#endif
  app.add_option("--backend", o.backend, backends)
      ->check(CLI::IsMember({"local", "mpi", "slurm"}));
  app.add_option("--slurm-tasks", o.slurm_tasks, "array tasks (slurm backend)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--slice", o.slice, "run only slice I of K (I/K)");
  app.add_flag("--list", o.list, "print the points' run folders, run nothing");
  app.add_flag("--no-plots", o.no_plots, "summary tables only");
  app.add_flag("--quiet", o.quiet, "no progress lines");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (o.out.empty()) o.out = "sweeps/" + fs::path(o.spec).stem().string();
  o.out = fs::absolute(o.out).lexically_normal().string();
  pg::InstallInterruptHandler();
  if (o.backend == "mpi" || StartedByMpirunIfBuilt()) {
    return RunMpi(argc, argv, o);
  }
  const Plan plan = Prepare(o);
  if (plan.spec.optimise.enabled &&
      (o.backend == "slurm" || !o.slice.empty())) {
    throw pg::Error("sweep spec '" + o.spec +
                    "': an [optimise] search chooses its runs as it goes: run "
                    "it with the local or mpi backend, not as Slurm slices");
  }
  if (o.backend == "slurm") {
    if (o.slurm_tasks < 1)
      throw pg::Error("--backend slurm needs --slurm-tasks K");
    const std::string script =
        WriteSlurmArray(plan, o.out, (fs::path(o.out) / "spec.toml").string(),
                        (fs::path(BinDir()) / "sweep").string(), o.slurm_tasks);
    std::cout << "sweep: submit with: sbatch " << script
              << "\nsweep: afterwards: sweep collect " << o.out << "\n";
    return 0;
  }
  return RunHere(o, plan);
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Main(argc, argv);
  } catch (const pg::Error& e) {
    std::cerr << "sweep: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "sweep: internal error: " << e.what() << "\n";
    return 2;
  }
}
