#include "src/io/write_mjcf.h"

#include <stdlib.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "src/io/atomic_file.h"
#include "src/sim/error.h"
#include "src/sim/model_writer.h"

namespace pg {
namespace {

namespace fs = std::filesystem;

// A fresh folder under the system's temporary folder, removed on
// destruction (the scratch run folder of a model write).
class ScratchDir {
 public:
  ScratchDir() {
    std::string t =
        (fs::temp_directory_path() / "pg_write_mjcf_XXXXXX").string();
    if (!mkdtemp(t.data())) {
      throw Error("--write-mjcf: cannot create a scratch folder in '" +
                  fs::temp_directory_path().string() + "'");
    }
    dir_ = t;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string run() const { return (dir_ / "run").string(); }

 private:
  fs::path dir_;
};

// clears the hook however the run ends
struct HookGuard {
  ~HookGuard() { SetModelWriteHook(nullptr); }
};

// `run` in a scratch run folder, quiet, until it ends or a model is written
void RunModel(const ExperimentSpec& spec, const ParamSet& params,
              const std::function<void(RunContext&)>& run) {
  ScratchDir scratch;
  RunFolder folder(scratch.run());
  folder.set_quiet(true);
  RunContext ctx{spec,
                 params,
                 folder,
                 static_cast<std::uint64_t>(params.GetInt("run.seed")),
                 params.GetDouble("run.duration_s"),
                 params.Has("video.enabled") && params.GetBool("video.enabled"),
                 false};
  run(ctx);
}

}  // namespace

void CheckModelFileWritable(const std::string& path) {
  std::error_code ec;
  if (path.empty()) throw Error("--write-mjcf: empty file name");
  if (fs::is_directory(path, ec)) {
    throw Error("--write-mjcf '" + path + "': is a folder, not a file");
  }
  fs::path parent = fs::path(path).parent_path();
  if (parent.empty()) parent = ".";
  if (!fs::is_directory(parent, ec)) {
    throw Error("--write-mjcf '" + path + "': folder '" + parent.string() +
                "' does not exist");
  }
}

int WriteExperimentModel(const std::string& path, const ExperimentSpec& spec,
                         const ParamSet& params, bool quiet,
                         const std::function<void()>& resolve,
                         const std::function<void(RunContext&)>& run) {
  try {
    HookGuard guard;
    SetModelWriteHook([&](const ModelMjcf& model) {
      WriteFileAtomic(path, model.xml);
      if (model.exact) return;
      std::cerr << spec.name << ": warning: " << path
                << " is MuJoCo's mj_saveLastXML of the model as run, which "
                   "keeps 6 significant digits and drops changes it cannot "
                   "express: it compiles to a slightly different model\n";
    });
    CheckModelFileWritable(path);
    try {
      resolve();
      RunModel(spec, params, run);
    } catch (const ModelWritten&) {
    }
    if (!ModelWriteDone()) {
      throw Error("--write-mjcf '" + path + "': " + spec.name +
                  " simulates no MuJoCo model with these parameters; nothing "
                  "written");
    }
  } catch (const Error& e) {
    std::cerr << spec.name << ": error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << spec.name << ": internal error: " << e.what() << "\n";
    return 2;
  }
  if (!quiet) std::cout << "model: " << path << "\n";
  return 0;
}

}  // namespace pg
