// --write-mjcf FILE: an experiment resolves and checks its parameters as
// for a run, builds its model and writes the MJCF of the first model it
// would simulate (src/sim/model_writer.h) to FILE, then exits without
// running, without a run folder and without other files.
#ifndef PG_IO_WRITE_MJCF_H_
#define PG_IO_WRITE_MJCF_H_

#include <functional>
#include <string>

#include "src/io/experiment.h"

namespace pg {

// Throws pg::Error naming `path` when it cannot become a file: its folder
// is missing or no folder, or `path` is a folder. Creates nothing.
void CheckModelFileWritable(const std::string& path);

// With the model hook set: `resolve` (resolves and checks `params`, as
// for a run), then `run` with a scratch run folder (removed afterwards)
// until the first Simulation starts; that model's MJCF goes to `path`
// atomically (a failed write leaves nothing under its name). Returns the
// exit code: 0 written, 2 an error (printed, naming the file or key) or no
// model simulated.
int WriteExperimentModel(const std::string& path, const ExperimentSpec& spec,
                         const ParamSet& params, bool quiet,
                         const std::function<void()>& resolve,
                         const std::function<void(RunContext&)>& run);

}  // namespace pg

#endif  // PG_IO_WRITE_MJCF_H_
