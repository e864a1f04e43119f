#include "src/sim/model.h"

#include <cstring>
#include <filesystem>
#include <sstream>
#include <vector>

#include "src/sim/callbacks.h"
#include "src/sim/error.h"

namespace pg {
namespace {

constexpr int kErrorSize = 1024;

ModelPtr Own(mjModel* m) { return ModelPtr(m, ModelDeleter()); }

}  // namespace

ModelPtr LoadModelFile(const std::string& path) {
  InstallMujocoHooks();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw Error("cannot open model file '" + path + "': no such file");
  }
  char err[kErrorSize] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, kErrorSize);
  if (!m) {
    throw Error("cannot load model file '" + path + "': " + err);
  }
  return Own(m);
}

ModelPtr LoadModelString(const std::string& xml, const std::string& name,
                         const std::string& asset_dir) {
  InstallMujocoHooks();
  // the xml goes into a virtual file; relative assets resolve against
  // asset_dir because the loader takes directories from the file name
  const std::string file = name.empty() ? "model.xml" : name + ".xml";
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, file.c_str(), static_cast<int>(xml.size())) !=
      0) {
    mj_deleteVFS(&vfs);
    throw Error("cannot load model '" + name + "': virtual file failed");
  }
  const int index = mj_findFileVFS(&vfs, file.c_str());
  std::memcpy(vfs.filedata[index], xml.data(), xml.size());
  const std::string full = asset_dir.empty() ? file : asset_dir + "/" + file;
  char err[kErrorSize] = "";
  mjModel* m = mj_loadXML(full.c_str(), &vfs, err, kErrorSize);
  mj_deleteVFS(&vfs);
  if (!m) {
    throw Error("cannot load model '" + name + "': " + err);
  }
  return Own(m);
}

std::shared_ptr<mjModel> CopyModel(const mjModel* m) {
  mjModel* copy = mj_copyModel(nullptr, m);
  if (!copy) throw Error("cannot copy model: out of memory");
  return std::shared_ptr<mjModel>(copy, ModelDeleter());
}

std::string MjcfPath(const std::string& file) {
  return std::string(PG_MJCF_DIR) + "/" + file;
}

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
