// The formation experiment's video: an overview and a top view, the
// interaction graph's edges between the drones (bearing mode) or the
// leaders' hull, the followers' neighbour triangles and their set-points
// (containment), with the phase and the error on the overlay.
#ifndef EXPERIMENTS_FORMATION_VIDEO_H_
#define EXPERIMENTS_FORMATION_VIDEO_H_

#include <memory>
#include <string>
#include <vector>

#include "experiments/formation/scenario.h"
#include "src/render/recorder.h"

namespace pg::formation_exp {

std::unique_ptr<Recorder> MakeRecorder(const Flight& flight,
                                       const std::string& path,
                                       const VideoOptions& options);
std::vector<std::string> OverlayLines(const Flight& flight);

}  // namespace pg::formation_exp

#endif  // EXPERIMENTS_FORMATION_VIDEO_H_
