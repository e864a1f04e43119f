#include "src/io/experiment.h"

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>
#include <memory>
#include <variant>

#include "src/io/atomic_file.h"
#include "src/io/interrupt.h"
#include "src/io/provenance.h"
#include "src/io/report_html.h"
#include "src/io/shared_params.h"
#include "src/io/write_mjcf.h"
#include "src/sim/error.h"
#include "src/sim/fault_injection.h"

namespace pg {

void DeclareCommonParams(ParamSet& params, double default_duration) {
  RunParamBlock().Declare(params, RunParams{1, default_duration});
  VideoParamBlock().Declare(params);
  DebugParamBlock().Declare(params);
}

void ValidateCommonParams(const ParamSet& params) {
  for (const char* key : {"video.width", "video.height"}) {
    if (!params.Has(key)) continue;
    const std::int64_t v = params.GetInt(key);
    if (v % 2 != 0) {
      throw Error("parameter '" + std::string(key) + "': " + std::to_string(v) +
                  " is odd; H.264 yuv420p video needs "
                  "even sides");
    }
  }
}

namespace {

struct Options {
  std::string out_dir;
  std::string config;
  std::vector<std::string> sets;
  std::string seed;      // text, validated as run.seed
  std::string duration;  // text, validated as run.duration_s
  bool no_video = false;
  bool quiet = false;
  bool overwrite = false;
  bool print_config = false;
  std::string write_mjcf;  // --write-mjcf FILE (write_mjcf.h)
  bool write_mjcf_given = false;
};

// The resolved parameters as JSON, for metrics.json (a sweep's summary and
// a reader of one run need them beside the figures).
nlohmann::json ParamsToJson(const ParamSet& params) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& key : params.Keys()) {
    std::visit([&](const auto& v) { j[key] = v; }, params.GetValue(key));
  }
  return j;
}

// CLI11 parses; its errors (unknown flag, missing value) exit 2 like a bad
// key, --help and --version exit 0. Returns -1 to go on.
int ParseCommandLine(int argc, char** argv, const ExperimentSpec& spec,
                     const ParamSet& params, Options* o) {
  CLI::App app(spec.description, spec.name);
  app.add_option("--out", o->out_dir,
                 "run folder (must be empty or missing unless --overwrite)")
      ->capture_default_str();
  app.add_option("--config", o->config, "TOML file of parameters");
  app.add_option("--set", o->sets,
                 "override a parameter: key=value (repeatable)");
  app.add_option("--seed", o->seed, "seed (same as --set run.seed=N)");
  app.add_option("--duration", o->duration,
                 "simulated seconds (same as --set run.duration_s=S)");
  app.add_flag("--no-video", o->no_video, "do not record video");
  app.add_flag("--quiet", o->quiet, "no progress or log lines on the terminal");
  app.add_flag("--overwrite", o->overwrite,
               "clear an existing run folder (one holding config.toml) first");
  app.add_flag("--print-config", o->print_config,
               "resolve and check every parameter, print the configuration "
               "as TOML and exit (writes nothing)");
  app.add_option_function<std::string>(
      "--write-mjcf",
      [o](const std::string& file) {
        o->write_mjcf = file;
        o->write_mjcf_given = true;
      },
      "write the MJCF of the model the run would simulate to FILE and exit "
      "(no run folder)");
  app.set_version_flag("--version", VersionLine(spec.name));
  app.footer("Parameters (--set key=value or in the --config TOML file):\n" +
             params.HelpText());
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << spec.name << ": error: " << e.what() << " (see --help)\n";
    return 2;
  }
  return -1;
}

// every value from the file, --set and the flags, each validated as its key
void Resolve(const Options& o, ParamSet& params) {
  if (!o.config.empty()) params.LoadToml(o.config);
  for (const auto& s : o.sets) params.SetAssignment(s, "--set");
  if (!o.seed.empty()) params.SetFromText("run.seed", o.seed, "--seed");
  if (!o.duration.empty()) {
    params.SetFromText("run.duration_s", o.duration, "--duration");
  }
  if (o.no_video && params.Has("video.enabled"))
    params.SetFromText("video.enabled", "false", "--no-video");
}

// The metrics.json that a forced exit (second Ctrl-C) leaves.
void PrepareForcedExit(const RunFolder& folder, const nlohmann::json& prov) {
  nlohmann::json m = {
      {"status", "interrupted"},
      {"forced_exit", true},
      {"error",
       "forced exit (second Ctrl-C or SIGTERM): unfinished files were "
       "removed; no figures were computed"},
      {"provenance", prov}};
  // prepared at the start: a wall time would be wrong when it is written
  m["provenance"].erase("wall_time_s");
  const std::string path = folder.Path("metrics.json");
  SetForcedExitFile(
      path, TempPathFor(path),
      m.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

struct Outcome {
  std::string status = "completed";
  int code = 0;
};

// index.html before metrics.json, so that the status covers it; a failed
// write makes the run failed
void WriteIndexPage(RunFolder& folder, const ExperimentSpec& spec,
                    const ParamSet& params, nlohmann::json& metrics,
                    Outcome& r) {
  try {
    folder.WriteText("index.html",
                     RunIndexHtml(folder.dir(), spec.name + " run", metrics,
                                  params.ToToml()));
  } catch (const Error& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    if (r.code == 0) r = {"failed", 2};
    metrics["status"] = r.status;
    metrics["error"] = e.what();
  }
}

Outcome RunGuarded(const ExperimentSpec& spec, RunContext& ctx,
                   const std::function<void(RunContext&)>& run) {
  Outcome r;
  auto fail = [&](const std::string& what) {
    ctx.metrics["error"] = what;
    if (Interrupted()) {
      r = {"interrupted", 130};
      std::cerr << spec.name << ": interrupted: " << what << "\n";
    } else {
      r = {"failed", 2};
      std::cerr << spec.name << ": error: " << what << "\n";
    }
  };
  try {
    run(ctx);
    if (Interrupted()) r = {"interrupted", 130};
  } catch (const DivergenceError& e) {
    r = {"diverged", 3};
    ctx.metrics["error"] = e.what();
    ctx.metrics["diverged_at_s"] = e.time();
    std::cerr << spec.name << ": " << e.what() << "\n";
  } catch (const Error& e) {
    fail(e.what());
  } catch (const std::exception& e) {
    fail(std::string("internal error: ") + e.what());
  }
  return r;
}

}  // namespace

int RunExperiment(int argc, char** argv, const ExperimentSpec& spec,
                  const std::function<void(RunContext&)>& run) {
  const Provenance provenance(argc, argv);
  ParamSet params;
  Options o;
  o.out_dir = "runs/" + spec.name;
  try {
    if (spec.declares_shared_blocks) {
      RunParamBlock().Declare(params, RunParams{1, spec.default_duration});
    } else {
      DeclareCommonParams(params, spec.default_duration);
    }
    if (spec.declare) spec.declare(params);
  } catch (const Error& e) {
    std::cerr << spec.name << ": internal error: " << e.what() << "\n";
    return 2;
  }
  if (const int code = ParseCommandLine(argc, argv, spec, params, &o);
      code >= 0) {
    return code;
  }

  // everything the configuration can tell is checked before the folder
  // exists; then the folder must be usable before anything is simulated
  const auto resolve = [&] {
    Resolve(o, params);
    ValidateCommonParams(params);
    if (spec.validate) spec.validate(params);
  };
  if (o.write_mjcf_given && !o.print_config) {
    // a validation that builds a model (pingpong's rig) records it too
    return WriteExperimentModel(o.write_mjcf, spec, params, o.quiet, resolve,
                                run);
  }
  std::unique_ptr<RunFolder> folder;
  try {
    resolve();
    if (o.print_config) {
      std::cout << params.ToToml();
      return 0;
    }
    CheckRunFolderUsable(o.out_dir, o.overwrite);
    InstallInterruptHandler();
    folder = std::make_unique<RunFolder>(o.out_dir, o.overwrite);
    folder->set_quiet(o.quiet);
    folder->WriteText("config.toml", params.ToToml());
  } catch (const Error& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    return 2;
  }

  const auto seed = static_cast<std::uint64_t>(params.GetInt("run.seed"));
  PrepareForcedExit(*folder, provenance.ToJson(seed));
  SetNanInjectionTime(
      params.Has("debug.nan_at_s") ? params.GetDouble("debug.nan_at_s") : -1.0);
  RunContext ctx{spec,
                 params,
                 *folder,
                 seed,
                 params.GetDouble("run.duration_s"),
                 params.Has("video.enabled") && params.GetBool("video.enabled"),
                 !o.quiet};
  Outcome r = RunGuarded(spec, ctx, run);
  SetNanInjectionTime(-1);

  // log.txt before metrics.json, so that the status covers every file
  folder->Log(spec.name + ": " + r.status + "; run folder " + folder->dir());
  try {
    folder->FlushLog();
  } catch (const Error& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    if (r.code == 0) r = {"failed", 2};
    ctx.metrics["error"] = e.what();
  }
  ctx.metrics["status"] = r.status;
  ctx.metrics["parameters"] = ParamsToJson(params);
  ctx.metrics["provenance"] = provenance.ToJson(seed);
  WriteIndexPage(*folder, spec, params, ctx.metrics, r);
  try {
    folder->WriteJson("metrics.json", ctx.metrics);
  } catch (const Error& e) {
    SetOutcomeDecided(2);
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    folder->Log(spec.name + ": failed: " + e.what());
    try {
      folder->FlushLog();
    } catch (const Error&) {
    }
    return 2;
  }
  SetOutcomeDecided(r.code);
  if (r.code == 0 && !o.quiet) {
    std::cout << "metrics: " << folder->Path("metrics.json") << "\n";
  }
  return r.code;
}

}  // namespace pg
