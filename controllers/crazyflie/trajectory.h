// Uploaded trajectories of the high-level commander (crazyflie-firmware
// pptraj.c, commit 2a18fc29): pieces of four 7th-order polynomials (x, y, z
// [m], yaw [rad]) in seconds from each piece's start, as they sit in the
// drone's 4096-byte trajectory memory (per piece 4 x 8 float32
// coefficients, then the duration: 132 bytes), flown with a time scale and,
// for relative starts, shifted to the current position (and turned by the
// yaw difference, about the origin, before the shift: traj_eval_transform).
#ifndef CONTROLLERS_CRAZYFLIE_TRAJECTORY_H_
#define CONTROLLERS_CRAZYFLIE_TRAJECTORY_H_

#include <array>
#include <vector>

namespace pg::cf {

struct TrajectoryPiece {
  std::array<std::array<double, 8>, 4> c{};  // x, y, z, yaw; c[a][k] t^k
  double duration = 0;                       // [s]
};

inline constexpr int kTrajectoryMemoryBytes = 4096;  // TRAJECTORY_MEMORY_SIZE
inline constexpr int kTrajectoryPieceBytes = 132;    // sizeof(struct poly4d)
inline constexpr int kTrajectoryDefinitions = 31;  // NUM_TRAJECTORY_DEFINITIONS

struct PiecewiseTrajectory {
  std::vector<TrajectoryPiece> pieces;
  double t_begin = 0, timescale = 1;
  std::array<double, 3> shift{};
  double shift_yaw = 0;  // [rad]
  // pptraj.c piecewise_eval at time t [s]: the piece whose stretched span
  // holds t, then traj_eval_transform; after the end the last piece's end
  // point with zero derivatives
  void Eval(double t, double pos[4], double vel[4], double acc[4]) const;
};

// pieces read from float32 memory at byte `offset` (false if they do not
// fit or the offset is not float-aligned)
bool ReadPieces(const std::vector<float>& memory, int offset, int n_pieces,
                std::vector<TrajectoryPiece>& out);

}  // namespace pg::cf

#endif  // CONTROLLERS_CRAZYFLIE_TRAJECTORY_H_
