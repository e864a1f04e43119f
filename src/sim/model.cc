#include "src/sim/model.h"

#include <atomic>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "src/sim/callbacks.h"
#include "src/sim/error.h"
#include "src/sim/model_source.h"

namespace pg {
namespace {

constexpr int kErrorSize = 1024;

// the models' sources, recorded only while a model is to be written
struct SourceRegistry {
  std::mutex mutex;
  std::atomic<bool> on{false};
  std::map<const mjModel*, ModelSource> sources;
};
SourceRegistry& Registry() {
  static SourceRegistry r;
  return r;
}

void Remember(const mjModel* m, ModelSource s) {
  SourceRegistry& r = Registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.sources[m] = std::move(s);
}

ModelPtr Own(mjModel* m) { return ModelPtr(m, ModelDeleter()); }

// Compiles `s`, holding the parse lock while sources are recorded.
ModelPtr Compile(const ModelSource& s, const std::string& what) {
  InstallMujocoHooks();
  std::string err;
  mjModel* m = nullptr;
  if (RecordingModelSources()) {
    std::lock_guard<std::mutex> lock(ModelParseMutex());
    m = CompileModelSource(s, &err);
    if (m) Remember(m, s);
  } else {
    m = CompileModelSource(s, &err);
  }
  if (!m) throw Error(what + ": " + err);
  return Own(m);
}

}  // namespace

std::mutex& ModelParseMutex() {
  static std::mutex mutex;
  return mutex;
}

void RecordModelSources(bool on) {
  SourceRegistry& r = Registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.on = on;
  if (!on) r.sources.clear();
}

bool RecordingModelSources() { return Registry().on; }

std::optional<ModelSource> FindModelSource(const mjModel* m) {
  SourceRegistry& r = Registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  const auto it = r.sources.find(m);
  if (it == r.sources.end()) return std::nullopt;
  return it->second;
}

mjModel* CompileModelSource(const ModelSource& s, std::string* error) {
  char err[kErrorSize] = "";
  if (!s.path.empty()) {
    mjModel* m = mj_loadXML(s.path.c_str(), nullptr, err, kErrorSize);
    if (!m) *error = err;
    return m;
  }
  // the xml goes into a virtual file; relative assets resolve against
  // asset_dir because the loader takes directories from the file name
  const std::string file = s.name.empty() ? "model.xml" : s.name + ".xml";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, file.c_str(),
                          static_cast<int>(s.text.size())) != 0) {
    mj_deleteVFS(&vfs);
    *error = "virtual file failed";
    return nullptr;
  }
  const int index = mj_findFileVFS(&vfs, file.c_str());
  std::memcpy(vfs.filedata[index], s.text.data(), s.text.size());
  const std::string full =
      s.asset_dir.empty() ? file : s.asset_dir + "/" + file;
  mjModel* m = mj_loadXML(full.c_str(), &vfs, err, kErrorSize);
  mj_deleteVFS(&vfs);
  if (!m) *error = err;
  return m;
}

ModelPtr LoadModelFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error("cannot open model file '" + path + "': no such file");
  }
  return Compile(ModelSource{path, "", "", ""},
                 "cannot load model file '" + path + "'");
}

ModelPtr LoadModelString(const std::string& xml, const std::string& name,
                         const std::string& asset_dir) {
  return Compile(ModelSource{"", xml, name, asset_dir},
                 "cannot load model '" + name + "'");
}

std::shared_ptr<mjModel> CopyModel(const mjModel* m) {
  mjModel* copy = mj_copyModel(nullptr, m);
  if (!copy) throw Error("cannot copy model: out of memory");
  if (RecordingModelSources()) {
    if (auto s = FindModelSource(m)) Remember(copy, *s);
  }
  return std::shared_ptr<mjModel>(copy, ModelDeleter());
}

std::string MjcfDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (const char* env = std::getenv("PG_MJCF_DIR"); env && *env) {
    if (!fs::is_directory(env, ec)) {
      throw Error("PG_MJCF_DIR='" + std::string(env) +
                  "': no such folder (it names the folder of the project's "
                  "MJCF models)");
    }
    return env;
  }
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path dir =
      (exe.parent_path() / kMjcfFromExecutable).lexically_normal();
  if (!ec && fs::is_directory(dir, ec)) return dir.string();
  throw Error(
      "cannot find the project's MJCF models: PG_MJCF_DIR is not set and '" +
      (ec && exe.empty() ? std::string("<executable>/") + kMjcfFromExecutable
                         : dir.string()) +
      "' (beside the executable) is no folder; set PG_MJCF_DIR to the "
      "folder holding crazyflie2.xml");
}

std::string MjcfPath(const std::string& file) { return MjcfDir() + "/" + file; }

int RequireId(const mjModel* m, mjtObj type, const std::string& name,
              const std::string& who) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id >= 0) return id;
  // list what exists so the user sees the naming scheme
  int count = 0;
  switch (type) {
    case mjOBJ_BODY:
      count = m->nbody;
      break;
    case mjOBJ_JOINT:
      count = m->njnt;
      break;
    case mjOBJ_GEOM:
      count = m->ngeom;
      break;
    case mjOBJ_SITE:
      count = m->nsite;
      break;
    case mjOBJ_CAMERA:
      count = m->ncam;
      break;
    case mjOBJ_ACTUATOR:
      count = m->nu;
      break;
    case mjOBJ_SENSOR:
      count = m->nsensor;
      break;
    default:
      break;
  }
  std::ostringstream names;
  int listed = 0;
  for (int i = 0; i < count && listed < 12; ++i) {
    const char* n = mj_id2name(m, type, i);
    if (n && *n) names << (listed++ ? ", " : "") << n;
  }
  if (listed < count) names << ", ...";
  const char* type_name = mju_type2Str(type);
  throw Error(who + ": " + (type_name ? type_name : "object") + " '" + name +
              "' not found in model" +
              (listed ? " (have: " + names.str() + ")" : ""));
}

}  // namespace pg
