// Loading MJCF into an owned mjModel, and name look-ups with clear errors.
#ifndef PG_SIM_MODEL_H_
#define PG_SIM_MODEL_H_

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace pg {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::shared_ptr<const mjModel>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Loads an MJCF file. Throws pg::Error carrying the file name and MuJoCo's own
// message when the file is missing or malformed.
ModelPtr LoadModelFile(const std::string& path);

// Loads MJCF from a string. `name` labels the model in error messages;
// `asset_dir` resolves relative mesh/include paths (may be empty).
ModelPtr LoadModelString(const std::string& xml, const std::string& name,
                         const std::string& asset_dir = "");

// A mutable deep copy of a model, for callers that change options (timestep,
// integrator, offscreen size) before building data.
std::shared_ptr<mjModel> CopyModel(const mjModel* m);

// The folder of the project's MJCF models: $PG_MJCF_DIR when set (it must
// be a folder), else kMjcfFromExecutable beside the running program (an
// install's bin/ -> share/mujoco_playground/mjcf; the build tree links
// build/share/mujoco_playground/mjcf to the source's mjcf/). Throws
// pg::Error naming what was tried.
inline constexpr const char* kMjcfFromExecutable =
    "../share/mujoco_playground/mjcf";
std::string MjcfDir();

// Path of a file in MjcfDir().
std::string MjcfPath(const std::string& file);

// Id of a named element, or throws pg::Error "<who>: <type> '<name>' not
// found in model" listing the names of that type that do exist.
int RequireId(const mjModel* m, mjtObj type, const std::string& name,
              const std::string& who);

}  // namespace pg

#endif  // PG_SIM_MODEL_H_
