// Where a loaded model came from, kept only while a model is to be written
// (model_writer.h): the loaders record each model's source, CopyModel
// passes it on to the copy. Internal to pg_sim.
#ifndef PG_SIM_MODEL_SOURCE_H_
#define PG_SIM_MODEL_SOURCE_H_

#include <mujoco/mujoco.h>

#include <mutex>
#include <optional>
#include <string>

namespace pg {

struct ModelSource {
  std::string path;       // an MJCF file on disk, or empty
  std::string text;       // the MJCF text of a string model (path empty)
  std::string name;       // label of a string model
  std::string asset_dir;  // folder that resolves a string model's files
};

// Compiles `s` (mj_loadXML; the model becomes MuJoCo's "last XML", so call
// with ModelParseMutex() held). Null with MuJoCo's message in `error`.
mjModel* CompileModelSource(const ModelSource& s, std::string* error);

// Held by every load while sources are recorded, so that the last XML that
// mj_saveLastXML writes is the one parsed just before.
std::mutex& ModelParseMutex();

// On: every load and copy records its model's source (off by default:
// nothing is kept in an ordinary run).
void RecordModelSources(bool on);
bool RecordingModelSources();
std::optional<ModelSource> FindModelSource(const mjModel* m);

}  // namespace pg

#endif  // PG_SIM_MODEL_SOURCE_H_
