// --write-mjcf: the MJCF of the model a program runs. While a write hook is
// set, the loaders (model.h) remember every model's source; the first
// Simulation that starts (Simulation::Start) hands its model's MJCF to the
// hook and stops the program's work by throwing ModelWritten.
#ifndef PG_SIM_MODEL_WRITER_H_
#define PG_SIM_MODEL_WRITER_H_

#include <mujoco/mujoco.h>

#include <functional>
#include <string>

namespace pg {

// Thrown by Simulation::Start once the hook has the model. Not a
// std::exception, so that no handler of failures takes it for one.
struct ModelWritten {};

struct ModelMjcf {
  std::string xml;
  // true: `xml` compiles to the model as run, byte for byte (as MJB)
  bool exact = true;
};

// MJCF of `m`, a model from LoadModelFile / LoadModelString / CopyModel
// loaded while a hook was set: the source text unchanged when it compiles
// to the same model and names no other file (every experiment's model);
// otherwise MuJoCo's mj_saveLastXML of `m`, with its current values and
// includes expanded (the file stands alone), but numbers to 6 significant
// digits and without changes it cannot express (a body mass set over its
// geoms'), so then `exact` says whether it still compiles to `m`. Throws
// pg::Error when m's source is unknown or MuJoCo refuses.
ModelMjcf ModelXml(const mjModel* m);

// Sets the hook (and starts recording sources); null clears it. The hook
// may throw pg::Error (a write that failed): Start() passes it on.
void SetModelWriteHook(std::function<void(const ModelMjcf&)> hook);

// Whether the hook has been given a model since it was set.
bool ModelWriteDone();

// Called by Simulation::Start: with a hook set, the first call gives it
// ModelXml(m); every call then throws ModelWritten. No-op otherwise.
void NoteModelStarted(const mjModel* m);

}  // namespace pg

#endif  // PG_SIM_MODEL_WRITER_H_
